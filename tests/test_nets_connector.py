"""The Connector: six legs from three leg nets and a coupling net."""

from __future__ import annotations

import numpy as np
import pytest

from nets import InputError, Net, Neuron, Synapse, compile_net, load_net, seed_net
from nets.connector import assemble, coupling_net, with_interface
from nets.interface import HEXAPOD_LEGS, hexapod_motors, hexapod_sensors


def legs():
    return seed_net("stick-insect"), seed_net("oscillator"), seed_net("stick-insect", drive=1.5)


def test_assembled_net_has_the_hexapod_layout_and_leg_labels():
    net = assemble(*legs(), seed_net("coupling-none"))
    assert [n.label for n in net.inputs] == list(hexapod_sensors())
    assert [n.label for n in net.outputs] == list(hexapod_motors())
    assert [n.id for n in net.inputs] == list(range(1, 25))
    assert "L2.osc-8" in {n.label for n in net.hidden}
    assert all(n.label.split(".")[0] in HEXAPOD_LEGS for n in net.neurons)


def test_uncoupled_legs_behave_exactly_like_their_leg_nets():
    fore, middle, hind = legs()
    hexapod = compile_net(assemble(fore, middle, hind, seed_net("coupling-none")))
    singles = {
        leg: compile_net(net)
        for leg, net in zip(HEXAPOD_LEGS, (fore, middle, hind, fore, middle, hind), strict=True)
    }
    rng = np.random.default_rng(3)
    for _ in range(60):
        sensors = rng.uniform(-1, 1, 24)
        motors = hexapod.step(sensors)
        for k, leg in enumerate(HEXAPOD_LEGS):
            expected = singles[leg].step(sensors[4 * k : 4 * k + 4])
            np.testing.assert_allclose(motors[3 * k : 3 * k + 3], expected, atol=1e-12)


def test_coupling_synapse_links_a_sensor_to_another_legs_interface_neuron():
    coupling = coupling_net([("R1.foot", "R2.iface-1", 0.7)])
    net = assemble(*legs(), coupling)
    source, target = net.neuron("R1.foot").id, net.neuron("R2.iface-1").id
    assert net.synapse(source, target).weight == 0.7
    controller = compile_net(net)
    sensors = np.zeros(24)
    sensors[3] = 0.5  # R1 foot contact
    controller.step(sensors)
    assert controller.output_of("R2.iface-1") == pytest.approx(np.tanh(0.35))
    assert controller.output_of("L2.iface-1") == 0.0


def test_ipsilateral_mode_rejects_contralateral_coupling_and_any_accepts_it():
    coupling = coupling_net([("R1.foot", "L1.iface-1", 1.0)])
    with pytest.raises(InputError, match="ipsilateral"):
        assemble(*legs(), coupling)
    assert assemble(*legs(), coupling, mode="any").size[1] > 0


def test_bad_inputs_give_clear_errors():
    with pytest.raises(InputError, match="4 inputs"):
        assemble(seed_net("hysteresis-pair"), *legs()[1:], seed_net("coupling-none"))
    with pytest.raises(InputError, match="unknown coupling mode"):
        assemble(*legs(), seed_net("coupling-none"), mode="diagonal")
    bogus = Net(
        neurons=(Neuron(1, "input", "R9.foot"), Neuron(2, "output", "R1.iface-1")),
        synapses=(Synapse(1, 2, 1.0),),
    )
    with pytest.raises(InputError, match="does not name a leg"):
        assemble(*legs(), bogus)


def test_interface_neurons_are_added_once_and_protected():
    net = with_interface(seed_net("empty"))
    assert [n.label for n in net.hidden] == ["iface-1", "iface-2"]
    assert all(n.protected for n in net.hidden)
    assert with_interface(net) == net


def test_wired_interface_neurons_reach_every_leg_neuron_and_change_nothing_until_driven():
    leg = seed_net("stick-insect")
    wired = with_interface(leg, wire=True)
    ifaces = {wired.neuron(label).id for label in ("iface-1", "iface-2")}
    targets = {n.id for n in wired.neurons if n.role != "input" and n.id not in ifaces}
    from_iface = {(s.source, s.target) for s in wired.synapses if s.source in ifaces}
    assert from_iface == {(a, t) for a in ifaces for t in targets}
    assert all(s.weight == 0.0 for s in wired.synapses if s.source in ifaces)
    assert with_interface(wired, wire=True) == wired  # present ones are left alone
    plain, coupled = compile_net(leg), compile_net(wired)
    rng = np.random.default_rng(5)
    for _ in range(40):
        sensors = rng.uniform(-1, 1, 4)
        np.testing.assert_array_equal(coupled.step(sensors), plain.step(sensors))


def test_assemble_cli_writes_a_loadable_hexapod_net(cli, tmp_path):
    out = tmp_path / "hexapod.yaml"
    result = cli(
        "assemble",
        "seed:stick-insect",
        "seed:stick-insect",
        "seed:stick-insect",
        "seed:coupling-ipsilateral",
        "--out",
        str(out),
    )
    assert result.returncode == 0, result.stderr
    net = load_net(out)
    assert (len(net.inputs), len(net.outputs)) == (24, 18)
    bad = cli(
        "assemble",
        "seed:stick-insect",
        "seed:stick-insect",
        "seed:stick-insect",
        "seed:coupling-none",
        "--mode",
        "diagonal",
        "--out",
        str(out),
    )
    assert bad.returncode == 2 and "Traceback" not in bad.stderr
