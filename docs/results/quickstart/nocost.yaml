# Quick start: one hind leg on the rail learns to step from the empty net, by the thesis'
# method in short (configs/rail_hind.yaml at 40 generations; docs/thesis_method.md).
# About 5 minutes on 2 cores:  ens3 evolve configs/quickstart.yaml --out runs/quickstart
world: rail:hind
seeds: [seed:empty]          # only the 4 sensor and 3 motor neurons, no synapses
scenarios: [flat, rough]     # rough is drawn anew for every trial
steps: 150                   # counted net updates per trial (10 Hz: 15 s)
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 40
fitness:
  paced_distance: {0: 0.2, 12: 1.0}   # little reward for moving forward at first ...
  tc_amplitude: {0: 0.5, 12: 0.02}     # ... a high one for swinging the leg, then little
  jerk: -0.3                           # smooth: square flips every step cost
cost: {neuron: 0.0, synapse: 0.0}        # no size costs: the comparison batch
population:
  size: 30
  pressure: 0.55
  keep_best: 2
variation:
  weight: {probability: 0.3, sigma: {0: 1.0, 25: 0.5}, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.08, sigma: 1.5}
  insert_neuron: {probability: 0.04, connectivity: 0.5, max_hidden: 3, sigma: 1.5}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.04}
prune: {evaluations: 40, tolerance: 0.03}   # the best net, pruned: best-pruned.yaml
