ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:hind, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-1
  config: /work/s12/legs/hind/seed-1/config.yaml
  world: rail:hind
  generation: 49
  individual: 397
  fitness: 0.9158576572154793
  unpruned_fitness: 0.8926554921577242
  unpruned_size:
  - 0
  - 14
  prune_evaluations: 13
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.2591020072274068}
- {id: 6, role: output, label: CTr-motor, bias: -0.24968053743058347}
- {id: 7, role: output, label: FTi-motor, bias: 0.4285019419352964}
synapses:
- {from: 1, to: 5, weight: -0.6740636578837724}
- {from: 2, to: 5, weight: -2.555617583028568}
- {from: 3, to: 5, weight: -0.7502648909027194}
- {from: 5, to: 5, weight: 1.76787650774052}
- {from: 5, to: 6, weight: 3.8294102823518976}
- {from: 6, to: 6, weight: 2.42427396258431}
- {from: 1, to: 7, weight: 3.317665160899526}
- {from: 2, to: 7, weight: -1.2757433591268108}
- {from: 4, to: 7, weight: 4.391271540975876}
- {from: 5, to: 7, weight: 0.6786613224761828}
- {from: 6, to: 7, weight: -0.6251802686136245}
