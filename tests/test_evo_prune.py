"""Greedy pruning (evo.prune): what goes, what stays, the budget, the engine and the CLI."""

from __future__ import annotations

import math
from dataclasses import replace

import pytest
from conftest import without_provenance

from evo.api import evolve
from evo.configfile import parse_config_text
from evo.evaluate import Evaluator, TrialSettings
from evo.prune import max_evaluations, prune_net, trial_scorer
from nets import load_net, loads_net, save_net, seed_net
from nets.edit import add_neuron, add_synapse
from nets.errors import InputError

SCENARIOS = ("flat", "high-ground")


def scorer(evaluator, seed=1, calls=None):
    def count(net, value):
        if calls is not None:
            calls.append((net.size, value))

    settings = TrialSettings(
        world="none", scenarios=SCENARIOS, trials=1, steps=60, warmup=5, noise=0.02
    )
    return trial_scorer(
        evaluator,
        settings,
        weights={"forward_distance": 1.0},
        seed=seed,
        generation=0,
        individual=0,
        on_score=count,
    )


def walker_with_a_useless_neuron():
    """The stick-insect seed (it walks on world none) plus a hidden neuron that reads the
    foot sensor but feeds nothing: its synapse is a weight on an input never read."""
    net = seed_net("stick-insect")
    net, useless = add_neuron(net, label="useless")
    net = add_synapse(net, "foot", useless, 2.5)
    return net, useless


def test_a_neuron_nobody_reads_goes_and_a_needed_synapse_stays():
    net, useless = walker_with_a_useless_neuron()
    with Evaluator(1) as evaluator:
        score = scorer(evaluator)
        intact = score(net)
        result = prune_net(net, score, evaluations=40, tolerance=0.02)
        lesioned = score(
            replace(net, synapses=tuple(s for s in net.synapses if (s.source, s.target) != (14, 6)))
        )
    assert intact > 0.01
    assert lesioned < intact - 0.05  # CTr-drive -> CTr-motor carries the gait
    ids = {n.id for n in result.net.neurons}
    assert useless not in ids
    assert {"CTr-copy", "FTi-copy"}.isdisjoint(n.label for n in result.net.neurons)
    assert result.net.synapse(14, 6) is not None
    assert result.reference == intact
    assert result.fitness >= intact - 0.02 * abs(intact)
    assert result.net.size[0] < net.size[0] and result.net.size[1] < net.size[1]


def test_the_reported_fitness_is_the_pruned_nets_own_on_the_same_trials():
    net, _ = walker_with_a_useless_neuron()
    with Evaluator(1) as evaluator:
        score = scorer(evaluator)
        result = prune_net(net, score, evaluations=40, tolerance=0.02)
        assert score(result.net) == result.fitness
    kept = [step for step in result.steps if step.kept]
    assert kept and kept[-1].fitness == result.fitness


@pytest.mark.parametrize("evaluations", [0, 1, 3, 7])
def test_budget_accounting_is_exact(evaluations):
    net, _ = walker_with_a_useless_neuron()
    calls = []
    with Evaluator(1) as evaluator:
        result = prune_net(
            net, scorer(evaluator, calls=calls), evaluations=evaluations, tolerance=0.02
        )
    assert len(calls) == result.evaluations == evaluations  # more candidates than budget
    assert max_evaluations(net) + 1 > evaluations
    assert len(result.steps) == max(0, evaluations - 1)  # the first call is the reference
    if evaluations == 0:
        assert result.net == net and math.isnan(result.fitness)


def test_pruning_never_needs_more_than_max_evaluations():
    net, _ = walker_with_a_useless_neuron()
    with Evaluator(1) as evaluator:
        for bulk in (True, False):
            result = prune_net(net, scorer(evaluator), evaluations=1000, tolerance=0.3, bulk=bulk)
            assert result.evaluations <= max_evaluations(net, bulk) + 1
            assert result.fitness >= max(s.fitness for s in result.steps if s.kept) * 0.7 - 1e-12


def test_a_known_reference_saves_its_evaluation_and_gives_the_same_result():
    net, _ = walker_with_a_useless_neuron()
    with Evaluator(1) as evaluator:
        score = scorer(evaluator)
        computed = prune_net(net, score, evaluations=12, tolerance=0.02)
        given = prune_net(net, score, evaluations=11, tolerance=0.02, reference=computed.reference)
    assert given.net == computed.net and given.fitness == computed.fitness
    assert given.evaluations == 11


def test_same_trials_give_the_same_pruned_net_and_protected_parts_stay():
    net, _ = walker_with_a_useless_neuron()
    with Evaluator(1) as evaluator:
        a = prune_net(net, scorer(evaluator, seed=4), evaluations=30, tolerance=0.05)
    with Evaluator(2) as evaluator:
        b = prune_net(net, scorer(evaluator, seed=4), evaluations=30, tolerance=0.05)
    assert a.net == b.net and a.steps == b.steps
    frozen = replace(
        net,
        synapses=tuple(replace(s, protected=True) for s in net.synapses),
        neurons=tuple(replace(n, protected=True) for n in net.neurons),
    )
    with Evaluator(1) as evaluator:
        c = prune_net(frozen, scorer(evaluator), evaluations=30, tolerance=1.0)
    assert c.net == frozen and c.steps == ()


def test_score_failure_keeps_nothing_and_bad_arguments_are_refused():
    net, _ = walker_with_a_useless_neuron()
    result = prune_net(net, lambda n: math.nan, evaluations=5, tolerance=0.1)
    assert result.net == net and result.evaluations == 1
    # a failed candidate is never kept, whatever the tolerance
    values = iter([1.0, math.nan, math.nan, math.nan])
    result = prune_net(net, lambda n: next(values), evaluations=4, tolerance=1.0)
    assert result.net == net and not any(step.kept for step in result.steps)
    with pytest.raises(ValueError, match="tolerance"):
        prune_net(net, lambda n: 1.0, evaluations=5, tolerance=1.5)


RUN = """\
world: none
scenarios: [flat, high-ground]
steps: 60
warmup: 5
seed: 2
generations: 4
population: {size: 12, reevaluate: never}
variation:
  insert_neuron: {probability: 0.2, max_hidden: 3}
  insert_synapse: {probability: 0.3}
prune: {evaluations: 25, tolerance: 0.05}
"""


def test_the_run_loop_prunes_its_best_net_into_best_pruned_yaml(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text(RUN)
    state = evolve(path, tmp_path / "a", jobs=1)
    pruned = loads_net((tmp_path / "a" / "best-pruned.yaml").read_text())
    best = loads_net((tmp_path / "a" / "best.yaml").read_text())
    assert pruned.size[1] <= best.size[1] and pruned.size[0] <= best.size[0]
    assert pruned.meta["unpruned_size"] == list(best.size)
    assert pruned.meta["fitness"] >= pruned.meta["unpruned_fitness"] * 0.95 - 1e-12
    assert 1 <= pruned.meta["prune_evaluations"] <= 25
    events = (tmp_path / "a" / "events.log").read_text()
    assert "best-pruned.yaml" in events
    # the pruned net's fitness is its own on the trials of the best's evaluation
    winner = next(i for i in state.population if i.id == pruned.meta["individual"])
    with Evaluator(1) as evaluator:
        from evo.prune import config_scorer

        score = config_scorer(evaluator, state.config, winner.born, winner.id)
        assert score(winner.net) == winner.raw_fitness
        assert score(replace(pruned, meta={})) == pruned.meta["fitness"]
    # deterministic: the same seed gives the same pruned net, with two workers too
    evolve(path, tmp_path / "b", jobs=2)
    assert without_provenance((tmp_path / "a" / "best-pruned.yaml").read_text()) == (
        without_provenance((tmp_path / "b" / "best-pruned.yaml").read_text())
    )


@pytest.mark.parametrize(("seed", "evaluations"), [(1, 3), (2, 1)])
def test_the_run_loop_prunes_on_the_right_trials_with_reevaluate_elite(tmp_path, seed, evaluations):
    path = tmp_path / "run.yaml"
    text = RUN.replace("reevaluate: never", "keep_best: 2, reevaluate: elite")
    path.write_text(text.replace("seed: 2", f"seed: {seed}"))
    state = evolve(path, tmp_path / "a", jobs=1)
    pruned = loads_net((tmp_path / "a" / "best-pruned.yaml").read_text())
    winner = next(i for i in state.population if i.id == pruned.meta["individual"])
    assert winner.evaluations == evaluations  # seed 1: a re-tested elite; 2: a newborn
    # a net evaluated once is pruned on its birth trials, a re-tested elite on the last
    # generation's (its mean is no one trial set's score, so the reference is evaluated)
    generation = winner.born if winner.evaluations == 1 else state.generation
    with Evaluator(1) as evaluator:
        from evo.prune import config_scorer

        score = config_scorer(evaluator, state.config, generation, winner.id)
        assert score(replace(pruned, meta={})) == pruned.meta["fitness"]
        if winner.evaluations > 1:
            assert score(winner.net) == pruned.meta["unpruned_fitness"]
        else:
            assert winner.raw_fitness == pruned.meta["unpruned_fitness"]


def test_prune_config_is_validated_with_the_key_named():
    config = parse_config_text("prune: {evaluations: 10, tolerance: 0.1, bulk: false}")
    assert config.prune.evaluations == 10 and not config.prune.bulk
    with pytest.raises(InputError, match="prune.tolerance"):
        parse_config_text("prune: {tolerance: 2}")
    with pytest.raises(InputError, match="prune.evalutions|did you mean"):
        parse_config_text("prune: {evalutions: 10}")
    from evo.setup import check_semantics

    coevolving = parse_config_text(
        "world: none:hexapod\ncoevolution: {fore: [seed:empty], middle: [seed:empty], "
        "hind: [seed:empty], coupling: [seed:coupling-none]}\nprune: {evaluations: 5}"
    )
    with pytest.raises(InputError, match="prune.evaluations"):
        check_semantics(coevolving, file="x.yaml")


def test_ens3_prune_writes_the_pruned_net(tmp_path, cli):
    net, _ = walker_with_a_useless_neuron()
    source = save_net(net, tmp_path / "walker.yaml")
    out = tmp_path / "small.yaml"
    done = cli(
        "prune",
        str(source),
        "--world",
        "none",
        "--scenarios",
        *SCENARIOS,
        "--steps",
        "60",
        "--warmup",
        "5",
        "--seed",
        "1",
        "--evaluations",
        "40",
        "--out",
        str(out),
    )
    assert done.returncode == 0, done.stderr
    assert "pruned 9/14 ->" in done.stdout and "wrote" in done.stdout
    small = load_net(out)
    assert small.size[1] < net.size[1]
    assert small.meta["unpruned_size"] == [9, 14]
    bad = cli("prune", str(source), "--world", "none", "--tolerance", "3")
    assert bad.returncode == 2 and "--tolerance" in bad.stderr
    wrong = cli("prune", str(source), "--world", "hexapod")
    assert wrong.returncode == 2 and "world hexapod needs 24 and 18" in wrong.stderr


def test_pruning_scores_with_the_weights_scheduled_for_the_pruned_generation(tmp_path):
    path = tmp_path / "run.yaml"
    path.write_text(
        RUN.replace("generations: 4\n", "generations: 3\n")
        + "fitness:\n  forward_distance: {0: 0.1, 2: 1.0}\n  oscillation: {0: 1.0, 2: 0.0}\n"
    )
    state = evolve(path, tmp_path / "a", jobs=1)
    pruned = loads_net((tmp_path / "a" / "best-pruned.yaml").read_text())
    winner = next(i for i in state.population if i.id == pruned.meta["individual"])
    # reevaluate never: the reference is the winner's score from its birth generation
    assert pruned.meta["unpruned_fitness"] == winner.raw_fitness
    with Evaluator(1) as evaluator:
        from evo.prune import config_scorer

        score = config_scorer(evaluator, state.config, winner.born, winner.id)
        assert score(winner.net) == winner.raw_fitness
        weights = state.config.at(winner.born).fitness
        assert weights["forward_distance"] == (1.0 if winner.born >= 2 else 0.1)
