"""TrialLog sums equal the per-step accumulation the executor loop used to do, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from sim.state_read import state_size, state_views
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


def sound_state(joints: int = 3, legs: int = 1):
    """A world's state buffer (``sim.state_read`` layout) of a sound step, its views (joint
    state (3, joints), body position, foot frames), motors and contacts."""
    state = np.zeros(state_size(joints, legs))
    joint_state, body, _, frames, _, _ = state_views(state, legs)
    joint_state[:] = 0.5
    body[:] = (0.1, 0, 0.07)
    frames[:, 2] = 0.01
    return state, joint_state, body, frames, np.full(joints, 0.25), np.ones(legs, dtype=bool)


def test_keep_writes_the_row_of_a_sound_step():
    log = TrialLog(10, 3, 3, 1, max_velocity=50.0, lowest=-0.05)
    state, joints, body, _, motors, contacts = sound_state()
    assert log.keeper(state, motors, contacts)(4)
    assert np.array_equal(log.joints[4], joints) and np.array_equal(log.motors[4], motors)
    assert np.array_equal(log.contacts[4], contacts) and np.array_equal(log.body[4], body)
    assert not log.joints[3].any() and not log.motors[5].any() and not log.body[3].any()


@pytest.mark.parametrize(
    "broken",
    ["nan velocity", "fast joint", "infinite velocity", "body below", "foot below", "nan foot"],
)
def test_keep_refuses_a_blown_up_step_and_writes_nothing(broken):
    log = TrialLog(10, 3, 3, 2, max_velocity=50.0, lowest=-0.05)
    state, joints, body, frames, motors, contacts = sound_state(legs=2)
    if broken == "nan velocity":
        joints[1, 2] = np.nan
    elif broken == "fast joint":
        joints[1, 0] = -50.0
    elif broken == "infinite velocity":
        joints[1, 1] = np.inf
    elif broken == "body below":
        body[2] = -0.05
    elif broken == "foot below":
        frames[1, 2] = -0.06
    else:
        frames[0, 2] = np.nan
    assert not log.keeper(state, motors, contacts)(4)
    assert not log.joints[4].any() and not log.motors[4].any() and not log.body[4].any()
