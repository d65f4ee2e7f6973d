ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:fore, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-3
  config: /work/s13/legs/fore005/seed-3/config.yaml
  world: rail:fore
  generation: 49
  individual: 570
  fitness: 0.8010277802237651
  unpruned_fitness: 0.8177610670551339
  unpruned_size:
  - 1
  - 19
  prune_evaluations: 19
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.19517834387732752}
- {id: 6, role: output, label: CTr-motor, bias: -1.6311725583998178}
- {id: 7, role: output, label: FTi-motor, bias: 0.6622771078201111}
- {id: 8, role: hidden, bias: -0.19674517825267535}
synapses:
- {from: 2, to: 5, weight: -2.2855468569755177}
- {from: 5, to: 5, weight: 2.6032610800593154}
- {from: 6, to: 5, weight: -0.6505093656874061}
- {from: 8, to: 5, weight: 2.078363395549262}
- {from: 1, to: 6, weight: 4.5539205563666645}
- {from: 2, to: 6, weight: -1.1402805751896823}
- {from: 6, to: 6, weight: -0.6869920199794162}
- {from: 8, to: 6, weight: -1.2364000617041413}
- {from: 3, to: 7, weight: -1.3705987510776902}
- {from: 7, to: 7, weight: 1.1278921250904157}
- {from: 8, to: 7, weight: -1.7268280800031095}
- {from: 1, to: 8, weight: -3.316382103379861}
- {from: 7, to: 8, weight: -1.1150563598982337}
