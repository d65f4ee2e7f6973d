"""The world's side of a net update, compiled: sensor values in, servo targets out.

A net update maps the joint angles to [-1, 1] and puts them with the foot readings into
the sensor vector (plus noise), steps the net (:func:`nets.kernel.step_net`) and maps the
motor values (plus noise, clipped to [-1, 1]) onto the joints' ranges. On 3 to 19 joints
each numpy call costs more than its arithmetic, and after ten ``stepSimulation`` calls
every call runs cold: done as numpy calls this was about 15 us per update on the rail and
50 us on the hexapod; here it is one compiled call, :func:`control_step` (with the VAAM
layer, which runs in Python between the net and the servos: :func:`sensor_values`, the
net's own step, and :func:`servo_targets`).

The arithmetic is the numpy code's, operation for operation, in IEEE double precision
without fused multiply-add (numba compiles it as written), so the numbers are the same:
sensor = (angle - centre) / half_span + noise; command = max(min(motor + noise, 1), -1);
target = command * half_span + centre.

Shapes: ``joint_map`` is (2, joints), rows centre and half span (motor value -1 maps to
centre - half_span; a half span may be negative); ``slots`` holds, for every joint and
then every foot, the index of its value in the sensor vector. ``noise`` is a block of
rows, one per net update, each the sensor noise then the motor noise (already scaled by
its sd); ``noisy`` False adds none (not even zeros, which would turn -0.0 into 0.0).
"""

from __future__ import annotations

import numba
import numpy as np

from nets.kernel import step_net
from nets.layout import N_OUTPUTS
from sim.buffers import rows


@numba.njit(cache=True, error_model="numpy")
def sensor_values(
    angles: np.ndarray,
    readings: np.ndarray,
    joint_map: np.ndarray,
    slots: np.ndarray,
    noise: np.ndarray,
    row: int,
    noisy: bool,
    sensors: np.ndarray,
) -> None:
    """Fill ``sensors``: every mapped joint angle and foot reading at its slot, plus noise."""
    n_joints = angles.shape[0]
    for j in range(n_joints):
        slot = slots[j]
        value = (angles[j] - joint_map[0, j]) / joint_map[1, j]
        sensors[slot] = value + noise[row, slot] if noisy else value
    for k in range(readings.shape[0]):
        slot = slots[n_joints + k]
        sensors[slot] = readings[k] + noise[row, slot] if noisy else readings[k]


@numba.njit(cache=True, error_model="numpy")
def servo_targets(
    motors: np.ndarray,
    joint_map: np.ndarray,
    noise: np.ndarray,
    row: int,
    noisy: bool,
    command: np.ndarray,
    targets: np.ndarray,
) -> int:
    """Motor values plus their noise (the row's last ``len(motors)`` values), clipped to
    [-1, 1] into ``command`` (NaN stays NaN, as with numpy), and the joint targets.
    Returns the noise row of the next update (the next row, or the same without noise)."""
    first = noise.shape[1] - motors.shape[0]
    for j in range(motors.shape[0]):
        value = motors[j] + noise[row, first + j] if noisy else motors[j]
        if value > 1.0:
            value = 1.0
        if value < -1.0:
            value = -1.0
        command[j] = value
        targets[j] = value * joint_map[1, j] + joint_map[0, j]
    return row + 1 if noisy else row


def control_size(n_sensors: int, n_motors: int) -> int:
    """Length of the control buffer of a world with these sensors and motors."""
    return n_sensors + 5 * n_motors


@numba.njit(cache=True)
def control_views(
    control: np.ndarray, n_sensors: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The control buffer's parts, as views: the joint map (2, motors), the sensor vector,
    the net's motor outputs, the motor commands and the servo targets (one per motor)."""
    n_motors = (control.shape[0] - n_sensors) // 5
    sensors = 2 * n_motors
    motors = sensors + n_sensors
    command = motors + n_motors
    targets = command + n_motors
    return (
        rows(control, 0, 2, n_motors),
        control[sensors:motors],
        control[motors:command],
        control[command:targets],
        control[targets:],
    )


@numba.njit(cache=True, error_model="numpy")
def control_step(
    angles: np.ndarray,
    readings: np.ndarray,
    slots: np.ndarray,
    noise: np.ndarray,
    row: int,
    noisy: bool,
    control: np.ndarray,
    net_floats: np.ndarray,
    net_ints: np.ndarray,
) -> int:
    """A whole net update on the control buffer (:func:`control_views`):
    :func:`sensor_values`, one step of the net packed in ``net_floats``/``net_ints``
    (:mod:`nets.layout`) on them, its outputs into the motor outputs, and
    :func:`servo_targets` of those. Returns the noise row of the next update, or -1
    (nothing written but the sensors) for a net with other numbers of inputs or outputs
    than the sensors and motors."""
    joint_map, sensors, motors, command, targets = control_views(control, slots.shape[0])
    sensor_values(angles, readings, joint_map, slots, noise, row, noisy, sensors)
    if net_ints[N_OUTPUTS] != motors.shape[0]:  # the net kernel writes every output
        return -1
    if step_net(sensors, net_floats, net_ints, motors) != 0:
        return -1
    return servo_targets(motors, joint_map, noise, row, noisy, command, targets)
