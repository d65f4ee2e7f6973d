ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:fore, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-1
  config: /work/s13/legs/fore005/seed-1/config.yaml
  world: rail:fore
  generation: 49
  individual: 578
  fitness: 0.7824670388980428
  unpruned_fitness: 0.7375471882283319
  unpruned_size:
  - 2
  - 24
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.875093960700211}
- {id: 6, role: output, label: CTr-motor, bias: -0.22377724857905648}
- {id: 7, role: output, label: FTi-motor, bias: -0.12924880396678623}
- {id: 9, role: hidden, bias: 0.20123847250416577}
- {id: 10, role: hidden, bias: 1.4361787962859522}
synapses:
- {from: 3, to: 5, weight: 1.5472589902543956}
- {from: 9, to: 5, weight: -6.321392453835054}
- {from: 1, to: 6, weight: 2.907185410477697}
- {from: 9, to: 6, weight: -0.9672616897605708}
- {from: 10, to: 6, weight: 1.1852711137818244}
- {from: 2, to: 7, weight: 0.8519200869958274}
- {from: 5, to: 7, weight: -1.5800375876783468}
- {from: 7, to: 7, weight: 0.5085024978319604}
- {from: 9, to: 7, weight: -2.08942576723756}
- {from: 10, to: 7, weight: 3.1294580108698433}
- {from: 1, to: 9, weight: -2.458854807795179}
- {from: 2, to: 9, weight: 1.8517071296706236}
- {from: 6, to: 9, weight: 2.9478253842230497}
- {from: 10, to: 9, weight: 0.7924443353499687}
- {from: 2, to: 10, weight: 3.1083472617011063}
- {from: 6, to: 10, weight: 1.7948219220529649}
