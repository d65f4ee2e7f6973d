ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:middle, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-5
  config: /work/s13/legs/middle/seed-5/config.yaml
  world: rail:middle
  generation: 49
  individual: 598
  fitness: 0.3342296930826133
  unpruned_fitness: 0.3195543780242177
  unpruned_size:
  - 2
  - 25
  prune_evaluations: 29
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.7958318620200159}
- {id: 6, role: output, label: CTr-motor, bias: -0.9783390566147466}
- {id: 7, role: output, label: FTi-motor, bias: 1.328339525850847}
- {id: 9, role: hidden, bias: -0.3621569885953501}
- {id: 10, role: hidden, bias: 0.5816856945255502}
synapses:
- {from: 2, to: 5, weight: -0.7113568674097558}
- {from: 3, to: 5, weight: 3.6880831307556567}
- {from: 7, to: 5, weight: 0.7131816819165155}
- {from: 9, to: 5, weight: 1.674189786410564}
- {from: 2, to: 6, weight: 2.192740165986292}
- {from: 4, to: 6, weight: -0.8673110778196746}
- {from: 5, to: 6, weight: 1.8431734908920403}
- {from: 7, to: 6, weight: 0.5250156522705666}
- {from: 9, to: 6, weight: 4.675713145562201}
- {from: 10, to: 6, weight: 1.7300946802374306}
- {from: 2, to: 7, weight: -4.236034116289561}
- {from: 6, to: 7, weight: -1.1818334924683493}
- {from: 3, to: 9, weight: 2.302852342930998}
- {from: 7, to: 9, weight: -1.4358272371483711}
- {from: 10, to: 9, weight: 1.6562543372352538}
- {from: 5, to: 10, weight: 2.6824790408506343}
