name: random-gap
description: A gap whose position and width change every trial (thesis 2.1.4, random environments).
figure: Fig. 14 (6), randomised
friction: {uniform: [0.8, 1.0]}
features:
  - type: gap
    x: {mean: 0.04, sd: 0.01}
    width: {choices: [0.02, 0.03, 0.04], p: [0.25, 0.5, 0.25]}
    depth: 0.3
