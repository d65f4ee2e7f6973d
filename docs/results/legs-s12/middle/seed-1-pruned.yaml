ens3-net: 1
name: seed-1-gen49-pruned
description: best of generation 49 of run seed-1 (rail:middle, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-1
  config: /work/s12/legs/middle/seed-1/config.yaml
  world: rail:middle
  generation: 49
  individual: 639
  fitness: 0.8143177794996244
  unpruned_fitness: 0.7659306296377241
  unpruned_size:
  - 2
  - 24
  prune_evaluations: 31
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.2252326470421566}
- {id: 6, role: output, label: CTr-motor, bias: -0.7694219207149671}
- {id: 7, role: output, label: FTi-motor, bias: 1.9102258707590576}
- {id: 8, role: hidden}
- {id: 9, role: hidden, bias: 0.4667423722901513}
synapses:
- {from: 2, to: 5, weight: -0.9994677379425357}
- {from: 7, to: 5, weight: -0.2184010782021949}
- {from: 8, to: 5, weight: -1.7839932436896755}
- {from: 9, to: 5, weight: 0.5784404442938782}
- {from: 1, to: 6, weight: 1.0155337282816708}
- {from: 5, to: 6, weight: 0.8947111134048984}
- {from: 8, to: 6, weight: -1.0131426809232207}
- {from: 9, to: 6, weight: -2.310077047306134}
- {from: 4, to: 7, weight: 2.499625945482676}
- {from: 2, to: 8, weight: 1.5684264489217736}
- {from: 3, to: 8, weight: 1.0811015735675167}
- {from: 4, to: 8, weight: -1.4903291942679266}
- {from: 9, to: 8, weight: -0.11636037776171902}
- {from: 2, to: 9, weight: 1.26850103375175}
- {from: 3, to: 9, weight: -2.2372991121668617}
- {from: 5, to: 9, weight: -2.72496988694519}
- {from: 6, to: 9, weight: -3.2925889753544184}
