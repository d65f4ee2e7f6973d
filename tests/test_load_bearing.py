"""Carrying the body: the support and carried_distance terms, and world options in runs.

A rail leg's body normally rests on a stop at standing height; ``rail_clearance < 0``
lowers the stop so the body sinks whenever the leg does not hold it up, as a hexapod's
body does (these are the legs that later have to carry the hexapod)."""

from pathlib import Path

import pytest

from evo.configfile import parse_config_text
from evo.evaluate import run_job
from evo.population import initial_population
from evo.run import generation_jobs
from evo.setup import check_semantics
from nets import load_net, seed_net
from nets.errors import InputError
from scenarios import load_scenario
from sim import make_world, run_trial
from sim.world_options import parse_world_options

ROOT = Path(__file__).resolve().parents[1]
LOW_STOP = -0.04


def trial(net, world, steps=120, seed=0):
    return run_trial(net, world, load_scenario("flat"), steps, seed, warmup=20)


def test_a_walking_leg_on_the_default_rail_is_fully_supported():
    result = trial(load_net(ROOT / "configs/nets/shuffling/hind.yaml"), make_world("rail:hind"))
    assert result.forward_distance > 0.2
    assert result.support == pytest.approx(1.0)
    assert result.carried_distance == pytest.approx(result.forward_distance, rel=1e-9)


def test_on_a_low_stop_a_leg_that_does_not_push_down_drops_the_body_and_earns_little():
    world = make_world("rail:hind", rail_clearance=LOW_STOP)
    result = trial(load_net(ROOT / "configs/nets/shuffling/hind.yaml"), world)
    # the body sits on the stop, 0.04 ul below standing height, most of the time
    assert result.body_height < world.standing_height - 0.03
    assert result.support < 0.6
    assert 0 < result.carried_distance < 0.4 * result.forward_distance


def test_the_hexapod_standing_on_its_legs_is_supported():
    result = trial(seed_net("empty", world="hexapod"), make_world("hexapod"), steps=60)
    assert result.support > 0.95
    assert abs(result.carried_distance) < 0.01


def test_world_options_reach_the_trials_of_a_run(tmp_path):
    text = "world: rail:hind\nsteps: 40\nworld_options: {rail_clearance: -0.04}\n"
    config = parse_config_text(text)
    assert config.world_options == {"rail_clearance": -0.04}
    population = initial_population([seed_net("stick-insect")], config)
    low = run_job(generation_jobs(population, config, 0)[0])
    default = run_job(generation_jobs(population, parse_config_text("steps: 40"), 0)[0])
    assert default.terms["body_height"] - low.terms["body_height"] > 0.03


def test_bad_world_options_name_the_option():
    with pytest.raises(InputError, match="rail_clearance"):
        parse_config_text("world_options: {rail_clearence: -0.04}")
    with pytest.raises(InputError, match="expected text"):
        parse_config_text("world_options: {ground: 3}")
    with pytest.raises(InputError, match="no physics"):
        check_semantics(parse_config_text("world: none\nworld_options: {ground: soft}"), file="x")
    assert parse_world_options(["rail_clearance=-0.04", "ground=soft"]) == {
        "rail_clearance": -0.04,
        "ground": "soft",
    }
    with pytest.raises(InputError, match="--world-option expects key=value"):
        parse_world_options(["ground"])
