ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:hind, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-4
  config: /work/s13/legs/hind45/seed-4/config.yaml
  world: rail:hind
  generation: 49
  individual: 651
  fitness: 0.0010165212062194272
  unpruned_fitness: 6.260519404601046e-06
  unpruned_size:
  - 0
  - 9
  prune_evaluations: 6
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.40711232015744525}
- {id: 6, role: output, label: CTr-motor, bias: 0.006143964132622581}
- {id: 7, role: output, label: FTi-motor, bias: 0.033964597667335235}
synapses:
- {from: 1, to: 6, weight: -3.1521851122799913}
- {from: 3, to: 6, weight: -2.841935617774574}
- {from: 6, to: 7, weight: -2.276258541454787}
