ens3-net: 1
name: seed-2-gen69-pruned
description: best of generation 69 of run seed-2 (rail:fore, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-2
  config: /work/s14/fore70c/run/seed-2/config.yaml
  world: rail:fore
  generation: 69
  individual: 908
  fitness: 0.7911047783581029
  unpruned_fitness: 0.7907330488504618
  unpruned_size:
  - 2
  - 28
  prune_evaluations: 27
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.1986667920624416}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: 0.46586704397477147}
- {id: 8, role: hidden, bias: 0.88658348383582}
- {id: 9, role: hidden, bias: -0.5093584176962852}
synapses:
- {from: 8, to: 5, weight: -2.550325426348698}
- {from: 9, to: 5, weight: 0.884104928868916}
- {from: 1, to: 6, weight: -0.8028548610269396}
- {from: 2, to: 6, weight: -1.3124090686849086}
- {from: 3, to: 6, weight: -5.349506388458629}
- {from: 5, to: 6, weight: -1.8226183021362943}
- {from: 6, to: 6, weight: 1.3934825448984594}
- {from: 8, to: 6, weight: 3.2354300983306885}
- {from: 9, to: 6, weight: 5.162486176765974}
- {from: 2, to: 7, weight: 0.5522963534338842}
- {from: 3, to: 7, weight: -0.7520854445642176}
- {from: 8, to: 7, weight: 0.47109321169593943}
- {from: 9, to: 7, weight: -0.7303265799926117}
- {from: 3, to: 8, weight: -7.079619654484273}
- {from: 8, to: 8, weight: 2.1995099103994384}
- {from: 3, to: 9, weight: 1.27154355482836}
- {from: 8, to: 9, weight: -2.530196519155974}
