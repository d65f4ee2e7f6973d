# The hexapod stage with a coordination term first (docs/thesis_method.md, "Session 12"):
# as 2.1.4 rewards the wanted pattern before distance, generations 0-11 pay mostly for
# neighbouring legs alternating (alternation: exactly one of two neighbours in stance,
# stepping legs with even swing and stance), then mostly for carried distance. The shipped
# rail legs and the coupling co-evolve. Under test: its result is not in yet.
#   ens3 evolve configs/hexapod_alternation.yaml --out runs/hexapod_alternation --jobs 2
world: hexapod
scenarios: [flat, rough]
steps: 150
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 30
fitness:
  alternation: {0: 1.0, 12: 0.5}
  carried_distance: {0: 0.3, 12: 1.0}
  jerk: -0.3
population:
  size: 10                   # per population
  pressure: 0.55
  keep_best: 1
  min_size: 4
variation:                   # the legs already walk: weights and new synapses, no new neurons
  weight: {probability: 0.25, sigma: 0.7, limit: 20}
  bias: {probability: 0.1, sigma: 0.3, limit: 10}
  insert_synapse: {probability: 0.1, sigma: 1.0}
  insert_neuron: {probability: 0.0, connectivity: 0.5, max_hidden: 8, sigma: 1.0}
  delete_synapse: {probability: 0.02}
  delete_neuron: {probability: 0.0}
coevolution:
  fore: [nets/fore.yaml]
  middle: [nets/middle.yaml]
  hind: [nets/hind.yaml]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: any
  partners: best
