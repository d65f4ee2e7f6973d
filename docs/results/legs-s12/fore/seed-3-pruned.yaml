ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:fore, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-3
  config: /work/s12/legs/fore/seed-3/config.yaml
  world: rail:fore
  generation: 49
  individual: 550
  fitness: 0.8935727473820034
  unpruned_fitness: 0.7819829233296947
  unpruned_size:
  - 2
  - 25
  prune_evaluations: 29
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.2920408957568701}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: -0.04062490418797475}
- {id: 8, role: hidden, bias: -0.2665625650729588}
synapses:
- {from: 5, to: 5, weight: 1.1142623624265133}
- {from: 7, to: 5, weight: -0.4447470789536998}
- {from: 8, to: 5, weight: 1.2366281552556666}
- {from: 1, to: 6, weight: 3.6180300890625077}
- {from: 4, to: 6, weight: 2.064971947881852}
- {from: 6, to: 6, weight: 3.342647947760403}
- {from: 7, to: 6, weight: -4.580057465591958}
- {from: 3, to: 7, weight: 2.6463482849813724}
- {from: 8, to: 7, weight: -2.262841868700717}
- {from: 1, to: 8, weight: -2.204213188433949}
- {from: 2, to: 8, weight: -3.6284293803138663}
