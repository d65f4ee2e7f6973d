ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:hind, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-1
  config: /work/s13/legs/hind/seed-1/config.yaml
  world: rail:hind
  generation: 49
  individual: 578
  fitness: 0.8865203418478996
  unpruned_fitness: 0.881510698676832
  unpruned_size:
  - 1
  - 18
  prune_evaluations: 14
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.0542763498553227}
- {id: 6, role: output, label: CTr-motor, bias: -0.12600810257292575}
- {id: 7, role: output, label: FTi-motor, bias: 0.4285019419352964}
synapses:
- {from: 1, to: 5, weight: -0.5781256734245324}
- {from: 2, to: 5, weight: -2.7587225398643653}
- {from: 5, to: 5, weight: 1.4746132081741021}
- {from: 2, to: 6, weight: -0.5278681304241558}
- {from: 3, to: 6, weight: -1.7312926119250025}
- {from: 5, to: 6, weight: 1.8807027900343098}
- {from: 6, to: 6, weight: 1.4073852709497046}
- {from: 7, to: 6, weight: 1.1596521489375955}
- {from: 1, to: 7, weight: 2.5057394257638896}
- {from: 3, to: 7, weight: -1.5107781784892498}
- {from: 4, to: 7, weight: 2.3476462608143067}
