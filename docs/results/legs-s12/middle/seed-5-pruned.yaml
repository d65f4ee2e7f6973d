ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:middle, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-5
  config: /work/s12/legs/middle/seed-5/config.yaml
  world: rail:middle
  generation: 49
  individual: 627
  fitness: 0.6500803100868817
  unpruned_fitness: 0.56367811434806
  unpruned_size:
  - 2
  - 29
  prune_evaluations: 36
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.13031654750581437}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: -0.7536832042043045}
- {id: 8, role: hidden, bias: 2.020866323987083}
synapses:
- {from: 1, to: 5, weight: -2.481574718280335}
- {from: 7, to: 5, weight: -1.2898350243753378}
- {from: 8, to: 5, weight: -2.816415661877928}
- {from: 1, to: 6, weight: 0.32571336553677765}
- {from: 3, to: 6, weight: -0.1011242700835997}
- {from: 6, to: 6, weight: 0.6755719120902228}
- {from: 5, to: 7, weight: -1.920037366200547}
- {from: 7, to: 7, weight: 1.1894825422615556}
- {from: 8, to: 7, weight: 0.565217325453004}
- {from: 2, to: 8, weight: 1.1799267906935038}
- {from: 3, to: 8, weight: -2.3785728116563827}
- {from: 5, to: 8, weight: -2.2298856648629637}
- {from: 6, to: 8, weight: 1.4172285567460718}
- {from: 7, to: 8, weight: -1.5551427379689864}
