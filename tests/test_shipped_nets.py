"""Nets shipped in configs/nets: they load and walk their world forward; the rail legs
step as the thesis' legs did (a walking pace, full swings, marked swing and stance)."""

from __future__ import annotations

from pathlib import Path

import pytest

from nets import load_net
from scenarios import load_scenario
from sim.executor import run_trial
from sim.world import make_world

NETS = Path(__file__).parents[1] / "configs" / "nets"


@pytest.mark.parametrize(
    "name, world, steps",
    [
        ("fore", "rail:fore", 150),
        ("middle", "rail:middle", 150),
        ("hind", "rail:hind", 150),
        ("shuffling/hind_small", "rail:hind", 150),
        ("shuffling/hexapod_coevolved", "hexapod", 150),
        ("hexapod_pipeline", "hexapod", 150),
        ("amos_evolved", "hexapod:amos", 400),
    ],
)
def test_shipped_net_walks_its_world_forward_on_flat_ground(name, world, steps):
    net = load_net(NETS / f"{name}.yaml")
    result = run_trial(net, make_world(world), load_scenario("flat"), steps, 0)
    assert not result.failed
    assert result.forward_distance > 0.1


def hexapod_pairs(name: str):
    """(uncoupled rail legs, shipped hexapod net ``name``) trial results for seeds 0 and 1:
    the rail legs assembled without coupling as the baseline."""
    from nets import seed_net
    from nets.connector import assemble

    rail_legs = [load_net(NETS / "shuffling" / f"{leg}.yaml") for leg in ("fore", "middle", "hind")]
    uncoupled = assemble(*rail_legs, seed_net("coupling-none"))
    team = load_net(NETS / "shuffling" / f"{name}.yaml")
    world = make_world("hexapod")
    for seed in (0, 1):
        yield tuple(
            run_trial(net, world, load_scenario("flat"), 200, seed, warmup=20)
            for net in (uncoupled, team)
        )


def test_coevolved_hexapod_carries_its_body_and_outwalks_the_uncoupled_rail_legs():
    """The rail legs assembled without coupling drag the body (it sinks to the ground);
    the co-evolved team carries it and walks farther (issue 5's must-show, as physics)."""
    for plain, team in hexapod_pairs("hexapod_coevolved"):
        assert plain.fallen and plain.support < 0.5
        assert not team.fallen and team.support > 0.75
        assert team.forward_distance > plain.forward_distance + 0.05
        assert team.carried_distance > 3 * plain.carried_distance


def test_rail_legs_unchanged_but_coupled_carry_the_body_the_uncoupled_ones_drop():
    """Only the coupling (and the legs' interface weights) evolved, the legs are the rail
    ones: the coupling alone keeps the body up and multiplies the distance carried."""
    for plain, team in hexapod_pairs("hexapod_coupled_rail_legs"):
        assert plain.fallen and not team.fallen
        assert team.support > 0.55 > 0.5 > plain.support
        assert team.forward_distance > 0.2
        assert team.carried_distance > 2 * plain.carried_distance


@pytest.mark.parametrize("leg", ["fore", "middle", "hind"])
def test_shipped_rail_legs_step_at_a_walking_pace_with_full_swings(leg):
    net = load_net(NETS / f"{leg}.yaml")
    world = make_world(f"rail:{leg}")
    for seed in (0, 1):
        result = run_trial(net, world, load_scenario("flat"), 320, seed, warmup=20)
        assert 0.4 <= result.step_frequency <= 1.2, result.step_frequency
        assert result.tc_amplitude >= 0.4  # at least 40 % of the TC range in every cycle
        assert 0.3 <= result.duty_factor <= 0.8  # marked swing and stance
        assert result.mean_speed >= 0.048  # the open-loop calibration's speed
    hidden, synapses = net.size
    assert hidden <= 3 and synapses <= 20
    world.close()
