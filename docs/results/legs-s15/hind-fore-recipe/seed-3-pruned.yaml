ens3-net: 1
name: seed-3-gen69-pruned
description: best of generation 69 of run seed-3 (rail:hind, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-3
  config: /work/s14/hind70c/run/seed-3/config.yaml
  world: rail:hind
  generation: 69
  individual: 816
  fitness: 1.0164894685175425
  unpruned_fitness: 1.0164894685175425
  unpruned_size:
  - 1
  - 17
  prune_evaluations: 14
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.3148985532598616}
- {id: 6, role: output, label: CTr-motor, bias: -0.8697484410480749}
- {id: 7, role: output, label: FTi-motor, bias: 0.3147646408585703}
synapses:
- {from: 1, to: 5, weight: 3.0049747651333565}
- {from: 4, to: 5, weight: 5.0717002842968695}
- {from: 6, to: 5, weight: -1.7572816282228723}
- {from: 1, to: 6, weight: 2.3315165509353055}
- {from: 2, to: 6, weight: -1.5611102208257943}
- {from: 3, to: 6, weight: 2.694922096220015}
- {from: 4, to: 6, weight: -0.9293301154042504}
- {from: 6, to: 6, weight: 1.4596533266911527}
- {from: 7, to: 6, weight: 0.309506501224056}
- {from: 2, to: 7, weight: -2.953622074242999}
- {from: 7, to: 7, weight: 0.1770020172024008}
