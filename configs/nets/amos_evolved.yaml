ens3-net: 1
name: amos-mnn
description: AMOS II modular neural network, mi=0.1 (CPG, PCPG, PSN, VRNs, delays)
meta:
  seed: amos-mnn
  params:
    mi: 0.1
    i1: 0.0
    i2: 1.0
    i3: -1.0
    i4: -1.0
    world: hexapod:amos
    protected: false
  pcpg_phase_lengths:
    up: 8.044444444444444
    down: 36.63636363636363
  generation: 3
  individual: 45
  parent: 31
  fitness: 1.4318795502913368
  terms:
    body_height: 0.0777818491927236
    energy: 149.93553415056695
    failed: 0.0
    fallen: 0.0
    forward_distance: 1.4318795502913368
    jerk: 0.08171255224473396
    mean_speed: 0.14318795502913367
    oscillation: 0.5745732824014441
    smooth_oscillation: 0.3161990051339974
    stuck: 0.0
neurons:
- {id: 1, role: output, label: TR1, transfer: clip}
- {id: 2, role: output, label: TR2, transfer: clip}
- {id: 3, role: output, label: TR3, transfer: clip}
- {id: 4, role: output, label: TL1, transfer: clip}
- {id: 5, role: output, label: TL2, transfer: clip}
- {id: 6, role: output, label: TL3, transfer: clip}
- {id: 7, role: output, label: CR1, transfer: clip}
- {id: 8, role: output, label: CR2, transfer: clip}
- {id: 9, role: output, label: CR3, transfer: clip}
- {id: 10, role: output, label: CL1, transfer: clip}
- {id: 11, role: output, label: CL2, transfer: clip}
- {id: 12, role: output, label: CL3, transfer: clip}
- {id: 13, role: output, label: FR1, transfer: clip}
- {id: 14, role: output, label: FR2, bias: 0.06863302373757041, transfer: clip}
- {id: 15, role: output, label: FR3, transfer: clip}
- {id: 16, role: output, label: FL1, transfer: clip}
- {id: 17, role: output, label: FL2, transfer: clip}
- {id: 18, role: output, label: FL3, transfer: clip}
- {id: 19, role: output, label: BJ, bias: -0.05, transfer: clip}
- {id: 20, role: hidden, label: I1, transfer: linear}
- {id: 21, role: hidden, label: I2, bias: 0.9734784488471404, transfer: linear}
- {id: 22, role: hidden, label: I3, bias: -1.0, transfer: linear}
- {id: 23, role: hidden, label: I4, bias: -1.0, transfer: linear}
- {id: 24, role: hidden, label: C1, bias: 0.01}
- {id: 25, role: hidden, label: C2, bias: 0.01}
- {id: 26, role: hidden, label: S1, bias: -0.85, transfer: step}
- {id: 27, role: hidden, label: P1, bias: 0.004832371508875805, transfer: clip}
- {id: 28, role: hidden, label: S2, bias: -0.85, transfer: step}
- {id: 29, role: hidden, label: P2, bias: -0.05459057071960298, transfer: clip}
- {id: 30, role: hidden, label: psn0, bias: 1.0}
- {id: 31, role: hidden, label: psn1}
- {id: 32, role: hidden, label: psn2}
- {id: 33, role: hidden, label: psn3}
- {id: 34, role: hidden, label: psn4}
- {id: 35, role: hidden, label: psn5}
- {id: 36, role: hidden, label: psn6, bias: 0.5}
- {id: 37, role: hidden, label: psn7, bias: 0.5}
- {id: 38, role: hidden, label: psn8, bias: 0.5}
- {id: 39, role: hidden, label: psn9, bias: 0.5}
- {id: 40, role: hidden, label: psn10, bias: -1.35}
- {id: 41, role: hidden, label: psn11, bias: -1.35}
- {id: 42, role: hidden, label: vrnL0}
- {id: 43, role: hidden, label: vrnL1}
- {id: 44, role: hidden, label: vrnL2, bias: -2.48285}
- {id: 45, role: hidden, label: vrnL3, bias: -2.48285}
- {id: 46, role: hidden, label: vrnL4, bias: -2.439260997958134}
- {id: 47, role: hidden, label: vrnL5, bias: -2.48285}
- {id: 48, role: hidden, label: vrnL6}
- {id: 49, role: hidden, label: vrnR0}
- {id: 50, role: hidden, label: vrnR1}
- {id: 51, role: hidden, label: vrnR2, bias: -2.48285}
- {id: 52, role: hidden, label: vrnR3, bias: -2.48285}
- {id: 53, role: hidden, label: vrnR4, bias: -2.48285}
- {id: 54, role: hidden, label: vrnR5, bias: -2.48285}
- {id: 55, role: hidden, label: vrnR6}
- {id: 56, role: hidden, label: TR, bias: 0.07513106984019008}
- {id: 57, role: hidden, label: TL}
- {id: 58, role: hidden, label: C, bias: -0.5}
- {id: 59, role: hidden, label: Fm, bias: -0.5}
- {id: 60, role: hidden, label: F, bias: -0.5}
- {id: 61, role: hidden, label: fallCR1, bias: -0.034052699322342776, transfer: step}
- {id: 62, role: hidden, label: fallCR2, transfer: step}
- {id: 63, role: hidden, label: fallCR3, transfer: step}
- {id: 64, role: hidden, label: fallCL1, transfer: step}
- {id: 65, role: hidden, label: fallCL2, transfer: step}
- {id: 66, role: hidden, label: fallCL3, transfer: step}
- {id: 67, role: input, label: TR1-angle}
- {id: 68, role: input, label: TR2-angle}
- {id: 69, role: input, label: TR3-angle}
- {id: 70, role: input, label: TL1-angle}
- {id: 71, role: input, label: TL2-angle}
- {id: 72, role: input, label: TL3-angle}
- {id: 73, role: input, label: CR1-angle}
- {id: 74, role: input, label: CR2-angle}
- {id: 75, role: input, label: CR3-angle}
- {id: 76, role: input, label: CL1-angle}
- {id: 77, role: input, label: CL2-angle}
- {id: 78, role: input, label: CL3-angle}
- {id: 79, role: input, label: FR1-angle}
- {id: 80, role: input, label: FR2-angle}
- {id: 81, role: input, label: FR3-angle}
- {id: 82, role: input, label: FL1-angle}
- {id: 83, role: input, label: FL2-angle}
- {id: 84, role: input, label: FL3-angle}
- {id: 85, role: input, label: BJ-angle}
- {id: 86, role: input, label: R1.foot}
- {id: 87, role: input, label: R2.foot}
- {id: 88, role: input, label: R3.foot}
- {id: 89, role: input, label: L1.foot}
- {id: 90, role: input, label: L2.foot}
- {id: 91, role: input, label: L3.foot}
synapses:
- {from: 56, to: 1, weight: 1.0, delay: 33}
- {from: 56, to: 2, weight: 1.0, delay: 17}
- {from: 56, to: 3, weight: 1.0, delay: 1}
- {from: 57, to: 4, weight: 1.0, delay: 81}
- {from: 57, to: 5, weight: 1.0, delay: 65}
- {from: 57, to: 6, weight: 1.0, delay: 49}
- {from: 58, to: 7, weight: 1.0, delay: 35}
- {from: 61, to: 7, weight: -3.0}
- {from: 58, to: 8, weight: 1.057266698901361, delay: 18}
- {from: 62, to: 8, weight: -2.998270170339407}
- {from: 58, to: 9, weight: 1.0, delay: 1}
- {from: 63, to: 9, weight: -3.0}
- {from: 58, to: 10, weight: 1.0, delay: 83}
- {from: 64, to: 10, weight: -3.0}
- {from: 58, to: 11, weight: 1.0, delay: 66}
- {from: 65, to: 11, weight: -3.0}
- {from: 58, to: 12, weight: 1.0, delay: 49}
- {from: 66, to: 12, weight: -3.0}
- {from: 60, to: 13, weight: -1.5, delay: 33}
- {from: 59, to: 14, weight: -1.2, delay: 16}
- {from: 60, to: 15, weight: 1.5, delay: 1}
- {from: 60, to: 16, weight: -1.5, delay: 81}
- {from: 59, to: 17, weight: -1.2, delay: 64}
- {from: 60, to: 18, weight: 1.421904450584376, delay: 49}
- {from: 20, to: 24, weight: -5.0}
- {from: 24, to: 24, weight: 1.4}
- {from: 25, to: 24, weight: 0.28}
- {from: 20, to: 25, weight: -4.740343769830231}
- {from: 24, to: 25, weight: -0.3856171292061722}
- {from: 25, to: 25, weight: 1.4}
- {from: 24, to: 26, weight: 1.0}
- {from: 26, to: 27, weight: 0.3032093552499897}
- {from: 27, to: 27, weight: 1.0}
- {from: 25, to: 28, weight: 1.0}
- {from: 28, to: 29, weight: 0.3032093552499897}
- {from: 29, to: 29, weight: 1.0}
- {from: 21, to: 30, weight: -1.0}
- {from: 21, to: 31, weight: 1.0}
- {from: 27, to: 32, weight: 0.5}
- {from: 30, to: 32, weight: -5.0}
- {from: 29, to: 33, weight: 0.5}
- {from: 31, to: 33, weight: -5.0}
- {from: 29, to: 34, weight: 0.5445713803768554}
- {from: 30, to: 34, weight: -5.0}
- {from: 27, to: 35, weight: 0.5}
- {from: 31, to: 35, weight: -5.0}
- {from: 32, to: 36, weight: 0.5506301216992504}
- {from: 33, to: 37, weight: 0.7207042878305266}
- {from: 34, to: 38, weight: 0.5570204279531545}
- {from: 35, to: 39, weight: 0.5}
- {from: 36, to: 40, weight: 3.0}
- {from: 37, to: 40, weight: 3.0}
- {from: 38, to: 41, weight: 3.0}
- {from: 39, to: 41, weight: 3.0}
- {from: 41, to: 42, weight: 1.75}
- {from: 22, to: 43, weight: 5.0}
- {from: 42, to: 44, weight: 1.9835824382435785}
- {from: 43, to: 44, weight: 1.7246}
- {from: 42, to: 45, weight: -1.7246}
- {from: 43, to: 45, weight: -1.7246}
- {from: 42, to: 46, weight: 1.7246}
- {from: 43, to: 46, weight: -1.7246}
- {from: 42, to: 47, weight: -1.7246}
- {from: 43, to: 47, weight: 1.7246}
- {from: 44, to: 48, weight: 0.5}
- {from: 45, to: 48, weight: 0.43503091626299706}
- {from: 46, to: 48, weight: -0.5}
- {from: 47, to: 48, weight: -0.6388583272248529}
- {from: 41, to: 49, weight: 1.75}
- {from: 23, to: 50, weight: 5.0}
- {from: 49, to: 51, weight: 1.7246}
- {from: 50, to: 51, weight: 1.7246}
- {from: 49, to: 52, weight: -1.7246}
- {from: 50, to: 52, weight: -1.7246}
- {from: 49, to: 53, weight: 1.7246}
- {from: 50, to: 53, weight: -1.7246}
- {from: 49, to: 54, weight: -1.7246}
- {from: 50, to: 54, weight: 1.7246}
- {from: 51, to: 55, weight: 0.5}
- {from: 52, to: 55, weight: 0.5553185886943464}
- {from: 53, to: 55, weight: -0.5}
- {from: 54, to: 55, weight: -0.5}
- {from: 55, to: 56, weight: -2.5}
- {from: 48, to: 57, weight: -2.5}
- {from: 41, to: 58, weight: 4.863899286988097}
- {from: 40, to: 59, weight: 5.0}
- {from: 41, to: 60, weight: -5.0}
- {from: 58, to: 61, weight: -1.0, delay: 34}
- {from: 58, to: 61, weight: 1.0, delay: 35}
- {from: 58, to: 62, weight: -1.0, delay: 17}
- {from: 58, to: 62, weight: 1.0, delay: 18}
- {from: 58, to: 63, weight: -1.0864454941477735}
- {from: 58, to: 63, weight: 1.0, delay: 1}
- {from: 58, to: 64, weight: -1.0, delay: 82}
- {from: 58, to: 64, weight: 1.0, delay: 83}
- {from: 58, to: 65, weight: -1.0122092436655694, delay: 65}
- {from: 58, to: 65, weight: 1.0, delay: 66}
- {from: 58, to: 66, weight: -1.0, delay: 48}
- {from: 58, to: 66, weight: 1.0, delay: 49}
