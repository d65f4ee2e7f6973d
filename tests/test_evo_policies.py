"""The engine's search policies (evo.policies) as config sections of a run, on the
physics-free world: a trial budget, size costs switched on late or ramped, restarts, the
parameter phase (ENS3 or CMA-ES), pruning with a share of the budget, resume."""

from __future__ import annotations

import csv
import importlib.util
import sys

import pytest
from conftest import assert_same_run, kill_and_resume, log_without_seconds

from evo.api import evolve, resume, run_status
from evo.config import RunConfig
from evo.configfile import parse_config_text
from evo.policies import uses_policies
from evo.setup import prepare
from evo.store import RunStore
from nets import load_net
from nets.errors import InputError

CONFIG = """\
world: none
scenarios: [flat, high-ground]
steps: 60
warmup: 5
trials: 1
seed: 3
variation:
  insert_neuron: {probability: 0.05, max_hidden: 3}
"""
POPULATION = "population: {size: 10, keep_best: 2, reevaluate: never}\n"
"""Unless a test's own YAML has a population section."""
PER_NET = 2
"""Trials a net costs: two scenarios, one trial each."""

needs_cma = pytest.mark.skipif(
    importlib.util.find_spec("cma") is None, reason="pycma: pip install -e '.[compare]'"
)


def run(tmp_path, extra: str, name: str = "run", **kwargs):
    """``evolve`` a run of CONFIG plus ``extra`` YAML into ``tmp_path / name``."""
    path = tmp_path / f"{name}.yaml"
    path.write_text(CONFIG + ("" if "population:" in extra else POPULATION) + extra)
    return evolve(path, tmp_path / name, **kwargs), tmp_path / name


def events(out) -> list[str]:
    return (out / "events.log").read_text().splitlines()


def switched(out, what: str) -> list[int]:
    """Generations whose event line says ``generation G: WHAT``."""
    return [
        int(line.split("generation ")[1].split(":")[0])
        for line in events(out)
        if line.startswith("generation ") and line.endswith(f": {what}")
    ]


def trials_before(out) -> list[int]:
    """Trials used before each generation (the log's evaluations, summed)."""
    used, out_list = 0, []
    for row in log_without_seconds(out):
        out_list.append(used)
        used += int(row["evaluations"])
    return out_list


def lineage(out) -> dict[int, dict[str, str]]:
    with open(out / "lineage.csv", newline="") as handle:
        return {int(row["id"]): row for row in csv.DictReader(handle)}


def test_a_run_without_policy_keys_has_no_policy_state_and_no_result_file(tmp_path):
    assert not uses_policies(RunConfig())
    state, out = run(tmp_path, "generations: 2\n")
    assert state.policy is None
    assert not (out / "best-run.yaml").exists()


def test_a_budget_stops_the_run_when_no_net_fits_and_cuts_the_last_generation(tmp_path):
    """budget.trials without generations: every generation's trials count, the last one
    evaluates only the nets that still fit, and the run reports its trials."""
    extra = "budget: {trials: 85}\npopulation: {size: 10, reevaluate: always}\n"
    state, out = run(tmp_path, extra)
    rows = state.log_rows  # unrounded, unlike log.csv
    spent = [int(row["evaluations"]) for row in rows]
    assert sum(spent) == state.policy.used == 84  # 42 nets of 2 trials; 1 trial unused
    assert spent == [int(row["population"]) * PER_NET for row in rows]
    assert spent[0] == 10 * PER_NET and 0 < spent[-1] < min(spent[:-1]), "the last cut short"
    assert f"finished after generation {len(rows) - 1}; 84 of 85 trials used" in events(out)
    assert "budget     84 of 85 trials used; result" in run_status(out)
    result = load_net(out / "best-run.yaml")
    assert result.meta["fitness"] == state.policy.result_fitness
    assert state.policy.result_fitness == max(float(row["best_fitness"]) for row in rows)


def test_costs_switch_on_once_their_share_of_the_budget_is_used(tmp_path):
    """cost.start: generations that begin before half the budget is used are charged
    nothing, the first that begins after it and every later one the full costs."""
    state, out = run(tmp_path, "budget: {trials: 160}\ncost: {synapse: 0.05, start: 0.5}\n")
    before = trials_before(out)
    (on,) = switched(out, "size costs on")
    assert before[on] >= 80 > before[on - 1]
    assert all(
        ind.fitness == pytest.approx(ind.raw_fitness - 0.05 * ind.net.size[1])
        for ind in state.population
    )


def test_costs_switch_on_after_a_plateau_of_the_best_raw_fitness(tmp_path):
    """cost.plateau (no budget needed): the costs come in the first generation g for which
    the best raw fitness seen before g last rose in a generation before g - plateau."""
    plateau = 2
    state, out = run(tmp_path, f"generations: 25\ncost: {{synapse: 0.05, plateau: {plateau}}}\n")
    rows = state.log_rows
    (on,) = switched(out, "size costs on")
    best, since, expected = -float("inf"), 0, None
    for g in range(len(rows)):
        seen = max(float(row["best_fitness"]) for row in rows[:g]) if g else -float("inf")
        if seen > best:
            best, since = seen, g
        if g - since >= plateau:
            expected = g
            break
    assert on == expected
    charged = [ind for ind in state.population if ind.net.size[1]]
    assert charged and all(ind.fitness < ind.raw_fitness for ind in charged)


def test_ramped_costs_grow_with_the_share_of_the_structural_search_used(tmp_path):
    """cost.ramp: a generation pays the full costs times (trials used when it began) /
    (trials where the structural search ends), capped at 1."""
    extra = (
        "budget: {trials: 200}\ncost: {synapse: 0.05, ramp: true}\nparameter_phase: {share: 0.3}\n"
    )
    for generations in (4, 1000):
        state, out = run(tmp_path, extra + f"generations: {generations}\n", name=f"g{generations}")
        scale = min(1.0, trials_before(out)[-1] / (0.7 * 200))
        assert (scale < 1.0) == (generations == 4)
        for ind in state.population:
            expected = ind.raw_fitness - scale * 0.05 * ind.net.size[1]
            assert ind.fitness == pytest.approx(expected, abs=1e-12)


def test_a_stalled_population_is_replaced_by_a_fresh_start_population(tmp_path):
    """restart.after: generation g restarts exactly when the best raw fitness since the last
    restart (or the start) last rose more than ``after`` generations before g; the new
    population is generation 0's make-up (the seed net and varied copies) with new ids."""
    after = 2
    state, out = run(
        tmp_path, f"generations: 40\npopulation: {{size: 4}}\nrestart: {{after: {after}}}\n"
    )
    rows = log_without_seconds(out)
    restarts = [
        int(line.split("generation ")[1].split(":")[0])
        for line in events(out)
        if ": restart " in line
    ]
    expected, best, since = [], -float("inf"), 0
    run_best = -float("inf")
    for g in range(1, len(rows)):
        run_best = max(run_best, float(rows[g - 1]["best_fitness"]))
        if run_best > best:
            best, since = run_best, g
        elif g - since >= after:
            expected.append(g)
            since, best, run_best = g, -float("inf"), -float("inf")
    assert len(expected) >= 2 and restarts == expected
    born = lineage(out)
    for g in restarts:
        members = [row for row in born.values() if int(row["born"]) == g]
        seeds = [row for row in members if row["parent"] == ""]
        assert len(seeds) == 1 and (seeds[0]["hidden"], seeds[0]["synapses"]) == ("0", "0")
        assert all(row["parent"] == seeds[0]["id"] for row in members if row not in seeds)
    assert state.policy.restarts == len(restarts)


def test_restart_patience_is_live_but_policies_cannot_be_switched_on_mid_run(tmp_path):
    """control.yaml may shorten restart.after in a run with restarts (logged, restarts
    follow); in a plain run, turning restarts on is refused with an event naming the key."""
    state, out = run(tmp_path, "generations: 6\npopulation: {size: 4}\nrestart: {after: 100}\n")
    assert state.policy.restarts == 0
    control = (out / "control.yaml").read_text()
    assert "after: 100" in control
    (out / "control.yaml").write_text(
        control.replace("after: 100", "after: 1").replace("generations: 6", "generations: 40")
    )
    state = resume(out)
    assert "generation 6: control.yaml: restart.after: 100 -> 1" in events(out)
    assert state.policy.restarts >= 1
    assert all(
        int(line.split("generation ")[1].split(":")[0]) >= 6
        for line in events(out)
        if ": restart " in line
    )

    plain, out = run(tmp_path, "generations: 3\n", name="plain")
    control = (out / "control.yaml").read_text()
    (out / "control.yaml").write_text(
        control.replace("after: 0", "after: 2").replace("generations: 3", "generations: 5")
    )
    plain = resume(out)
    assert plain.policy is None and plain.config.restart.after == 0
    ignored = [line for line in events(out) if "control.yaml ignored" in line]
    assert len(ignored) == 1 and "restart.after" in ignored[0] and "switched on" in ignored[0]


def test_the_ens3_parameter_phase_changes_weights_and_biases_only(tmp_path):
    """parameter_phase (ens3): from the generation the phase begins every child has its
    parent's structure; before it the structure evolves."""
    extra = "budget: {trials: 200}\nparameter_phase: {share: 0.5, sigma: 0.3}\n"
    state, out = run(tmp_path, extra)
    (start,) = switched(out, "parameters only")
    assert trials_before(out)[start] >= 100 > trials_before(out)[start - 1]
    born = lineage(out)

    def same_shape(row):
        parent = born[int(row["parent"])]
        return (row["hidden"], row["synapses"]) == (parent["hidden"], parent["synapses"])

    children = [row for row in born.values() if row["parent"]]
    assert all(same_shape(row) for row in children if int(row["born"]) >= start)
    assert not all(same_shape(row) for row in children if int(row["born"]) < start)
    assert state.policy.used == 200


def test_merged_islands_become_one_population_when_the_phase_begins(tmp_path):
    extra = (
        "budget: {trials: 200}\npopulation: {size: 10, reevaluate: never, islands: 2}\n"
        "parameter_phase: {share: 0.5, merge_islands: true}\n"
    )
    state, out = run(tmp_path, extra)
    (start,) = switched(out, "islands merged")
    rows = log_without_seconds(out)
    assert all(row["island_best"] for row in rows[:start])
    assert not any(row["island_best"] for row in rows[start:])
    assert {ind.island for ind in state.population} == {0}


@needs_cma
def test_the_cma_phase_tunes_the_best_recorded_net_with_its_structure_fixed(tmp_path):
    """parameter_phase (cma): every net from the phase's start on is a child of the tuned
    individual with its structure, and the budget is used exactly."""
    extra = "budget: {trials: 200}\nparameter_phase: {share: 0.5, optimizer: cma, sigma: 0.1}\n"
    state, out = run(tmp_path, extra)
    (line,) = [line for line in events(out) if "CMA-ES on individual" in line]
    start = int(line.split("generation ")[1].split(":")[0])
    parent = int(line.split("individual ")[1].split("'")[0])
    born = lineage(out)
    tuned = [row for row in born.values() if int(row["born"]) >= start]
    assert tuned and all(int(row["parent"]) == parent for row in tuned)
    shape = (born[parent]["hidden"], born[parent]["synapses"])
    assert all((row["hidden"], row["synapses"]) == shape for row in tuned)
    assert state.policy.used == 200


def test_pruning_keeps_back_its_share_and_reports_the_pruned_net(tmp_path):
    """prune.share: evolution stops where the reserve begins; the best net recorded is
    pruned with what is left; best-run.yaml is the pruned net with its own fitness."""
    extra = "budget: {trials: 200}\nprune: {share: 0.2, tolerance: 0.1}\n"
    state, out = run(tmp_path, extra)
    evolved = sum(int(row["evaluations"]) for row in log_without_seconds(out))
    assert 200 - 40 <= evolved < state.policy.used <= 200
    pruned, result = load_net(out / "best-pruned.yaml"), load_net(out / "best-run.yaml")
    assert result.meta["fitness"] == pruned.meta["fitness"] == state.policy.result_fitness
    assert sum(pruned.size) < sum(pruned.meta["unpruned_size"])
    assert pruned.meta["fitness"] >= 0.9 * pruned.meta["unpruned_fitness"]


POLICIES = """\
budget: {trials: 240}
cost: {synapse: 0.01, start: 0.2}
restart: {after: 4}
parameter_phase: {share: 0.4, optimizer: cma}
prune: {share: 0.1, before_tuning: true, final_share: 0.1, final_tolerance: 0.05}
"""
"""Every policy at once: late costs, restarts, grow - prune - tune with CMA-ES - prune."""


@needs_cma
def test_a_run_stopped_in_the_cma_phase_resumes_to_the_same_result(tmp_path):
    """Policy state (costs, counters, the recorded best, CMA-ES's search) is in the
    checkpoint: a run stopped mid-phase (and pruned at its stop) and resumed continues
    exactly as the uninterrupted run, to the same nets and the same result."""
    full, out_full = run(tmp_path, POLICIES, name="full")
    starts = [line for line in events(out_full) if "CMA-ES on individual" in line]
    phase = int(starts[0].split("generation ")[1].split(":")[0])
    stop = phase + 1  # generations 0 .. phase: the first CMA-ES generation is the last
    assert stop <= full.generation, "stopped inside the phase"
    run(tmp_path, POLICIES + f"generations: {stop}\n", name="part")
    resume(tmp_path / "part", generations=1000)
    assert_same_run(out_full, tmp_path / "part", files=("best.yaml", "best-run.yaml"))
    _, part = RunStore.open(tmp_path / "part")
    assert part.policy.used == full.policy.used
    assert part.policy.result_fitness == full.policy.result_fitness


@needs_cma
def test_a_policy_run_killed_with_sigkill_in_the_cma_phase_resumes_to_the_same_result(tmp_path):
    """kill -9 mid-phase (no chance to save anything on the way out), then --resume: the
    same nets and the same result as the run that was never interrupted."""
    full, out_full = run(tmp_path, POLICIES, name="full")
    starts = [line for line in events(out_full) if "CMA-ES on individual" in line]
    phase = int(starts[0].split("generation ")[1].split(":")[0])
    path = tmp_path / "full.yaml"
    result = kill_and_resume(
        path, tmp_path / "killed", after=phase + 1, generations=full.generation + 1
    )
    assert result.returncode == 0, result.stderr
    assert_same_run(out_full, tmp_path / "killed", files=("best.yaml", "best-run.yaml"))
    assert "resumed after generation" in (tmp_path / "killed" / "events.log").read_text()


@needs_cma
@pytest.mark.slow
def test_policies_give_the_same_run_on_one_and_two_workers(tmp_path):
    run(tmp_path, POLICIES, name="one")
    run(tmp_path, POLICIES, name="two", jobs=2)
    assert_same_run(tmp_path / "one", tmp_path / "two", files=("best.yaml", "best-run.yaml"))


@pytest.mark.parametrize(
    ("extra", "key", "message"),
    [
        ("parameter_phase: {share: 0.3}", "parameter_phase.share", "needs budget.trials"),
        ("cost: {synapse: 0.1, ramp: true}", "cost.ramp", "needs budget.trials"),
        (
            "budget: {trials: 100}\nparameter_phase: {optimizer: cma}",
            "parameter_phase.optimizer",
            "needs parameter_phase.share > 0",
        ),
        (
            "budget: {trials: 100}\nparameter_phase: {share: 0.3, optimizer: cma, sigma_end: 0.1}",
            "parameter_phase.sigma_end",
            "'ens3' only",
        ),
        (
            "budget: {trials: 100}\nprune: {share: 0.1, before_tuning: true}",
            "prune.before_tuning",
            "needs parameter_phase.optimizer 'cma'",
        ),
        (
            "budget: {trials: 100}\nprune: {share: 0.1, final_share: 0.1}",
            "prune.final_share",
            "needs prune.before_tuning",
        ),
        (
            "budget: {trials: 100}\nprune: {share: 0.1, evaluations: 10}",
            "prune.evaluations",
            "set one",
        ),
        (
            "budget: {trials: 100}\nprune: {share: 0.5}\nparameter_phase: {share: 0.5}",
            "parameter_phase.share",
            "below 1",
        ),
        ("budget: {trials: 0}", "budget.trials", "between 1 and"),
        ("parameter_phase: {optimizer: adam}", "parameter_phase.optimizer", "ens3, cma"),
        ("cost: {start: 1.5}", "cost.start", "between 0 and 1"),
        ("restart: {afterwards: 3}", "restart.afterwards", "did you mean"),
    ],
)
def test_bad_policy_settings_name_the_file_and_key(tmp_path, extra, key, message):
    path = tmp_path / "bad.yaml"
    path.write_text(CONFIG + extra + "\n")
    with pytest.raises(InputError) as caught:
        prepare(path)
    assert caught.value.key == key and str(path) in str(caught.value)
    assert message in caught.value.message


def test_cma_without_pycma_is_a_clear_input_error(tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "cma", None)  # import cma now raises ImportError
    path = tmp_path / "cma.yaml"
    path.write_text(
        CONFIG + "budget: {trials: 100}\nparameter_phase: {share: 0.3, optimizer: cma}\n"
    )
    with pytest.raises(InputError, match="pycma") as caught:
        prepare(path)
    assert caught.value.key == "parameter_phase.optimizer"


def test_policy_keys_are_in_the_config_reference():
    from evo.options import reference_table

    table = reference_table()
    for key in ("budget.trials", "cost.start", "cost.plateau", "cost.ramp", "restart.after"):
        assert f"`{key}`" in table
    for key in ("share", "optimizer", "sigma", "sigma_end", "merge_islands"):
        assert f"`parameter_phase.{key}`" in table
    for key in ("share", "before_tuning", "final_share", "final_tolerance"):
        assert f"`prune.{key}`" in table
    assert parse_config_text("budget: {trials: 5}").budget.trials == 5
