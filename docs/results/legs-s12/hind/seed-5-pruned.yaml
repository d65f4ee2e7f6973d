ens3-net: 1
name: seed-5-gen49-pruned
description: best of generation 49 of run seed-5 (rail:hind, seed 5), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-5
  config: /work/s12/legs/hind/seed-5/config.yaml
  world: rail:hind
  generation: 49
  individual: 634
  fitness: 0.911197783676085
  unpruned_fitness: 0.9050764729324321
  unpruned_size:
  - 2
  - 23
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.23633933216942768}
- {id: 6, role: output, label: CTr-motor, bias: 0.03157715986133532}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, bias: -0.01602776529820038}
- {id: 9, role: hidden, bias: -0.07137317655045869}
synapses:
- {from: 4, to: 5, weight: -1.4771339125137584}
- {from: 8, to: 5, weight: -4.474525414155542}
- {from: 9, to: 5, weight: 0.9504732669299018}
- {from: 1, to: 6, weight: 5.073226842807903}
- {from: 2, to: 6, weight: -2.772177184740534}
- {from: 3, to: 6, weight: 2.2592530531307427}
- {from: 4, to: 6, weight: -3.3232452500128145}
- {from: 8, to: 6, weight: 2.684177709753908}
- {from: 4, to: 7, weight: 1.500708237776439}
- {from: 6, to: 7, weight: -1.9687181985758946}
- {from: 8, to: 7, weight: -2.5245655780352054}
- {from: 2, to: 8, weight: 1.6948002792876236}
- {from: 4, to: 8, weight: 0.3477456593142988}
- {from: 6, to: 8, weight: -0.408898467154308}
- {from: 9, to: 8, weight: 3.034582000604413}
- {from: 6, to: 9, weight: 0.9582163155508797}
