ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:fore, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-5
  config: /work/s12/legs/fore/seed-5/config.yaml
  world: rail:fore
  generation: 49
  individual: 583
  fitness: 0.7285984879905547
  unpruned_fitness: 0.7431029491337475
  unpruned_size:
  - 1
  - 15
  prune_evaluations: 19
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.45200442071005476}
- {id: 6, role: output, label: CTr-motor, bias: 0.2981348177537937}
- {id: 7, role: output, label: FTi-motor, bias: -0.12918734837593432}
- {id: 8, role: hidden, bias: 0.6756452232958419}
synapses:
- {from: 2, to: 5, weight: -3.2105013171983674}
- {from: 3, to: 5, weight: -0.8811101432611534}
- {from: 7, to: 5, weight: -4.225692523632531}
- {from: 8, to: 5, weight: -1.951301289255663}
- {from: 8, to: 6, weight: 1.225152628786385}
- {from: 1, to: 7, weight: -0.9073727145837507}
- {from: 2, to: 7, weight: 1.5542411845556028}
- {from: 5, to: 7, weight: -0.3064330242724487}
- {from: 8, to: 7, weight: 0.5328881917248186}
- {from: 1, to: 8, weight: 0.6425247797004046}
- {from: 3, to: 8, weight: -1.494479750567586}
- {from: 7, to: 8, weight: -1.2954544502468184}
