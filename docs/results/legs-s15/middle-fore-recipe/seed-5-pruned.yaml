ens3-net: 1
name: seed-5-gen69-pruned
description: best of generation 69 of run seed-5 (rail:middle, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-5
  config: /work/s14/middle70c/run/seed-5/config.yaml
  world: rail:middle
  generation: 69
  individual: 894
  fitness: 0.4773441729501545
  unpruned_fitness: 0.4679505144724689
  unpruned_size:
  - 1
  - 18
  prune_evaluations: 23
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.5835147435981127}
- {id: 6, role: output, label: CTr-motor, bias: -0.3153308924732581}
- {id: 7, role: output, label: FTi-motor, bias: 0.9709654854964606}
- {id: 9, role: hidden, bias: 0.08358461954986518}
synapses:
- {from: 1, to: 5, weight: 1.0515854569501886}
- {from: 2, to: 5, weight: -0.8059358511925904}
- {from: 3, to: 5, weight: 5.2831083676485395}
- {from: 4, to: 5, weight: 2.268510118515022}
- {from: 9, to: 5, weight: 1.101670118427101}
- {from: 1, to: 6, weight: 4.13998593242648}
- {from: 2, to: 6, weight: 2.150546743150017}
- {from: 4, to: 6, weight: 4.508088260785145}
- {from: 9, to: 6, weight: 4.567474014157184}
- {from: 2, to: 7, weight: -4.309687344323418}
- {from: 4, to: 7, weight: -0.8144495839951889}
- {from: 5, to: 7, weight: -1.4886893092431683}
- {from: 6, to: 7, weight: -0.46642625050279773}
- {from: 1, to: 9, weight: 0.6937092017195288}
- {from: 9, to: 9, weight: -0.3271617946227219}
