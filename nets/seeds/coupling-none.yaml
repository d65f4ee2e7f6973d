ens3-net: 1
name: coupling-none
description: no coupling synapses
meta:
  coupling: true
neurons:
- {id: 1, role: input, label: R1.TC-angle}
- {id: 2, role: input, label: R1.CTr-angle}
- {id: 3, role: input, label: R1.FTi-angle}
- {id: 4, role: input, label: R1.foot}
- {id: 5, role: input, label: R2.TC-angle}
- {id: 6, role: input, label: R2.CTr-angle}
- {id: 7, role: input, label: R2.FTi-angle}
- {id: 8, role: input, label: R2.foot}
- {id: 9, role: input, label: R3.TC-angle}
- {id: 10, role: input, label: R3.CTr-angle}
- {id: 11, role: input, label: R3.FTi-angle}
- {id: 12, role: input, label: R3.foot}
- {id: 13, role: input, label: L1.TC-angle}
- {id: 14, role: input, label: L1.CTr-angle}
- {id: 15, role: input, label: L1.FTi-angle}
- {id: 16, role: input, label: L1.foot}
- {id: 17, role: input, label: L2.TC-angle}
- {id: 18, role: input, label: L2.CTr-angle}
- {id: 19, role: input, label: L2.FTi-angle}
- {id: 20, role: input, label: L2.foot}
- {id: 21, role: input, label: L3.TC-angle}
- {id: 22, role: input, label: L3.CTr-angle}
- {id: 23, role: input, label: L3.FTi-angle}
- {id: 24, role: input, label: L3.foot}
- {id: 25, role: output, label: R1.iface-1}
- {id: 26, role: output, label: R1.iface-2}
- {id: 27, role: output, label: R2.iface-1}
- {id: 28, role: output, label: R2.iface-2}
- {id: 29, role: output, label: R3.iface-1}
- {id: 30, role: output, label: R3.iface-2}
- {id: 31, role: output, label: L1.iface-1}
- {id: 32, role: output, label: L1.iface-2}
- {id: 33, role: output, label: L2.iface-1}
- {id: 34, role: output, label: L2.iface-2}
- {id: 35, role: output, label: L3.iface-1}
- {id: 36, role: output, label: L3.iface-2}
synapses: []
