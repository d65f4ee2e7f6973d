ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:hind, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-3
  config: /work/s12/legs/hind/seed-3/config.yaml
  world: rail:hind
  generation: 49
  individual: 589
  fitness: 0.975234426548805
  unpruned_fitness: 0.937991441279582
  unpruned_size:
  - 3
  - 28
  prune_evaluations: 29
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor, bias: -0.8770702526690749}
- {id: 7, role: output, label: FTi-motor, bias: 1.0124526328937085}
- {id: 8, role: hidden, bias: 0.404994587980532}
- {id: 9, role: hidden, bias: 0.6565776428401849}
- {id: 10, role: hidden, bias: 0.5426348878837524}
synapses:
- {from: 1, to: 5, weight: 1.1443101180829456}
- {from: 2, to: 5, weight: -1.553617153784246}
- {from: 3, to: 5, weight: -0.5717392282234001}
- {from: 9, to: 5, weight: -1.9098134033074197}
- {from: 1, to: 6, weight: 3.837333066878619}
- {from: 4, to: 6, weight: -1.1934954548340624}
- {from: 3, to: 7, weight: -2.953371967293104}
- {from: 4, to: 7, weight: 3.2107001964612385}
- {from: 10, to: 7, weight: -2.69576144293786}
- {from: 1, to: 8, weight: -1.9446337329525565}
- {from: 5, to: 8, weight: 0.6810391358007712}
- {from: 6, to: 8, weight: 2.879193284043872}
- {from: 1, to: 9, weight: -1.1534379161083401}
- {from: 8, to: 9, weight: 2.9787791862214696}
- {from: 10, to: 9, weight: 2.0855232217447464}
- {from: 6, to: 10, weight: 1.847085168847856}
- {from: 8, to: 10, weight: 2.234154524851834}
