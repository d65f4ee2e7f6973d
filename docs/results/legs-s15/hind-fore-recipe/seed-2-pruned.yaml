ens3-net: 1
name: seed-2-gen69-pruned
description: best of generation 69 of run seed-2 (rail:hind, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-2
  config: /work/s14/hind70c/run/seed-2/config.yaml
  world: rail:hind
  generation: 69
  individual: 913
  fitness: 1.0510731750814495
  unpruned_fitness: 1.006958287112027
  unpruned_size:
  - 3
  - 38
  prune_evaluations: 48
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.6313926461888357}
- {id: 6, role: output, label: CTr-motor, bias: -0.4361212814393895}
- {id: 7, role: output, label: FTi-motor, bias: -0.05361476597948783}
- {id: 9, role: hidden, bias: -0.2458402999035653}
- {id: 10, role: hidden}
- {id: 11, role: hidden, bias: 0.0011522172703849732}
synapses:
- {from: 4, to: 5, weight: 2.1941728089781174}
- {from: 5, to: 5, weight: 3.1134573438490536}
- {from: 6, to: 5, weight: -2.527006346002554}
- {from: 7, to: 5, weight: 1.4688916120269533}
- {from: 9, to: 5, weight: 1.9767152821918097}
- {from: 10, to: 5, weight: 0.3705111268439679}
- {from: 1, to: 6, weight: 1.3501494168573513}
- {from: 6, to: 6, weight: 3.265859248337789}
- {from: 10, to: 6, weight: 1.3294503572592447}
- {from: 11, to: 6, weight: -0.7274740409278057}
- {from: 1, to: 7, weight: 0.2788033545593188}
- {from: 2, to: 7, weight: -1.1115600461466097}
- {from: 3, to: 7, weight: 0.774808860980585}
- {from: 5, to: 7, weight: 0.17962948024874914}
- {from: 6, to: 7, weight: -0.09766836571546161}
- {from: 9, to: 7, weight: 0.7841628814187943}
- {from: 10, to: 7, weight: 1.362709276414365}
- {from: 1, to: 9, weight: -2.896390326102725}
- {from: 11, to: 9, weight: 3.477985508840403}
- {from: 1, to: 10, weight: 3.0034807841655313}
- {from: 3, to: 10, weight: -0.8605584286914912}
- {from: 4, to: 10, weight: 3.2001735649892575}
- {from: 5, to: 10, weight: 3.590060393983656}
- {from: 6, to: 10, weight: -3.6759281839737934}
- {from: 7, to: 10, weight: -2.29848247579774}
- {from: 1, to: 11, weight: 0.2334602993088522}
- {from: 3, to: 11, weight: 0.5103895833164782}
- {from: 5, to: 11, weight: -3.165593750524055}
- {from: 6, to: 11, weight: 0.5852179504154997}
- {from: 7, to: 11, weight: -2.299975957639254}
- {from: 9, to: 11, weight: 0.8869149545830144}
