ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:hind, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-2
  config: /work/s13/legs/hind/seed-2/config.yaml
  world: rail:hind
  generation: 49
  individual: 630
  fitness: 0.7527045209145996
  unpruned_fitness: 0.6581998401757435
  unpruned_size:
  - 1
  - 22
  prune_evaluations: 14
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor}
- {id: 6, role: output, label: CTr-motor, bias: -0.508051596295497}
- {id: 7, role: output, label: FTi-motor, bias: -0.5145448214308639}
- {id: 9, role: hidden, bias: -0.3957958107357302}
synapses:
- {from: 3, to: 5, weight: 4.083839307249942}
- {from: 4, to: 5, weight: 2.6486430863687276}
- {from: 6, to: 5, weight: 1.5504232250073497}
- {from: 9, to: 5, weight: -3.102420360311933}
- {from: 1, to: 6, weight: 1.3489957333939953}
- {from: 9, to: 6, weight: 1.4810077056851538}
- {from: 3, to: 7, weight: -2.1835251629614527}
- {from: 4, to: 7, weight: 1.5095343700699022}
- {from: 6, to: 7, weight: -4.988461569292854}
- {from: 2, to: 9, weight: 1.3583692857696674}
- {from: 3, to: 9, weight: 1.5087326022030212}
