ens3-net: 1
name: hysteresis-pair
description: two-neuron hysteresis, self-excitation b=2.4, mutual inhibition c=-3.5
meta:
  seed: hysteresis-pair
  params:
    b: 2.4
    c: -3.5
    input_weight: 1.0
neurons:
- {id: 1, role: input, label: I1}
- {id: 2, role: input, label: I2}
- {id: 3, role: output, label: O1}
- {id: 4, role: output, label: O2}
synapses:
- {from: 1, to: 3, weight: 1.0}
- {from: 3, to: 3, weight: 2.4}
- {from: 4, to: 3, weight: -3.5}
- {from: 2, to: 4, weight: 1.0}
- {from: 3, to: 4, weight: -3.5}
- {from: 4, to: 4, weight: 2.4}
