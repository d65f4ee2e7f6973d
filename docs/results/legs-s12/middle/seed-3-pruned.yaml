ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:middle, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-3
  config: /work/s12/legs/middle/seed-3/config.yaml
  world: rail:middle
  generation: 49
  individual: 552
  fitness: 0.37434189525371264
  unpruned_fitness: 0.33907630069249817
  unpruned_size:
  - 1
  - 19
  prune_evaluations: 8
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.1025002734523135}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: 0.11390161106359348}
synapses:
- {from: 6, to: 5, weight: -2.6232031249905745}
- {from: 7, to: 5, weight: 6.852479131092022}
- {from: 1, to: 6, weight: 1.8645853849758431}
- {from: 3, to: 6, weight: 1.770871477745228}
- {from: 2, to: 7, weight: -3.0397174842699957}
