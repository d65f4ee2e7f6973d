# The thesis' pipeline (von Twickel, 2.1.4-2.1.5): each leg type evolved on the rail,
# then six copies coupled through sensor-to-interface synapses and co-evolved with the
# coupling, then tested on flat and rough ground.
#   ens3 pipeline configs/thesis_pipeline.yaml --out runs/thesis --jobs 2
ens3-pipeline: 1
legs:
  fore: rail_fore.yaml
  middle: rail_middle.yaml
  hind: rail_hind.yaml
leg_net: best-pruned.yaml    # each leg run's pruned best seeds the hexapod
leg_motor_range:             # ... its CTr motor moved from the full range (a lift the 1.2 rad/s
  CTr-motor: [-0.6, 0.0]     # servos cannot undo within a tripod's swing) onto -13..+20 deg
hexapod: hexapod_thesis.yaml
seed: 1                      # run seed of every stage
evaluation:
  scenarios: [flat, rough]
  steps: 300                 # counted net steps per trial (30 s)
  seeds: [0, 1, 2]
