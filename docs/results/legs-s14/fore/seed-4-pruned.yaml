ens3-net: 1
name: seed-4-gen69-pruned
description: best of generation 69 of run seed-4 (rail:fore, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-4
  config: /work/s14/fore70c/run45/seed-4/config.yaml
  world: rail:fore
  generation: 69
  individual: 921
  fitness: 0.856940812353312
  unpruned_fitness: 0.8494646201719225
  unpruned_size:
  - 2
  - 27
  prune_evaluations: 31
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.156465170476238}
- {id: 6, role: output, label: CTr-motor, bias: -0.20172096286857258}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, bias: -0.9768069273214932}
- {id: 9, role: hidden, bias: 0.28632039933022857}
synapses:
- {from: 3, to: 5, weight: -1.232958625330174}
- {from: 9, to: 5, weight: -2.0704964045142185}
- {from: 1, to: 6, weight: 1.4532101555450112}
- {from: 8, to: 6, weight: 0.282497496705137}
- {from: 1, to: 7, weight: 1.3876466909562}
- {from: 2, to: 7, weight: -1.7004313037107308}
- {from: 3, to: 7, weight: 0.6514951331562406}
- {from: 4, to: 7, weight: 2.2456521054246865}
- {from: 5, to: 7, weight: 2.5188494229298075}
- {from: 7, to: 7, weight: 2.007606524520701}
- {from: 9, to: 7, weight: 3.494270486477234}
- {from: 2, to: 8, weight: 1.0215025840513752}
- {from: 3, to: 8, weight: -3.9451441499352495}
- {from: 4, to: 8, weight: 1.7370079718993945}
- {from: 6, to: 8, weight: -0.7097895405464968}
- {from: 3, to: 9, weight: -4.11471977764494}
- {from: 4, to: 9, weight: 3.117441317976706}
- {from: 5, to: 9, weight: 0.7075524971798413}
- {from: 6, to: 9, weight: 3.3400089981012404}
- {from: 8, to: 9, weight: -2.1825341631949557}
- {from: 9, to: 9, weight: 2.680842945197267}
