"""The NetEvaluator: nets judged on identical trials, statistics per scenario."""

from __future__ import annotations

import csv
from pathlib import Path

import pytest

from evo.netevaluator import evaluate_nets
from nets import InputError, seed_net

HIND = Path(__file__).resolve().parents[1] / "configs" / "nets" / "hind.yaml"


def nets():
    return {"stick": seed_net("stick-insect"), "osc": seed_net("oscillator")}


def test_every_net_runs_every_scenario_repeats_times():
    evaluation = evaluate_nets(nets(), "none", repeats=4, steps=80)
    assert len(evaluation.scores) == 2 * 3
    assert all(s.repeats == 4 and s.failed == 0 for s in evaluation.scores)
    for score in evaluation.scores:
        assert score.fitness_min <= score.fitness_mean <= score.fitness_max
    assert evaluation.generalisation["stick"] == pytest.approx(
        sum(s.fitness_mean for s in evaluation.scores if s.net == "stick")
    )


def test_all_nets_meet_the_same_noise_and_terrain():
    net = seed_net("stick-insect")
    evaluation = evaluate_nets({"a": net, "b": net}, "none", repeats=3, steps=80)
    by_net = {s.net: s for s in evaluation.scores if s.scenario == "flat"}
    assert by_net["a"].fitness_mean == by_net["b"].fitness_mean
    assert by_net["a"].fitness_sd > 0  # the repeats themselves differ: fresh noise each


def test_results_do_not_depend_on_worker_count():
    one = evaluate_nets(nets(), "none", repeats=3, steps=60, jobs=1)
    two = evaluate_nets(nets(), "none", repeats=3, steps=60, jobs=2)
    assert one == two


def test_bad_inputs_are_input_errors():
    with pytest.raises(InputError, match="unknown scenario"):
        evaluate_nets(nets(), "none", scenarios=["flatt"], repeats=1)
    with pytest.raises(InputError, match="needs 4 and 3"):
        evaluate_nets({"pair": seed_net("hysteresis-pair")}, "none", repeats=1)


def test_cli_prints_the_table_and_writes_csv(cli, tmp_path):
    out = tmp_path / "table.csv"
    result = cli(
        "evaluate",
        "seed:stick-insect",
        "seed:empty",
        "--world",
        "none",
        "--repeats",
        "2",
        "--steps",
        "50",
        "--scenarios",
        "flat",
        "--out",
        str(out),
        "--no-progress",
    )
    assert result.returncode == 0, result.stderr
    assert "generalisation score" in result.stdout
    rows = list(csv.DictReader(out.open()))
    assert [r["net"] for r in rows] == ["seed:stick-insect", "seed:empty"]
    assert cli("evaluate", "seed:empty", "--world", "moon").returncode == 2


def test_cli_fitness_weights_and_world_options_change_the_scores(cli, tmp_path):
    def fitness(*extra: str) -> float:
        out = tmp_path / "t.csv"
        args = ["evaluate", str(HIND), "--world", "rail:hind", "--repeats", "1"]
        args += ["--steps", "60", "--scenarios", "flat", "--out", str(out), "--no-progress"]
        result = cli(*args, *extra)
        assert result.returncode == 0, result.stderr
        return float(next(csv.DictReader(out.open()))["fitness_mean"])

    distance = fitness()
    carried_low = fitness(
        "--fitness", "carried_distance=1", "--world-option", "rail_clearance=-0.04"
    )
    assert distance > 0.1
    # on the low stop the body rests well below standing height: little is carried
    assert carried_low < 0.5 * distance
    bad = cli("evaluate", "seed:empty", "--world", "rail:hind", "--fitness", "carried_distance")
    assert bad.returncode == 2 and "--fitness expects key=value" in bad.stderr
    unknown = cli(
        "evaluate", "seed:empty", "--world", "rail:hind", "--fitness", "forward_distanse=1"
    )
    assert unknown.returncode == 2
    # refused before any trial: the one line is the error, no progress bar came first
    assert unknown.stderr.strip().splitlines() == [
        next(line for line in unknown.stderr.splitlines() if "unknown fitness term" in line)
    ]
    assert "did you mean 'forward_distance'?" in unknown.stderr
