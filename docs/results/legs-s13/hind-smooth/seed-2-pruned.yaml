ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:hind, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-2
  config: /work/s13/hsmooth/s2/seed-2/config.yaml
  world: rail:hind
  generation: 49
  individual: 663
  fitness: 0.8560900135469293
  unpruned_fitness: 0.8106140127258581
  unpruned_size:
  - 3
  - 34
  prune_evaluations: 39
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.15156525289995848}
- {id: 6, role: output, label: CTr-motor, bias: -0.8045259821950785}
- {id: 7, role: output, label: FTi-motor, bias: 0.5455011958398037}
- {id: 9, role: hidden, bias: -0.2670235917991714}
- {id: 10, role: hidden}
- {id: 11, role: hidden, bias: 0.07856599578219599}
synapses:
- {from: 2, to: 5, weight: -0.8583054046537708}
- {from: 3, to: 5, weight: -1.2149181979198806}
- {from: 5, to: 5, weight: 3.1769578007746606}
- {from: 6, to: 5, weight: -1.6177294675071092}
- {from: 7, to: 5, weight: 1.2475457401184353}
- {from: 9, to: 5, weight: 0.9493554923266894}
- {from: 10, to: 5, weight: -0.7357430803192003}
- {from: 1, to: 6, weight: 1.2771084303645588}
- {from: 9, to: 6, weight: -5.374242497260698}
- {from: 11, to: 6, weight: -0.5351060134404297}
- {from: 3, to: 7, weight: 0.7686638868454363}
- {from: 4, to: 7, weight: 0.7749923574376678}
- {from: 5, to: 7, weight: 0.4851213161610918}
- {from: 6, to: 7, weight: -0.3970412726360524}
- {from: 9, to: 7, weight: 0.6327324230412208}
- {from: 10, to: 7, weight: 1.473766273428957}
- {from: 1, to: 9, weight: 1.1634445747446698}
- {from: 7, to: 9, weight: 0.6446309382800568}
- {from: 11, to: 9, weight: 3.408111671419353}
- {from: 5, to: 10, weight: 3.3369965696009602}
- {from: 5, to: 11, weight: -3.165593750524055}
- {from: 6, to: 11, weight: 0.5852179504154997}
