# The benchmark's best ENS3 method, ens3-cost-restart-tune (benchmarks/compare.py), as a run:
# one hind leg on the rail, 900 trials. ENS3's structural search under size costs (60 % of
# the budget), its population started afresh after 10 generations without progress; then
# the best net recorded is pruned (at most 10 % of the budget) and CMA-ES tunes the pruned
# net's weights and biases for the rest. The run's result is best-run.yaml (its fitness in
# meta, without size costs); see docs/evolution.md (search policies) and docs/benchmarks.md.
#   ens3 evolve configs/rail_cost_restart_tune.yaml --seeds 1-5 --out runs/crt --jobs 2
# CMA-ES needs pycma: pip install -e '.[compare]'.
world: rail:hind
seeds: [seed:empty]
scenarios: [flat, small-obstacles]   # the benchmark's rail:hind task
steps: 150
warmup: 20
trials: 1
noise: 0.02
seed: 1
fitness: {forward_distance: 1.0, smooth_oscillation: 0.02}
budget: {trials: 900}                # no generation limit: the run ends with its budget
cost: {neuron: 0.02, synapse: 0.01}  # selection only; recorded fitness has none
restart: {after: 10}
parameter_phase: {share: 0.3, optimizer: cma, sigma: 0.3}
prune: {share: 0.1, tolerance: 0.04, before_tuning: true}
population:
  size: 20
  pressure: 1.0
  keep_best: 2
  reevaluate: never                  # each net costs its trials once
variation:
  weight: {probability: 0.3, sigma: 0.7, limit: 20}
  bias: {probability: 0.2, sigma: 0.5, limit: 10}
  insert_synapse: {probability: 0.08095238095238096, sigma: 1.5}   # 1.7 of 21 pairs
  insert_neuron: {probability: 0.04, connectivity: 0.25, max_hidden: 2, sigma: 1.5}
  delete_synapse: {probability: 0.04}
  delete_neuron: {probability: 0.04}
