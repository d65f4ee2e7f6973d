ens3-net: 1
name: seed-5-gen69-pruned
description: best of generation 69 of run seed-5 (rail:hind, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-5
  config: /work/s14/hind70c/run/seed-5/config.yaml
  world: rail:hind
  generation: 69
  individual: 848
  fitness: 0.9788488723708847
  unpruned_fitness: 1.0009452988462308
  unpruned_size:
  - 2
  - 23
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.5760973561023334}
- {id: 6, role: output, label: CTr-motor, bias: -0.331156885531973}
- {id: 7, role: output, label: FTi-motor, bias: -0.35424446521778025}
- {id: 8, role: hidden, bias: 0.20471366232206548}
synapses:
- {from: 1, to: 5, weight: 2.5304705510801435}
- {from: 2, to: 5, weight: -3.063597089165828}
- {from: 4, to: 5, weight: 2.5859050773242642}
- {from: 6, to: 5, weight: -2.2186960983403314}
- {from: 1, to: 6, weight: 2.786544531705112}
- {from: 4, to: 6, weight: -0.955483998832897}
- {from: 8, to: 6, weight: -2.028233058374789}
- {from: 4, to: 7, weight: 1.8714169761297375}
- {from: 5, to: 7, weight: 1.7643129525384635}
- {from: 8, to: 7, weight: 1.8457867276635964}
- {from: 1, to: 8, weight: -0.5081840337752468}
