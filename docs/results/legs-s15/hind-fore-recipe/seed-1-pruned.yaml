ens3-net: 1
name: seed-1-gen69-pruned
description: best of generation 69 of run seed-1 (rail:hind, seed 1), pruned
meta:
  seed: empty
  params:
    world: rail:hind
  run: seed-1
  config: /work/s14/hind70c/run/seed-1/config.yaml
  world: rail:hind
  generation: 69
  individual: 819
  fitness: 1.0697199935768067
  unpruned_fitness: 1.1018664445143258
  unpruned_size:
  - 1
  - 13
  prune_evaluations: 17
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.0649331819808634}
- {id: 6, role: output, label: CTr-motor, bias: 0.4216728603987122}
- {id: 7, role: output, label: FTi-motor, bias: -0.07867894382204449}
- {id: 8, role: hidden, bias: 0.5505151667016925}
synapses:
- {from: 1, to: 5, weight: -1.1196295648154102}
- {from: 5, to: 5, weight: 5.439211994183184}
- {from: 8, to: 5, weight: -3.7928831595512493}
- {from: 1, to: 6, weight: 4.532324605217997}
- {from: 4, to: 6, weight: -4.74381026857146}
- {from: 1, to: 7, weight: 0.867695657652797}
- {from: 7, to: 7, weight: 1.2394321370384114}
- {from: 8, to: 7, weight: -2.342002264945806}
- {from: 1, to: 8, weight: 0.2702925907977076}
- {from: 2, to: 8, weight: 1.0896944464742222}
- {from: 4, to: 8, weight: 1.1553867382846028}
- {from: 6, to: 8, weight: 3.0256457785650523}
