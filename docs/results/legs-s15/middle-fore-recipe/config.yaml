# One middle leg on the rail, evolved by the thesis' method (section 2.1.4):
# first a high reward for large, smooth, slow swings and little for forward movement,
# then forward movement weighted up; neuron and synapse costs only once the leg walks;
# a new rough terrain every trial. Distance counts at a walking pace only
# (paced_distance: stepping faster than 1.2 /s is discounted), see docs/thesis_method.md.
#   ens3 evolve configs/rail_middle.yaml --out runs/rail_middle --jobs 2
world: rail:middle
seeds: [seed:empty]
scenarios: [flat, rough]     # rough is drawn anew for every trial
steps: 150                   # counted net updates per trial (10 Hz: 15 s)
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 70
fitness:
  paced_distance: {0: 0.2, 15: 1.0}   # little reward for moving forward at first ...
  smooth_oscillation: {0: 0.5, 15: 0.0}  # ... a high one for smooth oscillation (2.1.4);
                                       # the TC-swing reward led to slow, short steps
  jerk: -0.3                           # smooth: square flips every step cost
cost:                                  # free growth first, costs once the leg walks
  neuron: {0: 0.0, 45: 0.02}
  synapse: {0: 0.0, 45: 0.005, 55: 0.015}
population:
  size: 30
  pressure: 0.55
  keep_best: 2
variation:
  weight: {probability: 0.3, sigma: {0: 1.0, 30: 0.5}, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.08, sigma: 1.5}
  insert_neuron: {probability: 0.04, connectivity: 0.5, max_hidden: 3, sigma: 1.5}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.04}
prune: {evaluations: 60, tolerance: 0.03}   # the best net, pruned: best-pruned.yaml
mode: {0: structure, 62: parameters}
