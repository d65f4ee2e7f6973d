"""A failed trial leaves nothing behind: the next trial on the same world is the trial a
freshly built world gives, bit for bit, on the rail and on the hexapod."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nets import Net, seed_net
from nets.model import Neuron, Synapse
from sim import executor, make_world, run_trial


def exploding(world: str) -> Net:
    """The world's empty net plus two linear neurons, one multiplying itself by 1e10 each
    step, one doing so and flipping sign: both reach infinity within 31 steps, and every
    motor then gets inf - inf = NaN."""
    net = seed_net("empty", world=world)
    grow, flip = 1000, 1001
    neurons = [
        *net.neurons,
        Neuron(id=grow, role="hidden", bias=1.0, transfer="linear"),
        Neuron(id=flip, role="hidden", bias=1.0, transfer="linear"),
    ]
    synapses = [Synapse(grow, grow, 1e10), Synapse(flip, flip, -1e10)]
    for out in net.outputs:
        synapses += [Synapse(grow, out.id, 1.0), Synapse(flip, out.id, 1.0)]
    return Net(neurons=tuple(neurons), synapses=tuple(synapses), name="exploding")


def walker(world: str) -> Net:
    return (
        seed_net("stick-insect")
        if world.startswith("rail")
        else seed_net("amos-mnn", mi=0.18, world="hexapod:amos")
    )


CASES = [("rail:hind", "rail:hind", 120), ("hexapod:amos", "hexapod:amos", 150)]


@pytest.mark.parametrize(("world_name", "net_world", "steps"), CASES)
def test_a_net_going_nan_fails_as_the_net_and_leaves_the_world_clean(world_name, net_world, steps):
    fresh = make_world(world_name)
    reference = run_trial(walker(net_world), fresh, "flat", steps, seed=3)
    fresh.close()
    world = make_world(world_name)
    bad = run_trial(exploding(net_world), world, "flat", steps, seed=1)
    assert bad.failed and bad.failure == executor.NET_FAILURE
    after = run_trial(walker(net_world), world, "flat", steps, seed=3)
    world.close()
    assert after.fitness_terms == reference.fitness_terms


@pytest.mark.parametrize(("world_name", "net_world", "steps"), CASES)
def test_a_real_physics_blow_up_does_not_poison_the_next_trial(
    world_name, net_world, steps, monkeypatch
):
    fresh = make_world(world_name)
    reference = run_trial(walker(net_world), fresh, "flat", steps, seed=3)
    fresh.close()
    world = make_world(world_name)
    with monkeypatch.context() as patch:  # let the NaN targets reach the physics
        patch.setattr(executor, "_finite", lambda motors: True)
        bad = run_trial(exploding(net_world), world, "flat", steps, seed=1)
    assert bad.failed and bad.failure != executor.NET_FAILURE
    after = run_trial(walker(net_world), world, "flat", steps, seed=3)
    world.close()
    assert not after.failed
    assert after.fitness_terms == reference.fitness_terms


def test_every_term_of_an_unfailed_trial_is_finite_with_huge_linear_outputs():
    net = seed_net("empty", world="rail:hind")
    huge = 1000
    neurons = [*net.neurons, Neuron(id=huge, role="hidden", bias=1.0, transfer="linear")]
    synapses = [Synapse(huge, huge, 20.0)] + [Synapse(huge, o.id, 1.0) for o in net.outputs]
    for out in net.outputs:
        out_index = neurons.index(out)
        neurons[out_index] = Neuron(id=out.id, role="output", label=out.label, transfer="linear")
    result = run_trial(
        Net(neurons=tuple(neurons), synapses=tuple(synapses)), "rail:hind", "flat", 120, seed=0
    )
    assert not result.failed
    assert all(math.isfinite(v) for v in result.fitness_terms.values())
    assert 0.0 <= result.jerk <= 4.0 and np.isfinite(result.smooth_oscillation)
