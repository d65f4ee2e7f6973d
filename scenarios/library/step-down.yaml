name: step-down
description: The ground drops by one step and stays down.
figure: Fig. 14 (5)
features:
  - type: step
    x: 0.04
    height: -0.02
