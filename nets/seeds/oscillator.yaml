ens3-net: 1
name: oscillator
description: two-neuron oscillator (neurons 8, 9) driving TC and CTr, no sensory feedback
meta:
  seed: oscillator
  params:
    self_8: 1.4
    self_9: 1.6
    cross: 0.35
    motor_weight: 1.0
    kick: 0.01
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, label: osc-8, bias: 0.01}
- {id: 9, role: hidden, label: osc-9}
synapses:
- {from: 8, to: 5, weight: 1.0}
- {from: 9, to: 6, weight: 1.0}
- {from: 8, to: 8, weight: 1.4}
- {from: 9, to: 8, weight: 0.35}
- {from: 8, to: 9, weight: -0.35}
- {from: 9, to: 9, weight: 1.6}
