name: flat
description: Flat ground, nothing in the way.
figure: Fig. 14 (1)
friction: 1.0
features: []
