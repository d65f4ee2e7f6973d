"""pybullet's state tuples into a world's arrays, and the foot readings, in one compiled call.

After ten ``stepSimulation`` calls every Python and numpy code path runs cold. On the
hexapod, turning the tuples of ``getBasePositionAndOrientation``, ``getJointStates`` and
``getLinkStates`` into arrays by numpy assignments cost about 50 us per net update, and the
foot sensor's own compiled call 25 us more (a cold call costs about 5 us plus 0.7 us per
array argument). numba takes tuples as they are (their lengths are part of their type: one
compiled specialisation per robot, cached on disk) and runs the foot sensor's kernel on
the frames it has just written. The caller transposes pybullet's per-joint and per-link
tuples with ``zip`` first: flat tuples of the entries needed unbox faster than the nested
answers (13 vs 22 us on the hexapod; 6 us for the zips). The contacts, a tuple of varying
length, are split per foot in Python and come in as two tuples of one entry per foot.
"""

from __future__ import annotations

import numba
import numpy as np

from sim.foot_sensor import read_feet

FIXED_BASE = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0))
"""The base pose handed in for a robot whose body moves on slider joints (the rail)."""


@numba.njit(cache=True, error_model="numpy")
def read_robot(
    base: tuple,
    angles: tuple,
    velocities: tuple,
    torques: tuple,
    places: tuple,
    turns: tuple,
    touching: tuple,
    forces: tuple,
    sliders: bool,
    joint_state: np.ndarray,
    body_position: np.ndarray,
    body_orientation: np.ndarray,
    frames: np.ndarray,
    contacts: np.ndarray,
    foot_forces: np.ndarray,
    readings: np.ndarray,
    rays: np.ndarray,
    zones: np.ndarray,
    params: np.ndarray,
    centres: np.ndarray,
    matrices: np.ndarray,
    cast: np.ndarray,
) -> int:
    """Fill the arrays from pybullet's answers and return the number of feet whose rays
    must still be cast (:meth:`~sim.foot_sensor.FootSensors.cast_marked`).

    ``base`` is ``getBasePositionAndOrientation``'s (position, quaternion). ``angles``,
    ``velocities`` and ``torques`` are entries 0, 1 and 3 of ``getJointStates``' tuple per
    joint; with ``sliders`` the first two joints are the body's x and z slider joints (the
    rail: ``base`` is then FIXED_BASE and gives only y and the orientation), the rest the
    joints in motor order; they go into the rows of ``joint_state``. ``places`` and
    ``turns`` are entries 4 and 5 (the link frame) of ``getLinkStates``' tuple per foot and
    go into the rows of ``frames``. ``touching`` and ``forces`` (per foot: any contact, sum
    of the normal forces) go into ``contacts`` and ``foot_forces``. The remaining arguments
    are :func:`~sim.foot_sensor.read_feet`'s."""
    position, orientation = base
    for i in range(3):
        body_position[i] = position[i]
    for i in range(4):
        body_orientation[i] = orientation[i]
    first = 0
    if sliders:
        body_position[0] = angles[0]
        body_position[2] = angles[1]
        first = 2
    for j in range(joint_state.shape[1]):
        joint_state[0, j] = angles[first + j]
        joint_state[1, j] = velocities[first + j]
        joint_state[2, j] = torques[first + j]
    for foot in range(frames.shape[0]):
        contacts[foot] = touching[foot]
        foot_forces[foot] = forces[foot]
        place, turn = places[foot], turns[foot]
        for i in range(3):
            frames[foot, i] = place[i]
        for i in range(4):
            frames[foot, 3 + i] = turn[i]
    return read_feet(frames, False, readings, rays, zones, params, centres, matrices, cast)
