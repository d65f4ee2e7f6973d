ens3-net: 1
name: seed-3-gen69-pruned
description: best of generation 69 of run seed-3 (rail:middle, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-3
  config: /work/s14/middle70c/run/seed-3/config.yaml
  world: rail:middle
  generation: 69
  individual: 831
  fitness: 0.5731286171145566
  unpruned_fitness: 0.5631149889542473
  unpruned_size:
  - 1
  - 14
  prune_evaluations: 18
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.9852277850349553}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: 0.10181664318300676}
- {id: 8, role: hidden, bias: 1.4292418916923655}
synapses:
- {from: 4, to: 5, weight: 3.1860100416535753}
- {from: 5, to: 5, weight: 1.2784326199168912}
- {from: 7, to: 5, weight: -3.857093242483119}
- {from: 8, to: 5, weight: -0.3424452512038017}
- {from: 2, to: 6, weight: -2.6377262668423604}
- {from: 8, to: 6, weight: 1.4936572002036161}
- {from: 4, to: 8, weight: -0.6274606387462583}
- {from: 5, to: 8, weight: 3.1670901938648806}
- {from: 8, to: 8, weight: 1.0568599967115295}
