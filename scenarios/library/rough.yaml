name: rough
description: Rough ground, a height field of random cells up to 0.012 high (new every trial).
figure: Fig. 14 (7)
features:
  - type: rough
    x: 0.02
    length: 2.0
    cell: 0.02
    height: 0.012
