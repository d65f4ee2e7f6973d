"""The net model: validation rules, canonical order, lookups and structural edits."""

from __future__ import annotations

import pickle

import pytest

from nets import (
    InputError,
    Net,
    Neuron,
    Synapse,
    add_neuron,
    add_synapse,
    remove_neuron,
    remove_synapse,
    seed_net,
    set_bias,
    set_weight,
)


def small() -> Net:
    return Net(
        neurons=(
            Neuron(1, "input", "TC-angle"),
            Neuron(2, "output", "TC-motor"),
            Neuron(3, "hidden", "h"),
        ),
        synapses=(Synapse(1, 3, 0.5), Synapse(3, 2, -1.0)),
    )


def test_input_neurons_receive_no_synapses():
    with pytest.raises(InputError, match="input neuron"):
        Net(neurons=(Neuron(1, "input"), Neuron(2, "hidden")), synapses=(Synapse(2, 1, 1.0),))


def test_ids_are_unique():
    with pytest.raises(InputError, match="duplicate neuron id 1"):
        Net(neurons=(Neuron(1, "input"), Neuron(1, "hidden")))


def test_synapse_endpoints_must_exist():
    with pytest.raises(InputError, match="target neuron 9 does not exist"):
        Net(neurons=(Neuron(1, "input"),), synapses=(Synapse(1, 9, 1.0),))


def test_at_most_one_synapse_per_source_target_delay():
    neurons = (Neuron(1, "input"), Neuron(2, "output"))
    with pytest.raises(InputError, match="duplicate synapse"):
        Net(neurons=neurons, synapses=(Synapse(1, 2, 1.0), Synapse(1, 2, 2.0)))
    # a different delay is a different synapse
    Net(neurons=neurons, synapses=(Synapse(1, 2, 1.0), Synapse(1, 2, 2.0, delay=3)))


@pytest.mark.parametrize(
    "bad", [Neuron(1, "sensor"), Neuron(1, transfer="sin"), Neuron(1, bias=float("nan"))]
)
def test_invalid_neuron_fields_are_rejected(bad):
    with pytest.raises(InputError):
        Net(neurons=(bad,))


def test_canonical_order_makes_equal_nets_equal():
    a = small()
    b = Net(neurons=tuple(reversed(a.neurons)), synapses=tuple(reversed(a.synapses)))
    assert a == b


def test_net_pickles_to_an_equal_net():
    net = seed_net("stick-insect")
    assert pickle.loads(pickle.dumps(net)) == net


def test_lookup_by_id_or_label_and_ambiguous_label():
    net = small()
    assert net.neuron("TC-motor").id == 2 and net.neuron(3).label == "h"
    twins = Net(neurons=(Neuron(1, "hidden", "x"), Neuron(2, "hidden", "x")))
    with pytest.raises(InputError, match="ambiguous"):
        twins.neuron("x")
    with pytest.raises(InputError, match="did you mean 'TC-motor'"):
        net.neuron("TC-motr")


def test_roles_and_size():
    net = small()
    assert [n.id for n in net.inputs] == [1]
    assert [n.id for n in net.outputs] == [2]
    assert net.size == (1, 2)


def test_edits_return_new_nets_and_leave_the_original():
    net = small()
    grown, new_id = add_neuron(net, label="extra", bias=0.2)
    assert new_id == 4 and len(grown.neurons) == 4 and len(net.neurons) == 3
    wired = add_synapse(grown, "extra", "TC-motor", 0.7, delay=2)
    assert wired.synapse(4, 2, 2).weight == 0.7
    assert set_weight(wired, 4, 2, -0.1, delay=2).synapse(4, 2, 2).weight == -0.1
    assert set_bias(net, "h", 1.5).neuron("h").bias == 1.5
    assert remove_synapse(net, 1, 3).synapse(1, 3) is None


def test_removing_a_neuron_removes_its_synapses():
    net = remove_neuron(small(), "h")
    assert net.ids == (1, 2) and net.synapses == ()


def test_adding_an_invalid_synapse_fails():
    with pytest.raises(InputError):
        add_synapse(small(), "h", "TC-angle", 1.0)
