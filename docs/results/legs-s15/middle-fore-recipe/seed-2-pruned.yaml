ens3-net: 1
name: seed-2-gen69-pruned
description: best of generation 69 of run seed-2 (rail:middle, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-2
  config: /work/s14/middle70c/run/seed-2/config.yaml
  world: rail:middle
  generation: 69
  individual: 895
  fitness: 0.6018653159670051
  unpruned_fitness: 0.6018653159670051
  unpruned_size:
  - 1
  - 19
  prune_evaluations: 23
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.9014546990424273}
- {id: 6, role: output, label: CTr-motor, bias: -0.782107938632943}
- {id: 7, role: output, label: FTi-motor, bias: -0.29509565170447666}
- {id: 9, role: hidden, bias: -0.9581905477507111}
synapses:
- {from: 1, to: 5, weight: 0.13320742288492443}
- {from: 3, to: 5, weight: 2.1186763907842145}
- {from: 4, to: 5, weight: 1.9011068868196648}
- {from: 5, to: 5, weight: 1.6056038906429202}
- {from: 1, to: 6, weight: -1.998506835450566}
- {from: 2, to: 6, weight: -0.7879439462163056}
- {from: 3, to: 6, weight: -0.4331489036089401}
- {from: 4, to: 6, weight: 3.331796126299303}
- {from: 6, to: 6, weight: 1.8404404324901267}
- {from: 7, to: 6, weight: -1.8127877416130471}
- {from: 2, to: 7, weight: 1.4457949548352034}
- {from: 3, to: 7, weight: 1.1641093164986518}
- {from: 4, to: 7, weight: -0.6952221810773827}
- {from: 5, to: 7, weight: -2.742730063113826}
- {from: 9, to: 7, weight: -1.1275681507295992}
- {from: 1, to: 9, weight: 0.4160614378843315}
- {from: 2, to: 9, weight: 1.9117513313505201}
- {from: 5, to: 9, weight: 1.3104582105465574}
- {from: 7, to: 9, weight: -0.774546173696562}
