"""The stance detector on synthetic foot readings whose steps are known."""

from __future__ import annotations

import numpy as np
import pytest

from sim.gait import gait_of_stance, touchdowns
from sim.stance import StanceDetector, detect_stance


def stepping(frequency: float, duty: float, seconds: float, dt: float, lift: float = 1.0):
    """One foot's readings: 1 in stance, ``1 - lift`` in swing (0: lifted clear)."""
    t = np.arange(int(round(seconds / dt))) * dt
    stance = (t * frequency) % 1.0 < duty
    return np.where(stance, 1.0, 1.0 - lift)


@pytest.mark.parametrize("dt", [0.002, 0.01, 0.02, 0.1])
def test_steps_are_counted_at_every_sampling_rate(dt):
    readings = stepping(2.0, 0.2, 10.0, dt)  # the rail fore leg: 2 /s, foot down 1/5
    stance = detect_stance(readings, dt)
    report = gait_of_stance(stance, ["leg"], dt)
    assert report.step_frequency["leg"] == pytest.approx(2.0, rel=0.02)
    assert report.duty_factor["leg"] == pytest.approx(0.2, abs=0.03)


@pytest.mark.parametrize("dt", [0.002, 0.01, 0.02])
def test_the_amos_fast_swing_of_0_07_s_survives_the_flicker_filter(dt):
    readings = stepping(1.6, 1 - 0.07 * 1.6, 8.0, dt)
    assert gait_of_stance(detect_stance(readings, dt), ["R1"], dt).step_frequency[
        "R1"
    ] == pytest.approx(1.6, rel=0.03)


def test_a_rocking_stance_foot_that_never_clears_the_sensor_is_not_stepping():
    dt = 0.01
    readings = np.ones(1000)
    readings[5::25] = 0.3  # contact lost for an instant, foot still within range
    readings[10::25] = 0.2
    stance = detect_stance(readings, dt)
    assert stance.all() and len(touchdowns(stance)) == 0


def test_a_swinging_foot_that_grazes_the_ground_does_not_stand():
    dt = 0.01
    readings = stepping(1.0, 0.5, 6.0, dt)
    swing = readings == 0.0
    readings[swing & (np.arange(len(readings)) % 7 == 0)] = 0.4  # near, never on
    report = gait_of_stance(detect_stance(readings, dt), ["leg"], dt)
    assert report.step_frequency["leg"] == pytest.approx(1.0, rel=0.02)


def test_flicker_shorter_than_the_minimum_phase_is_dropped_whatever_the_rate():
    for dt in (0.002, 0.01):
        readings = stepping(1.0, 0.5, 6.0, dt)
        flicker = int(round(0.02 / dt))  # 20 ms of touch in mid-swing, 20 ms lift in stance
        for start in np.flatnonzero(np.diff((readings > 0).astype(int)) == 1):
            readings[start + int(0.25 / dt) : start + int(0.25 / dt) + flicker] = 0.0
            readings[start - int(0.25 / dt) : start - int(0.25 / dt) + flicker] = 1.0
        report = gait_of_stance(detect_stance(readings, dt), ["leg"], dt)
        assert report.step_frequency["leg"] == pytest.approx(1.0, rel=0.02), dt


def test_a_longer_minimum_phase_erases_fast_steps():
    dt = 0.01
    readings = stepping(2.0, 0.2, 10.0, dt)  # stance 0.1 s
    stance = StanceDetector(min_phase=0.15).stance(readings, dt)
    assert len(touchdowns(stance)) == 0


def test_thresholds_must_be_ordered():
    with pytest.raises(ValueError):
        StanceDetector(on=0.2, off=0.5)


def test_reading_the_feet_every_physics_step_changes_nothing_in_the_trial(monkeypatch):
    from nets import seed_net
    from sim import make_world, run_trial
    from sim.world import World

    world = make_world("rail:hind")
    logged = run_trial(seed_net("stick-insect"), world, "small-obstacles", 150, seed=2)
    monkeypatch.setattr(World, "log_readings", lambda self, buffer: None)
    plain = run_trial(seed_net("stick-insect"), world, "small-obstacles", 150, seed=2)
    world.close()
    gait = {"step_frequency", "stride_length", "duty_factor", "paced_distance"}
    for term, value in logged.fitness_terms.items():
        if term not in gait:
            assert plain.fitness_terms[term] == value, term
    assert logged.step_frequency > 0 and plain.step_frequency == 0  # no readings, no steps


def test_the_fast_foot_reading_between_net_steps_equals_the_full_state_read(monkeypatch):
    from nets import seed_net
    from sim import make_world, run_trial
    from sim.world import World

    world = make_world("hexapod:amos")
    net = seed_net("amos-mnn", mi=0.18, world="hexapod:amos")
    fast = run_trial(net, world, "flat", 120, seed=0, record=True)
    monkeypatch.setattr(World, "_read_readings", World._read_state)
    full = run_trial(net, world, "flat", 120, seed=0, record=True)
    world.close()
    assert np.array_equal(fast.trace.fine_readings, full.trace.fine_readings)
    assert fast.fitness_terms == full.fitness_terms
