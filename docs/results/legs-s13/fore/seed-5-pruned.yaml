ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:fore, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-5
  config: /work/s13/legs/fore005/seed-5/config.yaml
  world: rail:fore
  generation: 49
  individual: 643
  fitness: 0.6288964997932955
  unpruned_fitness: 0.6244380936896509
  unpruned_size:
  - 1
  - 15
  prune_evaluations: 12
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.7844106382115745}
- {id: 6, role: output, label: CTr-motor, bias: -0.1424055365705293}
- {id: 7, role: output, label: FTi-motor, bias: -0.11800506083676128}
synapses:
- {from: 4, to: 5, weight: 2.868360006540522}
- {from: 6, to: 5, weight: -0.7101675674732798}
- {from: 7, to: 5, weight: -3.311919755070392}
- {from: 1, to: 6, weight: 4.069821074832409}
- {from: 5, to: 6, weight: -1.4063284999497114}
- {from: 1, to: 7, weight: -0.6917122741476358}
- {from: 2, to: 7, weight: 2.9288475503200844}
