ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:middle, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-2
  config: /work/s13/legs/middle/seed-2/config.yaml
  world: rail:middle
  generation: 49
  individual: 667
  fitness: 0.6041886836033585
  unpruned_fitness: 0.5427567841433837
  unpruned_size:
  - 1
  - 20
  prune_evaluations: 14
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.2336892123369125}
- {id: 6, role: output, label: CTr-motor, bias: -0.8290503684590214}
- {id: 7, role: output, label: FTi-motor, bias: -0.5331522135831677}
synapses:
- {from: 4, to: 5, weight: 2.237930257469056}
- {from: 5, to: 5, weight: 2.446942007967742}
- {from: 6, to: 5, weight: -2.0184145337529142}
- {from: 4, to: 6, weight: 1.1820704817823573}
- {from: 7, to: 6, weight: -1.9273848834837217}
- {from: 3, to: 7, weight: 0.707645307178105}
- {from: 5, to: 7, weight: -1.698270865445826}
- {from: 6, to: 7, weight: -0.5820402558770996}
