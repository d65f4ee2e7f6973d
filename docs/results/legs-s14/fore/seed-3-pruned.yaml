ens3-net: 1
name: seed-3-gen69-pruned
description: best of generation 69 of run seed-3 (rail:fore, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-3
  config: /work/s14/fore70c/run/seed-3/config.yaml
  world: rail:fore
  generation: 69
  individual: 874
  fitness: 0.8446105637796626
  unpruned_fitness: 0.8291814272315623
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
- {id: 6, role: output, label: CTr-motor, bias: -0.5821566660129746}
- {id: 7, role: output, label: FTi-motor, bias: 0.004763374971346657}
- {id: 8, role: hidden, bias: -0.5631306622030849}
synapses:
- {from: 2, to: 5, weight: -2.2855468569755177}
- {from: 4, to: 5, weight: 2.162570637649604}
- {from: 5, to: 5, weight: 2.9249575498017713}
- {from: 6, to: 5, weight: -1.4890834800354877}
- {from: 8, to: 5, weight: 1.7418449596767553}
- {from: 1, to: 6, weight: 3.6111937420516944}
- {from: 2, to: 6, weight: -1.1402805751896823}
- {from: 6, to: 6, weight: -0.9590556611252469}
- {from: 8, to: 6, weight: -0.8808026029869513}
- {from: 7, to: 7, weight: 1.1311894662700732}
- {from: 8, to: 7, weight: -1.5181160296354914}
- {from: 1, to: 8, weight: -3.872475183916146}
- {from: 7, to: 8, weight: -0.9376783461796957}
