"""Physical sanity of the worlds: hand-written open-loop patterns and what they must do."""

from __future__ import annotations

import numpy as np
import pytest

from nets.interface import HEXAPOD_LEGS
from scenarios import load_scenario
from sim import make_world
from sim.executor import run_pattern
from sim.patterns import HEXAPOD_SWING_CTR, hold, leg_step, tripod

PERIOD = 20  # net steps per step cycle (2 s)


@pytest.fixture(scope="module")
def rail():
    world = make_world("rail:hind", noise=0.0)
    yield world
    world.close()


@pytest.fixture(scope="module")
def hexapod():
    world = make_world("hexapod", noise=0.0)
    yield world
    world.close()


def drive(world, pattern, steps: int, warmup: int = 20) -> tuple[float, list]:
    """Run an open-loop pattern; return forward distance after warm-up and the states."""
    world.reset()
    states = []
    start = 0.0
    for t in range(steps):
        world.act(pattern(t))
        world.step(10)
        states.append(
            (world.body_position.copy(), world.foot_readings.copy(), world.foot_contacts.copy())
        )
        if t == warmup - 1:
            start = world.body_position[0]
    return float(world.body_position[0] - start), states


def test_open_loop_stepping_moves_rail_body_forward(rail):
    distance, _ = drive(rail, lambda t: leg_step(t / PERIOD), 200)
    assert distance > 0.05


def test_reversed_stepping_moves_rail_body_backward(rail):
    distance, _ = drive(rail, lambda t: leg_step(t / PERIOD, reverse=True), 200)
    assert distance < -0.05


@pytest.mark.parametrize("ctr", [0.0, -0.5])
def test_leg_holding_still_does_not_move_rail_body(rail, ctr):
    distance, _ = drive(rail, lambda t: hold(1, ctr), 150)
    assert abs(distance) < 0.01


def test_foot_sensor_reads_contact_in_stance_and_none_in_swing(rail):
    _, states = drive(rail, lambda t: leg_step(t / PERIOD), 80)
    phases = [(t / PERIOD) % 1.0 for t in range(80)]
    stance = [s[1][0] for t, s in enumerate(states) if t >= 20 and 0.15 < phases[t] < 0.45]
    swing = [s[1][0] for t, s in enumerate(states) if t >= 20 and 0.65 < phases[t] < 0.85]
    assert np.mean(stance) > 0.35 and min(stance) > 0.1 and max(stance) <= 0.5
    assert max(swing) == 0.0


def test_hexapod_standing_keeps_body_height(hexapod):
    _, states = drive(hexapod, lambda t: hold(6), 100)
    heights = np.array([s[0][2] for s in states])
    assert abs(heights[-1] - hexapod.start_height) < 0.01
    assert np.ptp(heights[30:]) < 0.002
    assert all(states[-1][2])  # every foot on the ground


def test_hexapod_open_loop_tripod_moves_forward(hexapod):
    distance, states = drive(hexapod, lambda t: tripod(t / PERIOD, HEXAPOD_LEGS), 140)
    assert distance > 0.03
    assert states[-1][0][2] > 0.5 * hexapod.start_height  # still upright


def test_an_open_loop_tripod_within_the_servos_reach_is_measured_as_a_carried_tripod():
    """The hexapod targets are physically reachable, and the one stance detector reads a
    real tripod as one: every leg at the pattern's 0.5 steps/s, the tripods in antiphase,
    the body held at standing height, none standing more than 80 % of the time."""
    world = make_world("hexapod")
    try:
        result = run_pattern(
            lambda t: tripod(t / PERIOD, HEXAPOD_LEGS, swing_ctr=HEXAPOD_SWING_CTR),
            world,
            "flat",
            steps=320,
            seed=0,
        )
    finally:
        world.close()
    gait = result.gait
    assert not result.failed and not result.fallen
    assert all(abs(f - 0.5) < 0.06 for f in gait.step_frequency.values()), gait.step_frequency
    assert all(0.3 <= d <= 0.8 for d in gait.duty_factor.values()), gait.duty_factor
    assert gait.tripod_index >= 0.7 and result.support >= 0.9
    assert result.carried_distance > 0.5  # ul in 30 s: it walks, not only steps


def test_a_high_lift_the_servos_cannot_complete_drags_the_fore_and_hind_feet():
    """At the rail pattern's lift the fore and hind feet are not clear before they are
    lowered again (1.2 rad/s servos), so they read as standing most of the cycle."""
    world = make_world("hexapod")
    try:
        result = run_pattern(lambda t: tripod(t / PERIOD, HEXAPOD_LEGS), world, "flat", 320)
    finally:
        world.close()
    duty = result.gait.duty_factor
    assert max(duty["R3"], duty["L3"]) > 0.75
    assert min(duty["R2"], duty["L2"]) < 0.55


def test_foot_sensor_skipping_high_feet_reads_the_same_as_casting_every_ray(hexapod):
    """The executor skips rays of feet far above the terrain; the readings must not change."""
    hexapod.reset(load_scenario("rough"))
    for t in range(2 * PERIOD):
        hexapod.act(tripod(t / PERIOD, HEXAPOD_LEGS))
        hexapod.step(10)
        every = np.zeros(6)
        hexapod.feet_sensors.read(hexapod.foot_frames, every, cast_all=True)
        assert np.array_equal(every, hexapod.foot_readings)
