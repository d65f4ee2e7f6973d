# The simulated robot of von Twickel's thesis (Fig. 5, Fig. 7, Table 1), in thesis units:
# lengths in ul, masses in um, forces in uf, velocities in uv (read them as m, kg, N, m/s).
# Bullet is stable at this true scale (../shared/reference/pybullet.md), so no scale factor.
#
# Frames: x = walking direction, y = left, z = up. Every value below describes the RIGHT
# legs; the left legs are their mirror image (y -> -y, and the Cx-Tr rotation mirrored so
# that forward is negative on both sides).
#
# Joint angles, in degrees, follow the thesis sign conventions (Fig. 7):
#   TC  (thesis Cx-Tr): forward -, backward +   (rotation about the vertical)
#   CTr (thesis Tr-Fe): up +, down -             (femur elevation from the horizontal)
#   FTi (thesis Fe-Ti): inside -, outside +      (tibia from the perpendicular to the femur)
# Angle 0 of every joint is the "standard posture": trochanter and femur pointing straight
# out along the leg's orientation, horizontal, tibia hanging at a right angle to the femur.
#
# Our reading of Fig. 5 (its angle marks 60, 30, 23, 20, 30, 20, 23, 30 in the top view and
# 75, 35, 30, 10, 60 in the side view; the figure gives no legend, so this is one reading):
#   - orientation: the leg's resting direction in the horizontal plane, measured from the
#     lateral axis; fore legs turned 30 deg forward, middle legs straight out, hind legs
#     30 deg backward (the two "30" marks flanking the figure).
#   - TC range relative to that orientation: fore -30..+30 (the leg sweeps from 60 deg in
#     front of the lateral axis back to the lateral axis: all in front of the shoulder and
#     the largest range, 60 deg), middle -23..+20 (around the shoulder), hind -20..+23
#     (entirely behind the shoulder, from 10 to 53 deg behind the lateral axis).
#   - side view, same for all legs ("1 + 2 + 3"): CTr -35..+75 (35 deg down, 75 deg up),
#     FTi -60..+30 (60 deg inside, 30 deg outside). The 10 deg mark we read as a drawing
#     offset and do not use. With this reading the mid posture (all motors 0: CTr +20,
#     FTi -15) has the tibia 5 deg off vertical, so a servo (0.3) holds a tripod share;
#     the opposite FTi reading (-30..+60) put the foot 0.094 out and no leg could stand.
# Motor and angle-sensor values -1 and +1 are the two ends of each range.

name: thesis
description: Hexapod of von Twickel's thesis (scorpion-inspired, servo-driven), true scale.

body:
  mass: 0.8
  size: [0.16, 0.06, 0.02]     # box: length (x), width (y), height (z); Fig. 5 leaves it open

segments:                      # Table 1; capsule radii from the prototype
  trochanter: {length: 0.025, mass: 0.065, radius: 0.006}
  femur: {length: 0.050, mass: 0.065, radius: 0.005}
  tibia: {length: 0.085, mass: 0.016, radius: 0.003}

servo:                         # position-controlled servos, one type for every joint
  max_force: 0.3
  max_velocity: 1.2
  position_gain: 1.0           # pybullet POSITION_CONTROL gain; 0.3 left 0.017 rad error under load, 1.0 0.003
  velocity_gain: 1.0

foot:
  friction: 0.8                # lateral friction of the tibia (the hexapod needs >= 0.5 to stand)
  sensor_range: 0.008          # infrared contact sensor reach beyond the foot surface
  sensor_opening: 125.0        # opening angle of the sensor cone, degrees
  sensor_full_reading: 0.5     # reading at full contact; 0 means nothing within range

legs:                          # right legs; attach = shoulder (TC joint) in the body frame
  fore:
    attach: [0.05, -0.03, 0.0]
    orientation: -30.0         # degrees about the vertical, forward negative like Cx-Tr
    ranges: {TC: [-30.0, 30.0], CTr: [-35.0, 75.0], FTi: [-60.0, 30.0]}
  middle:
    attach: [0.0, -0.03, 0.0]
    orientation: 0.0
    ranges: {TC: [-23.0, 20.0], CTr: [-35.0, 75.0], FTi: [-60.0, 30.0]}
  hind:
    attach: [-0.05, -0.03, 0.0]
    orientation: 30.0
    ranges: {TC: [-20.0, 23.0], CTr: [-35.0, 75.0], FTi: [-60.0, 30.0]}
