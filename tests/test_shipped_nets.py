"""Nets shipped in configs/nets: they load and walk their world forward."""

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
        ("hind_small", "rail:hind", 150),
        ("hexapod_coevolved", "hexapod", 150),
        ("amos_evolved", "hexapod:amos", 400),
    ],
)
def test_shipped_net_walks_its_world_forward_on_flat_ground(name, world, steps):
    net = load_net(NETS / f"{name}.yaml")
    result = run_trial(net, make_world(world), load_scenario("flat"), steps, 0)
    assert not result.failed
    assert result.forward_distance > 0.1
