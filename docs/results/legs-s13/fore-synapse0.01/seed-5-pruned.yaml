ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:fore, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-5
  config: /work/s13/legs/fore/seed-5/config.yaml
  world: rail:fore
  generation: 49
  individual: 579
  fitness: 0.6263654753354272
  unpruned_fitness: 0.6538631130036496
  unpruned_size:
  - 0
  - 10
  prune_evaluations: 12
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.7844106382115745}
- {id: 6, role: output, label: CTr-motor, bias: -0.025622120672813553}
- {id: 7, role: output, label: FTi-motor, bias: -0.11800506083676128}
synapses:
- {from: 4, to: 5, weight: 2.6086722945949017}
- {from: 7, to: 5, weight: -2.7861189294895228}
- {from: 1, to: 6, weight: 4.527423087700765}
- {from: 3, to: 6, weight: -0.42305935032860503}
- {from: 5, to: 6, weight: -1.3649410570282368}
- {from: 1, to: 7, weight: -1.0830119714788828}
- {from: 2, to: 7, weight: 3.9621610165358008}
- {from: 4, to: 7, weight: -0.7707009758886377}
