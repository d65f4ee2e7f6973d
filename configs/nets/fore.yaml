ens3-net: 1
name: rail-fore
description: 'fore leg from the exploration recipe (docs/thesis_method.md section 3): paced_distance alone
  from the empty net, then 30 generations seeded with that net with a penalty for oscillating under held
  sensors, pruned; steps about 0.83 /s, 0.053 ul/s on flat'
meta:
  generation: 29
  individual: 358
  fitness: 0.799963738014485
  unpruned_fitness: 0.7930707252247648
  unpruned_size:
  - 1
  - 11
  prune_evaluations: 13
  world: rail:fore
  config: exploration (paced_distance; stage 2 with a held-sensor penalty), not a shipped config
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.3805983151522463}
- {id: 6, role: output, label: CTr-motor, bias: -0.5785397726668664}
- {id: 7, role: output, label: FTi-motor, bias: -0.44447080302387854}
- {id: 9, role: hidden, bias: -0.08020451298014417}
synapses:
- {from: 7, to: 5, weight: -1.5289795775732975}
- {from: 6, to: 6, weight: 0.5953598168223156}
- {from: 7, to: 6, weight: -1.43201534259382}
- {from: 9, to: 6, weight: -1.97880501055068}
- {from: 9, to: 7, weight: -2.5317841750112047}
- {from: 1, to: 9, weight: -2.119942580547093}
- {from: 2, to: 9, weight: -2.009576264507238}
- {from: 5, to: 9, weight: 0.2058587311446772}
