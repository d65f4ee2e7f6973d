# Co-evolution of three leg controllers and a coupling net on the hexapod (thesis 2.1.4):
# four populations evolve in parallel; each evaluation assembles one fore, middle and
# hind leg net (copied to both sides) and one coupling net into a hexapod net.
#   ens3 evolve configs/hexapod_coevolution.yaml --jobs 2
# About 40 teams x 2 trials per generation of ~0.6 s each (150 steps): ~30 s per generation
# on 2 idle cores.
world: hexapod
scenarios: [flat]
steps: 150                   # net updates per trial after the warm-up (10 Hz: 15 s)
warmup: 20
trials: 2                    # one trial per team was too noisy to select on
noise: 0.02
seed: 1
generations: 25
fitness:
  carried_distance: 1.0      # distance made while the legs carry the body (dragging earns ~15 %)
  smooth_oscillation: 0.02   # a little reward for large, smooth joint movements
population:
  size: 10                   # per population
  pressure: 0.55
  keep_best: 1               # the best team's members survive as the next partners
  min_size: 4
variation:
  weight: {probability: 0.3, sigma: {0: 1.0, 15: 0.5}, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.05, sigma: 1.0}
  insert_neuron: {probability: 0.03, connectivity: 0.5, max_hidden: 12, sigma: 1.0}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.03}
coevolution:
  fore: [seed:stick-insect, seed:empty]
  middle: [seed:stick-insect, seed:empty]
  hind: [seed:stick-insect, seed:empty]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: any         # contralateral copies start in phase: only 'any' can split them
  partners: best              # each member with the other populations' last best
