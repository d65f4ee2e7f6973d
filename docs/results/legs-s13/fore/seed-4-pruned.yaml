ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:fore, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-4
  config: /work/s13/legs/fore005/seed-4/config.yaml
  world: rail:fore
  generation: 49
  individual: 636
  fitness: 0.7390365891920383
  unpruned_fitness: 0.7581822477149891
  unpruned_size:
  - 2
  - 31
  prune_evaluations: 38
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.156465170476238}
- {id: 6, role: output, label: CTr-motor, bias: -0.20172096286857258}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, bias: -0.9856600197718028}
- {id: 9, role: hidden, bias: 0.5263956069868962}
synapses:
- {from: 1, to: 5, weight: -0.26731818309005195}
- {from: 3, to: 5, weight: -2.242251419980213}
- {from: 9, to: 5, weight: -1.9724278383685725}
- {from: 1, to: 6, weight: 1.5680401575695573}
- {from: 5, to: 6, weight: -0.025702901610358153}
- {from: 7, to: 6, weight: -0.22600894372533004}
- {from: 8, to: 6, weight: 0.6490144928401969}
- {from: 1, to: 7, weight: 0.9992894340690107}
- {from: 3, to: 7, weight: -0.19019986476556516}
- {from: 4, to: 7, weight: 2.092640949724997}
- {from: 7, to: 7, weight: 1.1852654066154176}
- {from: 8, to: 7, weight: 1.3045936987435403}
- {from: 9, to: 7, weight: 2.8917830366172788}
- {from: 3, to: 8, weight: -3.9451441499352495}
- {from: 4, to: 8, weight: 1.7370079718993945}
- {from: 5, to: 8, weight: -1.8025078939222603}
- {from: 7, to: 8, weight: 0.887347319067562}
- {from: 3, to: 9, weight: -4.11471977764494}
- {from: 4, to: 9, weight: 1.416435763621445}
- {from: 6, to: 9, weight: 3.3400089981012404}
- {from: 7, to: 9, weight: 1.7438264618047143}
- {from: 8, to: 9, weight: -1.9035285955685781}
- {from: 9, to: 9, weight: 2.680842945197267}
