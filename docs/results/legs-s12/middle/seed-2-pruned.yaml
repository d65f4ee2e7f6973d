ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:middle, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-2
  config: /work/s12/legs/middle/seed-2/config.yaml
  world: rail:middle
  generation: 49
  individual: 666
  fitness: 0.680902241577476
  unpruned_fitness: 0.5504501069154559
  unpruned_size:
  - 1
  - 17
  prune_evaluations: 17
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.43932489090620175}
- {id: 6, role: output, label: CTr-motor, bias: 0.42300468160470894}
- {id: 7, role: output, label: FTi-motor, bias: 0.6419096800555552}
- {id: 9, role: hidden, bias: -1.5309741912446797}
synapses:
- {from: 1, to: 5, weight: 3.4572110349465257}
- {from: 2, to: 5, weight: -2.7218286588093394}
- {from: 3, to: 5, weight: 0.9520897487549601}
- {from: 4, to: 5, weight: 1.3678637864285057}
- {from: 9, to: 5, weight: 4.258704799562665}
- {from: 1, to: 6, weight: 1.6813034331716763}
- {from: 5, to: 7, weight: -5.668486193606902}
- {from: 4, to: 9, weight: 2.446793621449172}
- {from: 7, to: 9, weight: 0.5065830005309941}
