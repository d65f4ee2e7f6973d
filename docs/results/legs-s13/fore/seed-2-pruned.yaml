ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:fore, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-2
  config: /work/s13/legs/fore005/seed-2/config.yaml
  world: rail:fore
  generation: 49
  individual: 671
  fitness: 0.6809146976700563
  unpruned_fitness: 0.6887957345193753
  unpruned_size:
  - 2
  - 24
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.0475696505746646}
- {id: 6, role: output, label: CTr-motor, bias: -0.39152245696672616}
- {id: 7, role: output, label: FTi-motor, bias: 0.3721162064195013}
- {id: 8, role: hidden, bias: 0.4039247280472882}
- {id: 9, role: hidden, bias: -1.9658935040472256}
synapses:
- {from: 8, to: 5, weight: -2.846608446415016}
- {from: 2, to: 6, weight: -1.8700131140490013}
- {from: 4, to: 6, weight: 1.7802048415065062}
- {from: 8, to: 6, weight: 2.6161404866614455}
- {from: 9, to: 6, weight: 1.6346154952896863}
- {from: 6, to: 7, weight: 2.3251574766128646}
- {from: 3, to: 8, weight: -7.0056940703698025}
- {from: 7, to: 8, weight: 1.4925259612688828}
- {from: 8, to: 8, weight: 1.3638126235427863}
- {from: 9, to: 8, weight: 0.5690166744987075}
- {from: 1, to: 9, weight: 0.40704986416047223}
- {from: 4, to: 9, weight: 2.620859799158577}
- {from: 8, to: 9, weight: -1.6732425357091294}
