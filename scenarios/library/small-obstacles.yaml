name: small-obstacles
description: A row of low bars across the path that the foot must step over or onto.
figure: Fig. 14 (2)
features:
  - type: obstacles
    x: 0.03          # near edge of the first bar, ahead of the frontmost foot
    count: 4
    spacing: 0.06
    height: 0.01     # an eighth of the tibia length
    length: 0.02
