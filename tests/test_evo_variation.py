"""ENS3 variation operators: pure, seeded, respecting protection and restrictions."""

from dataclasses import replace

import numpy as np
import pytest

from evo.config import (
    BiasChange,
    DeleteNeuron,
    DeleteSynapse,
    InsertNeuron,
    InsertSynapse,
    Restrictions,
    Variation,
    WeightChange,
)
from evo.variation import (
    change_biases,
    change_weights,
    delete_neurons,
    delete_synapses,
    insert_neurons,
    insert_synapses,
    limited_change,
    vary,
)
from nets import Net, Neuron, Synapse, seed_net


def rng(seed=0):
    return np.random.default_rng(seed)


def oscillator():
    return seed_net("oscillator")


def test_limited_change_adds_delta_inside_the_limit():
    assert limited_change(1.0, 0.5, 20) == pytest.approx(1.5)


def test_limited_change_shrinks_magnitude_when_limit_would_be_exceeded():
    assert limited_change(19.0, 2.0, 20) == pytest.approx(17.0)
    assert limited_change(-19.0, -2.0, 20) == pytest.approx(-17.0)


def test_negative_bias_beyond_limit_stays_negative_not_plus_limit():
    # The original set a negative out-of-range bias to +limit; ours shrinks it instead.
    assert limited_change(-9.5, -1.0, 10) == pytest.approx(-8.5)


def test_weights_never_leave_the_limit():
    net = oscillator()
    params = WeightChange(probability=1.0, sigma=50.0, limit=3.0)
    for seed in range(30):
        net = change_weights(net, params, rng(seed))
        assert all(abs(s.weight) <= 3.0 for s in net.synapses)


def test_operators_do_not_change_their_input_net():
    net = oscillator()
    before = net
    vary(net, Variation(weight=WeightChange(probability=1.0)), Restrictions(), "structure", rng())
    assert net == before


def test_protected_synapses_and_neurons_are_never_changed():
    net = oscillator()
    net = replace(
        net,
        synapses=tuple(replace(s, protected=True) for s in net.synapses),
        neurons=tuple(replace(n, protected=True) for n in net.neurons),
    )
    everything = Variation(
        weight=WeightChange(probability=1.0),
        bias=BiasChange(probability=1.0),
        delete_synapse=DeleteSynapse(probability=1.0),
        delete_neuron=DeleteNeuron(probability=1.0),
        insert_synapse=InsertSynapse(probability=0.0),
        insert_neuron=InsertNeuron(probability=0.0),
    )
    for seed in range(10):
        assert vary(net, everything, Restrictions(), "structure", rng(seed)) == net


def test_input_biases_are_not_mutated():
    net = change_biases(oscillator(), BiasChange(probability=1.0, sigma=1.0), rng())
    assert all(n.bias == 0.0 for n in net.inputs)


def test_insert_synapse_respects_all_restrictions():
    net = seed_net("empty")
    strict = Restrictions(no_sensor_feedback=True, no_self_connections=True)
    grown = insert_synapses(net, InsertSynapse(probability=1.0), strict, rng())
    inputs = {n.id for n in net.inputs}
    assert grown.synapses, "outputs may still connect to each other"
    assert all(s.source not in inputs and s.source != s.target for s in grown.synapses)


def test_no_sensor_to_motor_forbids_only_input_output_shortcuts():
    net = seed_net("empty")
    grown = insert_synapses(
        net, InsertSynapse(probability=1.0), Restrictions(no_sensor_to_motor=True), rng()
    )
    inputs, outputs = {n.id for n in net.inputs}, {n.id for n in net.outputs}
    assert not any(s.source in inputs and s.target in outputs for s in grown.synapses)


def test_insert_synapse_with_probability_one_fills_every_allowed_pair():
    net = seed_net("empty")  # 4 inputs, 3 outputs: targets are the 3 outputs
    grown = insert_synapses(net, InsertSynapse(probability=1.0), Restrictions(), rng())
    assert len(grown.synapses) == 3 * 7


def test_insert_neuron_stops_at_max_hidden():
    net = seed_net("empty")
    params = InsertNeuron(probability=1.0, connectivity=1.0, max_hidden=2)
    for seed in range(5):
        net = insert_neurons(net, params, Restrictions(), rng(seed))
    assert len(net.hidden) == 2


def test_inserted_neuron_without_any_synapse_is_dropped():
    net = insert_neurons(
        seed_net("empty"), InsertNeuron(probability=1.0, connectivity=0.0), Restrictions(), rng()
    )
    assert net.hidden == ()


def test_delete_synapse_removes_hidden_neurons_left_isolated():
    net = Net(
        neurons=(Neuron(1, "input"), Neuron(2, "output"), Neuron(3, "hidden")),
        synapses=(Synapse(1, 3, 1.0), Synapse(3, 2, 1.0), Synapse(1, 2, 1.0, protected=True)),
    )
    pruned = delete_synapses(net, DeleteSynapse(probability=1.0), rng())
    assert pruned.hidden == ()
    assert [s.key for s in pruned.synapses] == [(1, 2, 0)]


def test_delete_neuron_removes_its_synapses():
    net = delete_neurons(oscillator(), DeleteNeuron(probability=1.0), rng())
    assert net.hidden == () and net.synapses == ()


def test_parameters_mode_keeps_the_structure():
    params = Variation(
        insert_synapse=InsertSynapse(probability=1.0),
        delete_neuron=DeleteNeuron(probability=1.0),
        weight=WeightChange(probability=1.0),
    )
    net = oscillator()
    varied = vary(net, params, Restrictions(), "parameters", rng())
    assert [s.key for s in varied.synapses] == [s.key for s in net.synapses]
    assert varied.ids == net.ids
    assert varied != net


def test_same_seed_same_offspring():
    net = seed_net("empty")
    a = vary(net, Variation(), Restrictions(), "structure", rng(3))
    b = vary(net, Variation(), Restrictions(), "structure", rng(3))
    assert a == b
