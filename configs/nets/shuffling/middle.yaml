ens3-net: 1
name: rail-middle
description: middle leg evolved on rail:middle from seed:empty (configs/quickstart.yaml with world rail:middle,
  40 generations, seed 1); best of generation 39, fitness 1.607
meta:
  evolved:
    config: configs/quickstart.yaml
    world: rail:middle
    generation: 39
    fitness: 1.6072
    terms:
      body_height: 0.0702
      energy: 1.398
      failed: 0.0
      fallen: 0.0
      forward_distance: 1.6067
      jerk: 0.671
      mean_speed: 0.1071
      oscillation: 0.1898
      smooth_oscillation: 0.0246
      stuck: 0.0
neurons:
- {id: 1, role: input, label: TC-angle}
- {id: 2, role: input, label: CTr-angle}
- {id: 3, role: input, label: FTi-angle}
- {id: 4, role: input, label: foot}
- {id: 5, role: output, label: TC-motor, bias: 0.8741909351827747}
- {id: 6, role: output, label: CTr-motor, bias: -0.9801047522834045}
- {id: 7, role: output, label: FTi-motor, bias: 1.0290502257785854}
- {id: 8, role: hidden, bias: -0.033206140501670055}
- {id: 9, role: hidden, bias: -0.5660314220376234}
- {id: 10, role: hidden, bias: 0.6129413459133424}
- {id: 11, role: hidden, bias: -0.34217713689376306}
synapses:
- {from: 2, to: 5, weight: -4.0065494219337}
- {from: 3, to: 5, weight: -2.262162422090004}
- {from: 4, to: 5, weight: -0.5077593963502738}
- {from: 5, to: 5, weight: 1.6742478761697992}
- {from: 8, to: 5, weight: -2.7112712943482657}
- {from: 10, to: 5, weight: 2.1450112902579095}
- {from: 11, to: 5, weight: -1.8157861775921988}
- {from: 1, to: 6, weight: 0.9336933393351652}
- {from: 2, to: 6, weight: 2.503243861750961}
- {from: 3, to: 6, weight: 0.46237231520135047}
- {from: 5, to: 6, weight: 2.0797265998033456}
- {from: 6, to: 6, weight: 0.9827997598394576}
- {from: 8, to: 6, weight: 2.600023294409755}
- {from: 1, to: 7, weight: 2.1216749388786416}
- {from: 4, to: 7, weight: 1.9602159143250026}
- {from: 5, to: 7, weight: 1.779418233177544}
- {from: 8, to: 7, weight: -2.3348914067531354}
- {from: 10, to: 7, weight: -1.7326914736245396}
- {from: 1, to: 8, weight: 2.7726281373868598}
- {from: 2, to: 8, weight: 3.0799351306438334}
- {from: 3, to: 8, weight: -2.4509749352774732}
- {from: 4, to: 8, weight: -0.9623006140228904}
- {from: 5, to: 8, weight: 2.1748421323712375}
- {from: 6, to: 8, weight: -0.6722638291966998}
- {from: 10, to: 8, weight: 0.26079744283761347}
- {from: 1, to: 9, weight: -0.3620695402861004}
- {from: 2, to: 9, weight: -1.4221268587270122}
- {from: 3, to: 9, weight: 1.9422707441000333}
- {from: 4, to: 9, weight: -1.3219934317654882}
- {from: 5, to: 9, weight: 2.300224903106329}
- {from: 6, to: 9, weight: -2.4844179400386324}
- {from: 7, to: 9, weight: -1.546223673490975}
- {from: 8, to: 9, weight: -3.01335067268446}
- {from: 10, to: 9, weight: 1.6787432107624558}
- {from: 1, to: 10, weight: -4.402731582472921}
- {from: 2, to: 10, weight: 1.8173864397995878}
- {from: 3, to: 10, weight: 1.9461588864899266}
- {from: 5, to: 10, weight: 0.6262530027674484}
- {from: 6, to: 10, weight: -2.203517677305458}
- {from: 7, to: 10, weight: 0.6614085294714938}
- {from: 11, to: 10, weight: -1.1967159490067132}
- {from: 3, to: 11, weight: 0.9704538542920829}
- {from: 5, to: 11, weight: 2.863136914911035}
- {from: 8, to: 11, weight: 4.742830652155023}
- {from: 10, to: 11, weight: -1.655458060869277}
