ens3-net: 1
name: rail-fore
description: fore leg evolved on rail:fore from seed:empty (configs/quickstart.yaml with world rail:fore,
  40 generations, seed 1); best of generation 39, fitness 1.429
meta:
  evolved:
    config: configs/quickstart.yaml
    world: rail:fore
    generation: 39
    fitness: 1.4293
    terms:
      body_height: 0.07
      energy: 1.0359
      failed: 0.0
      fallen: 0.0
      forward_distance: 1.4291
      jerk: 1.3149
      mean_speed: 0.0953
      oscillation: 0.1358
      smooth_oscillation: 0.0096
      stuck: 0.0
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: -0.5527797496618354}
- {id: 6, role: output, label: CTr-motor, bias: -0.40558383679752047}
- {id: 7, role: output, label: FTi-motor, bias: 0.4469104051340178}
- {id: 8, role: hidden, bias: 0.5949087902650485}
- {id: 11, role: hidden}
- {id: 12, role: hidden}
synapses:
- {from: 5, to: 5, weight: 0.31703178713983027}
- {from: 6, to: 5, weight: -0.873289638092924}
- {from: 8, to: 5, weight: 1.7626120421852636}
- {from: 11, to: 5, weight: 0.10053629460273869}
- {from: 12, to: 5, weight: -0.25496803229343656}
- {from: 1, to: 6, weight: -0.3297348865254289}
- {from: 2, to: 6, weight: -2.661634420810587}
- {from: 3, to: 6, weight: 1.7344283416153041}
- {from: 4, to: 6, weight: -0.5236964782124975}
- {from: 5, to: 6, weight: 1.1946620407460216}
- {from: 8, to: 6, weight: -1.9949857763815753}
- {from: 12, to: 6, weight: 1.1522631379440078}
- {from: 4, to: 7, weight: 1.7222221679259722}
- {from: 5, to: 7, weight: -0.5586687699990333}
- {from: 6, to: 7, weight: 1.351880590817883}
- {from: 7, to: 7, weight: -0.17942015283416007}
- {from: 8, to: 7, weight: -0.5540338929866712}
- {from: 11, to: 7, weight: -0.21483979905151285}
- {from: 1, to: 8, weight: 0.22284050752338436}
- {from: 2, to: 8, weight: 1.5985357803905966}
- {from: 3, to: 8, weight: -2.0197472443741793}
- {from: 4, to: 8, weight: 0.5163343266610172}
- {from: 5, to: 8, weight: -1.1500420890644238}
- {from: 6, to: 8, weight: -0.8983419444806926}
- {from: 7, to: 8, weight: 2.7027995194829924}
- {from: 12, to: 8, weight: -0.028938696844001077}
- {from: 1, to: 11, weight: -0.7209122751419738}
- {from: 2, to: 11, weight: -0.01434452880172829}
- {from: 3, to: 11, weight: -2.3270387516533146}
- {from: 4, to: 11, weight: -0.22877095222791655}
- {from: 5, to: 11, weight: 2.1784681755015347}
- {from: 6, to: 11, weight: 0.5849533904282402}
- {from: 8, to: 11, weight: -0.8493311488930283}
- {from: 11, to: 11, weight: -0.00776307407683835}
- {from: 12, to: 11, weight: 2.1335890306448553}
- {from: 1, to: 12, weight: -0.9558819206866519}
- {from: 2, to: 12, weight: -0.5396202786036681}
- {from: 3, to: 12, weight: -2.0522028054203867}
- {from: 5, to: 12, weight: 0.12263024753059679}
- {from: 6, to: 12, weight: 0.18675076048361608}
- {from: 8, to: 12, weight: -1.1683027519848104}
