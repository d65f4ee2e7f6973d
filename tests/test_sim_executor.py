"""The executor: fitness terms, failures, reproducibility on reused worlds, seeds."""

from __future__ import annotations

import math
from dataclasses import fields

import numpy as np
import pytest

from nets import InputError, seed_net
from scenarios import load_scenario
from sim import make_world, run_trial, run_trials
from sim.executor import TrialResult, child_seed

STEPS = 120


@pytest.fixture(scope="module")
def rail():
    world = make_world("rail:hind")
    yield world
    world.close()


@pytest.fixture(scope="module")
def walker():
    return seed_net("stick-insect")


def same(a, b) -> bool:
    return a.fitness_terms == b.fitness_terms and a.foot_contact_fraction == b.foot_contact_fraction


def test_trial_on_reused_world_equals_trial_on_fresh_world(rail, walker):
    fresh = make_world("rail:hind")
    reference = run_trial(walker, fresh, "small-obstacles", STEPS, seed=7, record=True)
    fresh.close()
    earlier = [("gap", 1), ("rough", 2), ("small-obstacles", 3), ("flat", 4), ("step-up", 5)]
    for scenario, seed in earlier:
        run_trial(walker, rail, scenario, 60, seed=seed)
        again = run_trial(walker, rail, "small-obstacles", STEPS, seed=7, record=True)
        assert same(again, reference), f"differs after a {scenario} trial"
        assert np.array_equal(again.trace.neurons, reference.trace.neurons)


def test_hexapod_trial_on_reused_world_equals_fresh_world():
    net = seed_net("empty", world="hexapod")
    fresh = make_world("hexapod")
    reference = run_trial(net, fresh, "rough", 40, seed=3)
    run_trial(net, fresh, "gap", 30, seed=9)
    run_trial(net, fresh, "flat", 30, seed=1)
    assert same(run_trial(net, fresh, "rough", 40, seed=3), reference)
    fresh.close()


def test_same_seed_same_result_other_seed_other_noise(rail, walker):
    a = run_trial(walker, rail, "flat", STEPS, seed=11)
    b = run_trial(walker, rail, "flat", STEPS, seed=11)
    c = run_trial(walker, rail, "flat", STEPS, seed=12)
    assert same(a, b)
    assert a.energy != c.energy


def test_noise_free_trial_does_not_depend_on_seed(rail, walker):
    a = run_trial(walker, rail, "flat", 60, seed=1, noise=0.0)
    b = run_trial(walker, rail, "flat", 60, seed=2, noise=0.0)
    assert same(a, b)


def test_fitness_terms_agree_with_each_other_and_with_the_trial(rail, walker):
    result = run_trial(walker, rail, "flat", STEPS, seed=0, record=True)
    terms = result.fitness_terms
    counted_time = (STEPS - result.warmup) * result.net_dt
    assert terms["mean_speed"] == pytest.approx(terms["forward_distance"] / counted_time)
    x = result.trace.body_position[:, 0]
    assert terms["forward_distance"] == pytest.approx(x[-1] - x[result.warmup - 1])
    assert terms["smooth_oscillation"] == pytest.approx(
        terms["oscillation"] / (1 + 10 * terms["jerk"])
    )
    steps = terms["forward_distance"] / terms["stride_length"]
    assert steps == pytest.approx(terms["step_frequency"] * counted_time, rel=0.35)
    assert terms["fallen"] == terms["stuck"] == terms["failed"] == 0.0
    assert result.energy > 0
    assert result.oscillation > 0.1
    assert set(result.foot_contact_fraction) == {"leg"}
    assert 0.0 < result.foot_contact_fraction["leg"] < 1.0


def test_fitness_terms_are_the_results_scalars_each_finite(rail, walker):
    # a scalar added to TrialResult but not to its terms (or a term read off the wrong
    # field) would fail here: the terms are exactly the result's float and bool fields
    result = run_trial(walker, rail, "flat", STEPS, seed=0)
    terms = result.fitness_terms
    scalars = {f.name for f in fields(TrialResult) if f.type in ("float", "bool")}
    assert set(terms) == scalars - {"net_dt"}
    assert terms == {name: float(getattr(result, name)) for name in terms}
    assert all(math.isfinite(value) for value in terms.values())


def test_empty_net_is_stuck_and_barely_moves(rail):
    result = run_trial(seed_net("empty", world="rail"), rail, "flat", STEPS, seed=0)
    assert result.oscillation < 0.05
    assert abs(result.forward_distance) < 0.01


def test_recorded_trace_has_every_neuron_and_sensor(rail, walker, tmp_path):
    result = run_trial(walker, rail, "flat", 30, seed=0, warmup=5, record=True)
    trace = result.trace
    assert trace.neurons.shape == (30, len(walker.neurons))
    assert trace.sensors.shape == (30, 4) and trace.motors.shape == (30, 3)
    path = tmp_path / "trace.csv"
    trace.write_csv(path)
    lines = path.read_text().splitlines()
    assert len(lines) == 31 and "sensor:foot" in lines[0]


def test_net_with_wrong_interface_is_an_input_error(rail):
    with pytest.raises(InputError, match="4 sensors and 3 motors"):
        run_trial(seed_net("empty", world="hexapod"), rail, "flat", 30, seed=0)


def test_physics_blow_up_ends_trial_as_failed(rail, walker, monkeypatch):
    original = rail._read_state
    calls = {"n": 0}

    def exploding() -> None:
        original()
        calls["n"] += 1
        if calls["n"] > 30:
            rail.joint_velocities[1] = np.nan

    monkeypatch.setattr(rail, "_read_state", exploding)
    result = run_trial(walker, rail, "flat", STEPS, seed=0)
    assert result.failed and result.steps_run < STEPS
    assert result.failure == "the physics went non-finite (NaN)"
    assert result.fitness_terms["failed"] == 1.0


def test_gap_changes_the_trial_compared_with_flat(rail, walker):
    flat = run_trial(walker, rail, "flat", 250, seed=0)
    gap = run_trial(walker, rail, "gap", 250, seed=0)
    assert not flat.failed and not gap.failed
    assert abs(flat.forward_distance - gap.forward_distance) > 0.01 or (
        abs(flat.foot_contact_fraction["leg"] - gap.foot_contact_fraction["leg"]) > 0.05
    )


def test_obstacle_changes_the_trial_compared_with_flat(rail, walker):
    flat = run_trial(walker, rail, "flat", 250, seed=0)
    block = run_trial(walker, rail, "high-obstacle", 250, seed=0)
    assert abs(flat.forward_distance - block.forward_distance) > 0.01


def test_scenario_list_runs_each_trial_with_its_own_child_seed(rail, walker):
    results = run_trials(walker, rail, ["flat", "gap"], 40, seed=5)
    assert [r.scenario.name for r in results] == ["flat", "gap"]
    alone = run_trial(walker, rail, "gap", 40, seed=child_seed(5, 1))
    assert same(results[1], alone)


def test_random_scenario_draws_differ_between_seeds(rail, walker):
    scenario = load_scenario("random-gap")
    draws = {repr(run_trial(walker, rail, scenario, 25, seed=s).scenario) for s in range(6)}
    assert len(draws) > 1


def test_stick_insect_seed_walks_rail_hind_forward(rail, walker):
    result = run_trial(walker, rail, "flat", 300, seed=0)
    assert result.forward_distance > 0.04
    assert not result.failed and not result.stuck
