# The hexapod stage of the thesis pipeline (configs/thesis_pipeline.yaml): the three rail
# legs (their nets replace the seeds below; the pipeline first moves their CTr motor onto a
# lift the servos complete in a swing) and the coupling net co-evolved as one hexapod.
# The coupling reaches each leg only through its two interface neurons, from other legs'
# sensors (thesis 2.1.5); 'any' lets contralateral legs, which start in phase, split.
# Coordination is weighted to dominate (alternation beyond chance), trials are 300 steps
# and the variation gentle, because shorter trials and the leg configs' variation select
# on noise in a six-legged team (docs/thesis_method.md, section 5).
world: hexapod
scenarios: [flat]            # the tripod is wanted on flat ground; rough is evaluated after
steps: 300
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 40
fitness:
  alternation_beyond_chance: 3.0   # neighbours alternating more than independent legs would
  carried_distance: 0.5      # distance made while the legs carry the body
  frequency_spread: -1.0     # one rate for all six legs, which a phase relation needs
  jerk: -0.3                 # smooth: the legs' own swings, not chatter
population:
  size: 10                   # per population
  pressure: 0.55
  keep_best: 1
  min_size: 4
variation:                   # gentle: about 2 weights per leg child, 0.01 per missing coupling pair
  weight: {probability: 0.1, sigma: 0.5, limit: 20}
  bias: {probability: 0.05, sigma: 0.2, limit: 10}
  insert_synapse: {probability: 0.01, sigma: 1.0}
  insert_neuron: {probability: 0.0, connectivity: 0.5, max_hidden: 8, sigma: 1.0}
  delete_synapse: {probability: 0.005}
  delete_neuron: {probability: 0.0}
coevolution:
  fore: [seed:stick-insect]  # replaced by the pipeline's fore leg
  middle: [seed:stick-insect]
  hind: [seed:stick-insect]
  coupling: [seed:coupling-none]
  coupling_mode: any
  partners: best
