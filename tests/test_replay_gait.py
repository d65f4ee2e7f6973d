"""``ens3 replay`` reports the gait: JSON object, footfall diagram, trace plot."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from matplotlib.image import imread

DATA = Path(__file__).parent / "data"
"""Nets kept for tests: ``shuffling_fore.yaml`` is the fore leg shipped before the
thesis-method legs (2 quick steps a second, foot down one net step in five)."""


def test_replay_json_has_a_gait_object_per_leg(cli, tmp_path):
    footfall, plot = tmp_path / "gait.png", tmp_path / "traces.png"
    result = cli(
        "replay",
        "seed:stick-insect",
        "--world",
        "rail:hind",
        "--scenario",
        "flat",
        "--steps",
        "200",
        "--json",
        "--gait",
        str(footfall),
        "--plot",
        str(plot),
    )
    assert result.returncode == 0, result.stderr
    gait = json.loads(result.stdout)["gait"]
    assert set(gait) >= {"step_frequency", "duty_factor", "tripod_index", "wave_index"}
    assert gait["step_frequency"]["leg"] > 0.2  # the stick insect steps
    assert 0.2 < gait["duty_factor"]["leg"] < 0.9
    assert gait["tripod_index"] is None  # one leg has no coordination
    assert imread(footfall).shape[1] == 800
    assert imread(plot).shape[0] > 300


def test_standing_hexapod_takes_no_steps(cli):
    result = cli(
        "replay",
        "seed:empty",
        "--param",
        "world=hexapod",
        "--world",
        "hexapod",
        "--scenario",
        "flat",
        "--steps",
        "120",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    gait = json.loads(result.stdout)["gait"]
    assert len(gait["step_frequency"]) == 6
    assert max(gait["step_frequency"].values()) == 0.0
    assert min(gait["duty_factor"].values()) > 0.95


def test_replay_and_cot_count_the_same_amos_tripod(cli, tmp_path):
    from analysis.amos_study import run_gait
    from sim import make_world

    world = make_world("hexapod:amos")
    study = run_gait(world, 0.18, 0, steps=500, warmup=200, ground="hard")
    world.close()
    args = ["seed:amos-mnn", "--param", "mi=0.18", "--param", "world=hexapod:amos"]
    result = cli(
        "replay", *args, "--world", "hexapod:amos", "--steps", "500", "--warmup", "200", "--json"
    )
    gait = json.loads(result.stdout)["gait"]
    frequency = sum(gait["step_frequency"].values()) / 6
    assert abs(gait["tripod_index"] - study.tripod_index) < 0.05
    assert abs(frequency - study.step_frequency) < 0.05
    assert gait["tripod_index"] > 0.6 and 1.2 < frequency < 2.2  # the MNN's fast tripod


def test_the_rail_fore_leg_quick_steps_are_counted():
    from nets import load_net
    from sim import run_trial

    result = run_trial(load_net(DATA / "shuffling_fore.yaml"), "rail:fore", "flat", 200, seed=0)
    # foot down one net step in five, twice a second: every touchdown counts
    assert 1.5 < result.step_frequency < 2.5
    assert 0.1 < result.duty_factor < 0.5
    assert result.stride_length > 0
    # twice the walking pace: paced_distance pays (1.2 / 2)^2 of the distance
    pace = (1.2 / result.step_frequency) ** 2
    # the rail's stop holds the body up: all of its distance is carried
    assert result.carried_distance == pytest.approx(result.forward_distance)
    assert result.paced_distance == pytest.approx(result.forward_distance * pace)
    assert result.paced_distance < 0.5 * result.forward_distance


def test_a_leg_stepping_at_a_walking_pace_keeps_its_whole_distance():
    from nets import seed_net
    from sim import run_trial

    result = run_trial(seed_net("stick-insect"), "rail:hind", "flat", 200, seed=0)
    assert 0 < result.step_frequency <= 1.2
    assert result.forward_distance > 0
    assert result.paced_distance == pytest.approx(result.forward_distance, rel=1e-9)


def test_distance_made_without_steps_is_not_paid_as_walking():
    """A fore leg that evolved to vibrate with its foot down moves the body at a walking
    speed with hardly a step: paced_distance pays only f / 0.4 of it."""
    from nets import load_net
    from sim import run_trial
    from sim.executor import SLOWEST_PACE, pace_factor

    result = run_trial(load_net(DATA / "vibrating_fore.yaml"), "rail:fore", "flat", 200, seed=0)
    assert result.forward_distance / (180 * result.net_dt) > 0.048  # as fast as a walker
    assert result.step_frequency < 0.25 and result.duty_factor > 0.95
    assert result.paced_distance == pytest.approx(
        result.forward_distance * result.step_frequency / SLOWEST_PACE
    )
    assert pace_factor(0.0) == 0.0 and pace_factor(0.8) == 1.0 and pace_factor(2.4) == 0.25


def test_on_a_lowered_rail_distance_counts_only_while_the_leg_holds_the_body_up():
    """With the rail's stop 3 cm below standing height a leg that walks without pressing
    its body up drags it low: paced_distance pays the carried distance, not all of it."""
    from nets import load_net
    from sim import run_trial
    from sim.world import shared_world

    net = load_net(DATA.parents[1] / "configs" / "nets" / "hind.yaml")
    high = run_trial(net, "rail:hind", "flat", 200, seed=0)
    low = run_trial(net, shared_world("rail:hind", rail_clearance=-0.03), "flat", 200, seed=0)
    assert high.support == 1.0 and high.paced_distance == pytest.approx(high.forward_distance)
    assert low.support < 0.75
    assert 0 < low.paced_distance < 0.8 * low.forward_distance
