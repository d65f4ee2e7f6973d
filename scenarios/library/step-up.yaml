name: step-up
description: The ground rises by one step and stays up.
figure: Fig. 14 (4)
features:
  - type: step
    x: 0.04
    height: 0.02
