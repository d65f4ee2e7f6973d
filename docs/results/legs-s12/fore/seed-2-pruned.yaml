ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:fore, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-2
  config: /work/s12/legs/fore/seed-2/config.yaml
  world: rail:fore
  generation: 49
  individual: 637
  fitness: 0.5864798292452367
  unpruned_fitness: 0.5728875169590579
  unpruned_size:
  - 3
  - 34
  prune_evaluations: 39
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.590048389049956}
- {id: 6, role: output, label: CTr-motor, bias: -0.12284457367768159}
- {id: 7, role: output, label: FTi-motor, bias: 0.7059568354115092}
- {id: 8, role: hidden, bias: -0.39771366054725826}
- {id: 9, role: hidden}
- {id: 10, role: hidden, bias: 0.47494367602179893}
synapses:
- {from: 6, to: 5, weight: 2.9777236637097197}
- {from: 8, to: 5, weight: -3.8715192116415267}
- {from: 9, to: 5, weight: 0.7217882298866016}
- {from: 1, to: 6, weight: 1.7609994464859167}
- {from: 2, to: 6, weight: -3.8649697799410307}
- {from: 5, to: 6, weight: -1.18644183994613}
- {from: 8, to: 6, weight: 1.2134476333401591}
- {from: 9, to: 6, weight: -1.2280987622062576}
- {from: 10, to: 6, weight: -1.3345881181299455}
- {from: 5, to: 7, weight: -2.5723555007252794}
- {from: 6, to: 7, weight: 1.496650366084789}
- {from: 7, to: 7, weight: 1.530727168627338}
- {from: 8, to: 7, weight: 2.621393024095315}
- {from: 3, to: 8, weight: -4.062508333337386}
- {from: 4, to: 8, weight: -1.9641113103498977}
- {from: 5, to: 8, weight: -1.4973764282399744}
- {from: 1, to: 9, weight: -1.929805974540264}
- {from: 8, to: 9, weight: -1.4863866491911064}
- {from: 9, to: 9, weight: 1.4418532626682723}
- {from: 3, to: 10, weight: 1.7185193745976477}
- {from: 7, to: 10, weight: 3.725970261257597}
- {from: 8, to: 10, weight: -2.115743085811149}
