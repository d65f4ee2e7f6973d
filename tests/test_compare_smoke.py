"""Smoke tests of the peer benchmark (benchmarks/compare.py) on the fast kinematic world.

The ENS3 adapter's search policies (costs, restarts, parameter phase, islands, pruning)
have their own tests, in test_benchmark_policies.py."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

pytest.importorskip("neat")
pytest.importorskip("cma")

from analysis import stats  # noqa: E402
from benchmarks import compare  # noqa: E402
from benchmarks.peers.cma_adapter import CmaMethod, CmaSettings, FixedNet  # noqa: E402
from benchmarks.peers.common import TASKS, run_method  # noqa: E402
from benchmarks.peers.ens3_adapter import (  # noqa: E402
    Ens3Method,
    Ens3Settings,
    direct_seed,
    seed_nets,
)
from benchmarks.peers.neat_adapter import (  # noqa: E402
    NeatMethod,
    NeatSettings,
    config_text,
    genome_to_net,
    load_neat_config,
)
from evo.evaluate import Evaluator, TrialJob, run_job  # noqa: E402
from nets import compile_net  # noqa: E402

TASK = TASKS["none"]
BUDGET = 61
"""Not a multiple of the task's 2 trials per net: the last trial must stay unused."""


SHIPPED_VARIANTS = [
    compare.make_method(name, argparse.Namespace(), None) for name in compare.ENS3_VARIANTS
]
"""The ENS3 variants of the table, with exactly the settings compare.py gives them."""
ENS3_VARIANTS = [
    *SHIPPED_VARIANTS,
    Ens3Method(Ens3Settings(reevaluate="never"), name="ens3-never"),
    Ens3Method(Ens3Settings(reevaluate="average", seed_net="direct"), name="ens3-average-direct"),
    Ens3Method(Ens3Settings(reevaluate="elite", prune_share=0.2), name="ens3-elite-prune"),
    Ens3Method(Ens3Settings(cost_synapse=0.01, cost_start=0.5), name="ens3-late-cost"),
    Ens3Method(Ens3Settings(cost_neuron=0.02, cost_plateau=2), name="ens3-plateau-cost"),
    Ens3Method(
        Ens3Settings(cost_synapse=0.01, cost_relative=True, cost_start=0.5),
        name="ens3-late-relative-cost",
    ),
    Ens3Method(
        Ens3Settings(cost_synapse=0.01, cost_relative=True, cost_ramp=True, parameter_phase=0.3),
        name="ens3-ramped-relative-cost",
    ),
    Ens3Method(
        Ens3Settings(prune_share=0.2, parameter_phase=0.4, parameter_sigma=0.3),
        name="ens3-parameter-phase-prune",
    ),
    Ens3Method(
        Ens3Settings(islands=2, parameter_phase=0.4, merge_islands=True),
        name="ens3-islands-merged-for-the-phase",
    ),
    Ens3Method(
        Ens3Settings(
            islands=3,
            migration_interval=2,
            restart_after=3,
            prune_share=0.1,
            initial_population_size=30,
        ),
        name="ens3-islands-restart-prune",
    ),
    Ens3Method(
        Ens3Settings(islands=2, parameter_phase=0.4, parameter_optimizer="cma", prune_share=0.1),
        name="ens3-islands-cma-phase-prune",
    ),
    Ens3Method(
        Ens3Settings(
            parameter_phase=0.3,
            parameter_optimizer="cma",
            prune_share=0.2,
            prune_before_tuning=True,
        ),
        name="ens3-grow-prune-tune",
    ),
]


@pytest.mark.parametrize(
    "method", [Ens3Method(), *ENS3_VARIANTS, NeatMethod(), CmaMethod()], ids=str
)
def test_adapter_respects_budget_and_scores_every_net_it_reports(method) -> None:
    with Evaluator(1) as evaluator:
        result = run_method(method, TASK, budget=BUDGET, seed=3, evaluator=evaluator)
    assert result.trials_used <= BUDGET
    assert result.trials_used == BUDGET - BUDGET % TASK.trials_per_net
    assert len(result.evaluations) * TASK.trials_per_net == result.trials_used
    assert [e.trials_used for e in result.evaluations] == list(
        range(TASK.trials_per_net, result.trials_used + 1, TASK.trials_per_net)
    )
    assert all(math.isfinite(e.fitness) for e in result.evaluations)
    if getattr(getattr(method, "options", None), "prune_share", 0) > 0:
        # a pruning run reports its pruned net, which may score below the best seen
        assert any(
            (e.fitness, e.hidden, e.synapses)
            == (result.best_fitness, result.hidden, result.synapses)
            for e in result.evaluations
        )
    else:
        assert result.best_fitness == max(e.fitness for e in result.evaluations)
    assert math.isfinite(result.retest_fitness)


@pytest.mark.parametrize("method", [Ens3Method(), NeatMethod(), CmaMethod()], ids=str)
def test_adapter_best_net_fits_the_rail_interface_and_runs(method) -> None:
    from benchmarks.peers.common import Budget, Scorer

    with Evaluator(1) as evaluator:
        scorer = Scorer(task=TASK, evaluator=evaluator, budget=Budget(40), run_seed=5)
        method.run(TASK, scorer, np.random.SeedSequence(5))
    net = scorer.recorder.best_net
    assert net is not None
    assert len(net.inputs) == 4 and len(net.outputs) == 3
    motors = compile_net(net).step(np.zeros(4))
    assert np.shape(motors) == (3,)
    report = run_job(TrialJob(0, "none", net, "flat", 0, 30, 5, 0.02, 1))
    assert report.error is None


def test_neat_genome_converts_to_a_net_with_the_same_outputs() -> None:
    import random

    import neat

    config = load_neat_config(config_text(NeatSettings(node_add_prob=0.6), 4, 3, 1))
    state = random.getstate()
    try:
        population = neat.Population(config, seed=7)  # sets up the innovation tracker
        genome = next(iter(population.population.values()))
        for _ in range(25):  # grow hidden nodes and recurrent links
            genome.mutate(config.genome_config)
    finally:
        random.setstate(state)
    net = genome_to_net(genome, config, "rail:hind")
    assert net.size[0] > 0
    reference = neat.nn.RecurrentNetwork.create(genome, config)
    controller = compile_net(net)
    controller.reset()
    rng = np.random.default_rng(0)
    for _ in range(30):
        sensors = rng.uniform(-1, 1, 4)
        expected = reference.activate(list(sensors))
        np.testing.assert_allclose(controller.step(sensors), expected, atol=1e-12)


def test_cma_vector_fills_every_weight_and_bias_of_the_fixed_net() -> None:
    layout = FixedNet.for_world("rail:hind", hidden=2)
    # 4 inputs + 3 outputs + 2 hidden project to the 5 non-input neurons, plus 5 biases
    assert layout.dimension == 9 * 5 + 5
    vector = np.arange(1, layout.dimension + 1, dtype=float)
    net = layout.net(vector)
    assert sorted(s.weight for s in net.synapses) + sorted(
        n.bias for n in net.neurons if n.role != "input"
    ) == list(vector)
    assert CmaMethod(CmaSettings(hidden=1)).settings(TASK)["parameters"] == 8 * 4 + 4


def test_compare_without_peers_says_what_to_install_and_exits_2(monkeypatch, capsys) -> None:
    monkeypatch.setattr(compare, "missing_peers", lambda: ["cma"])
    assert compare.main(["--budget", "10", "--tasks", "none"]) == 2
    assert "pip install -e '.[compare]'" in capsys.readouterr().err


def test_compare_writes_table_plot_and_curves(tmp_path) -> None:
    argv = ["--budget", "20", "--seeds", "1", "--tasks", "none", "--out", str(tmp_path)]
    assert compare.main(argv) == 0
    table = (tmp_path / "compare.md").read_text(encoding="utf-8")
    assert "python benchmarks/compare.py --budget 20" in table
    for method in ("ens3", "neat", "cma"):
        assert f"| {method} | 1 |" in table
    assert (tmp_path / "compare.png").stat().st_size > 0
    runs = compare.load_results(tmp_path / "compare.json")
    assert {r.method for r in runs} == {"ens3", "neat", "cma"}


def test_verdict_fails_the_goal_when_ens3_fits_better_but_its_net_is_larger() -> None:
    def row(method: str, best: float, hidden: int, synapses: int) -> dict:
        return {
            "method": method,
            "best": (best, best, best),
            "retest": (best, best, best),
            "hidden": (float(hidden), 0.0, 0.0),
            "synapses": (float(synapses), 0.0, 0.0),
            "best_values": [best],
            "size_values": [float(hidden + synapses)],
        }

    rows = [row("ens3", 2.0, 2, 30), row("neat", 1.5, 0, 13), row("cma", 1.8, 2, 45)]
    text = compare.verdict(rows)
    assert "goal NOT met" in text
    assert "best peer (cma)" in text and "-> met" in text and "-> NOT met" in text
    rows[0] = row("ens3", 2.0, 1, 10)
    assert "goal met" in compare.verdict(rows)
    assert "hybrid" not in compare.verdict(rows)
    rows[0] = row("ens3-grow-prune-tune", 2.0, 1, 10)
    assert "(a hybrid: CMA-ES tunes" in compare.verdict(rows, "ens3-grow-prune-tune")


def test_direct_seed_wires_every_input_to_every_output_from_the_run_seed() -> None:
    net = direct_seed("rail:hind", 1.5, seed=4)
    assert {(s.source, s.target) for s in net.synapses} == {
        (i.id, o.id) for i in net.inputs for o in net.outputs
    }
    assert net == direct_seed("rail:hind", 1.5, seed=4) != direct_seed("rail:hind", 1.5, seed=5)
    nets = seed_nets(TASK, Ens3Settings(seed_net="direct", population_size=6), seed=4)
    assert len({n.synapses for n in nets}) == 6  # one start net per individual, all different
    (empty,) = seed_nets(TASK, Ens3Settings(), seed=4)
    assert not empty.synapses and len(empty.inputs) == 4


def test_resume_reuses_runs_whose_settings_match_and_reruns_changed_ones(
    tmp_path, monkeypatch, capsys
) -> None:
    argv = ["--budget", "20", "--seeds", "1", "--tasks", "none", "--methods", "ens3-phase"]
    argv += ["--out", str(tmp_path), "--resume"]
    assert compare.main(argv) == 0
    first = compare.load_results(tmp_path / "compare.json")
    capsys.readouterr()
    assert compare.main(argv) == 0  # same settings: nothing runs again
    assert compare.load_results(tmp_path / "compare.json") == first
    assert "running it again" not in capsys.readouterr().out
    changed = {**compare.ENS3_PHASE, "parameter_sigma": 0.5}
    monkeypatch.setitem(compare.ENS3_SETTINGS, "ens3-phase", changed)
    assert compare.main(argv) == 0
    out = capsys.readouterr().out
    assert "none ens3-phase seed 1: settings changed" in out
    assert "parameter_sigma: 0.3 -> 0.5" in out
    (rerun,) = compare.load_results(tmp_path / "compare.json")
    assert rerun.settings["parameter_sigma"] == 0.5


def test_a_setting_added_since_a_run_counts_only_when_it_leaves_its_default() -> None:
    stored = {"sigma": 0.3}
    defaults = {"sigma": 0.7, "relative": False}
    assert compare.settings_change(stored, {"sigma": 0.3, "relative": False}, defaults) is None
    change = compare.settings_change(stored, {"sigma": 0.3, "relative": True}, defaults)
    assert change == "relative: True (new)"


def test_tune_names_a_bad_setting_and_what_it_expected() -> None:
    from benchmarks import tune

    with pytest.raises(SystemExit, match="islands='two': expected an integer"):
        tune.parse_settings(["islands=two"])
    with pytest.raises(SystemExit, match="tune: parameter_optimizer 'cma' needs parameter_phase"):
        tune.parse_settings(["parameter_optimizer=cma"])
    assert tune.parse_settings(["islands=2", "merge_islands=yes"]) == {
        "islands": 2,
        "merge_islands": True,
    }


def test_a12_is_the_chance_that_one_seed_beats_the_other() -> None:
    assert stats.a12([1.0, 2.0], [1.0, 2.0]) == 0.5
    assert stats.a12([3.0, 4.0], [1.0, 2.0]) == 1.0
    assert stats.a12([1.0, 3.0], [2.0]) == 0.5
    assert stats.a12([0.0], [1.0]) == 0.0


def test_bootstrap_tells_separated_seeds_apart_and_not_overlapping_ones() -> None:
    rng = np.random.default_rng(3)
    low, high = list(rng.normal(1.0, 0.1, 15)), list(rng.normal(1.5, 0.1, 15))
    apart = stats.compare_medians(high, low)
    assert apart.clear and apart.low > 0.3 and apart.a12 > 0.95
    assert apart.low <= apart.difference <= apart.high
    same = stats.compare_medians(low, list(rng.normal(1.0, 0.1, 15)))
    assert not same.clear and same.low < 0 < same.high
    assert stats.compare_medians(high, low) == apart  # a fixed bootstrap seed


def test_verdict_calls_a_met_by_a_hair_a_tie_within_seed_noise() -> None:
    def row(method: str, values: list[float], size: float) -> dict:
        return {
            "method": method,
            "best": (float(np.median(values)), 0.0, 0.0),
            "retest": (float(np.median(values)), 0.0, 0.0),
            "hidden": (0.0, 0.0, 0.0),
            "synapses": (size, 0.0, 0.0),
            "best_values": values,
            "size_values": [size] * len(values),
        }

    spread = [0.6, 0.9, 1.0, 1.1, 1.2, 1.3, 1.5]
    rows = [row("ens3", [v + 0.01 for v in spread], 10.0), row("cma", spread, 40.0)]
    text = compare.verdict(rows + [row("neat", [0.5] * 7, 13.0)])
    assert "-> met, difference +0.010" in text and "within seed noise" in text
    assert "size 10.0 neurons+synapses vs NEAT 13.0 -> met, difference -3.0" in text
    rows[0] = row("ens3", [v + 1.0 for v in spread], 10.0)
    assert "+1.000" in compare.verdict(rows) and ": clear" in compare.verdict(rows)
