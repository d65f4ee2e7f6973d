"""A catalogue of inputs that cannot be meant: each is one clear line, exit status 2, and
nothing written."""

from __future__ import annotations

import pytest

from evo.cli import main

BASE = "world: none\nscenarios: [flat]\nsteps: 20\ngenerations: 1\npopulation: {size: 4}\n"

CONFIG_CASES = [
    ("noise: .nan\n", "noise: expected a finite number"),
    ("noise: 5\n", "noise: expected a number between 0 and 1"),
    ("cost: {synapse: .nan}\n", "cost.synapse: expected a finite number"),
    ("fitness: {forward_distance: .nan}\n", "forward_distance: expected a finite number"),
    ("variation: {weight: {probability: .nan}}\n", "variation.weight.probability: expected a fin"),
    ("steps: 1e300\n", "steps: expected an integer between 1 and 100000"),
    ("warmup: 1e300\n", "warmup: expected an integer between 0 and 100000"),
    ("trials: 1e300\n", "trials: expected an integer between 1 and 1000"),
    ("population: {size: 1e300}\n", "population.size: expected an integer between 1 and 10000"),
    ("population: {pressure: .inf}\n", "population.pressure: expected a finite number"),
    ("variation: {insert_neuron: {max_hidden: 1e9}}\n", "max_hidden: expected an integer between"),
    ("trial_timeout: 0\n", "trial_timeout: expected an integer between 1 and 86400"),
    ("trial_timeout: .nan\n", "trial_timeout: expected a finite integer, got nan"),
    ("seeds: [{net: seed:empty, frozen: true}]\n", "seeds: every seed is frozen"),
]


def config_with(line: str) -> str:
    """BASE with ``line``'s top-level key replacing BASE's own (if it has one)."""
    key = line.split(":")[0]
    kept = [row for row in BASE.splitlines(keepends=True) if not row.startswith(f"{key}:")]
    return "".join(kept) + line


@pytest.mark.parametrize(("line", "message"), CONFIG_CASES)
def test_a_config_value_that_cannot_be_meant_is_one_line_and_exit_2(
    tmp_path, capsys, line, message
):
    config = tmp_path / "bad.yaml"
    config.write_text(config_with(line))
    out = tmp_path / "run"
    assert main(["evolve", str(config), "--out", str(out), "--jobs", "1"]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
    assert str(config) in error
    assert not out.exists()


def test_yaml_1_1_exponent_without_a_dot_is_read_as_a_number(tmp_path, capsys):
    config = tmp_path / "ok.yaml"
    config.write_text(config_with("steps: 2e1\n"))
    assert main(["evolve", str(config), "--out", str(tmp_path / "run"), "--no-progress"]) == 0
    from evo.store import RunStore

    _, state = RunStore.open(tmp_path / "run")
    assert state.config.steps == 20


CONTROL_CASES = [
    (b"population: {pressure: .inf}\n", "population.pressure: expected a finite number"),
    (b"population: {size: 1e300}\n", "population.size: expected an integer between"),
    (b"noise: .nan\n", "noise: expected a finite number"),
    (b"\xff\xfe\x00garbage\n", "not UTF-8 text"),
    (b"steps: [\n", "control.yaml"),
]


@pytest.mark.parametrize(("content", "message"), CONTROL_CASES)
def test_a_bad_control_yaml_edit_is_logged_never_applied_never_fatal(tmp_path, content, message):
    from evo.api import evolve, resume

    config = tmp_path / "run.yaml"
    config.write_text(BASE.replace("generations: 1", "generations: 2"))
    out = tmp_path / "run"
    evolve(config, out)
    (out / "control.yaml").write_bytes(content)
    state = resume(out, generations=4)  # every later generation reads the bad file
    assert state.generation == 3 and state.config.noise == 0.02
    assert state.config.population.size == 4
    events = (out / "events.log").read_text()
    ignored = [line for line in events.splitlines() if "control.yaml ignored" in line]
    assert len(ignored) == 1 and message in ignored[0], events


NET = "ens3-net: 1\nneurons:\n- {id: 1, role: input}\n- {id: 2, role: output}\n"
NET_CASES = [
    (NET.replace("role: input}", "role: input, label: [a, b]}"), "label: expected text"),
    (NET.replace("{id: 2,", "{id: [2],"), "id: expected an integer"),
    (NET.replace("role: input}", "role: input, transfer: {x: 1}}"), "transfer: expected text"),
    (
        NET + "synapses:\n- {from: 1, to: 2, weight: 1, delay: 1000000000}\n",
        "delay: expected an integer between 0 and 1000",
    ),
    (NET + "meta:\n  a: &a [x, x]\n  b: [*a, *a]\n", "YAML alias *a not allowed"),
]


@pytest.mark.parametrize(("text", "message"), NET_CASES)
def test_a_net_file_that_cannot_be_meant_is_reported_with_its_line(tmp_path, capsys, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    assert main(["net", "check", str(path)]) == 2
    error = capsys.readouterr().err
    assert message in error and f"{path}:" in error, error


SCENARIO = "name: bad\nfeatures:\n  - type: {kind}\n    {line}\n"
SCENARIO_CASES = [
    ("rough", "cell: 0", "cell: expected a value between 0.002 and 1"),
    ("rough", "cell: 0.002", "cells, more than 100000"),
    ("obstacles", "count: 100000000", "count: expected a value between 0 and 1000"),
    ("block", "width: -1", "width: expected a value between 0.001 and 100"),
    ("obstacles", "height: {uniform: [-1, 0.01]}", "height: expected a value between 0 and 1"),
]


@pytest.mark.parametrize(("kind", "line", "message"), SCENARIO_CASES)
def test_a_scenario_that_cannot_be_built_is_one_line_and_exit_2(
    tmp_path, capsys, kind, line, message
):
    path = tmp_path / "bad.yaml"
    path.write_text(SCENARIO.format(kind=kind, line=line))
    assert main(["scenarios", "show", str(path)]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error


CLI_CASES = [
    (["replay", "seed:stick-insect", "--world", "rail:hind", "--noise", "-1"], "--noise"),
    (["replay", "seed:stick-insect", "--world", "rail:hind", "--noise", "nan"], "--noise"),
    (["replay", "seed:stick-insect", "--world", "rail:hind", "--seed", "-1"], "--seed"),
    (["evaluate", "seed:stick-insect", "--world", "rail:hind", "--steps", "0"], "--steps"),
    (["evaluate", "seed:stick-insect", "--world", "rail:hind", "--steps", "-5"], "--steps"),
    (["replay", "seed:stick-insect"], "records no world"),
    (
        [
            "evaluate",
            "seed:stick-insect",
            "--world",
            "rail:hind",
            "--backend",
            "ray",
            "--jobs",
            "2",
            "--steps",
            "5",
            "--repeats",
            "1",
        ],
        "needs the ray package",
    ),
]


@pytest.mark.parametrize(("argv", "message"), CLI_CASES)
def test_a_command_line_option_out_of_range_is_one_line_and_exit_2(tmp_path, capsys, argv, message):
    import importlib.util

    if "ray" in argv and importlib.util.find_spec("ray") is not None:
        pytest.skip("ray is installed here")
    assert main(argv) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
