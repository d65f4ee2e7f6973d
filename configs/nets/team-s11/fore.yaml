ens3-net: 1
name: empty-pruned
description: input and output neurons of a rail:fore world, no synapses
meta:
  seed: empty
  params:
    world: rail:fore
  generation: 24
  individual: 94
  fitness: 0.27413822036710644
  unpruned_fitness: 0.5772110566507781
  unpruned_size:
  - 0
  - 13
  prune_evaluations: 15
  population: fore
  parent: 72
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.8276179459035555}
- {id: 6, role: output, label: CTr-motor, bias: -0.7590088077819728}
- {id: 7, role: output, label: FTi-motor, bias: 2.024125451008768}
- {id: 8, role: hidden, label: iface-1, protected: true}
- {id: 9, role: hidden, label: iface-2, protected: true}
synapses:
- {from: 1, to: 5, weight: 0.0801297938475315}
- {from: 2, to: 5, weight: -0.9877917712705536}
- {from: 3, to: 5, weight: -0.9434120723701851}
- {from: 4, to: 5, weight: 5.928460389801944}
- {from: 8, to: 5, weight: -0.5662932571324185}
- {from: 9, to: 5, weight: -2.145391279262732}
- {from: 1, to: 6, weight: 8.32553483950919}
- {from: 2, to: 6, weight: 1.6787446171991274}
- {from: 4, to: 6, weight: -1.0567631176131382}
- {from: 5, to: 6, weight: -0.7165668950851849}
- {from: 7, to: 6, weight: -1.8132460805946127}
- {from: 9, to: 6, weight: -0.5680587491188511}
- {from: 1, to: 7, weight: -1.9855570441026646}
- {from: 3, to: 7, weight: 1.9509921986641634}
- {from: 5, to: 7, weight: 0.8900324018713744}
- {from: 7, to: 7, weight: -0.18043372611836844}
- {from: 8, to: 7, weight: 0.17936984255822572}
- {from: 9, to: 7, weight: 1.0672884011773345}
