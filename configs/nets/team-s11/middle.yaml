ens3-net: 1
name: empty-pruned
description: input and output neurons of a rail:middle world, no synapses
meta:
  seed: empty
  params:
    world: rail:middle
  generation: 24
  individual: 84
  fitness: 0.16938866741996367
  unpruned_fitness: 0.7659306296377241
  unpruned_size:
  - 2
  - 24
  prune_evaluations: 31
  population: middle
  parent: 60
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.2252326470421566}
- {id: 6, role: output, label: CTr-motor, bias: -0.7694219207149671}
- {id: 7, role: output, label: FTi-motor, bias: 1.9102258707590576}
- {id: 8, role: hidden, bias: 0.2694153749133301}
- {id: 9, role: hidden, bias: 0.4667423722901513}
- {id: 10, role: hidden, label: iface-1, protected: true}
- {id: 11, role: hidden, label: iface-2, protected: true}
synapses:
- {from: 1, to: 5, weight: -0.5717852143028156}
- {from: 2, to: 5, weight: -0.9401936268378682}
- {from: 7, to: 5, weight: -0.49043692777808867}
- {from: 8, to: 5, weight: -2.4821182281062706}
- {from: 9, to: 5, weight: 0.6424108561823069}
- {from: 10, to: 5, weight: -0.18891218810230687}
- {from: 11, to: 5, weight: 0.0}
- {from: 1, to: 6, weight: 0.9760132782845095}
- {from: 2, to: 6, weight: -0.7297910391954012}
- {from: 5, to: 6, weight: 2.16808140434916}
- {from: 6, to: 6, weight: 1.176552885286765}
- {from: 7, to: 6, weight: 0.6604870528231115}
- {from: 8, to: 6, weight: -1.2811284208560343}
- {from: 9, to: 6, weight: -1.376800261344476}
- {from: 10, to: 6, weight: -1.0662853920254218}
- {from: 11, to: 6, weight: 0.0}
- {from: 2, to: 7, weight: 1.820650999402032}
- {from: 4, to: 7, weight: 4.12655696896794}
- {from: 5, to: 7, weight: -1.4263001922375538}
- {from: 8, to: 7, weight: -0.5766189716522713}
- {from: 9, to: 7, weight: -0.43247200017802423}
- {from: 10, to: 7, weight: 0.0}
- {from: 11, to: 7, weight: 0.014881013353175892}
- {from: 2, to: 8, weight: 1.464835167202322}
- {from: 3, to: 8, weight: 1.2420642746835817}
- {from: 4, to: 8, weight: -0.8008368690493968}
- {from: 7, to: 8, weight: 0.2209732372072281}
- {from: 9, to: 8, weight: -0.6070678458840044}
- {from: 10, to: 8, weight: 0.046278473066139574}
- {from: 11, to: 8, weight: -0.06457407226233099}
- {from: 2, to: 9, weight: 0.9164242502022781}
- {from: 3, to: 9, weight: -2.2372991121668617}
- {from: 5, to: 9, weight: -3.1610969965274}
- {from: 6, to: 9, weight: -4.423597811310261}
- {from: 10, to: 9, weight: 2.140475836224405}
- {from: 11, to: 9, weight: 0.0}
