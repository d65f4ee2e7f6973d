"""The ENS3 benchmark adapter (benchmarks/peers/ens3_adapter.py) on the engine's search
policies (evo.policies): size costs switched on late or ramped, restarts of a stalled
population, the parameter phase (ENS3 or CMA-ES), islands, and pruning, seen through the
benchmark's recorder on the fast kinematic world; and the recorder's trace of a shipped
method equal, number for number, to the one the adapter's own loop gave before the engine
owned these policies."""

from __future__ import annotations

import importlib.util
import json
import sys
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks import compare  # noqa: E402
from benchmarks.peers.common import TASKS, RunResult, run_method  # noqa: E402
from benchmarks.peers.ens3_adapter import (  # noqa: E402
    Ens3Method,
    Ens3Settings,
    run_config,
)
from evo.evaluate import Evaluator  # noqa: E402
from evo.policies import Policies  # noqa: E402
from evo.run import Evolution  # noqa: E402

DATA = Path(__file__).resolve().parent / "data"

TASK = TASKS["none"]

needs_cma = pytest.mark.skipif(
    importlib.util.find_spec("cma") is None, reason="pycma: pip install -e '.[compare]'"
)
"""For the policies that tune with CMA-ES (the rest need no peer package)."""

SAME_AS_ENGINE = pytest.mark.slow
"""The policy through the benchmark adapter: tests/test_evo_policies.py tests the same logic
in the engine in the default run, so these run with the slow tests only."""


def run_ens3(settings: Ens3Settings, budget: int, seed: int) -> RunResult:
    """One benchmark run of ENS3 with ``settings`` on the kinematic task, in this process."""
    with Evaluator(1) as evaluator:
        return run_method(Ens3Method(settings), TASK, budget=budget, seed=seed, evaluator=evaluator)


def watch_generations(
    monkeypatch: pytest.MonkeyPatch,
    note: Callable[[Evolution, int, Any], Any],
    before: Callable[[Evolution], Any] = lambda evolution: None,
) -> list[Any]:
    """The list that gets ``note(evolution, generation, before(evolution))`` after each
    generation of the next runs: what a policy did, next to what it saw when it began
    (``evolution.policies.state``: the policies' state)."""
    seen = []
    original = Evolution.step

    def step(self: Evolution, generation: int) -> None:
        start = before(self)
        original(self, generation)
        seen.append(note(self, generation, start))

    monkeypatch.setattr(Evolution, "step", step)
    return seen


def policy(evolution: Evolution) -> Any:
    """The policies' state of a run (:class:`evo.policies.PolicyState`)."""
    return evolution.policies.state


def generation_config(evolution: Evolution, generation: int) -> Any:
    """The config generation ``generation`` ran with (the policies applied)."""
    return evolution.policies.configure(evolution.state.config.at(generation))


def test_the_recorder_trace_is_the_one_of_the_adapters_own_loop_before_the_engine() -> None:
    """ens3-cost-restart-tune (late costs, restarts, grow - prune - tune with CMA-ES) on the
    kinematic task: every (trials used, fitness, size) the recorder saw and the reported
    net are what benchmarks/peers/ens3_adapter.py's BudgetedEvolution gave at commit
    9d4f5ba, bit for bit (tests/data/ens3_cost_restart_tune_trace.json)."""
    pytest.importorskip("cma")
    expected = json.loads((DATA / "ens3_cost_restart_tune_trace.json").read_text())
    method = compare.make_method(expected["method"], None, expected["population"])  # type: ignore[arg-type]
    with Evaluator(1) as evaluator:
        result = run_method(
            method,
            TASKS[expected["task"]],
            budget=expected["budget"],
            seed=expected["seed"],
            evaluator=evaluator,
        )
    trace = [[e.trials_used, e.fitness, e.hidden, e.synapses] for e in result.evaluations]
    assert trace == expected["trace"]
    assert result.best_fitness == expected["best_fitness"]
    assert [result.hidden, result.synapses] == expected["size"]
    assert result.trials_used == expected["trials_used"]


def test_the_shipped_config_is_the_benchmarks_ens3_cost_restart_tune_on_the_rail() -> None:
    """configs/rail_cost_restart_tune.yaml is the run config the benchmark builds for
    ens3-cost-restart-tune on rail:hind at 900 trials (same task, operators and policies):
    ``ens3 evolve`` with the benchmark's run seed runs the benchmark's run."""
    from evo.configfile import load_config

    config = load_config(
        Path(__file__).resolve().parents[1] / "configs/rail_cost_restart_tune.yaml"
    )
    method = compare.make_method("ens3-cost-restart-tune", None, None)  # type: ignore[arg-type]
    assert config == run_config(TASKS["rail:hind"], method.options, config.seed, budget=900)


@SAME_AS_ENGINE
def test_ramped_costs_charge_each_generation_its_share_of_the_structural_search(
    monkeypatch,
) -> None:
    """cost_ramp: each generation's selection fitness is its raw fitness less the full size
    costs times the share of the structural search done when it began (trials used over
    the trials where the parameter phase starts), capped at 1: nothing in generation 0,
    part of the costs on the way, all of them in the parameter phase."""
    settings = Ens3Settings(
        cost_neuron=0.02, cost_synapse=0.01, cost_ramp=True, parameter_phase=0.3
    )
    budget = 200
    structure_end = (1 - settings.parameter_phase) * budget
    seen = watch_generations(
        monkeypatch,
        lambda evolution, generation, used: (
            used,
            policy(evolution).parameters_only,
            evolution.state.population,
        ),
        before=lambda evolution: policy(evolution).used,
    )
    run_ens3(settings, budget=budget, seed=1)
    partly_charged = 0
    for used, parameters_only, population in seen:
        scale = min(1.0, used / structure_end)
        assert scale == 1.0 or not parameters_only
        for individual in population:
            hidden, synapses = individual.net.size
            cost = scale * (settings.cost_neuron * hidden + settings.cost_synapse * synapses)
            assert individual.fitness == pytest.approx(individual.raw_fitness - cost, abs=1e-12)
            partly_charged += 0.0 < scale < 1.0 and cost > 0.0
    assert seen[0][0] == 0, "generation 0 is charged nothing"
    assert partly_charged, "nets with synapses paid part of their costs on the way"
    assert seen[-1][1], "the run ended in the parameter phase, at full costs"


@SAME_AS_ENGINE
def test_a_restart_comes_exactly_when_the_best_since_the_last_one_has_stalled(
    monkeypatch,
) -> None:
    """restart_after=2: generation g restarts if and only if the best raw fitness since the
    last restart (or the start) has not risen over the last 2 generations and that restart
    lies more than 2 generations back (its fresh population's best counts as a rise)."""
    after = 2
    seen = watch_generations(
        monkeypatch,
        lambda evolution, generation, start: (*start, policy(evolution).restarts > start[1]),
        before=lambda evolution: (policy(evolution).since_restart, policy(evolution).restarts),
    )
    run_ens3(Ens3Settings(restart_after=after, population_size=8), budget=400, seed=3)
    bests = [best for best, _, _ in seen]
    restarted = [g for g, (_, _, restart) in enumerate(seen) if restart]
    expected, last = [], 0
    for g in range(len(bests)):
        if g - last > after and len(set(bests[g - after : g + 1])) == 1:
            expected.append(g)
            last = g
    assert len(expected) >= 3, "the run stalls again and again"
    assert restarted == expected


@SAME_AS_ENGINE
def test_restart_replaces_a_stalled_population_by_a_fresh_start_and_keeps_the_best_seen(
    monkeypatch,
) -> None:
    """restart_after: the run is the plain one until the first restart; a restart's
    population is generation 0's make-up born anew (the seed net and varied copies of it,
    new ids, nobody from before); the result is the best net seen over all restarts."""
    seen = watch_generations(
        monkeypatch,
        lambda evolution, generation, start: (
            policy(evolution).restarts > start[0],
            start[1],
            evolution.state.population,
        ),
        before=lambda evolution: (policy(evolution).restarts, evolution.state.next_id),
    )
    plain = run_ens3(Ens3Settings(), budget=200, seed=3).evaluations
    seen.clear()
    result = run_ens3(Ens3Settings(restart_after=1), budget=200, seed=3)
    restarts = [  # the last generation may be cut short by the budget
        (g, first_id, population)
        for g, (restart, first_id, population) in enumerate(seen[:-1])
        if restart
    ]
    assert restarts, "a stalled population is restarted"
    size = Ens3Settings().population_size
    for generation, first_id, population in restarts:
        assert len(population) == size
        assert all(ind.born == generation and ind.id >= first_id for ind in population)
        seed, *copies = population
        assert seed.parent is None and seed.net.size == (0, 0), "the empty seed net again"
        assert all(ind.parent == seed.id for ind in copies)
    restarted = result.evaluations
    fresh = next(k for k, e in enumerate(restarted) if k >= size and e.synapses == 0)
    assert plain[:fresh] == restarted[:fresh] and plain != restarted
    assert result.best_fitness == max(e.fitness for e in restarted)
    assert result.trials_used == 200


def test_costs_act_on_selection_only_and_late_costs_let_nets_grow_first() -> None:
    """Generation 0 is recorded alike with and without costs (the recorded fitness has
    none); huge costs from the start keep nets smaller than costs switched on late."""
    runs = {}
    for name, settings in {
        "free": Ens3Settings(),
        "costly": Ens3Settings(cost_synapse=5.0),
        "late": Ens3Settings(cost_synapse=5.0, cost_start=0.6),
    }.items():
        runs[name] = run_ens3(settings, budget=120, seed=2).evaluations
    first = Ens3Settings().population_size
    assert runs["free"][:first] == runs["costly"][:first] == runs["late"][:first]
    assert any(e.synapses for e in runs["costly"][:first])
    early = slice(first, 30)  # after the first selection, before the late costs start

    def grown(evaluations):
        return sum(e.synapses for e in evaluations)

    assert grown(runs["costly"][early]) < grown(runs["late"][early])
    assert runs["late"][early] == runs["free"][early]


def test_a_larger_generation_zero_samples_more_start_nets_then_shrinks() -> None:
    """initial_population_size: generation 0 evaluates that many nets, later generations
    aim at population_size again."""
    settings = Ens3Settings(initial_population_size=30, reevaluate="never")
    config = run_config(TASK, settings, seed=3)
    assert config.at(0).population.size == 30 and config.at(1).population.size == 20
    wide = run_ens3(settings, budget=120, seed=3)
    plain = run_ens3(Ens3Settings(reevaluate="never"), budget=120, seed=3)
    # generation 0 is the seed net and its varied copies: the plain run's 20 are the
    # wide run's first 20, and the wide run's next 10 are more of the same kind of copies
    assert wide.evaluations[:20] == plain.evaluations[:20]
    assert wide.evaluations[20:30] != plain.evaluations[20:30]
    assert wide.trials_used == plain.trials_used == 120


@SAME_AS_ENGINE
def test_parameter_phase_changes_weights_only_after_its_start() -> None:
    """parameter_phase: the run is the plain one until the switch to the parameters-only
    mode; after it no net of a new size appears (weights and biases vary only), and the
    budget is used exactly."""
    budget, phase = 200, 0.5
    runs = {}
    for share in (0.0, phase):
        settings = Ens3Settings(parameter_phase=share, parameter_sigma=0.3)
        runs[share] = run_ens3(settings, budget=budget, seed=3)
    per_net = TASK.trials_per_net
    start = int((1 - phase) * budget) // per_net  # nets evaluated before the switch
    after = start + Ens3Settings().population_size  # a generation later: surely switched
    plain, tuned = runs[0.0].evaluations, runs[phase].evaluations
    assert plain[:start] == tuned[:start]
    sizes = {(e.hidden, e.synapses) for e in tuned[:after]}
    assert {(e.hidden, e.synapses) for e in tuned[after:]} <= sizes
    assert {(e.hidden, e.synapses) for e in plain[after:]} - sizes, "the plain run grows on"
    assert runs[phase].trials_used == budget == len(tuned) * per_net


def test_parameter_sigma_end_shrinks_the_steps_geometrically_over_the_phase(monkeypatch) -> None:
    """parameter_sigma_end: constant sigmas before the phase; within it the weight sigma
    falls from parameter_sigma towards the end value and the bias sigma by the same factor."""
    seen = watch_generations(
        monkeypatch,
        lambda evolution, generation, start: (
            policy(evolution).parameters_only,
            generation_config(evolution, generation).variation.weight.sigma,
            generation_config(evolution, generation).variation.bias.sigma,
        ),
    )
    settings = Ens3Settings(parameter_phase=0.6, parameter_sigma=0.4, parameter_sigma_end=0.05)
    result = run_ens3(settings, budget=300, seed=1)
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


@SAME_AS_ENGINE
def test_islands_merge_into_one_population_when_the_parameter_phase_begins(monkeypatch) -> None:
    """merge_islands: both islands live until the parameter phase; from its first
    generation on there is one population, and the budget is still used exactly."""
    seen = watch_generations(
        monkeypatch,
        lambda evolution, generation, start: (
            policy(evolution).parameters_only,
            generation_config(evolution, generation).population.islands,
            {ind.island for ind in evolution.state.population},
        ),
    )
    settings = Ens3Settings(islands=2, parameter_phase=0.5, merge_islands=True)
    result = run_ens3(settings, budget=200, seed=1)
    before = [s for s in seen if not s[0]]
    after = [s for s in seen if s[0]]
    assert before and after
    assert all(count == 2 and islands == {0, 1} for _, count, islands in before)
    assert all(count == 1 and islands == {0} for _, count, islands in after)
    assert result.trials_used == 200


@needs_cma
@SAME_AS_ENGINE
def test_cma_phase_tunes_the_recorded_best_net_with_its_structure_fixed(monkeypatch) -> None:
    """parameter_optimizer 'cma': from the switch on, every net is the recorded best net
    of that moment with other weights and biases (same neurons, same synapses), the
    first samples lie around that net's own values, and the budget is used exactly."""
    starts = []
    original_start = Policies.start_tuning

    def start_tuning(self, net, parent):  # noqa: ANN001, ANN202
        assert net is self.state.best.individual.net, "without before_tuning: the recorded best"
        starts.append(net)
        return original_start(self, net, parent)

    monkeypatch.setattr(Policies, "start_tuning", start_tuning)
    tuned_generations = watch_generations(
        monkeypatch,
        lambda evolution, generation, tuning: (
            [ind.net for ind in evolution.state.population] if tuning is not None else None
        ),
        before=lambda evolution: policy(evolution).tuning,
    )
    settings = Ens3Settings(parameter_phase=0.5, parameter_optimizer="cma", parameter_sigma=0.1)
    result = run_ens3(settings, budget=200, seed=2)
    samples = [nets for nets in tuned_generations if nets is not None]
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


@needs_cma
def test_prune_before_tuning_tunes_the_pruned_net_and_reports_a_tuned_one(monkeypatch) -> None:
    """Grow, prune, tune: the best net is pruned when the structural search ends, CMA-ES
    samples only the pruned structure, and the run reports a net of that structure with
    its own recorded fitness (no pruning at the end); the budget is used exactly."""
    chosen = []
    original = Policies.net_to_tune

    def net_to_tune(self, engine):  # noqa: ANN001, ANN202
        best = self.state.best.individual.net
        net, parent = original(self, engine)
        chosen.append((best, net))
        return net, parent

    monkeypatch.setattr(Policies, "net_to_tune", net_to_tune)
    settings = Ens3Settings(
        parameter_phase=0.4,
        prune_share=0.2,
        prune_tolerance=0.2,
        parameter_optimizer="cma",
        prune_before_tuning=True,
    )
    result = run_ens3(settings, budget=240, seed=4)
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


@needs_cma
def test_final_prune_prunes_the_best_tuned_net_and_reports_it(monkeypatch) -> None:
    """Grow, prune, tune, prune: the last pruning starts from the net the run would
    otherwise report (the best tuned one, or the pruned one standing in for its parent),
    removes something at a tolerance of 20 % and reports that net, charged to the budget."""
    starts = []
    original = Policies.prune_recorded_best

    def prune_recorded_best(self, engine, tolerance, limit):  # noqa: ANN001, ANN202
        if self.state.tuning is not None:  # the final pruning, after the tuning began
            individual, reference = self.state.best.individual, self.state.best.fitness
            assert individual.net is self.state.result_net
            assert reference == self.state.result_fitness
            starts.append((individual.net, reference))
        return original(self, engine, tolerance, limit)

    monkeypatch.setattr(Policies, "prune_recorded_best", prune_recorded_best)
    settings = Ens3Settings(
        parameter_phase=0.4,
        prune_share=0.1,
        parameter_optimizer="cma",
        prune_before_tuning=True,
        final_prune_share=0.2,
        final_prune_tolerance=0.2,
    )
    result = run_ens3(settings, budget=240, seed=4)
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
