ens3-net: 1
name: seed-1-gen69-pruned
description: best of generation 69 of run seed-1 (rail:middle, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:middle
  run: seed-1
  config: /work/s14/middle70c/run/seed-1/config.yaml
  world: rail:middle
  generation: 69
  individual: 849
  fitness: 0.6650212355678998
  unpruned_fitness: 0.60913624943045
  unpruned_size:
  - 2
  - 23
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.37900817340357945}
- {id: 6, role: output, label: CTr-motor, bias: -1.4034319846764698}
- {id: 7, role: output, label: FTi-motor, bias: 1.1829186787993609}
- {id: 8, role: hidden, bias: -1.1988187204551215}
- {id: 10, role: hidden, bias: 0.5902925127297751}
synapses:
- {from: 1, to: 5, weight: 0.5581524437707516}
- {from: 2, to: 5, weight: -0.9356378242631405}
- {from: 5, to: 5, weight: 1.769147920298301}
- {from: 8, to: 5, weight: -1.3747546853371706}
- {from: 2, to: 6, weight: -1.3529132035573264}
- {from: 4, to: 6, weight: 1.4408406441424204}
- {from: 5, to: 6, weight: 2.3910497871451586}
- {from: 6, to: 6, weight: 0.5564030950700514}
- {from: 7, to: 6, weight: -1.0889306450840164}
- {from: 5, to: 7, weight: -2.827073464599801}
- {from: 6, to: 7, weight: -0.9005394472197947}
- {from: 10, to: 7, weight: 1.0869419412002534}
- {from: 1, to: 8, weight: 2.9241860332786187}
- {from: 10, to: 8, weight: 2.924579184918625}
- {from: 1, to: 10, weight: 3.3268653366868497}
