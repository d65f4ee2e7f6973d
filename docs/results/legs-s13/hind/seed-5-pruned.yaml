ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:hind, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-5
  config: /work/s13/legs/hind45/seed-5/config.yaml
  world: rail:hind
  generation: 49
  individual: 597
  fitness: 0.0009341628606258428
  unpruned_fitness: 0.0006372805149414594
  unpruned_size:
  - 0
  - 11
  prune_evaluations: 7
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.3107999730536008}
- {id: 6, role: output, label: CTr-motor, bias: -0.19568261664349876}
- {id: 7, role: output, label: FTi-motor, bias: -0.22265589445658895}
synapses:
- {from: 7, to: 5, weight: -1.7842419941585577}
- {from: 4, to: 7, weight: 2.705450510238083}
- {from: 5, to: 7, weight: -6.973976081177805}
