name: gap
description: A deep gap across the path, narrower than a step.
figure: Fig. 14 (6)
features:
  - type: gap
    x: 0.03
    width: 0.04
    depth: 0.3
