"""The compiled kernel against a plain per-synapse implementation, and the runtime's inputs.

The kernel sums bias first, then synapses in the net's order, without fused multiply-add,
and calls the C library's tanh and exp: so a reference written with Python floats and
:mod:`math` must agree with it exactly, not just closely.
"""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

from nets import Net, Neuron, Synapse, compile_net
from nets.layout import TRANSFER_CODES
from nets.transfer import TRANSFER_FUNCTIONS, apply_transfer

SCALAR_TRANSFER = {
    "tanh": math.tanh,
    "linear": lambda a: a,
    "step": lambda a: 1.0 if a > 0.0 else 0.0,
    "clip": lambda a: 1.0 if a > 1.0 else (-1.0 if a < -1.0 else a),
    "relu": lambda a: a if a > 0.0 or a != a else 0.0,
    "sigmoid": lambda a: 1.0 / (1.0 + (math.exp(-a) if -a < 700.0 else math.inf)),
}


class Reference:
    """The update rule, one synapse and one neuron at a time, with clamps and lesions."""

    def __init__(self, net: Net) -> None:
        self.net = net
        self.history = [dict.fromkeys(net.ids, 0.0)]  # history[-1] is o(t)
        self.overrides: dict[int, float] = {}
        self.silenced: set[tuple[int, int, int]] = set()

    def step(self, x: np.ndarray) -> list[float]:
        now = dict(self.history[-1])
        for neuron, value in zip(self.net.inputs, x, strict=True):
            now[neuron.id] = float(value)
        now.update(self.overrides)
        self.history[-1] = now
        new = dict(now)
        for neuron in self.net.neurons:
            if neuron.role == "input":
                continue
            a = neuron.bias
            for s in self.net.synapses:
                if s.target == neuron.id and len(self.history) > s.delay:
                    weight = 0.0 if s.key in self.silenced else s.weight
                    a += weight * self.history[-1 - s.delay][s.source]
            new[neuron.id] = SCALAR_TRANSFER[neuron.transfer](a)
        new.update(self.overrides)
        self.history.append(new)
        return [new[n.id] for n in self.net.outputs]


def random_net(rng: np.random.Generator, delays: tuple[int, ...], hidden: int = 9) -> Net:
    """Three inputs, ``hidden`` hidden and two output neurons of every transfer function,
    some without incoming synapses, synapses with delays drawn from ``delays``."""
    names = sorted(TRANSFER_FUNCTIONS)
    neurons = [Neuron(i, "input") for i in (1, 2, 3)]
    for k, i in enumerate(range(4, 4 + hidden + 2)):
        role = "output" if k >= hidden else "hidden"
        bias = float(rng.normal(0, 0.3))
        neurons.append(Neuron(i, role, bias=bias, transfer=names[k % len(names)]))
    last = 4 + hidden + 1
    synapses = {}
    for _ in range(5 * hidden):
        source, target = int(rng.integers(1, last + 1)), int(rng.integers(5, last + 1))
        delay = int(rng.choice(delays))
        synapses[(source, target, delay)] = Synapse(source, target, rng.normal(0, 0.6), delay)
    return Net(neurons=tuple(neurons), synapses=tuple(synapses.values()))


@pytest.mark.parametrize("seed", range(3))
@pytest.mark.parametrize("delays", [(0,), (0, 1, 2, 3), (1, 4), (0, 9, 30)])
def test_kernel_equals_the_per_synapse_rule_exactly(delays, seed):
    rng = np.random.default_rng(seed * 100 + sum(delays))
    net = random_net(rng, delays, hidden=int(rng.integers(1, 14)))
    controller, reference = compile_net(net), Reference(net)
    hidden = [n.id for n in net.neurons if n.role == "hidden"]
    synapse = net.synapses[len(net.synapses) // 2]
    for t, x in enumerate(rng.uniform(-1, 1, (160, 3))):
        if t == 40:
            controller.clamp(hidden[0], 0.7)
            reference.overrides[hidden[0]] = 0.7
        if t == 60:
            controller.silence_neuron(net.outputs[0].id)
            reference.overrides[net.outputs[0].id] = 0.0
        if t == 80:
            controller.silence_synapse(synapse.source, synapse.target, synapse.delay)
            reference.silenced.add(synapse.key)
        if t == 120:
            controller.restore()
            reference.overrides.clear()
            reference.silenced.clear()
        out = controller.step(x)
        expected = reference.step(x)
        assert np.all(np.isfinite(out))
        assert out.tolist() == expected, f"step {t}"
        state = reference.history[-1]
        hidden_now = controller.outputs[[net.index_of(i) for i in hidden]]
        assert hidden_now.tolist() == [state[i] for i in hidden]


def test_transfer_functions_agree_with_the_numpy_ones():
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
