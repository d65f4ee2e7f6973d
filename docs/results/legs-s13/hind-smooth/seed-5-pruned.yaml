ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:hind, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-5
  config: /work/s13/hsmooth/s5/seed-5/config.yaml
  world: rail:hind
  generation: 49
  individual: 562
  fitness: 0.8725430123548396
  unpruned_fitness: 0.8968640588498294
  unpruned_size:
  - 2
  - 19
  prune_evaluations: 25
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.5760973561023334}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: -0.35424446521778025}
- {id: 8, role: hidden, bias: 0.20471366232206548}
- {id: 9, role: hidden}
synapses:
- {from: 1, to: 5, weight: 2.333024286912664}
- {from: 2, to: 5, weight: -2.5926582205890236}
- {from: 4, to: 5, weight: 2.5859050773242642}
- {from: 6, to: 5, weight: -2.4295428244346584}
- {from: 1, to: 6, weight: 2.0881553992001125}
- {from: 8, to: 6, weight: -1.5034820779254827}
- {from: 2, to: 7, weight: 0.7180990878825417}
- {from: 4, to: 7, weight: 0.5883398441095341}
- {from: 5, to: 7, weight: 2.181486032407535}
- {from: 7, to: 7, weight: -2.341808478571604}
- {from: 8, to: 7, weight: 2.682810942303562}
- {from: 1, to: 8, weight: -0.9788488317879716}
- {from: 9, to: 8, weight: 0.4754685108528073}
- {from: 2, to: 9, weight: -0.8449169836169066}
- {from: 3, to: 9, weight: -0.9358746114922977}
- {from: 4, to: 9, weight: -3.0105252880872273}
- {from: 6, to: 9, weight: -3.4987964823272213}
