ens3-net: 1
name: seed-4-gen69-pruned
description: best of generation 69 of run seed-4 (rail:hind, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-4
  config: /work/s14/hind70c/run/seed-4/config.yaml
  world: rail:hind
  generation: 69
  individual: 897
  fitness: 0.6777806594320426
  unpruned_fitness: 0.6783472451882095
  unpruned_size:
  - 0
  - 15
  prune_evaluations: 17
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -2.1379916140175927}
- {id: 6, role: output, label: CTr-motor, bias: 0.7961380436657239}
- {id: 7, role: output, label: FTi-motor, bias: 0.6068575602162166}
synapses:
- {from: 1, to: 5, weight: 2.719865317707359}
- {from: 2, to: 5, weight: -2.3543233401474635}
- {from: 3, to: 5, weight: 1.8114318392909408}
- {from: 4, to: 5, weight: 1.6957880590166765}
- {from: 5, to: 5, weight: -0.7850236732993529}
- {from: 7, to: 5, weight: 1.1655810522095384}
- {from: 1, to: 6, weight: 3.2837744350238416}
- {from: 3, to: 6, weight: 0.07359452419850904}
- {from: 5, to: 6, weight: 0.9789034168242152}
- {from: 7, to: 6, weight: 0.27173439994953796}
- {from: 2, to: 7, weight: -2.2660076214632374}
- {from: 4, to: 7, weight: -2.4119656594749252}
- {from: 6, to: 7, weight: -1.5210104259377484}
