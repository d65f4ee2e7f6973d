"""pybullet's state tuples into a world's arrays, and the foot readings, in one compiled call.

After ten ``stepSimulation`` calls every Python and numpy code path runs cold. On the
hexapod, turning the tuples of ``getBasePositionAndOrientation`` and ``getJointStates``
into arrays by numpy assignments cost about 50 us per net update, and the foot sensor's
own compiled call 25 us more (a cold call costs about 5 us plus 0.7 us per array
argument). numba takes tuples as they are (their lengths are part of their type: one
compiled specialisation per robot, cached on disk), computes the foot frames
(:func:`sim.kinematics.foot_frames`) and runs the foot sensor's kernel on them. The caller
transposes pybullet's per-joint tuples with ``zip`` first: flat tuples of the entries
needed unbox faster than the nested answers. The contacts, a tuple of varying length, are
split per foot in Python and come in as two tuples of one entry per foot.

The float state a step reads lives in one buffer (:func:`state_views` lays it out), so the
call takes one array for six (and the foot sensor's buffers three for six).
"""

from __future__ import annotations

import numba
import numpy as np

from sim.buffers import rows
from sim.foot_sensor import read_feet
from sim.kinematics import foot_frames


def state_size(n_joints: int, n_feet: int) -> int:
    """Length of the state buffer of a robot with these joints (motor order) and feet."""
    return 3 * n_joints + 7 + 9 * n_feet


@numba.njit(cache=True)
def state_views(
    state: np.ndarray, n_feet: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The state buffer's parts, as views: joint state (3, joints; rows angles, velocities,
    torques), body position (3), body orientation (quaternion xyzw), foot frames (feet, 7:
    position then quaternion), foot normal forces and foot readings (one per foot)."""
    n_joints = (state.shape[0] - 7 - 9 * n_feet) // 3
    body = 3 * n_joints
    frames = body + 7
    forces = frames + 7 * n_feet
    readings = forces + n_feet
    return (
        rows(state, 0, 3, n_joints),
        state[body : body + 3],
        state[body + 3 : frames],
        rows(state, frames, n_feet, 7),
        state[forces:readings],
        state[readings:],
    )


@numba.njit(cache=True, error_model="numpy")
def read_robot(
    base: tuple,
    angles: tuple,
    velocities: tuple,
    torques: tuple,
    touching: tuple,
    forces: tuple,
    sliders: bool,
    state: np.ndarray,
    contacts: np.ndarray,
    links: np.ndarray,
    sensor: np.ndarray,
    zones: np.ndarray,
    cast: np.ndarray,
) -> int:
    """Fill the state buffer (:func:`state_views`) and ``contacts`` from pybullet's answers
    and return the number of feet whose rays must still be cast
    (:meth:`~sim.foot_sensor.FootSensors.cast_marked`).

    ``base`` is ``getBasePositionAndOrientation``'s (position, quaternion). ``angles``,
    ``velocities`` and ``torques`` are entries 0, 1 and 3 of ``getJointStates``' tuple per
    joint; with ``sliders`` the first two joints are the body's x and z slider joints (the
    rail: the body's y is 0 and it does not turn), the rest the joints in motor order; they
    go into the rows of the joint state. The foot frames are computed from ``base`` and
    ``angles`` by the kinematic rows ``links`` (:func:`sim.kinematics.link_table`).
    ``touching`` and ``forces`` (per foot: any contact, sum of the normal forces) go into
    ``contacts`` and the foot forces. The remaining arguments are
    :func:`~sim.foot_sensor.read_feet`'s."""
    joint_state, body_position, body_orientation, frames, foot_forces, readings = state_views(
        state, contacts.shape[0]
    )
    first = 0
    if sliders:
        body_position[0], body_position[1], body_position[2] = angles[0], 0.0, angles[1]
        first = 2
    else:
        position, orientation = base
        for i in range(3):
            body_position[i] = position[i]
        for i in range(4):
            body_orientation[i] = orientation[i]
    for j in range(joint_state.shape[1]):
        joint_state[0, j] = angles[first + j]
        joint_state[1, j] = velocities[first + j]
        joint_state[2, j] = torques[first + j]
    for foot in range(frames.shape[0]):
        contacts[foot] = touching[foot]
        foot_forces[foot] = forces[foot]
    foot_frames(links, base, angles, frames)
    return read_feet(frames, False, readings, sensor, zones, cast)


@numba.njit(cache=True, error_model="numpy")
def read_readings(
    base: tuple,
    angles: tuple,
    state: np.ndarray,
    n_feet: int,
    links: np.ndarray,
    sensor: np.ndarray,
    zones: np.ndarray,
    cast: np.ndarray,
) -> int:
    """Only the foot frames and readings of the state buffer, from ``base`` and the joint
    ``angles`` (as :func:`read_robot` takes them): what the stance detector needs after a
    physics step that no net step reads. Returns the feet whose rays must be cast."""
    _, _, _, frames, _, readings = state_views(state, n_feet)
    foot_frames(links, base, angles, frames)
    return read_feet(frames, False, readings, sensor, zones, cast)
