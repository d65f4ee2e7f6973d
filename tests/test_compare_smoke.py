"""Smoke tests of the peer benchmark (benchmarks/compare.py) on the fast kinematic world."""

from __future__ import annotations

import argparse
import math
import sys
from dataclasses import replace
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
    BudgetedEvolution,
    Ens3Method,
    Ens3Settings,
    direct_seed,
    run_config,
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


def test_costs_act_on_selection_only_and_late_costs_let_nets_grow_first() -> None:
    """Generation 0 is recorded alike with and without costs (the recorded fitness has
    none); huge costs from the start keep nets smaller than costs switched on late."""
    runs = {}
    for name, settings in {
        "free": Ens3Settings(),
        "costly": Ens3Settings(cost_synapse=5.0),
        "late": Ens3Settings(cost_synapse=5.0, cost_start=0.6),
    }.items():
        with Evaluator(1) as evaluator:
            runs[name] = run_method(
                Ens3Method(settings), TASK, budget=120, seed=2, evaluator=evaluator
            ).evaluations
    first = Ens3Settings().population_size
    assert runs["free"][:first] == runs["costly"][:first] == runs["late"][:first]
    assert any(e.synapses for e in runs["costly"][:first])
    early = slice(first, 30)  # after the first selection, before the late costs start

    def grown(evaluations):
        return sum(e.synapses for e in evaluations)

    assert grown(runs["costly"][early]) < grown(runs["late"][early])
    assert runs["late"][early] == runs["free"][early]


def test_ens3_prune_reports_the_pruned_net_with_its_own_fitness() -> None:
    """compare.py's ens3-prune: evolution stops where the pruning reserve begins (at most
    prune_share of the budget), every pruning candidate is charged and recorded, and the
    run reports the pruned net with the fitness it scored (within the tolerance of the
    unpruned best's)."""
    method = compare.make_method("ens3-prune", None, None)  # type: ignore[arg-type]
    assert method.options.prune_share == compare.ENS3_PRUNE["prune_share"] > 0
    settings = replace(method.options, prune_share=0.4)
    budget = 121
    with Evaluator(1) as evaluator:
        result = run_method(
            Ens3Method(settings, name="ens3-prune"),
            TASK,
            budget=budget,
            seed=3,
            evaluator=evaluator,
        )
        plain = run_method(
            Ens3Method(replace(settings, prune_share=0.0), name="ens3-prune"),
            TASK,
            budget=budget,
            seed=3,
            evaluator=evaluator,
        )
    per_net = TASK.trials_per_net
    assert result.trials_used <= budget
    assert [e.trials_used for e in result.evaluations] == list(
        range(per_net, result.trials_used + 1, per_net)
    )
    evolved = (budget - 48) // per_net  # the reserve is at most 0.4 x 121 = 48 trials
    assert result.evaluations[:evolved] == plain.evaluations[:evolved]
    pairs = zip(result.evaluations, plain.evaluations, strict=False)
    split = next(k for k, (a, b) in enumerate(pairs) if a != b)  # where pruning starts
    unpruned = max(e.fitness for e in result.evaluations[:split])
    assert result.best_fitness >= unpruned - settings.prune_tolerance * abs(unpruned)
    assert any(
        (e.fitness, e.hidden, e.synapses) == (result.best_fitness, result.hidden, result.synapses)
        for e in result.evaluations
    )
    best = max(result.evaluations[:split], key=lambda e: e.fitness)
    assert result.hidden + result.synapses < best.hidden + best.synapses
    assert result.best_so_far([budget])[0] == result.best_fitness


def test_restart_replaces_a_stalled_population_and_keeps_the_best_seen() -> None:
    """restart_after: the run is the plain one until the first restart, which evaluates
    the seed net (the empty net) afresh; the result is the best net seen over all."""
    runs = {}
    for after in (0, 1):
        with Evaluator(1) as evaluator:
            runs[after] = run_method(
                Ens3Method(Ens3Settings(restart_after=after)),
                TASK,
                budget=200,
                seed=3,
                evaluator=evaluator,
            )
    plain, restarted = runs[0].evaluations, runs[1].evaluations
    first = Ens3Settings().population_size
    assert plain[:first] == restarted[:first]
    assert plain != restarted
    fresh = [k for k, e in enumerate(restarted) if k >= first and e.synapses == 0]
    assert fresh, "a restart evaluates the empty seed net again"
    assert plain[: fresh[0]] == restarted[: fresh[0]]
    assert runs[1].best_fitness == max(e.fitness for e in restarted)
    assert runs[1].trials_used == 200


def test_parameter_phase_changes_weights_only_after_its_start() -> None:
    """parameter_phase: the run is the plain one until the switch to the parameters-only
    mode; after it no net of a new size appears (weights and biases vary only), and the
    budget is used exactly."""
    budget, phase = 200, 0.5
    runs = {}
    for share in (0.0, phase):
        with Evaluator(1) as evaluator:
            runs[share] = run_method(
                Ens3Method(Ens3Settings(parameter_phase=share, parameter_sigma=0.3)),
                TASK,
                budget=budget,
                seed=3,
                evaluator=evaluator,
            )
    per_net = TASK.trials_per_net
    start = int((1 - phase) * budget) // per_net  # nets evaluated before the switch
    after = start + Ens3Settings().population_size  # a generation later: surely switched
    plain, tuned = runs[0.0].evaluations, runs[phase].evaluations
    assert plain[:start] == tuned[:start]
    sizes = {(e.hidden, e.synapses) for e in tuned[:after]}
    assert {(e.hidden, e.synapses) for e in tuned[after:]} <= sizes
    assert {(e.hidden, e.synapses) for e in plain[after:]} - sizes, "the plain run grows on"
    assert runs[phase].trials_used == budget == len(tuned) * per_net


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


def test_ramped_costs_rise_from_zero_to_full_over_the_structural_search(monkeypatch) -> None:
    seen = []
    original = BudgetedEvolution.step

    def step(self, generation):  # noqa: ANN001, ANN202
        original(self, generation)
        seen.append((self.state.config.cost.synapse, self.parameters_only))

    monkeypatch.setattr(BudgetedEvolution, "step", step)
    settings = Ens3Settings(cost_synapse=0.01, cost_ramp=True, parameter_phase=0.3)
    with Evaluator(1) as evaluator:
        run_method(Ens3Method(settings), TASK, budget=200, seed=1, evaluator=evaluator)
    costs = [cost for cost, _ in seen]
    assert costs[0] == 0.0 and costs == sorted(costs)
    assert 0.0 < costs[len(costs) // 3] < 0.01
    assert costs[-1] == pytest.approx(0.01)
    assert seen[-1][1], "the run ended in the parameter phase, at full costs"


def test_a_larger_generation_zero_samples_more_start_nets_then_shrinks() -> None:
    """initial_population_size: generation 0 evaluates that many nets, later generations
    aim at population_size again."""
    settings = Ens3Settings(initial_population_size=30, reevaluate="never")
    config = run_config(TASK, settings, seed=3)
    assert config.at(0).population.size == 30 and config.at(1).population.size == 20
    with Evaluator(1) as evaluator:
        wide = run_method(Ens3Method(settings), TASK, budget=120, seed=3, evaluator=evaluator)
        plain = run_method(
            Ens3Method(Ens3Settings(reevaluate="never")),
            TASK,
            budget=120,
            seed=3,
            evaluator=evaluator,
        )
    # generation 0 is the seed net and its varied copies: the plain run's 20 are the
    # wide run's first 20, and the wide run's next 10 are more of the same kind of copies
    assert wide.evaluations[:20] == plain.evaluations[:20]
    assert wide.evaluations[20:30] != plain.evaluations[20:30]
    assert wide.trials_used == plain.trials_used == 120


def test_islands_merge_into_one_population_when_the_parameter_phase_begins(monkeypatch) -> None:
    """merge_islands: both islands live until the parameter phase; from its first
    generation on there is one population, and the budget is still used exactly."""
    seen = []
    original = BudgetedEvolution.step

    def step(self, generation):  # noqa: ANN001, ANN202
        original(self, generation)
        islands = {ind.island for ind in self.state.population}
        seen.append((self.parameters_only, self.state.config.population.islands, islands))

    monkeypatch.setattr(BudgetedEvolution, "step", step)
    settings = Ens3Settings(islands=2, parameter_phase=0.5, merge_islands=True)
    with Evaluator(1) as evaluator:
        result = run_method(Ens3Method(settings), TASK, budget=200, seed=1, evaluator=evaluator)
    before = [s for s in seen if not s[0]]
    after = [s for s in seen if s[0]]
    assert before and after
    assert all(count == 2 and islands == {0, 1} for _, count, islands in before)
    assert all(count == 1 and islands == {0} for _, count, islands in after)
    assert result.trials_used == 200


def test_cma_phase_tunes_the_recorded_best_net_with_its_structure_fixed(monkeypatch) -> None:
    """parameter_optimizer 'cma': from the switch on, every net is the recorded best net
    of that moment with other weights and biases (same neurons, same synapses), the
    first samples lie around that net's own values, and the budget is used exactly."""
    starts, samples = [], []
    original_start, original_step = BudgetedEvolution.start_cma, BudgetedEvolution.cma_step

    def start_cma(self, net, parent):  # noqa: ANN001, ANN202
        assert net is self.best.individual.net, "without prune_before_tuning: the recorded best"
        starts.append(net)
        return original_start(self, net, parent)

    def cma_step(self, generation):  # noqa: ANN001, ANN202
        original_step(self, generation)
        samples.append([ind.net for ind in self.state.population])

    monkeypatch.setattr(BudgetedEvolution, "start_cma", start_cma)
    monkeypatch.setattr(BudgetedEvolution, "cma_step", cma_step)
    settings = Ens3Settings(parameter_phase=0.5, parameter_optimizer="cma", parameter_sigma=0.1)
    with Evaluator(1) as evaluator:
        result = run_method(Ens3Method(settings), TASK, budget=200, seed=2, evaluator=evaluator)
    assert len(starts) == 1 and len(samples) >= 2
    (tuned,) = starts

    def shape(net):  # noqa: ANN001, ANN202
        return (
            [(n.id, n.role) for n in net.neurons],
            [(s.source, s.target) for s in net.synapses],
        )

    nets = [net for generation in samples for net in generation]
    assert all(shape(net) == shape(tuned) for net in nets)
    values = [s.weight for s in tuned.synapses]
    first = np.array([[s.weight for s in net.synapses] for net in samples[0]])
    assert not np.allclose(first, values), "the samples vary the weights"
    assert np.abs(first - values).max() < 1.0, "around the tuned net's own weights (sigma 0.1)"
    assert result.trials_used == 200
    assert result.best_fitness == max(e.fitness for e in result.evaluations)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"parameter_optimizer": "adam"}, "parameter_optimizer 'adam'.*'ens3', 'cma'"),
        ({"parameter_optimizer": "cma"}, "'cma' needs parameter_phase > 0"),
        (
            {"parameter_optimizer": "cma", "parameter_phase": 0.3, "parameter_sigma_end": 0.1},
            "parameter_sigma_end applies to parameter_optimizer 'ens3' only",
        ),
    ],
)
def test_parameter_phase_settings_that_would_do_nothing_are_refused(settings, message) -> None:
    with pytest.raises(ValueError, match=message):
        Ens3Settings(**settings)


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


def test_parameter_sigma_end_shrinks_the_steps_geometrically_over_the_phase(monkeypatch) -> None:
    """parameter_sigma_end: constant sigmas before the phase; within it the weight sigma
    falls from parameter_sigma towards the end value and the bias sigma by the same factor."""
    seen = []
    original = BudgetedEvolution.step

    def step(self, generation):  # noqa: ANN001, ANN202
        original(self, generation)
        variation = self.state.config.variation
        seen.append((self.parameters_only, variation.weight.sigma, variation.bias.sigma))

    monkeypatch.setattr(BudgetedEvolution, "step", step)
    settings = Ens3Settings(parameter_phase=0.6, parameter_sigma=0.4, parameter_sigma_end=0.05)
    with Evaluator(1) as evaluator:
        result = run_method(Ens3Method(settings), TASK, budget=300, seed=1, evaluator=evaluator)
    before = [s for s in seen if not s[0]]
    after = [s for s in seen if s[0]]
    assert before and len(after) >= 3
    assert {(w, b) for _, w, b in before} == {(settings.weight_sigma, settings.bias_sigma)}
    weights = [w for _, w, _ in after]
    assert weights[0] == pytest.approx(0.4, rel=0.15)
    assert all(later < earlier for earlier, later in zip(weights, weights[1:], strict=False))
    assert 0.05 <= weights[-1] < 0.1
    assert all(b / settings.bias_sigma == pytest.approx(w / 0.4) for _, w, b in after)
    assert result.trials_used == 300


def test_prune_before_tuning_tunes_the_pruned_net_and_reports_a_tuned_one(monkeypatch) -> None:
    """Grow, prune, tune: the best net is pruned when the structural search ends, CMA-ES
    samples only the pruned structure, and the run reports a net of that structure with
    its own recorded fitness (no pruning at the end); the budget is used exactly."""
    chosen = []
    original = BudgetedEvolution.net_to_tune

    def net_to_tune(self):  # noqa: ANN001, ANN202
        best = self.best.individual.net
        net, parent = original(self)
        chosen.append((best, net))
        return net, parent

    monkeypatch.setattr(BudgetedEvolution, "net_to_tune", net_to_tune)
    settings = Ens3Settings(
        parameter_phase=0.4,
        prune_share=0.2,
        prune_tolerance=0.2,
        parameter_optimizer="cma",
        prune_before_tuning=True,
    )
    with Evaluator(1) as evaluator:
        result = run_method(Ens3Method(settings), TASK, budget=240, seed=4, evaluator=evaluator)
    assert len(chosen) == 1
    best, pruned = chosen[0]
    assert sum(pruned.size) < sum(best.size), "a tolerance of 20 % removes something"
    assert (result.hidden, result.synapses) == pruned.size
    assert any(
        (e.fitness, e.hidden, e.synapses) == (result.best_fitness, *pruned.size)
        for e in result.evaluations
    )
    tail = result.evaluations[-5:]  # CMA-ES's last samples: the pruned structure only
    assert all((e.hidden, e.synapses) == pruned.size for e in tail)
    assert result.trials_used == 240


def test_final_prune_prunes_the_best_tuned_net_and_reports_it(monkeypatch) -> None:
    """Grow, prune, tune, prune: the last pruning starts from the net the run would
    otherwise report (the best tuned one, or the pruned one standing in for its parent),
    removes something at a tolerance of 20 % and reports that net, charged to the budget."""
    starts = []
    original = BudgetedEvolution.prune_recorded_best

    def prune_recorded_best(self, tolerance):  # noqa: ANN001, ANN202
        if self.cma is not None:  # the final pruning, after the tuning began
            individual, reference = self.best.individual, self.best.fitness
            assert individual.net is self.scorer.recorder.best_net
            assert reference == self.scorer.recorder.best_fitness
            starts.append((individual.net, reference))
        return original(self, tolerance)

    monkeypatch.setattr(BudgetedEvolution, "prune_recorded_best", prune_recorded_best)
    settings = Ens3Settings(
        parameter_phase=0.4,
        prune_share=0.1,
        parameter_optimizer="cma",
        prune_before_tuning=True,
        final_prune_share=0.2,
        final_prune_tolerance=0.2,
    )
    with Evaluator(1) as evaluator:
        result = run_method(Ens3Method(settings), TASK, budget=240, seed=4, evaluator=evaluator)
    assert len(starts) == 1
    tuned, fitness = starts[0]
    assert (result.hidden, result.synapses) != tuned.size
    assert result.hidden <= tuned.size[0] and result.synapses <= tuned.size[1]
    assert result.best_fitness >= fitness - 0.2 * abs(fitness)
    assert any(
        (e.fitness, e.hidden, e.synapses) == (result.best_fitness, result.hidden, result.synapses)
        for e in result.evaluations
    )
    assert 240 - 0.2 * 240 <= result.trials_used <= 240  # pruning may finish early


def test_final_prune_without_prune_before_tuning_is_refused() -> None:
    with pytest.raises(ValueError, match="final_prune_share needs prune_before_tuning"):
        Ens3Settings(final_prune_share=0.1, prune_share=0.1)


def test_prune_before_tuning_without_cma_or_pruning_is_refused() -> None:
    with pytest.raises(ValueError, match="prune_before_tuning needs parameter_optimizer 'cma'"):
        Ens3Settings(prune_before_tuning=True, prune_share=0.1, parameter_phase=0.3)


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
