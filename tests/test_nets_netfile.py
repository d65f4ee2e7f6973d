"""YAML net files: lossless round trip, hand editing, and one clear message per mistake."""

from __future__ import annotations

import pytest

from nets import (
    InputError,
    Net,
    Neuron,
    Synapse,
    dumps_net,
    load_net,
    loads_net,
    save_net,
    seed_net,
)
from nets.netfile import check_net_file
from nets.seeds import SEEDS


@pytest.mark.parametrize("name", sorted(SEEDS))
def test_save_then_load_gives_an_equal_net(tmp_path, name):
    net = seed_net(name)
    assert load_net(save_net(net, tmp_path / "net.yaml")) == net


def test_round_trip_keeps_every_field_exactly():
    net = Net(
        neurons=(
            Neuron(1, "input", "a"),
            Neuron(2, "hidden", "", 0.1 + 0.2, "clip", True),
            Neuron(7, "output", "m", -1e-17, "step"),
        ),
        synapses=(
            Synapse(1, 2, 1 / 3, 0, True),
            Synapse(2, 7, -2.5e-9, 4),
            Synapse(2, 2, 19.999999999999996),
        ),
        name="exact",
        description="floats at repr precision",
        meta={"generation": 12},
    )
    assert loads_net(dumps_net(net)) == net


def test_file_has_one_line_per_neuron_and_per_synapse():
    net = seed_net("stick-insect")
    lines = dumps_net(net).splitlines()
    assert sum(line.startswith("- {id:") for line in lines) == len(net.neurons)
    assert sum(line.startswith("- {from:") for line in lines) == len(net.synapses)


def test_deleting_a_neuron_and_its_synapse_lines_by_hand_still_loads(tmp_path):
    text = dumps_net(seed_net("stick-insect"))
    kept = [
        line
        for line in text.splitlines()
        if "id: 15," not in line and "from: 15," not in line and "to: 15," not in line
    ]
    path = tmp_path / "edited.yaml"
    path.write_text("\n".join(kept) + "\n")
    net = load_net(path)
    assert 15 not in net.ids and len(net.neurons) == 14


def test_synapse_ends_may_be_labels_or_ids():
    net = loads_net(
        "ens3-net: 1\n"
        "neurons:\n- {id: 1, role: input, label: foot}\n- {id: 2, role: output}\n"
        "synapses:\n- {from: foot, to: 2, weight: 0.5}\n- {from: 2, to: 2, weight: 1}\n"
    )
    assert net.synapse(1, 2).weight == 0.5 and net.synapse(2, 2).weight == 1.0


def error_for(tmp_path, text: str) -> InputError:
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        load_net(path)
    return info.value


HEADER = "ens3-net: 1\nneurons:\n- {id: 1, role: input}\n- {id: 2, role: output}\n"


@pytest.mark.parametrize(
    "text, line, needle",
    [
        ("ens3-net: 1\nneurons: [\n- {id: 1}\n", 3, "YAML syntax error"),
        (HEADER + "synapses: []\ncolour: red\n", 6, "unknown key"),
        (HEADER + "synapses:\n- {from: 2, to: 1, weight: 1.0}\n", 6, "input neuron"),
        (HEADER + "synapses:\n- {from: 2, to: 9, weight: 1.0}\n", 6, "does not exist"),
        (HEADER + "- {id: 2, role: hidden}\nsynapses: []\n", 5, "duplicate neuron id 2"),
        (HEADER + "synapses:\n- {from: 1, to: 2, weight: heavy}\n", 6, "expected a number"),
        (HEADER + "synapses:\n- {from: 1, to: 2, weigth: 1}\n", 6, "did you mean 'weight'"),
        (
            HEADER + "synapses:\n- {from: 1, to: 2, weight: 1, delay: -1}\n",
            6,
            "integer between 0 and 1000",
        ),
        (HEADER + "synapses:\n- {from: ghost, to: 2, weight: 1}\n", 6, "no neuron labelled"),
    ],
    ids=[
        "syntax",
        "unknown-key",
        "into-input",
        "missing-neuron",
        "duplicate-id",
        "non-numeric-weight",
        "misspelt-key",
        "negative-delay",
        "unknown-label",
    ],
)
def test_bad_file_gives_one_message_with_file_and_line(tmp_path, text, line, needle):
    err = error_for(tmp_path, text)
    assert needle in str(err)
    assert str(err).startswith(f"{tmp_path / 'bad.yaml'}:{line}:")


def test_check_reports_every_problem_not_just_the_first(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(
        HEADER + "synapses:\n- {from: 2, to: 1, weight: 1.0}\n- {from: 1, to: 8, weight: x}\n"
    )
    problems = check_net_file(path)
    assert len(problems) == 3
    assert {p.line for p in problems} == {6, 7}


def test_missing_file_and_wrong_version(tmp_path):
    assert "not found" in str(check_net_file(tmp_path / "nope.yaml")[0])
    err = error_for(tmp_path, HEADER.replace("ens3-net: 1", "ens3-net: 7"))
    assert "version" in str(err) and ":1:" in str(err)
