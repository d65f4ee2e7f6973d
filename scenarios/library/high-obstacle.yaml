name: high-obstacle
description: One high block to climb onto; about half a tibia high.
figure: Fig. 14 (3)
features:
  - type: block
    x: 0.04
    height: 0.035
    length: 0.15
