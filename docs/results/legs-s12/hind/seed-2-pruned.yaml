ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:hind, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-2
  config: /work/s12/legs/hind/seed-2/config.yaml
  world: rail:hind
  generation: 49
  individual: 637
  fitness: 0.9772743522375873
  unpruned_fitness: 0.970108823459513
  unpruned_size:
  - 2
  - 23
  prune_evaluations: 23
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor, bias: -1.4542597371011712}
- {id: 7, role: output, label: FTi-motor}
- {id: 9, role: hidden, bias: 0.6445011079110068}
synapses:
- {from: 2, to: 5, weight: -1.540738189115502}
- {from: 3, to: 5, weight: 1.6263690073510833}
- {from: 9, to: 5, weight: -0.4149284329626415}
- {from: 5, to: 6, weight: 0.9308916766721231}
- {from: 7, to: 6, weight: 1.2813324681189124}
- {from: 9, to: 6, weight: 0.5070750245238911}
- {from: 1, to: 7, weight: -0.3459540124655412}
- {from: 2, to: 7, weight: -1.6881999577798164}
- {from: 3, to: 7, weight: 0.7821110568890748}
- {from: 4, to: 7, weight: 0.4665067618384242}
- {from: 7, to: 7, weight: 0.4690554636206915}
- {from: 2, to: 9, weight: 0.3880974433431166}
- {from: 3, to: 9, weight: 3.239158792295653}
- {from: 6, to: 9, weight: 2.7363200031647765}
- {from: 7, to: 9, weight: -1.694703535121876}
