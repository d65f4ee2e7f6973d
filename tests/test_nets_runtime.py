"""ENS3 update order, delays, state, clamps and lesions, met by the compiled runtime and by
the per-synapse definition it is tested against bit for bit (``tests/test_nets_kernel.py``)."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest

from nets import CompiledNet, InputError, Net, Neuron, Synapse, compile_net, seed_net
from nets.reference import ReferenceNet

Stepper = Callable[[Net], CompiledNet | ReferenceNet]


@pytest.fixture(params=[compile_net, ReferenceNet], ids=["compiled", "reference"])
def build(request: pytest.FixtureRequest) -> Stepper:
    """Both steppers of a net: every rule here holds for the runtime and its definition."""
    return request.param


def chain(k: int, delay_on_last: int = 0) -> Net:
    """Input 1 -> hidden 2 -> ... -> output k+1, linear neurons, unit weights."""
    neurons = [Neuron(1, "input")]
    neurons += [Neuron(i, "hidden", transfer="linear") for i in range(2, k + 1)]
    neurons += [Neuron(k + 1, "output", transfer="linear")]
    synapses = [Synapse(i, i + 1, 1.0) for i in range(1, k)]
    synapses.append(Synapse(k, k + 1, 1.0, delay=delay_on_last))
    return Net(neurons=tuple(neurons), synapses=tuple(synapses))


def first_response(build: Stepper, net: Net, calls: int = 30) -> int:
    """Index of the first step() call whose output shows an impulse given at call 0."""
    controller = build(net)
    for call in range(calls):
        out = controller.step([1.0 if call == 0 else 0.0])
        if out[0] != 0.0:
            return call
    raise AssertionError("no response")


@pytest.mark.parametrize("k", [1, 2, 3, 5])
def test_chain_of_k_synapses_delays_signal_by_k_steps(build, k):
    # input at time t (call 0) reaches the output at time t + k, returned by call k - 1
    assert first_response(build, chain(k)) == k - 1


@pytest.mark.parametrize("d", [1, 2, 7])
def test_synapse_delay_adds_d_steps(build, d):
    assert first_response(build, chain(3, delay_on_last=d)) == first_response(build, chain(3)) + d


def test_update_is_synchronous_not_sequential(build):
    # 2 -> 3 and 3 -> 2 swap values each step; a sequential update would copy one into both
    net = Net(
        neurons=(
            Neuron(2, "hidden", transfer="linear", bias=0.0),
            Neuron(3, "output", transfer="linear"),
        ),
        synapses=(Synapse(2, 3, 1.0), Synapse(3, 2, 1.0)),
    )
    controller = build(net)
    controller.reset(np.array([1.0, -1.0]))
    controller.step()
    assert controller.outputs.tolist() == [-1.0, 1.0]
    controller.step()
    assert controller.outputs.tolist() == [1.0, -1.0]


def test_activation_is_bias_plus_weighted_sum_then_transfer(build):
    net = Net(
        neurons=(
            Neuron(1, "input"),
            Neuron(2, "input"),
            Neuron(3, "output", bias=0.3, transfer="tanh"),
        ),
        synapses=(Synapse(1, 3, 0.5), Synapse(2, 3, -2.0)),
    )
    out = build(net).step([0.4, 0.1])
    assert out[0] == pytest.approx(np.tanh(0.3 + 0.5 * 0.4 - 2.0 * 0.1))


@pytest.mark.parametrize(
    "transfer, a, expected",
    [
        ("linear", -2.5, -2.5),
        ("step", 0.2, 1.0),
        ("step", -0.2, 0.0),
        ("clip", 3.0, 1.0),
        ("clip", -0.4, -0.4),
        ("relu", -1.0, 0.0),
        ("relu", 2.0, 2.0),
        ("sigmoid", 0.0, 0.5),
        ("tanh", 1.0, np.tanh(1.0)),
    ],
)
def test_transfer_functions(build, transfer, a, expected):
    net = Net(neurons=(Neuron(1, "output", bias=a, transfer=transfer),))
    assert build(net).step()[0] == pytest.approx(expected)


def test_mixed_transfer_functions_in_one_net(build):
    net = Net(
        neurons=(
            Neuron(1, "output", bias=2.0, transfer="clip"),
            Neuron(2, "output", bias=2.0, transfer="tanh"),
            Neuron(3, "output", bias=-2.0, transfer="relu"),
        )
    )
    assert build(net).step().tolist() == pytest.approx([1.0, np.tanh(2.0), 0.0])


def test_state_persists_until_reset(build):
    controller = build(seed_net("oscillator"))
    first = np.array([controller.step(np.zeros(4)).copy() for _ in range(30)])
    controller.reset()
    again = np.array([controller.step(np.zeros(4)).copy() for _ in range(30)])
    assert np.array_equal(first, again)
    assert controller.steps_taken == 30


def test_oscillator_seed_oscillates_by_itself(build):
    controller = build(seed_net("oscillator"))
    tc = np.array([controller.step(np.zeros(4))[0] for _ in range(400)])[200:]
    assert tc.max() > 0.5 and tc.min() < -0.5
    upward_crossings = np.flatnonzero((tc[:-1] < 0) & (tc[1:] >= 0))
    periods = np.diff(upward_crossings)
    assert len(periods) >= 2 and np.ptp(periods) <= 2  # regular, about 48 steps
    assert 30 <= periods.mean() <= 80


def test_inputs_carry_sensor_values_unchanged(build):
    net = Net(neurons=(Neuron(1, "input", bias=5.0, transfer="step"), Neuron(2, "output")))
    controller = build(net)
    controller.step([0.37])
    assert controller.output_of(1) == 0.37


def test_clamp_holds_a_neuron_and_release_frees_it(build):
    net = chain(2)
    controller = build(net)
    controller.clamp(2, 0.5)
    for _ in range(3):
        out = controller.step([0.0])
    assert controller.output_of(2) == 0.5 and out[0] == 0.5
    controller.clamp(2, None)
    controller.step([0.0])
    assert controller.output_of(2) == 0.0


def test_clamping_an_input_overrides_the_sensor(build):
    controller = build(chain(1))
    controller.clamp(1, -0.25)
    assert controller.step([0.9])[0] == -0.25


def test_silenced_synapse_stops_its_signal_and_restore_brings_it_back(build):
    net = Net(
        neurons=(Neuron(1, "input"), Neuron(2, "input"), Neuron(3, "output", transfer="linear")),
        synapses=(Synapse(1, 3, 1.0), Synapse(2, 3, 1.0)),
    )
    controller = build(net)
    controller.silence_synapse(1, 3)
    assert controller.step([1.0, 0.25])[0] == 0.25
    controller.restore()
    assert controller.step([1.0, 0.25])[0] == 1.25


def test_silenced_neuron_outputs_zero_and_influences_nobody(build):
    controller = build(chain(3))
    controller.silence_neuron(3)
    outs = [controller.step([1.0])[0] for _ in range(5)]
    assert outs == [0.0] * 5
    controller.silence_neuron(3, silenced=False)
    assert [controller.step([1.0])[0] for _ in range(3)][-1] == 1.0


def test_lesioning_a_missing_synapse_is_an_input_error(build):
    with pytest.raises(InputError, match="no synapse"):
        build(chain(2)).silence_synapse(1, 3)


def test_compiling_leaves_the_net_unchanged():
    net = seed_net("stick-insect")
    copy = Net(
        neurons=net.neurons,
        synapses=net.synapses,
        name=net.name,
        description=net.description,
        meta=net.meta,
    )
    controller = compile_net(net)
    controller.silence_synapse(12, 12)
    controller.step(np.zeros(4))
    assert net == copy
