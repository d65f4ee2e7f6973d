"""What a trial keeps of each net step for its fitness terms, summed once at the end.

Summing every term in the loop cost about a dozen numpy calls per net step (at 3-18 joints
each call costs more than its arithmetic); copying five rows costs a handful of cheap
assignments, and the sums are taken over the whole trial in a few calls. Every sum runs
in the order the loop ran it (``np.cumsum`` adds row after row; a row's own sum is the same
reduction as before), so the terms are bit for bit those of per-step accumulation.

The rows are written, after a check that the physics has not blown up, in one compiled
call per net step (:meth:`TrialLog.keep`): as four numpy row copies and three checks this
cost about 10 us per step on the rail and 35 us on the hexapod, cold after the physics.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numba
import numpy as np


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
    """Sum over steps of sum over motors of |m(t) - 2 m(t-1) + m(t-2)|."""
    height_sum: float
    support_sum: float
    """Sum over steps of min(1, body height / standing height)."""
    carried: float
    """Sum over steps of (x advance) x support squared."""


class TrialLog:
    """Preallocated rows, one per net step: the joint state (angles, velocities, torques,
    as ``World.joint_state``), motor outputs, foot contacts and the body position, written
    by :meth:`keep` (or directly into the row views)."""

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
        self._limits = np.array([max_velocity, lowest])
        """Both limits in one array: one argument of the compiled call instead of two floats."""
        self.joints = np.zeros((steps, 3, n_joints))
        self.angles, self.velocities, self.torques = self.joints.transpose(1, 0, 2)
        # two rows of zeros first: the motors "before" the trial, for the second difference
        self._motors = np.zeros((steps + 2, n_motors))
        self.motors = self._motors[2:]
        self.contacts = np.zeros((steps, n_legs), dtype=bool)
        # row 0 is the body before the first step: the x the first advance is measured from
        self._body = np.zeros((steps + 1, 3))
        self.body = self._body[1:]

    def start(self, body: np.ndarray) -> None:
        """The body position before the first step."""
        self._body[0] = body

    def keep(
        self,
        t: int,
        joints: np.ndarray,
        motors: np.ndarray,
        contacts: np.ndarray,
        body: np.ndarray,
        feet_z: np.ndarray,
    ) -> bool:
        """Write row ``t`` (joint state (3, joints), motor outputs, foot contacts, body
        position) if the physics is sound: every joint slower than ``max_velocity``, the
        body and every foot (``feet_z``) above ``lowest``. False, writing nothing, if not."""
        return _keep(
            t,
            joints,
            motors,
            contacts,
            body,
            feet_z,
            self._limits,
            self.joints,
            self.motors,
            self.contacts,
            self.body,
        )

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


@numba.njit(cache=True, error_model="numpy")
def _keep(
    t: int,
    joints: np.ndarray,
    motors: np.ndarray,
    contacts: np.ndarray,
    body: np.ndarray,
    feet_z: np.ndarray,
    limits: np.ndarray,
    log_joints: np.ndarray,
    log_motors: np.ndarray,
    log_contacts: np.ndarray,
    log_body: np.ndarray,
) -> bool:
    """:meth:`TrialLog.keep`; ``limits`` holds max_velocity and lowest (written as
    ``not x < limit`` so that NaN fails every test)."""
    max_velocity, lowest = limits[0], limits[1]
    for velocity in joints[1]:
        if not abs(velocity) < max_velocity:
            return False
    if not body[2] > lowest:
        return False
    for z in feet_z:
        if not z > lowest:
            return False
    log_joints[t] = joints
    log_motors[t] = motors
    log_contacts[t] = contacts
    log_body[t] = body
    return True
