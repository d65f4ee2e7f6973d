ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:middle, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-4
  config: /work/s12/legs/middle/seed-4/config.yaml
  world: rail:middle
  generation: 49
  individual: 610
  fitness: 0.38129163108722963
  unpruned_fitness: 0.3643432600319487
  unpruned_size:
  - 2
  - 26
  prune_evaluations: 27
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.5110593808473347}
- {id: 6, role: output, label: CTr-motor, bias: 0.6572054246112728}
- {id: 7, role: output, label: FTi-motor, bias: -0.1671728765541473}
- {id: 11, role: hidden}
synapses:
- {from: 7, to: 5, weight: -3.0712749342884234}
- {from: 1, to: 6, weight: 2.501629101370069}
- {from: 3, to: 6, weight: -2.30831136999627}
- {from: 5, to: 6, weight: -2.634711866419279}
- {from: 6, to: 6, weight: 1.5125117961665449}
- {from: 7, to: 6, weight: -1.8751760160776216}
- {from: 1, to: 7, weight: 0.4805938895254949}
- {from: 2, to: 7, weight: 2.4330043430014436}
- {from: 4, to: 7, weight: -3.778864714741251}
- {from: 6, to: 7, weight: 0.036835174428958284}
- {from: 7, to: 7, weight: 4.2831133727762065}
- {from: 11, to: 7, weight: 1.7536205780105019}
- {from: 1, to: 11, weight: 0.9638983732476281}
- {from: 7, to: 11, weight: -0.30117168023953655}
