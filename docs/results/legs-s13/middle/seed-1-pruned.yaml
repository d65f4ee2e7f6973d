ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:middle, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-1
  config: /work/s13/legs/middle/seed-1/config.yaml
  world: rail:middle
  generation: 49
  individual: 601
  fitness: 0.6267199823287145
  unpruned_fitness: 0.5755330650141146
  unpruned_size:
  - 1
  - 18
  prune_evaluations: 23
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.03854355925370817}
- {id: 6, role: output, label: CTr-motor, bias: -0.5851250550557481}
- {id: 7, role: output, label: FTi-motor, bias: 0.3889517200225072}
- {id: 8, role: hidden, bias: 0.6973637878411205}
synapses:
- {from: 1, to: 5, weight: 2.3440687006278784}
- {from: 2, to: 5, weight: -3.5280815613186904}
- {from: 4, to: 5, weight: 2.042721811074287}
- {from: 5, to: 5, weight: -0.41717158195628945}
- {from: 8, to: 5, weight: -0.775911320641104}
- {from: 1, to: 6, weight: 2.7539865099532874}
- {from: 8, to: 6, weight: 0.8916178494066115}
- {from: 5, to: 7, weight: -1.2970542563764451}
- {from: 6, to: 7, weight: -1.0269680150815819}
- {from: 8, to: 7, weight: 0.17194131536189522}
- {from: 1, to: 8, weight: 1.0181022788145093}
