ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:hind, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-1
  config: /work/s13/hsmooth/s1/seed-1/config.yaml
  world: rail:hind
  generation: 49
  individual: 539
  fitness: 0.9987481894028731
  unpruned_fitness: 1.0100387073509356
  unpruned_size:
  - 2
  - 19
  prune_evaluations: 26
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.27746188238550806}
- {id: 6, role: output, label: CTr-motor, bias: 0.10090720249551499}
- {id: 7, role: output, label: FTi-motor, bias: -0.7521414021877699}
- {id: 8, role: hidden, bias: 0.15006492870876664}
- {id: 9, role: hidden, bias: 0.585341928976013}
synapses:
- {from: 1, to: 5, weight: -1.1519798348022865}
- {from: 5, to: 5, weight: 5.032678674380123}
- {from: 6, to: 5, weight: -0.817674677779923}
- {from: 8, to: 5, weight: -2.77353144815361}
- {from: 1, to: 6, weight: 3.9397331612497193}
- {from: 4, to: 6, weight: -4.719680927976887}
- {from: 9, to: 6, weight: 1.0605380840384275}
- {from: 5, to: 7, weight: 1.0164058038922237}
- {from: 8, to: 7, weight: -2.784146992785828}
- {from: 3, to: 8, weight: 0.5654111750408308}
- {from: 4, to: 8, weight: 0.7664602178342057}
- {from: 6, to: 8, weight: 3.0523321299043786}
- {from: 3, to: 9, weight: 0.76835577358347}
- {from: 5, to: 9, weight: 0.5997732977183048}
- {from: 7, to: 9, weight: -0.3755524686514501}
- {from: 8, to: 9, weight: 1.002524396318009}
