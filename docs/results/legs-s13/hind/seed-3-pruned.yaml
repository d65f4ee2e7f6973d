ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:hind, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-3
  config: /work/s13/legs/hind/seed-3/config.yaml
  world: rail:hind
  generation: 49
  individual: 637
  fitness: 1.0524710894964526
  unpruned_fitness: 1.0533299214973513
  unpruned_size:
  - 0
  - 13
  prune_evaluations: 12
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.0924813059925156}
- {id: 6, role: output, label: CTr-motor, bias: -0.7481173943080177}
- {id: 7, role: output, label: FTi-motor, bias: 0.3696070183001042}
synapses:
- {from: 1, to: 5, weight: 1.7527893960585756}
- {from: 4, to: 5, weight: 4.159652790524258}
- {from: 5, to: 5, weight: 1.1036218921555412}
- {from: 6, to: 5, weight: -1.6068722070869148}
- {from: 1, to: 6, weight: 2.5109767720201646}
- {from: 2, to: 6, weight: 0.5820179231095572}
- {from: 1, to: 7, weight: -0.7137109226958387}
- {from: 4, to: 7, weight: 2.645032474145133}
- {from: 5, to: 7, weight: 0.7680115112929492}
