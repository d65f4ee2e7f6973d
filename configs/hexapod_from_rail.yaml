# The thesis' route to a hexapod: leg controllers evolved on the rail (configs/nets/,
# from configs/quickstart.yaml with world rail:fore / rail:middle / rail:hind), then
# co-evolved with a coupling net on the hexapod (thesis 2.1.4).
#   ens3 evolve configs/hexapod_from_rail.yaml --jobs 2
# About 35 teams per generation of ~0.6 s each (150 steps): ~12 s per generation on 2 cores.
world: hexapod
scenarios: [flat]
steps: 150
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 25
fitness:
  forward_distance: 1.0
  body_height: 3.0           # rail legs never carried the body: reward holding it up
  smooth_oscillation: 0.02   # a little reward for large, smooth joint movements
population:
  size: 10                   # per population
  pressure: 0.55
  keep_best: 1
  min_size: 4
variation:                   # the legs already walk: smaller steps than from scratch
  weight: {probability: 0.2, sigma: 0.5, limit: 20}
  bias: {probability: 0.1, sigma: 0.3, limit: 10}
  insert_synapse: {probability: 0.04, sigma: 1.0}
  insert_neuron: {probability: 0.02, connectivity: 0.5, max_hidden: 8, sigma: 1.0}
  delete_synapse: {probability: 0.02}
  delete_neuron: {probability: 0.02}
coevolution:
  fore: [nets/fore.yaml]     # paths relative to this file
  middle: [nets/middle.yaml]
  hind: [nets/hind.yaml]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: ipsilateral
  partners: best
