# Quick start: one hind leg on the rail learns to walk from the empty net.
# About 2-3 minutes on 2 cores:  ens3 evolve configs/quickstart.yaml --out runs/quickstart
world: rail:hind
seeds: [seed:empty]          # only the 4 sensor and 3 motor neurons, no synapses
scenarios: [flat, small-obstacles]
steps: 150                   # net updates per trial after the warm-up (10 Hz: 15 s)
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 40
fitness:
  forward_distance: 1.0      # walk forward along the rail
  smooth_oscillation: 0.02   # a little reward for large, smooth joint movements
population:
  size: 30
  pressure: 0.55
  keep_best: 2
variation:
  weight: {probability: 0.3, sigma: {0: 1.0, 25: 0.5}, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.08, sigma: 1.5}
  insert_neuron: {probability: 0.04, connectivity: 0.5, max_hidden: 4, sigma: 1.5}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.04}
