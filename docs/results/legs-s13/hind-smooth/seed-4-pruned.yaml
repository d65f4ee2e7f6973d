ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:hind, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-4
  config: /work/s13/hsmooth/s4/seed-4/config.yaml
  world: rail:hind
  generation: 49
  individual: 628
  fitness: 1.0182379066419722
  unpruned_fitness: 0.7287212659003731
  unpruned_size:
  - 3
  - 35
  prune_evaluations: 30
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.34805255000796415}
- {id: 6, role: output, label: CTr-motor, bias: 0.2948501667572567}
- {id: 7, role: output, label: FTi-motor, bias: 1.255816075119674}
- {id: 9, role: hidden, bias: 0.04328268542444384}
synapses:
- {from: 2, to: 5, weight: -1.1653257287130894}
- {from: 7, to: 5, weight: 1.0003848260689927}
- {from: 1, to: 6, weight: 2.4064253367125135}
- {from: 4, to: 6, weight: -1.7108776653506117}
- {from: 1, to: 7, weight: -0.932234805783033}
- {from: 4, to: 7, weight: 0.21807127857411734}
- {from: 5, to: 7, weight: 2.471907537618565}
- {from: 6, to: 7, weight: -0.9011388844048346}
- {from: 9, to: 7, weight: 1.2092987114664344}
- {from: 3, to: 9, weight: -3.5652151539928005}
- {from: 5, to: 9, weight: 0.21484054475086994}
