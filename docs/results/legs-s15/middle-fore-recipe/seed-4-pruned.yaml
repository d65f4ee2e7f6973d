ens3-net: 1
name: seed-4-gen69-pruned
description: best of generation 69 of run seed-4 (rail:middle, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-4
  config: /work/s14/middle70c/run/seed-4/config.yaml
  world: rail:middle
  generation: 69
  individual: 812
  fitness: 0.503168157013357
  unpruned_fitness: 0.503168157013357
  unpruned_size:
  - 0
  - 8
  prune_evaluations: 10
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.33952243688867356}
- {id: 6, role: output, label: CTr-motor, bias: -0.7045282904799341}
- {id: 7, role: output, label: FTi-motor, bias: 0.2694296546295971}
synapses:
- {from: 6, to: 5, weight: -5.70706084999147}
- {from: 7, to: 5, weight: 1.786654393979256}
- {from: 1, to: 6, weight: 0.7390571572789906}
- {from: 4, to: 6, weight: -1.2456239527327755}
- {from: 5, to: 6, weight: 1.5136926154443813}
- {from: 6, to: 6, weight: 1.658690233883454}
- {from: 3, to: 7, weight: 1.2517564054046733}
- {from: 5, to: 7, weight: 2.3545586033493424}
