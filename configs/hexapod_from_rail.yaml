# The thesis' route to a hexapod: leg controllers evolved on the rail (configs/nets/,
# from configs/quickstart.yaml with world rail:fore / rail:middle / rail:hind), then
# co-evolved with a coupling net on the hexapod (thesis 2.1.4).
#   ens3 evolve configs/hexapod_from_rail.yaml --jobs 2
# About 32 teams x 2 trials per generation (150 steps each): ~45 s per generation on 2 idle
# cores. 22 generations made configs/nets/shuffling/hexapod_coevolved.yaml (see README).
world: hexapod
scenarios: [flat]
steps: 150
warmup: 20
trials: 2                    # one trial per team was too noisy to select on
noise: 0.02
seed: 1
generations: 22
fitness:
  carried_distance: 1.0      # distance made while the legs carry the body (dragging earns ~15 %)
  smooth_oscillation: 0.02   # a little reward for large, smooth joint movements
population:
  size: 8                    # per population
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
  fore: [nets/shuffling/fore.yaml]     # paths relative to this file
  middle: [nets/shuffling/middle.yaml]
  hind: [nets/shuffling/hind.yaml]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: any         # contralateral copies start in phase: only 'any' can split them
  partners: best
