ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:fore, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-1
  config: /work/s12/legs/fore/seed-1/config.yaml
  world: rail:fore
  generation: 49
  individual: 639
  fitness: 0.8128876742058624
  unpruned_fitness: 0.7869133431476673
  unpruned_size:
  - 2
  - 29
  prune_evaluations: 33
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor, bias: -0.8632940471756184}
- {id: 7, role: output, label: FTi-motor, bias: 0.6463907562466953}
- {id: 9, role: hidden, bias: -1.100008406461117}
- {id: 10, role: hidden, bias: 0.45134401764513343}
synapses:
- {from: 1, to: 5, weight: 2.4230295970642888}
- {from: 4, to: 5, weight: 2.182118130525767}
- {from: 7, to: 5, weight: -0.503454031668419}
- {from: 10, to: 5, weight: 0.7909531680502982}
- {from: 1, to: 6, weight: 0.8494838868164006}
- {from: 2, to: 6, weight: -2.049139149648761}
- {from: 9, to: 6, weight: -0.3799430813536422}
- {from: 10, to: 6, weight: -0.3877107227414578}
- {from: 1, to: 7, weight: 1.684347124702478}
- {from: 5, to: 7, weight: 2.9368641385255034}
- {from: 6, to: 7, weight: 3.514624684104384}
- {from: 7, to: 7, weight: 2.078021733472026}
- {from: 9, to: 7, weight: -2.5211105754379597}
- {from: 10, to: 7, weight: -2.1172782781490183}
- {from: 3, to: 9, weight: 1.8820936343766526}
- {from: 5, to: 9, weight: -4.5784218021632475}
- {from: 6, to: 9, weight: 1.2021829200169583}
- {from: 10, to: 9, weight: -0.35396367897820213}
- {from: 6, to: 10, weight: -1.511041295402058}
- {from: 7, to: 10, weight: -2.516545501238551}
- {from: 9, to: 10, weight: 1.083049462741641}
