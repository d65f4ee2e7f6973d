"""What a trial keeps of each net step for its fitness terms, summed once at the end.

Summing every term in the loop cost about a dozen numpy calls per net step (at 3-18 joints
each call costs more than its arithmetic); copying five rows costs a handful of cheap
assignments, and the sums are taken over the whole trial in a few calls. Every sum runs
in the order the loop ran it (``np.cumsum`` adds row after row; a row's own sum is the same
reduction as before), so the terms are bit for bit those of per-step accumulation.

The rows are written, after a check that the physics has not blown up, in one compiled
call per net step (:meth:`TrialLog.keeper`): as four numpy row copies and three checks this
cost about 10 us per step on the rail and 35 us on the hexapod, cold after the physics. The
call reads the world's state buffer (``sim.state_read``) and writes one float buffer of the
log, so it takes five arrays, bound once per trial (``functools.partial``: no Python frame
per call).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import partial

import numba
import numpy as np

from sim.buffers import rows
from sim.state_read import state_views


@dataclass
class TrialSums:
    """The per-step sums over the counted steps that the fitness terms are made of."""

    start_x: float
    """Body x after the warm-up (before the first counted step)."""
    energy: float
    """Sum over steps of sum over joints of |torque x velocity|."""
    angle_sum: np.ndarray
    angle_sq: np.ndarray
    contact_steps: np.ndarray
    jerk_sum: float
    """Sum over steps of sum over motors of |m(t) - 2 m(t-1) + m(t-2)|, the net's outputs
    clipped to the motor range [-1, 1] (a linear output neuron may leave it, the servo
    cannot), so the term is finite for every trial that did not fail."""
    height_sum: float
    support_sum: float
    """Sum over steps of min(1, body height / standing height)."""
    carried: float
    """Sum over steps of (x advance) x support squared."""


class TrialLog:
    """Preallocated rows, one per net step: the joint state (angles, velocities, torques,
    as ``World.joint_state``), motor outputs, foot contacts and the body position, written
    by :meth:`keeper`'s function (or directly into the row views)."""

    def __init__(
        self,
        steps: int,
        n_joints: int,
        n_motors: int,
        n_legs: int,
        *,
        max_velocity: float = math.inf,
        lowest: float = -math.inf,
    ) -> None:
        self.max_velocity = max_velocity
        """A joint this fast (rad/s), or NaN, means the physics has blown up."""
        self.lowest = lowest
        """The body or a foot at or below this height (or NaN) has fallen through the ground."""
        self._floats = np.zeros(2 + steps * 3 * n_joints + (steps + 2) * n_motors + (steps + 1) * 3)
        """Every float row in one buffer (:func:`_log_views`): the two limits, the joint
        states, the motors (after two rows of zeros: the motors "before" the trial, for the
        second difference), the body positions (after row 0: the body before the first step,
        the x the first advance is measured from)."""
        limits, self.joints, self._motors, self._body = _log_views(self._floats, steps, n_joints)
        limits[:] = (max_velocity, lowest)
        self.angles, self.velocities, self.torques = self.joints.transpose(1, 0, 2)
        self.motors = self._motors[2:]
        self.contacts = np.zeros((steps, n_legs), dtype=bool)
        self.body = self._body[1:]

    def start(self, body: np.ndarray) -> None:
        """The body position before the first step."""
        self._body[0] = body

    def keeper(
        self, state: np.ndarray, motors: np.ndarray, contacts: np.ndarray
    ) -> Callable[[int], bool]:
        """``keep(t)``: write row ``t`` from a world's state buffer (``sim.state_read``: joint
        state, body position; its foot frames give the feet's heights), its motor outputs
        and foot contacts, if the physics is sound: every joint slower than ``max_velocity``,
        the body and every foot above ``lowest``. False, writing nothing, if not."""
        return partial(_keep, state, motors, contacts, self._floats, self.contacts)

    def sums(self, warmup: int, logged: int, standing: float) -> TrialSums:
        """Sums over the counted steps ``warmup`` .. ``logged - 1`` (``logged`` rows were
        written: a failed step is not). A trial failing in its warm-up counts from its
        last logged step."""
        warmup = min(warmup, logged)
        steps_run = logged
        counted = slice(warmup, steps_run)
        power = np.abs(self.torques[counted] * self.velocities[counted]).sum(axis=1)
        angles = self.angles[counted]
        motors = self._motors[warmup : steps_run + 2]
        second = np.abs(motors[2:] - motors[1:-1] * 2.0 + motors[:-2]).sum(axis=1)
        heights = self.body[counted, 2]
        held = np.where(heights < standing, heights / standing, 1.0)
        x = self._body[warmup : steps_run + 1, 0]  # x before each counted step, then after
        advance = (x[1:] - x[:-1]) * held * held
        return TrialSums(
            start_x=x[0],
            energy=_running_total(power),
            angle_sum=_running_rows(angles),
            angle_sq=_running_rows(angles * angles),
            contact_steps=self.contacts[counted].sum(axis=0).astype(float),
            jerk_sum=_running_total(second),
            height_sum=_running_total(heights),
            support_sum=_running_total(held),
            carried=_running_total(advance),
        )


def _running_total(values: np.ndarray) -> float:
    """0.0 + v0 + v1 + ... in that order (``sum`` would add pairwise)."""
    if len(values) == 0:
        return 0.0
    return float(np.cumsum(np.concatenate([[0.0], values]))[-1])


def _running_rows(rows: np.ndarray) -> np.ndarray:
    """zeros + row0 + row1 + ... in that order."""
    start = np.zeros((1, rows.shape[1]))
    return np.cumsum(np.concatenate([start, rows]), axis=0)[-1]


@numba.njit(cache=True)
def _log_views(
    floats: np.ndarray, steps: int, n_joints: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The log's float buffer as views: limits (max_velocity, lowest), joint states
    (steps, 3, joints), motors (steps + 2, motors), body positions (steps + 1, 3)."""
    size = floats.itemsize
    joints = 2 + steps * 3 * n_joints
    n_motors = (floats.shape[0] - joints - (steps + 1) * 3) // (steps + 2)
    body = joints + (steps + 2) * n_motors
    return (
        floats[:2],
        np.lib.stride_tricks.as_strided(
            floats[2:joints], (steps, 3, n_joints), (3 * n_joints * size, n_joints * size, size)
        ),
        rows(floats, joints, steps + 2, n_motors),
        rows(floats, body, steps + 1, 3),
    )


@numba.njit(cache=True, error_model="numpy")
def _keep(
    state: np.ndarray,
    motors: np.ndarray,
    contacts: np.ndarray,
    floats: np.ndarray,
    log_contacts: np.ndarray,
    t: int,
) -> bool:
    """:meth:`TrialLog.keeper`'s ``keep(t)`` (the tests are written as ``not x < limit``
    so that NaN fails every one)."""
    joints, body, _, frames, _, _ = state_views(state, contacts.shape[0])
    limits, log_joints, log_motors, log_body = _log_views(
        floats, log_contacts.shape[0], joints.shape[1]
    )
    max_velocity, lowest = limits[0], limits[1]
    for velocity in joints[1]:
        if not abs(velocity) < max_velocity:
            return False
    if not body[2] > lowest:
        return False
    for foot in range(frames.shape[0]):
        if not frames[foot, 2] > lowest:
            return False
    log_joints[t] = joints
    for j in range(motors.shape[0]):  # the outputs as the servos take them: within [-1, 1]
        log_motors[t + 2, j] = min(1.0, max(-1.0, motors[j]))
    log_contacts[t] = contacts
    log_body[t + 1] = body
    return True
