ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:fore, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-1
  config: /work/s13/legs/fore/seed-1/config.yaml
  world: rail:fore
  generation: 49
  individual: 596
  fitness: 0.7790786919551389
  unpruned_fitness: 0.7707605030828015
  unpruned_size:
  - 3
  - 32
  prune_evaluations: 37
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.3729585320578552}
- {id: 6, role: output, label: CTr-motor, bias: 0.0827040138217143}
- {id: 7, role: output, label: FTi-motor, bias: 0.1412539483413754}
- {id: 9, role: hidden, bias: 0.09955452345680678}
- {id: 10, role: hidden, bias: 1.719408623783003}
- {id: 11, role: hidden, bias: -0.26942129745162263}
synapses:
- {from: 2, to: 5, weight: -1.4015611108835981}
- {from: 3, to: 5, weight: 1.3523464519286166}
- {from: 5, to: 5, weight: 1.3119305460322235}
- {from: 7, to: 5, weight: 1.6497304316626444}
- {from: 9, to: 5, weight: -6.847291347114211}
- {from: 10, to: 5, weight: -2.267093381589354}
- {from: 11, to: 5, weight: 1.7917186032940178}
- {from: 1, to: 6, weight: 2.610643236729636}
- {from: 3, to: 6, weight: -1.5432105905270068}
- {from: 4, to: 6, weight: -0.8925968793758758}
- {from: 3, to: 7, weight: 2.1026404217901327}
- {from: 4, to: 7, weight: 2.4559543198521334}
- {from: 7, to: 7, weight: 0.7867680749212024}
- {from: 10, to: 7, weight: 2.156985628808208}
- {from: 1, to: 9, weight: -1.9873770934083532}
- {from: 2, to: 9, weight: 1.1801138618083553}
- {from: 6, to: 9, weight: 3.752213847991009}
- {from: 10, to: 9, weight: 2.287274725973714}
- {from: 3, to: 10, weight: 3.094658950307002}
- {from: 6, to: 10, weight: -0.8297882837933737}
- {from: 9, to: 10, weight: 3.512103346974383}
- {from: 10, to: 10, weight: -1.3691815775112475}
- {from: 11, to: 10, weight: 2.7592917721797705}
- {from: 3, to: 11, weight: 2.0500749977185864}
- {from: 7, to: 11, weight: 2.4988338676121113}
