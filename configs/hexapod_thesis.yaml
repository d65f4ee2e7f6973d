# The hexapod stage of the thesis pipeline (configs/thesis_pipeline.yaml): the three rail
# legs (their nets replace the seeds below) and the coupling net co-evolved as one hexapod.
# The coupling reaches each leg only through its two interface neurons, from other legs'
# sensors (thesis 2.1.5); 'any' lets contralateral legs, which start in phase, split.
world: hexapod
scenarios: [flat, rough]
steps: 150
warmup: 20
trials: 1
noise: 0.02
seed: 1
generations: 25
fitness:
  carried_distance: 1.0      # distance made while the legs carry the body
  jerk: -0.3                 # smooth: the legs' own swings, not chatter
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
  fore: [seed:stick-insect]  # replaced by the pipeline's fore leg
  middle: [seed:stick-insect]
  hind: [seed:stick-insect]
  coupling: [seed:coupling-none, seed:coupling-ipsilateral]
  coupling_mode: any
  partners: best
