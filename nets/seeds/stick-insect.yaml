ens3-net: 1
name: stick-insect
description: swing/stance hysteresis driven by TC angle and foot contact (thesis Fig. 11)
meta:
  seed: stick-insect
  params:
    state_self: 1.2
    angle_to_state: 1.4
    contact_to_state: -1.3
    drive: 2.3
    motor_gain: 1.4
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, label: TC-copy}
- {id: 9, role: hidden, label: CTr-copy}
- {id: 10, role: hidden, label: FTi-copy}
- {id: 11, role: hidden, label: contact, bias: -1.0}
- {id: 12, role: hidden, label: swing-state}
- {id: 13, role: hidden, label: TC-drive}
- {id: 14, role: hidden, label: CTr-drive}
- {id: 15, role: hidden, label: FTi-drive}
synapses:
- {from: 13, to: 5, weight: 1.4}
- {from: 14, to: 6, weight: 1.4}
- {from: 15, to: 7, weight: 0.7}
- {from: 1, to: 8, weight: 1.0}
- {from: 2, to: 9, weight: 1.0}
- {from: 3, to: 10, weight: 1.0}
- {from: 4, to: 11, weight: 4.0}
- {from: 8, to: 12, weight: 1.4}
- {from: 11, to: 12, weight: -1.3}
- {from: 12, to: 12, weight: 1.2}
- {from: 12, to: 13, weight: -2.3}
- {from: 12, to: 14, weight: 2.3}
- {from: 12, to: 15, weight: 1.15}
