"""The net commands as a user runs them: output, JSON shape, exit codes, no tracebacks."""

from __future__ import annotations

import json


def test_seeds_lists_every_seed_with_a_description(cli):
    result = cli("seeds")
    assert result.returncode == 0
    for name in ("empty", "oscillator", "stick-insect", "hysteresis-pair"):
        assert name in result.stdout


def test_net_show_prints_neurons_and_synapses(cli):
    result = cli("net", "show", "seed:oscillator")
    assert result.returncode == 0
    assert "osc-8" in result.stdout and "1.4000" in result.stdout


def test_net_run_json_traces_every_neuron(cli):
    result = cli(
        "net",
        "run",
        "seed:hysteresis-pair",
        "--steps",
        "5",
        "--input",
        "I1=1",
        "--param",
        "c=-3.5",
        "--json",
    )
    assert result.returncode == 0
    data = json.loads(result.stdout)
    assert data["steps"] == 5 and set(data["trace"]) == {"I1", "I2", "O1", "O2"}
    assert data["trace"]["I1"] == [1.0] * 5
    assert data["trace"]["O1"][-1] > 0.9 and data["trace"]["O2"][-1] < -0.9


def test_net_check_reports_problems_with_exit_2(cli, tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        "ens3-net: 1\nneurons:\n- {id: 1, role: input}\nsynapses:\n- {from: 1, to: 1, weight: 1}\n"
    )
    result = cli("net", "check", str(bad))
    assert result.returncode == 2
    assert f"{bad}:5:" in result.stderr and "Traceback" not in result.stderr
    ok = cli("net", "check", "seed:stick-insect")
    assert ok.returncode == 0 and "8 hidden neurons" in ok.stdout


def test_user_errors_are_one_line_without_traceback(cli, tmp_path):
    for args in (
        ["net", "show", str(tmp_path / "missing.yaml")],
        ["net", "run", "seed:nosuch"],
        ["net", "run", "seed:oscillator", "--input", "ghost=1"],
    ):
        result = cli(*args)
        assert result.returncode == 2, args
        assert "Traceback" not in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1


def test_a_seed_name_given_as_a_file_suggests_the_seed(cli):
    result = cli("net", "show", "stick-insect")
    assert result.returncode == 2
    assert "did you mean the seed net seed:stick-insect?" in result.stderr


def test_an_output_path_that_cannot_be_written_is_one_line(cli, tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("not a folder")
    out = blocker / "net.yaml"
    result = cli("net", "save", "seed:oscillator", "--out", str(out))
    assert result.returncode == 2
    assert str(out.parent) in result.stderr or str(out) in result.stderr
    assert "Traceback" not in result.stderr
    assert len(result.stderr.strip().splitlines()) == 1


def test_net_save_writes_a_loadable_file(cli, tmp_path):
    out = tmp_path / "pair.yaml"
    assert (
        cli("net", "save", "seed:hysteresis-pair", "--param", "b=2", "--out", str(out)).returncode
        == 0
    )
    shown = cli("net", "show", str(out))
    assert shown.returncode == 0 and "2.0000" in shown.stdout
