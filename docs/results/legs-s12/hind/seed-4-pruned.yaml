ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:hind, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-4
  config: /work/s12/legs/hind/seed-4/config.yaml
  world: rail:hind
  generation: 49
  individual: 580
  fitness: 0.40468222689928907
  unpruned_fitness: 0.37278487092729873
  unpruned_size:
  - 0
  - 10
  prune_evaluations: 10
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.7735241884122488}
- {id: 6, role: output, label: CTr-motor, bias: -0.5676386823339798}
- {id: 7, role: output, label: FTi-motor, bias: 0.6520886129314333}
synapses:
- {from: 3, to: 5, weight: 3.262805022603638}
- {from: 5, to: 5, weight: 2.070454978220737}
- {from: 1, to: 6, weight: -2.7080066136613605}
- {from: 4, to: 6, weight: 0.7191161074773988}
- {from: 5, to: 6, weight: 1.2272218645743915}
- {from: 7, to: 6, weight: -2.7256620748825933}
- {from: 1, to: 7, weight: -2.6467861630491756}
- {from: 6, to: 7, weight: -1.245574664388126}
