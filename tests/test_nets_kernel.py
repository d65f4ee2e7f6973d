"""The compiled kernel against the per-synapse definition (:mod:`nets.reference`), and the
runtime's inputs.

The kernel sums bias first, then synapses in the net's order, without fused multiply-add,
and calls the C library's tanh and exp: so the reference, written with Python floats and
:mod:`math`, must agree with it exactly, not just closely.
"""

from __future__ import annotations

import math
import pickle
from collections.abc import Callable
from typing import Any

import numpy as np
import pytest

from nets import Net, Neuron, Synapse, compile_net
from nets.layout import TRANSFER_CODES
from nets.reference import SCALAR_TRANSFER, ReferenceNet
from nets.transfer import TRANSFER_FUNCTIONS, apply_transfer


def random_net(rng: np.random.Generator, delays: tuple[int, ...], hidden: int = 9) -> Net:
    """Three inputs, ``hidden`` hidden and two output neurons of every transfer function,
    some without incoming synapses, synapses with delays drawn from ``delays``, and at
    least one self-loop (with the longest delay)."""
    names = sorted(TRANSFER_FUNCTIONS)
    neurons = [Neuron(i, "input") for i in (1, 2, 3)]
    for k, i in enumerate(range(4, 4 + hidden + 2)):
        role = "output" if k >= hidden else "hidden"
        bias = float(rng.normal(0, 0.3))
        neurons.append(Neuron(i, role, bias=bias, transfer=names[k % len(names)]))
    last = 4 + hidden + 1
    synapses = {(last, last, max(delays)): Synapse(last, last, 0.8, max(delays))}
    for _ in range(5 * hidden):
        source, target = int(rng.integers(1, last + 1)), int(rng.integers(5, last + 1))
        delay = int(rng.choice(delays))
        synapses[(source, target, delay)] = Synapse(source, target, rng.normal(0, 0.6), delay)
    return Net(neurons=tuple(neurons), synapses=tuple(synapses.values()))


def interventions(net: Net, rng: np.random.Generator) -> dict[int, Callable[[Any], None]]:
    """Step -> a call made on both the compiled and the reference net before that step:
    clamp, silence a neuron, a synapse, all delays of a pair, restore, reset to a state."""
    hidden = [n.id for n in net.neurons if n.role == "hidden"]
    synapse, pair = net.synapses[len(net.synapses) // 2], net.synapses[0]
    start = rng.uniform(-1, 1, len(net.neurons)).tolist()
    return {
        40: lambda n: n.clamp(hidden[0], 0.7),
        60: lambda n: n.silence_neuron(net.outputs[0].id),
        80: lambda n: n.silence_synapse(synapse.source, synapse.target, synapse.delay),
        100: lambda n: n.silence_synapse(pair.source, pair.target),
        120: lambda n: n.restore(),
        140: lambda n: n.reset(start),
    }


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize(
    "delays", [(0,), (0, 1, 2, 3), (1, 2, 4), (1, 4), (0, 9), (0, 9, 30), (3, 17, 30)]
)
def test_kernel_equals_the_reference_stepper_bit_for_bit(delays, seed):
    # dense delay sets read in place from the doubled ring, sparse ones skip rows
    rng = np.random.default_rng(seed * 100 + sum(delays))
    net = random_net(rng, delays, hidden=int(rng.integers(1, 14)))
    controller, reference = compile_net(net), ReferenceNet(net)
    calls = interventions(net, rng)
    for t, x in enumerate(rng.uniform(-1, 1, (180, 3))):
        for stepper in (controller, reference) if t in calls else ():
            calls[t](stepper)
        out, expected = controller.step(x), reference.step(x)
        assert np.all(np.isfinite(out))
        assert out.tobytes() == expected.tobytes(), f"motors, step {t}"
        assert controller.outputs.tobytes() == reference.outputs.tobytes(), f"outputs, step {t}"
        assert controller.activations.tobytes() == reference.activations.tobytes()
    assert controller.steps_taken == reference.steps_taken == 180 - 140


def test_transfer_functions_equal_the_reference_ones_and_agree_with_numpy():
    a = np.concatenate(
        [np.linspace(-800, 800, 161), np.linspace(-3, 3, 241)]
        + [[0.0, -0.0, np.inf, -np.inf, np.nan, 1e-300, -1e-300]]
    )
    assert set(TRANSFER_CODES) == set(TRANSFER_FUNCTIONS)
    # output i reads input i with weight 1 and bias -0.0: its activation is exactly a[i]
    inputs = [Neuron(i + 1, "input") for i in range(a.size)]
    identity = [Synapse(i + 1, a.size + i + 1, 1.0) for i in range(a.size)]
    for name in TRANSFER_FUNCTIONS:
        outputs = [
            Neuron(a.size + i + 1, "output", bias=-0.0, transfer=name) for i in range(a.size)
        ]
        ours = compile_net(Net(neurons=(*inputs, *outputs), synapses=tuple(identity))).step(a)
        reference = np.array([SCALAR_TRANSFER[name](value) for value in a.tolist()])
        assert ours.tobytes() == reference.tobytes(), name  # to the bit, NaN and -0.0 too
        with np.errstate(over="ignore"):
            theirs = apply_transfer(name, a)
        np.testing.assert_array_equal(np.isnan(ours), np.isnan(theirs))
        if name in ("tanh", "sigmoid"):  # C library vs numpy's own vector code: last bits
            np.testing.assert_array_max_ulp(ours, theirs, maxulp=4)
        else:  # same values, and the same signs of zero
            np.testing.assert_array_equal(ours, theirs)
            np.testing.assert_array_equal(np.signbit(ours), np.signbit(theirs))


def test_each_step_returns_a_new_array():
    controller = compile_net(random_net(np.random.default_rng(1), (0, 2)))
    first = controller.step([0.1, 0.2, 0.3])
    kept = first.copy()
    second = controller.step([0.4, 0.5, 0.6])
    assert second is not first and np.array_equal(first, kept)
    second[:] = 99.0
    assert not np.any(controller.step([0.0, 0.0, 0.0]) == 99.0)


@pytest.mark.parametrize(
    "form",
    [
        lambda x: x.tolist(),
        lambda x: tuple(x.tolist()),
        lambda x: np.repeat(x, 2)[::2],  # strided view
        lambda x: np.lib.stride_tricks.as_strided(x, writeable=False),  # read-only
        lambda x: x.reshape(1, -1),
    ],
)
def test_any_vector_of_sensor_values_gives_the_same_step(form):
    net = random_net(np.random.default_rng(2), (0, 1))
    inputs = np.random.default_rng(3).uniform(-1, 1, (20, 3))
    plain, other = compile_net(net), compile_net(net)
    for x in inputs:
        np.testing.assert_array_equal(other.step(form(x.copy())), plain.step(x))


def test_integer_inputs_and_one_value_for_all_inputs():
    net = random_net(np.random.default_rng(4), (0,))
    a, b, c = compile_net(net), compile_net(net), compile_net(net)
    np.testing.assert_array_equal(a.step(np.array([1, 0, -1])), b.step([1.0, 0.0, -1.0]))
    np.testing.assert_array_equal(a.step(0.5), c.step([0.5, 0.5, 0.5]) * 0 + b.step([0.5] * 3))


def test_wrong_number_of_sensor_values_is_an_error_and_changes_nothing():
    controller = compile_net(random_net(np.random.default_rng(5), (0, 3)))
    controller.step([0.1, 0.2, 0.3])
    before = controller.outputs
    with pytest.raises(ValueError, match="2 sensor values for 3 input neurons"):
        controller.step([0.1, 0.2])
    assert controller.steps_taken == 1 and np.array_equal(controller.outputs, before)


def test_a_pickled_controller_continues_where_it_was():
    net = random_net(np.random.default_rng(6), (0, 1, 5))
    controller = compile_net(net)
    inputs = np.random.default_rng(7).uniform(-1, 1, (40, 3))
    for x in inputs[:20]:
        controller.step(x)
    controller.clamp(net.outputs[0].id, 0.25)
    copy = pickle.loads(pickle.dumps(controller))
    assert copy.steps_taken == 20
    for x in inputs[20:]:
        np.testing.assert_array_equal(copy.step(x), controller.step(x))
    copy.restore()
    assert copy.step(inputs[0])[0] != 0.25


def test_nets_without_neurons_or_synapses_step():
    assert compile_net(Net()).step().shape == (0,)
    alone = Net(neurons=(Neuron(1, "input"), Neuron(2, "output", bias=0.5)))
    assert compile_net(alone).step([3.0]).tolist() == [math.tanh(0.5)]
