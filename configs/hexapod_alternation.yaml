# The hexapod stage with a coordination term (docs/thesis_method.md, section 5): neighbouring
# legs alternating (alternation: exactly one of two neighbours in stance, stepping legs
# with even swing and stance) weighted as much as carried distance, from a team that
# already carries the body: session 11's pipeline hexapod after 25 generations of carried
# distance alone (configs/nets/team-s11/; the shipped rail legs let the body sag to half
# its standing height). Measured: alternation rises to chance level, no tripod (section 5).
#   ens3 evolve configs/hexapod_alternation.yaml --out runs/hexapod_alternation --jobs 2
world: hexapod
scenarios: [flat, rough]
steps: 150
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 20
fitness:
  alternation: 1.0
  carried_distance: 1.0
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
  fore: [nets/team-s11/fore.yaml]
  middle: [nets/team-s11/middle.yaml]
  hind: [nets/team-s11/hind.yaml]
  coupling: [nets/team-s11/coupling.yaml]
  coupling_mode: any
  partners: best
