ens3-net: 1
name: empty
description: input and output neurons of a rail world, no synapses
meta:
  seed: empty
  params:
    world: rail
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor}
synapses: []
