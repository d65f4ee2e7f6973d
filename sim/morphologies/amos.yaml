# An AMOS II-like hexapod (lpzrobots' AMOS II body at scale 1; numbers from
# ../shared/reference/amos_mnn.md), for the world 'hexapod:amos'. Units: m, kg, N, N m.
#
# Frames as in thesis.yaml: x forward, y left, z up; values describe the RIGHT legs, the
# left legs mirror them. Joint angles in this file use the thesis sign conventions of the
# simulator (TC backward +, CTr up +, FTi outward +, 0 = femur horizontal with the tibia
# hanging at a right angle); the comments give the AMOS angles they come from.
#
# Body: the trunk (0.43 x 0.07 x 0.065 m, 3.0 kg) is two boxes: the rear 0.31 m (2.16 kg)
# and the 0.12 m front segment (0.84 kg) on the backbone hinge (+-45 deg, 80.26 N m),
# which carries the fore legs. The backbone motor BJ is the 19th motor; the MNN holds it
# at -0.05 (its middle position).
# Legs: mounts at x = 0.175 / 0.025 / -0.165 m, y = -0.035 (trunk side), z = +0.0325; the
# 0.045 m shoulder is rigid with the trunk, so the TC joint sits at its outer end
# (y = -0.080) and the shoulder's mass is in the trunk's. Segments: coxa (the simulator's
# 'trochanter'), femur, and tibia + foot as one capsule (0.087 + 0.013 m, 0.192 + 0.040 kg).
# Total 3.0 + 6 x 0.616 = 6.70 kg (the paper's m g = 52.97 N is 5.40 kg: the lpzrobots
# segment masses do not add up to it; COT here uses the simulated mass).
#
# Motor value m in [-1, 1] -> angle = (m + 1) (to - from) / 2 + from over 'ranges'
# [from, to] (the reference's formula; a pair may run against the thesis sign):
#   TC: AMOS + = protraction (forward) = thesis -. Working ranges of the AMOS controller:
#       front 0..50, middle -30..20, hind -60..-10 deg (AMOS), so thesis [0, -50],
#       [30, -20], [60, 10]: m rising = leg swinging forward (the MNN's fast rise is the
#       swing, its slow fall the stance; verified: the robot walks forward).
#   CTr: AMOS +-75 deg hardware. The reference gives no working range for CTr and FTi;
#       the full +-75 range put the stance femur (m = -1) 75 deg down and the foot under
#       the TC joint, so, like TC, they are squeezed (this project's choice, within the
#       hardware limits): CTr m = -1 (the MNN's stance value) -> femur 10 deg down,
#       m = +1 (its swing peak) -> 50 deg up (re-checked after the link-order fix:
#       -20..40 lifted the feet too little for the mi 0.02-0.06 gaits, wave index 0.39
#       instead of 0.76 at mi 0.02, and slowed mi 0.18 to 0.09 m/s).
#   FTi: AMOS 20..130 deg read as the knee's inner angle (180 = straight), i.e. thesis
#       -70..+40; m = +1 opens the knee. That reading makes the MNN's stance ramps (front
#       legs flexing, hind legs extending through stance) shorten and lengthen the reach
#       the way a foot fixed on the ground needs. Working range thesis [-3, 3]: the MNN's
#       FTi outputs are near square waves that flip inside stance; at +-10 deg the flip
#       shoved the middle feet off the ground (two touch-downs per cycle at mi 0.04-0.10)
#       and at mi 0.02 the metachronal wave was lost (wave index 0.26); +-3 deg keeps the
#       knee nearly fixed as the paper's own swing mapping does (eq. 4: O_FTi = -0.02 N -
#       0.43, i.e. +-1 deg of the AMOS FTi range), and the stepping then follows the MNN.
# 'limits' are the hardware limits (pybullet joint limits); TC +-70 (middle +-60), CTr
# +-75, FTi -70..40 (AMOS 20..130).

name: amos
description: AMOS II-like hexapod (lpzrobots dimensions), backbone joint, AMOS motor order.
interface: amos

body:
  mass: 2.16
  size: [0.31, 0.07, 0.065]
  centre: [-0.06, 0.0, 0.0]    # rear trunk spans x = -0.215 .. 0.095

backbone:
  hinge: [0.095, 0.0, 0.0]
  mass: 0.84
  size: [0.12, 0.07, 0.065]
  range: [-45.0, 45.0]         # motor -1 .. +1, up positive
  max_force: 80.26

segments:
  trochanter: {length: 0.035, mass: 0.192, radius: 0.0172}   # coxa
  femur: {length: 0.060, mass: 0.192, radius: 0.0129}
  tibia: {length: 0.100, mass: 0.232, radius: 0.013}         # tibia + foot

servo:
  max_force: 26.75
  max_velocity: 10.47
  position_gain: 0.3           # an RC servo yields; see the note below
  velocity_gain: 1.0
# Servo gain: at pybullet position gain 1.0 the six rigid legs are statically
# indeterminate position-controlled props: the solver hands the load from foot to foot
# and every stance foot chattered (about 100 contact touch-downs per leg in 10 s at
# mi 0.02, where the MNN steps 4 times). 0.3 lets the stance legs share the load (body
# height sd 0.3-1.1 mm) and still tracks the 0.07 s swing of mi 0.18; 0.1 was too slow
# for it (hind feet touched down 15 net steps late). 0.005 s physics steps, more solver
# iterations and compliant foot pads (contact stiffness 2e4-1e5 N/m) did not remove the
# chatter at gain 1.0 and were not kept.

foot:
  friction: 0.8
  sensor_range: 0.005
  sensor_opening: 125.0
  sensor_full_reading: 1.0     # AMOS foot contact sensors read 0 .. 1

legs:
  fore:
    attach: [0.175, -0.080, 0.0325]
    orientation: 0.0
    ranges: {TC: [0.0, -50.0], CTr: [-10.0, 50.0], FTi: [-3.0, 3.0]}
    limits: {TC: [-70.0, 70.0], CTr: [-75.0, 75.0], FTi: [-70.0, 40.0]}
  middle:
    attach: [0.025, -0.080, 0.0325]
    orientation: 0.0
    ranges: {TC: [30.0, -20.0], CTr: [-10.0, 50.0], FTi: [-3.0, 3.0]}
    limits: {TC: [-60.0, 60.0], CTr: [-75.0, 75.0], FTi: [-70.0, 40.0]}
  hind:
    attach: [-0.165, -0.080, 0.0325]
    orientation: 0.0
    ranges: {TC: [60.0, 10.0], CTr: [-10.0, 50.0], FTi: [-3.0, 3.0]}
    limits: {TC: [-70.0, 70.0], CTr: [-75.0, 75.0], FTi: [-70.0, 40.0]}
control_period: 0.02          # AMOS: a controller step every 0.019 s (Xiong et al. 2015)
