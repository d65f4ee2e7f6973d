ens3-net: 1
name: seed-4-gen49-pruned
description: best of generation 49 of run seed-4 (rail:fore, seed 4), pruned
meta:
  seed: empty
  params:
    world: rail:fore
  run: seed-4
  config: /work/s12/legs/fore/seed-4/config.yaml
  world: rail:fore
  generation: 49
  individual: 721
  fitness: 0.794435911468447
  unpruned_fitness: 0.6948743570126322
  unpruned_size:
  - 3
  - 26
  prune_evaluations: 34
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.8822429688010083}
- {id: 6, role: output, label: CTr-motor, bias: 0.5548880590051555}
- {id: 7, role: output, label: FTi-motor}
- {id: 8, role: hidden, bias: -0.5481948374699432}
- {id: 9, role: hidden, bias: -0.023540668754054972}
- {id: 10, role: hidden}
synapses:
- {from: 2, to: 5, weight: -0.2314085559974582}
- {from: 6, to: 5, weight: -0.4639235423452277}
- {from: 8, to: 5, weight: 1.5488840334404306}
- {from: 10, to: 5, weight: 1.1451490610768629}
- {from: 4, to: 6, weight: 1.078577825835257}
- {from: 5, to: 6, weight: 1.8030929122611097}
- {from: 6, to: 6, weight: -0.0737683299605753}
- {from: 1, to: 7, weight: 0.08682070190381563}
- {from: 6, to: 7, weight: 0.2803692992501533}
- {from: 8, to: 7, weight: -0.3625659089948593}
- {from: 9, to: 7, weight: -1.7365007928523983}
- {from: 10, to: 7, weight: -1.095874564753356}
- {from: 1, to: 8, weight: 0.46473169951951865}
- {from: 4, to: 8, weight: 1.054960582664068}
- {from: 6, to: 8, weight: 3.616826174146456}
- {from: 2, to: 9, weight: 0.7295366045089239}
- {from: 3, to: 9, weight: 1.5906074496194402}
- {from: 5, to: 9, weight: 0.5705694966843866}
- {from: 7, to: 9, weight: 0.47362357717986514}
- {from: 10, to: 9, weight: -2.031331188223665}
- {from: 1, to: 10, weight: -2.0860764509143843}
- {from: 3, to: 10, weight: -0.9818746264344917}
- {from: 10, to: 10, weight: 1.8696005961824622}
