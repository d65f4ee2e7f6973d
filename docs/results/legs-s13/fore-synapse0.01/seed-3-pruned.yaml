ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:fore, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-3
  config: /work/s13/legs/fore/seed-3/config.yaml
  world: rail:fore
  generation: 49
  individual: 582
  fitness: 0.8543749648862629
  unpruned_fitness: 0.8543749648862629
  unpruned_size:
  - 0
  - 9
  prune_evaluations: 11
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.19517834387732752}
- {id: 6, role: output, label: CTr-motor, bias: -0.8080403468013944}
- {id: 7, role: output, label: FTi-motor, bias: 0.7909640444079752}
synapses:
- {from: 1, to: 5, weight: -1.0556816057036416}
- {from: 2, to: 5, weight: -2.895210862858547}
- {from: 4, to: 5, weight: 2.74132147979203}
- {from: 5, to: 5, weight: 1.8223596951263707}
- {from: 6, to: 5, weight: -0.8234396538555709}
- {from: 1, to: 6, weight: 4.222712677912739}
- {from: 7, to: 6, weight: -1.5887239765925953}
- {from: 5, to: 7, weight: -0.3657789179430076}
- {from: 7, to: 7, weight: 1.1278921250904157}
