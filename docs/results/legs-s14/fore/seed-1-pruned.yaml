ens3-net: 1
name: seed-1-gen69-pruned
description: best of generation 69 of run seed-1 (rail:fore, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-1
  config: /work/s14/fore70c/run/seed-1/config.yaml
  world: rail:fore
  generation: 69
  individual: 732
  fitness: 0.7549572706830585
  unpruned_fitness: 0.7904802477524254
  unpruned_size:
  - 3
  - 37
  prune_evaluations: 36
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.0641709386412326}
- {id: 6, role: output, label: CTr-motor, bias: 0.38755999308462125}
- {id: 7, role: output, label: FTi-motor, bias: 0.10416592067932523}
- {id: 9, role: hidden, bias: 0.19691141353589553}
- {id: 10, role: hidden, bias: 1.5191120315542084}
synapses:
- {from: 4, to: 5, weight: 0.9812891475248936}
- {from: 9, to: 5, weight: -6.847291347114211}
- {from: 1, to: 6, weight: 3.0429721421498948}
- {from: 9, to: 6, weight: -0.6273989032813805}
- {from: 10, to: 6, weight: 0.6612805844737613}
- {from: 10, to: 7, weight: 3.003866105203968}
- {from: 1, to: 9, weight: -3.099854871762078}
- {from: 2, to: 9, weight: 1.614228215752632}
- {from: 6, to: 9, weight: 3.7179253698933543}
- {from: 9, to: 9, weight: 0.6964222673552705}
- {from: 1, to: 10, weight: 0.5576309632619958}
- {from: 5, to: 10, weight: 0.9029441588542412}
- {from: 9, to: 10, weight: 3.1523588464091943}
