# Parameter evolution from the AMOS II MNN on the AMOS-like body, over seven scenarios.
# The MNN keeps its structure (mode: parameters: weights and biases only); its neurons and
# synapses are left unprotected (protected: false) so those values may change. The 25
# world inputs are added unconnected (world: hexapod:amos) and stay so in this mode.
#   ens3 evolve configs/amos_seed.yaml --out runs/amos_seed
# then compare with the unmodified MNN:
#   ens3 evaluate <best net> seed:amos-mnn --world hexapod:amos ...
world: hexapod:amos
seeds:
  - {net: seed:amos-mnn, params: {mi: 0.1, world: hexapod:amos, protected: false}}
scenarios: [flat, small-obstacles, gap, step-up, step-down, high-obstacle, rough]
steps: 500                   # net updates after the warm-up (AMOS: 50 Hz, 10 s)
warmup: 150                  # the delay lines (up to 83 steps) and the CPG settle
trials: 1
noise: 0.02
seed: 1
generations: 30
mode: parameters
fitness:
  forward_distance: 1.0
  fallen: -1.0
population:
  size: 20
  pressure: 0.55
  keep_best: 2
variation:
  weight: {probability: 0.05, sigma: 0.1, limit: 20}
  bias: {probability: 0.05, sigma: 0.05, limit: 10}
