ens3-net: 1
name: seed-3-gen49-pruned
description: best of generation 49 of run seed-3 (rail:hind, seed 3), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-3
  config: /work/s13/hsmooth/s3/seed-3/config.yaml
  world: rail:hind
  generation: 49
  individual: 621
  fitness: 0.8632829866819821
  unpruned_fitness: 0.7742362506544783
  unpruned_size:
  - 0
  - 11
  prune_evaluations: 11
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.065574617128806}
- {id: 6, role: output, label: CTr-motor, bias: 0.5519881986693113}
- {id: 7, role: output, label: FTi-motor, bias: 0.3147646408585703}
synapses:
- {from: 1, to: 5, weight: 2.0162297582983184}
- {from: 4, to: 5, weight: 5.613118075974811}
- {from: 6, to: 5, weight: -1.2336551225114176}
- {from: 1, to: 6, weight: 2.5794558029457555}
- {from: 2, to: 6, weight: -2.6975341594110134}
- {from: 6, to: 6, weight: 2.746436726155605}
- {from: 2, to: 7, weight: -2.5541319677906915}
