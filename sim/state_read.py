"""pybullet's state tuples into a world's arrays, and the foot readings, in one compiled call.

After ten ``stepSimulation`` calls every Python and numpy code path runs cold. On the
hexapod, turning the tuples of ``getBasePositionAndOrientation``, ``getJointStates`` and
``getLinkStates`` into arrays by numpy assignments cost about 50 us per net update, and the
foot sensor's own compiled call 25 us more (a cold call costs about 5 us plus 0.7 us per
array argument). numba takes the tuples as they are (their lengths are part of their type:
one compiled specialisation per robot, cached on disk) and runs the foot sensor's kernel
on the frames it has just written.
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
    states: tuple,
    links: tuple,
    sliders: bool,
    joint_state: np.ndarray,
    body_position: np.ndarray,
    body_orientation: np.ndarray,
    frames: np.ndarray,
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

    ``base`` is ``getBasePositionAndOrientation``'s (position, quaternion); ``states`` is
    ``getJointStates``' (angle, velocity, reaction forces, torque) per joint; with
    ``sliders`` the first two are the body's x and z slider joints (the rail: ``base`` is
    then FIXED_BASE and only gives y and the orientation), the rest the joints in motor
    order. ``joint_state`` gets rows angle, velocity, torque. ``links`` is
    ``getLinkStates``' tuple per foot, whose link frame (entries 4 and 5) goes into a row of
    ``frames``; the remaining arguments are :func:`~sim.foot_sensor.read_feet`'s."""
    position, orientation = base
    for i in range(3):
        body_position[i] = position[i]
    for i in range(4):
        body_orientation[i] = orientation[i]
    first = 0
    if sliders:
        body_position[0] = states[0][0]
        body_position[2] = states[1][0]
        first = 2
    for j in range(joint_state.shape[1]):
        state = states[first + j]
        joint_state[0, j] = state[0]
        joint_state[1, j] = state[1]
        joint_state[2, j] = state[3]
    for foot in range(frames.shape[0]):
        link = links[foot]
        place, turn = link[4], link[5]
        for i in range(3):
            frames[foot, i] = place[i]
        for i in range(4):
            frames[foot, 3 + i] = turn[i]
    return read_feet(frames, False, readings, rays, zones, params, centres, matrices, cast)
