ens3-net: 1
name: seed-5-gen69-pruned
description: best of generation 69 of run seed-5 (rail:fore, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-5
  config: /work/s14/fore70c/run45/seed-5/config.yaml
  world: rail:fore
  generation: 69
  individual: 888
  fitness: 0.7829327429239407
  unpruned_fitness: 0.7859003920875446
  unpruned_size:
  - 2
  - 26
  prune_evaluations: 26
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -2.337585485346671}
- {id: 6, role: output, label: CTr-motor, bias: 0.4738717517008561}
- {id: 7, role: output, label: FTi-motor, bias: 1.303408689438452}
- {id: 8, role: hidden, bias: -0.1996963299467261}
- {id: 9, role: hidden, bias: 0.8706967884558535}
synapses:
- {from: 4, to: 5, weight: 3.866058438007529}
- {from: 6, to: 5, weight: -2.4515982436746033}
- {from: 7, to: 5, weight: -3.1433603404949717}
- {from: 3, to: 6, weight: -0.954039596926848}
- {from: 4, to: 6, weight: -0.5059901231002233}
- {from: 8, to: 6, weight: 1.1216881776814054}
- {from: 9, to: 6, weight: 0.7202349895292903}
- {from: 4, to: 7, weight: -1.5645790880861743}
- {from: 5, to: 7, weight: -0.9767658361516477}
- {from: 6, to: 7, weight: 1.7378118267025628}
- {from: 5, to: 8, weight: 1.9243186697056136}
- {from: 8, to: 9, weight: 3.1951425243344556}
