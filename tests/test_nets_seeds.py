"""Seed nets: shipped files match their builders, parameters are checked."""

from __future__ import annotations

import numpy as np
import pytest

from nets import InputError, compile_net, load_net, resolve_net, seed_net
from nets.seeds import SEEDS


@pytest.mark.parametrize("name", sorted(SEEDS))
def test_shipped_yaml_equals_the_builders_default(name):
    spec = SEEDS[name]
    assert load_net(spec.shipped_file) == spec.build()


def test_empty_seed_is_only_sensors_and_motors():
    net = seed_net("empty")
    assert [n.label for n in net.inputs] == ["TC-angle", "CTr-angle", "FTi-angle", "foot"]
    assert [n.id for n in net.outputs] == [5, 6, 7] and net.synapses == ()
    hexapod = seed_net("empty", world="hexapod")
    assert (len(hexapod.inputs), len(hexapod.outputs)) == (24, 18)


def test_oscillator_has_the_thesis_weights_and_no_sensory_feedback():
    net = seed_net("oscillator")
    assert net.synapse(8, 8).weight == 1.4 and net.synapse(9, 9).weight == 1.6
    assert {net.synapse(9, 8).weight, net.synapse(8, 9).weight} == {0.35, -0.35}
    assert not [s for s in net.synapses if s.source <= 4]


def test_stick_insect_state_neuron_is_a_hysteresis_switch():
    # sweep the TC angle up and down with the foot in the air: the state neuron switches
    # to swing near the posterior extreme and back to stance near the anterior extreme
    controller = compile_net(seed_net("stick-insect"))
    sweep = np.r_[np.linspace(-1, 1, 41), np.linspace(1, -1, 41)]
    states = []
    for angle in sweep:
        for _ in range(8):
            controller.step([angle, 0.0, 0.0, 0.0])
        states.append(controller.output_of("swing-state"))
    states = np.array(states)
    up, down = states[:41], states[41:][::-1]
    assert up[0] < 0 and up[-1] > 0
    assert (up < 0).sum() > (down < 0).sum()  # switches later going up than coming down


def test_hysteresis_pair_labels_and_parameters():
    net = seed_net("hysteresis-pair", b=2.0, c=-1.5)
    assert [n.label for n in net.inputs] == ["I1", "I2"]
    assert [n.label for n in net.outputs] == ["O1", "O2"]
    assert net.synapse(3, 3).weight == 2.0 and net.synapse(4, 3).weight == -1.5


def test_seed_parameters_are_checked():
    with pytest.raises(InputError, match="did you mean 'b'"):
        seed_net("hysteresis-pair", bb=1.0)
    with pytest.raises(InputError, match="expected float"):
        seed_net("hysteresis-pair", b="strong")
    with pytest.raises(InputError, match="unknown seed"):
        seed_net("centipede")


def test_resolve_net_takes_seed_refs_with_params_and_files(tmp_path):
    assert resolve_net("seed:hysteresis-pair", ["b=3"]).synapse(3, 3).weight == 3.0
    with pytest.raises(InputError, match="seed nets only"):
        resolve_net(str(SEEDS["empty"].shipped_file), ["b=3"])
