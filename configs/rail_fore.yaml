# One fore leg on the rail over all seven terrain scenarios of thesis Fig. 14.
# ens3 evolve configs/rail_fore.yaml --jobs 2      (no generation limit: Ctrl-C stops
# cleanly; switch costs on later through runs/rail_fore/control.yaml, e.g. cost.synapse: 0.01)
world: rail:fore
seeds: [seed:empty]
scenarios: [flat, small-obstacles, high-obstacle, step-up, step-down, gap, rough]
steps: 200
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: null
fitness:
  forward_distance: 1.0
  smooth_oscillation: 0.02
cost:
  neuron: 0.0                # the thesis let nets grow first and switched costs on later
  synapse: 0.0
population:
  size: 35
  pressure: 0.55
  keep_best: 2
variation:
  weight: {probability: 0.3, sigma: {0: 1.0, 100: 0.5}, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.08, sigma: 1.5}
  insert_neuron: {probability: 0.04, connectivity: 0.5, max_hidden: 6, sigma: 1.5}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.04}
