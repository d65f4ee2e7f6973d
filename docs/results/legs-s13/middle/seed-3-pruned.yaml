ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:middle, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-3
  config: /work/s13/legs/middle/seed-3/config.yaml
  world: rail:middle
  generation: 49
  individual: 616
  fitness: 0.6736702342019038
  unpruned_fitness: 0.6098655583737785
  unpruned_size:
  - 2
  - 25
  prune_evaluations: 29
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.593945596011112}
- {id: 6, role: output, label: CTr-motor, bias: -0.4553031216562483}
- {id: 7, role: output, label: FTi-motor, bias: 0.1642334375586765}
- {id: 8, role: hidden, bias: 1.203784044259181}
- {id: 9, role: hidden, bias: -1.6594013705399453}
synapses:
- {from: 2, to: 5, weight: -1.9162845038134055}
- {from: 4, to: 5, weight: 4.420545876526172}
- {from: 5, to: 5, weight: 1.1595780104161066}
- {from: 7, to: 5, weight: -3.730673095207928}
- {from: 8, to: 5, weight: -0.3424452512038017}
- {from: 9, to: 5, weight: -1.3863396416549856}
- {from: 2, to: 6, weight: 1.1250713621780006}
- {from: 8, to: 6, weight: 2.863431348063849}
- {from: 9, to: 7, weight: -0.4271326433755377}
- {from: 3, to: 8, weight: -0.5163908443158494}
- {from: 4, to: 8, weight: -0.44279965161880186}
- {from: 5, to: 8, weight: 2.9549398423977653}
- {from: 8, to: 8, weight: 0.21895010435132475}
