ens3-net: 1
name: empty-pruned
description: input and output neurons of a rail:hind world, no synapses
meta:
  seed: empty
  params:
    world: rail:hind
  generation: 24
  individual: 111
  fitness: 0.21235112300219874
  unpruned_fitness: 0.8926554921577242
  unpruned_size:
  - 0
  - 14
  prune_evaluations: 13
  population: hind
  parent: 94
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.08046199029305379}
- {id: 6, role: output, label: CTr-motor, bias: -0.24968053743058347}
- {id: 7, role: output, label: FTi-motor, bias: 0.6922395936072906}
- {id: 8, role: hidden, label: iface-1, protected: true}
- {id: 9, role: hidden, label: iface-2, protected: true}
synapses:
- {from: 1, to: 5, weight: -0.3396278855363841}
- {from: 2, to: 5, weight: -1.6308204648693565}
- {from: 3, to: 5, weight: -0.7502648909027194}
- {from: 4, to: 5, weight: 2.103410739780021}
- {from: 5, to: 5, weight: 1.6462024978847931}
- {from: 8, to: 5, weight: -0.40957842816093476}
- {from: 9, to: 5, weight: 0.0}
- {from: 3, to: 6, weight: -0.8848228644444327}
- {from: 4, to: 6, weight: -1.6548400105515055}
- {from: 5, to: 6, weight: 3.8434233931620243}
- {from: 6, to: 6, weight: -1.1822632113143674}
- {from: 8, to: 6, weight: -0.8936666311324278}
- {from: 9, to: 6, weight: 2.3977188282362403}
- {from: 1, to: 7, weight: 3.9047427993115944}
- {from: 2, to: 7, weight: 0.14107669885639262}
- {from: 3, to: 7, weight: 2.9964965465164304}
- {from: 4, to: 7, weight: 4.391271540975876}
- {from: 5, to: 7, weight: 0.22020121445330929}
- {from: 7, to: 7, weight: 0.9639009134443989}
- {from: 8, to: 7, weight: 0.0}
- {from: 9, to: 7, weight: 3.4390083188376916}
