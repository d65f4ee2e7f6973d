"""TrialLog sums equal the per-step accumulation the executor loop used to do, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from sim.trial_log import TrialLog


def per_step(log: TrialLog, start: np.ndarray, warmup: int, logged: int, standing: float):
    """The former loop: running sums updated after every counted step."""
    n = log.angles.shape[1]
    energy, jerk_sum, height_sum, support_sum, carried = 0.0, 0.0, 0.0, 0.0, 0.0
    angle_sum, angle_sq = np.zeros(n), np.zeros(n)
    contact_steps = np.zeros(log.contacts.shape[1])
    previous, before = np.zeros(log.motors.shape[1]), np.zeros(log.motors.shape[1])
    start_x = last_x = start[0]
    for t in range(logged):
        motors, body = log.motors[t], log.body[t]
        if t < warmup:
            start_x = last_x = body[0]
            before, previous = previous, motors
            continue
        energy += np.abs(log.torques[t] * log.velocities[t]).sum()
        angle_sum += log.angles[t]
        angle_sq += log.angles[t] * log.angles[t]
        contact_steps += log.contacts[t]
        height = body[2]
        height_sum += height
        held = height / standing if height < standing else 1.0
        support_sum += held
        carried += (body[0] - last_x) * held * held
        last_x = body[0]
        second = np.abs(motors - previous * 2.0 + before)
        jerk_sum += second.sum()
        before, previous = previous, motors
    return (
        start_x, energy, angle_sum, angle_sq, contact_steps, jerk_sum, height_sum,
        support_sum, carried,
    )  # fmt: skip


@pytest.mark.parametrize("joints, legs", [(3, 1), (18, 6), (19, 6)])
@pytest.mark.parametrize("warmup, logged", [(20, 300), (0, 300), (20, 150), (20, 7), (0, 0)])
def test_sums_equal_per_step_accumulation(joints, legs, warmup, logged):
    rng = np.random.default_rng(joints + logged)
    steps = 300
    log = TrialLog(steps, joints, joints, legs)
    start = rng.normal(size=3)
    log.start(start)
    log.angles[:] = rng.normal(size=(steps, joints))
    log.velocities[:] = rng.normal(size=(steps, joints))
    log.torques[:] = rng.normal(size=(steps, joints))
    log.motors[:] = np.tanh(rng.normal(size=(steps, joints)))
    log.contacts[:] = rng.random((steps, legs)) < 0.5
    log.body[:] = np.cumsum(rng.normal(size=(steps, 3)) * 0.01, axis=0) + [0.0, 0.0, 0.07]
    standing = 0.0705
    sums = log.sums(warmup, logged, standing)
    expected = per_step(log, start, warmup, logged, standing)
    got = (
        sums.start_x, sums.energy, sums.angle_sum, sums.angle_sq, sums.contact_steps,
        sums.jerk_sum, sums.height_sum, sums.support_sum, sums.carried,
    )  # fmt: skip
    for name, a, b in zip(
        "start energy angle_sum angle_sq contacts jerk height support carried".split(),
        got,
        expected,
        strict=True,
    ):
        assert np.array_equal(a, b), name
