ens3-net: 1
name: hind-small
description: hind leg evolved on the rail from the empty net (quickstart), then shrunk by neuron and synapse costs
meta:
  seed: empty
  params:
    world: rail:hind
  generation: 74
  individual: 954
  parent: 900
  fitness: 0.7664396829584916
  terms:
    body_height: 0.06987216909390268
    energy: 4.358581798309641
    failed: 0.0
    fallen: 0.0
    forward_distance: 1.1562604596092574
    jerk: 1.8005059371759797
    mean_speed: 0.07708403064061717
    oscillation: 0.17030820152097942
    smooth_oscillation: 0.00896116746172326
    stuck: 0.0
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 2.0657120703919536}
- {id: 6, role: output, label: CTr-motor, bias: -1.7582765527992386}
- {id: 7, role: output, label: FTi-motor, bias: 0.12479903441986602}
- {id: 8, role: hidden, bias: -0.43340976577777157}
synapses:
- {from: 1, to: 5, weight: -3.2994703660689706}
- {from: 4, to: 5, weight: -1.190981224180262}
- {from: 7, to: 5, weight: 1.8129451500029046}
- {from: 8, to: 5, weight: -6.18732910540529}
- {from: 1, to: 6, weight: 0.9564916056017267}
- {from: 2, to: 6, weight: -0.13834560628864523}
- {from: 6, to: 6, weight: -0.6355703582793507}
- {from: 8, to: 6, weight: 1.9992368216696779}
- {from: 1, to: 7, weight: 1.629688803617533}
- {from: 2, to: 7, weight: 1.2586015387261367}
- {from: 5, to: 7, weight: 2.702665604113628}
- {from: 6, to: 7, weight: -4.500980392782087}
- {from: 2, to: 8, weight: -0.20430369191053743}
- {from: 3, to: 8, weight: 1.610977160610374}
- {from: 4, to: 8, weight: -2.2986571154466566}
- {from: 5, to: 8, weight: 2.867810925387246}
- {from: 6, to: 8, weight: -3.8008053567440885}
