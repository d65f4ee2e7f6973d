ens3-net: 1
name: seed-2-gen49-pruned
description: best of generation 49 of run seed-2 (rail:fore, seed 2), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-2
  config: /work/s13/legs/fore/seed-2/config.yaml
  world: rail:fore
  generation: 49
  individual: 480
  fitness: 0.6650418364566966
  unpruned_fitness: 0.6475038477213355
  unpruned_size:
  - 2
  - 23
  prune_evaluations: 24
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -1.0475696505746646}
- {id: 6, role: output, label: CTr-motor}
- {id: 7, role: output, label: FTi-motor, bias: 0.3721162064195013}
- {id: 8, role: hidden, bias: 0.489034826503175}
- {id: 9, role: hidden}
synapses:
- {from: 8, to: 5, weight: -2.9412642155229376}
- {from: 2, to: 6, weight: -1.6284602865638198}
- {from: 3, to: 6, weight: -3.0626297849270325}
- {from: 4, to: 6, weight: 1.0205558085239446}
- {from: 5, to: 6, weight: -1.4229276487102682}
- {from: 6, to: 6, weight: -0.24062675677410278}
- {from: 8, to: 6, weight: 2.0899471528486027}
- {from: 9, to: 6, weight: 2.2339921276485093}
- {from: 9, to: 7, weight: -1.1669772813180601}
- {from: 1, to: 8, weight: -1.0113339229936544}
- {from: 3, to: 8, weight: -7.0056940703698025}
- {from: 5, to: 8, weight: -0.8295604245293473}
- {from: 7, to: 8, weight: 1.4925259612688828}
- {from: 2, to: 9, weight: -0.774644080147312}
- {from: 8, to: 9, weight: -1.1460815197765395}
