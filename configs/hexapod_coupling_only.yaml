# Coupling only: the rail-evolved legs (configs/nets/) stay exactly as evolved (frozen);
# evolution changes the coupling net and the legs' interface weights only, so whatever the
# hexapod gains over the uncoupled assembly is the coupling's.
#   ens3 evolve configs/hexapod_coupling_only.yaml --jobs 2
# Same settings and cost as configs/hexapod_from_rail.yaml (~45 s per generation on 2 cores);
# 45 generations made configs/nets/shuffling/hexapod_coupled_rail_legs.yaml (see README).
world: hexapod
scenarios: [flat]
steps: 150
warmup: 20
trials: 2                    # one trial per team was too noisy to select on
noise: 0.02
seed: 1
generations: 45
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
  fore: [{net: nets/shuffling/fore.yaml, frozen: true}]   # the rail legs as they are
  middle: [{net: nets/shuffling/middle.yaml, frozen: true}]
  hind: [{net: nets/shuffling/hind.yaml, frozen: true}]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: any         # contralateral copies start in phase: only 'any' can split them
  partners: best
