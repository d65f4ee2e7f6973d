"""The generation loop on the physics-free world: runs, logs, determinism, resume, control."""

import signal
import subprocess
import sys

import numpy as np
import pytest
from conftest import (
    assert_same_run,
    kill_and_resume,
    log_without_seconds,
    start_evolve,
    wait_for_generations,
)

from evo.api import evolve, resume, run_status
from evo.config import Cost
from evo.evaluate import TrialJob, TrialReport, fitness_of, run_job
from evo.store import RunStore
from nets import loads_net, seed_net

CONFIG = """\
world: none
scenarios: [flat, high-ground]
steps: 60
warmup: 5
trials: 2
seed: {seed}
generations: {generations}
population: {{size: 16}}
variation:
  insert_neuron: {{probability: 0.05, max_hidden: 3}}
"""


def config(tmp_path, generations=6, seed=3, extra=""):
    path = tmp_path / f"cfg-{generations}-{seed}.yaml"
    path.write_text(CONFIG.format(seed=seed, generations=generations) + extra)
    return path


def test_run_writes_every_artefact(tmp_path):
    out = tmp_path / "run"
    state = evolve(config(tmp_path), out)
    assert state.finished and state.generation == 5
    for name in (
        "config.yaml",
        "control.yaml",
        "log.csv",
        "lineage.csv",
        "events.log",
        "best.yaml",
        "fitness.png",
        "checkpoint.pkl",
        "replay.json",
        "replay-trace.csv",
        "best/gen-00000.yaml",
        "best/gen-00005.yaml",
    ):
        assert (out / name).exists(), name
    rows = log_without_seconds(out)
    assert [int(r["generation"]) for r in rows] == list(range(6))
    assert {
        "best_fitness",
        "mean_fitness",
        "median_fitness",
        "best_hidden",
        "best_synapses",
        "evaluations",
        "population",
        "best_forward_distance",
    } <= set(rows[0])
    best = loads_net((out / "best.yaml").read_text())
    assert best.meta["generation"] == 5


def test_evolution_improves_the_kinematic_walker(tmp_path):
    state = evolve(config(tmp_path, generations=8), tmp_path / "run")
    first, last = state.log_rows[0], state.log_rows[-1]
    assert last["best_forward_distance"] > 2 * max(first["best_forward_distance"], 0.05)


def test_parents_are_re_evaluated_every_generation(tmp_path):
    state = evolve(config(tmp_path, generations=4), tmp_path / "run")
    old = [ind for ind in state.population if ind.born < state.generation]
    assert old, "some individual survived"
    assert all(not np.isnan(ind.fitness) for ind in state.population)
    lineage = (tmp_path / "run" / "lineage.csv").read_text().splitlines()
    assert len(lineage) - 1 == max(ind.id for ind in state.population)


def test_raw_fitness_is_fitness_before_size_costs(tmp_path):
    extra = "cost: {neuron: 0.03, synapse: 0.01}\n"
    state = evolve(config(tmp_path, generations=3, extra=extra), tmp_path / "run")
    for ind in state.population:
        hidden, synapses = ind.net.size
        assert ind.raw_fitness - 0.03 * hidden - 0.01 * synapses == pytest.approx(ind.fitness)
        assert ind.evaluations == state.generation - ind.born + 1


def test_relative_costs_are_shares_of_the_raw_fitness(tmp_path):
    extra = "cost: {neuron: 0.03, synapse: 0.01, relative: true}\n"
    state = evolve(config(tmp_path, generations=3, extra=extra), tmp_path / "run")
    sized = [ind for ind in state.population if ind.net.size != (0, 0)]
    assert sized, "no individual grew a synapse in 3 generations"
    for ind in state.population:
        hidden, synapses = ind.net.size
        share = 0.03 * hidden + 0.01 * synapses
        assert ind.fitness == pytest.approx(ind.raw_fitness - abs(ind.raw_fitness) * share)


def test_relative_cost_charges_a_poor_net_less_than_a_good_one():
    cost = Cost(neuron=0.02, synapse=0.01, relative=True)
    poor, good = cost.charged(0.2, (1, 10)), cost.charged(1.0, (1, 10))
    assert 0.2 - poor == pytest.approx(0.2 * 0.12) and 1.0 - good == pytest.approx(0.12)
    assert cost.charged(-0.5, (1, 10)) < -0.5  # a larger net is worse also below zero
    assert Cost(neuron=0.02, synapse=0.01).charged(0.2, (1, 10)) == pytest.approx(0.08)


def test_reevaluate_never_evaluates_only_new_individuals(tmp_path):
    never = {"population": {"size": 16, "reevaluate": "never"}}
    state = evolve(config(tmp_path, generations=4), tmp_path / "run", overrides=never)
    rows = log_without_seconds(tmp_path / "run")
    per_individual = 2 * 2  # scenarios x trials
    newborn = [int(r["population"]) for r in rows]  # generation 0: everyone is new
    assert int(rows[0]["evaluations"]) == newborn[0] * per_individual
    lineage = (tmp_path / "run" / "lineage.csv").read_text().splitlines()[1:]
    born = [int(line.split(",")[2]) for line in lineage]
    for row in rows[1:]:
        g = int(row["generation"])
        assert int(row["evaluations"]) == born.count(g) * per_individual
    assert all(ind.evaluations == 1 for ind in state.population)
    old = [ind for ind in state.population if ind.born < state.generation]
    assert old, "some individual survived"


def test_reevaluate_average_keeps_the_mean_of_every_evaluation(tmp_path):
    always = evolve(config(tmp_path, generations=3), tmp_path / "always")
    mean = {"population": {"size": 16, "reevaluate": "average"}}
    average = evolve(config(tmp_path, generations=3), tmp_path / "average", overrides=mean)
    # the same trials are run (and selection differs only from generation 1's choice on)
    assert (
        log_without_seconds(tmp_path / "always")[0] == log_without_seconds(tmp_path / "average")[0]
    )
    veteran = max(average.population, key=lambda ind: ind.evaluations)
    assert veteran.evaluations == average.generation - veteran.born + 1 > 1
    lineage = tmp_path / "average" / "lineage.csv"
    first = {
        int(line.split(",")[0]): float(line.split(",")[-1])
        for line in lineage.read_text().splitlines()[1:]
    }
    assert veteran.raw_fitness != first[veteran.id]  # later evaluations moved the mean
    assert always.generation == average.generation


def test_reevaluate_never_run_is_the_same_for_one_and_two_workers(tmp_path):
    never = {"population": {"size": 16, "reevaluate": "never"}}
    evolve(config(tmp_path, generations=3), tmp_path / "one", jobs=1, overrides=never)
    evolve(config(tmp_path, generations=3), tmp_path / "two", jobs=2, overrides=never)
    assert_same_run(tmp_path / "one", tmp_path / "two")


def test_reevaluate_average_resumes_to_the_same_result(tmp_path):
    mean = {"population": {"size": 16, "reevaluate": "average"}}
    evolve(config(tmp_path, generations=5), tmp_path / "full", overrides=mean)
    evolve(config(tmp_path, generations=5), tmp_path / "part", overrides={**mean, "generations": 2})
    resume(tmp_path / "part", generations=5)
    assert_same_run(tmp_path / "full", tmp_path / "part")


class ScriptedEvaluator:
    """A stand-in for :class:`evo.evaluate.Evaluator`: every trial of individual i reports
    ``scores[i]`` for each weighted term (so its raw fitness is ``scores[i]`` times the sum
    of the weights); the ids it was asked about are kept."""

    def __init__(self, scores, weights):
        self.scores, self.weights, self.asked = scores, weights, []
        self.log = None

    def run(self, jobs):
        total = sum(self.weights.values())
        for job in jobs:
            self.asked.append(job.individual)
            value = self.scores[job.individual] / total
            yield TrialReport(
                job.individual, job.scenario, job.trial, dict.fromkeys(self.weights, value)
            )


def scripted_generation(tmp_path, mode):
    """One evaluation of a hand-made population with keep_best 1 under ``mode``: a lucky
    elite (first score 0.9, now 0.0), a runner-up kept at 0.5, and a newborn (0.3)."""
    from dataclasses import replace

    from evo.population import Individual
    from evo.run import Evolution
    from evo.tasks import weights_of

    overrides = {"population": {"size": 16, "keep_best": 1, "reevaluate": mode}}
    state = evolve(config(tmp_path, generations=1), tmp_path / mode, overrides=overrides)
    cfg = state.config
    weights = weights_of(cfg)
    net = state.population[0].net
    lucky = Individual(id=1, net=net, parent=None, born=0, evaluations=1)
    lucky = replace(lucky, fitness=0.9, raw_fitness=0.9)
    runner = replace(lucky, id=2, fitness=0.5, raw_fitness=0.5)
    newborn = Individual(id=3, net=net, parent=1, born=1)
    fake = ScriptedEvaluator({1: 0.0, 2: 0.7, 3: 0.3}, weights)
    engine = Evolution.__new__(Evolution)
    engine.evaluator, engine.progress = fake, False
    evaluated, trials = engine.evaluate([lucky, runner, newborn], cfg, 1)
    return {ind.id: ind for ind in evaluated}, trials, fake.asked, cfg


def test_reevaluate_elite_retests_only_the_elite_and_a_lucky_one_loses_its_place(tmp_path):
    from evo.run import elites

    per_individual = 2 * 2  # scenarios x trials
    got, trials, asked, cfg = scripted_generation(tmp_path, "elite")
    assert sorted(set(asked)) == [1, 3] and trials == 2 * per_individual
    assert got[1].raw_fitness == pytest.approx(0.45) and got[1].evaluations == 2
    assert got[2].raw_fitness == 0.5 and got[2].evaluations == 1  # not re-tested
    assert got[3].raw_fitness == pytest.approx(0.3) and got[3].evaluations == 1
    assert elites(list(got.values()), 1) == {2}  # the runner-up is the elite now
    # with 'never' the lucky first score stays and keeps its place
    got, trials, asked, _ = scripted_generation(tmp_path, "never")
    assert sorted(set(asked)) == [3] and trials == per_individual
    assert got[1].raw_fitness == 0.9
    assert elites(list(got.values()), 1) == {1}


def test_elites_are_the_best_evaluated_survivors_ties_first_in_order():
    from dataclasses import replace

    from evo.population import Individual
    from evo.run import elites

    net = seed_net("empty")
    base = Individual(id=0, net=net, parent=None, born=0, evaluations=1)
    population = [
        replace(base, id=1, fitness=0.4),
        replace(base, id=2, fitness=0.7),
        replace(base, id=3, fitness=0.4),
        replace(base, id=4, fitness=float("nan"), error="boom"),
        Individual(id=5, net=net, parent=1, born=1),  # new: not an elite, evaluated anyway
    ]
    assert elites(population, 2) == {2, 1}
    assert elites(population, 0) == set()
    assert elites(population, 9) == {1, 2, 3}


def test_reevaluate_elite_run_charges_newborns_and_elites_only(tmp_path):
    elite = {"population": {"size": 16, "keep_best": 2, "reevaluate": "elite"}}
    state = evolve(config(tmp_path, generations=5), tmp_path / "run", overrides=elite)
    rows = log_without_seconds(tmp_path / "run")
    per_individual = 2 * 2
    lineage = (tmp_path / "run" / "lineage.csv").read_text().splitlines()[1:]
    born = [int(line.split(",")[2]) for line in lineage]
    assert int(rows[0]["evaluations"]) == born.count(0) * per_individual
    for row in rows[1:]:
        g = int(row["generation"])
        assert int(row["evaluations"]) == (born.count(g) + 2) * per_individual
    veteran = max(state.population, key=lambda ind: ind.evaluations)
    assert veteran.evaluations > 1
    assert any(ind.evaluations == 1 and ind.born < state.generation for ind in state.population)


def test_reevaluate_elite_is_the_same_for_one_and_two_workers_and_resumes(tmp_path):
    elite = {"population": {"size": 16, "keep_best": 2, "reevaluate": "elite"}}
    evolve(config(tmp_path, generations=4), tmp_path / "one", jobs=1, overrides=elite)
    evolve(config(tmp_path, generations=4), tmp_path / "two", jobs=2, overrides=elite)
    assert_same_run(tmp_path / "one", tmp_path / "two")
    evolve(
        config(tmp_path, generations=4), tmp_path / "part", overrides={**elite, "generations": 2}
    )
    resume(tmp_path / "part", generations=4)
    assert_same_run(tmp_path / "one", tmp_path / "part")


def test_same_seed_same_run_and_other_seed_other_run(tmp_path):
    a = evolve(config(tmp_path), tmp_path / "a")
    b = evolve(config(tmp_path), tmp_path / "b")
    c = evolve(config(tmp_path, seed=4), tmp_path / "c")
    assert log_without_seconds(tmp_path / "a") == log_without_seconds(tmp_path / "b")
    assert a.population[0].net == b.population[0].net
    assert log_without_seconds(tmp_path / "a") != log_without_seconds(tmp_path / "c")
    assert c.generation == 5


def test_one_and_two_loky_workers_give_identical_results(tmp_path):
    evolve(config(tmp_path, generations=3), tmp_path / "one", jobs=1)
    evolve(config(tmp_path, generations=3), tmp_path / "two", jobs=2)
    assert_same_run(tmp_path / "one", tmp_path / "two")


def test_dask_backend_on_a_local_cluster_gives_identical_results(tmp_path):
    distributed = pytest.importorskip("distributed")
    evolve(config(tmp_path, generations=3), tmp_path / "loky", jobs=2)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None
    ) as cluster:
        evolve(
            config(tmp_path, generations=3),
            tmp_path / "dask",
            jobs=2,
            backend="dask",
            scheduler=cluster.scheduler_address,
        )
    assert log_without_seconds(tmp_path / "loky") == log_without_seconds(tmp_path / "dask")


def test_resume_continues_to_the_same_result(tmp_path):
    evolve(config(tmp_path, generations=6), tmp_path / "full")
    evolve(config(tmp_path, generations=6), tmp_path / "part", overrides={"generations": 3})
    resume(tmp_path / "part", generations=6)
    assert_same_run(tmp_path / "full", tmp_path / "part")
    assert "resumed after generation 2" in (tmp_path / "part" / "events.log").read_text()


def test_run_killed_with_sigkill_and_resumed_matches_uninterrupted_run(tmp_path):
    generations = 25
    path = config(tmp_path, generations=generations)
    evolve(path, tmp_path / "full")
    out = tmp_path / "killed"
    result = kill_and_resume(path, out, after=3, generations=generations)
    assert result.returncode == 0, result.stderr
    assert_same_run(tmp_path / "full", out)


def test_control_yaml_changes_apply_at_next_generation_and_are_logged(tmp_path):
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=2), out)
    control = (out / "control.yaml").read_text()
    assert "size: 16" in control
    (out / "control.yaml").write_text(
        control.replace("size: 16", "size: 40").replace("generations: 2", "generations: 4")
    )
    state = resume(out)
    assert state.generation == 3
    events = (out / "events.log").read_text()
    assert "generation 2: control.yaml: population.size: 16 -> 40" in events
    assert state.config.population.size == 40
    assert int(state.log_rows[-1]["population"]) > 25


def test_broken_control_yaml_is_reported_and_ignored(tmp_path):
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=2), out)
    (out / "control.yaml").write_text("generations: 3\nworld: hexapod\n")
    state = resume(out)
    assert "cannot be changed during a run" in (out / "events.log").read_text()
    assert state.config.world == "none"


def test_status_summarises_the_run(tmp_path):
    evolve(config(tmp_path, generations=2), tmp_path / "run")
    text = run_status(tmp_path / "run")
    assert "finished; generations done 2 of 2" in text
    assert "best ever" in text


def test_out_directory_that_exists_is_refused_before_anything_is_written(tmp_path):
    from nets.errors import InputError

    out = tmp_path / "run"
    out.mkdir()
    (out / "keep.txt").write_text("mine")
    with pytest.raises(InputError, match="already exists"):
        evolve(config(tmp_path), out)
    assert sorted(p.name for p in out.iterdir()) == ["keep.txt"]


def test_a_trial_that_raises_marks_the_individual_failed_and_the_run_goes_on(tmp_path, monkeypatch):
    from evo.tasks import KinematicTask

    original = KinematicTask.run_trial

    def fragile(self, net, scenario, **kwargs):
        if len(net.synapses) % 3 == 0:
            raise RuntimeError("simulated physics blow-up")
        return original(self, net, scenario, **kwargs)

    monkeypatch.setattr(KinematicTask, "run_trial", fragile)
    state = evolve(config(tmp_path, generations=3), tmp_path / "run")
    events = (tmp_path / "run" / "events.log").read_text()
    assert "failed: flat trial 0: RuntimeError: simulated physics blow-up" in events
    assert state.generation == 2
    assert any(int(r["failed"]) > 0 for r in state.log_rows)


def test_fitness_is_weighted_mean_minus_costs():
    reports = [
        TrialReport(1, "flat", 0, {"a": 1.0, "b": 4.0}),
        TrialReport(1, "flat", 1, {"a": 3.0, "b": 0.0}),
    ]
    raw, terms, error = fitness_of(reports, {"a": 2.0, "b": 0.5})
    assert error is None and terms == {"a": 2.0, "b": 2.0}
    assert raw == pytest.approx(2 * 2 + 0.5 * 2)
    value = Cost(neuron=0.1, synapse=0.01).charged(raw, (2, 5))
    assert value == pytest.approx(2 * 2 + 0.5 * 2 - 0.2 - 0.05)


def test_trial_result_does_not_depend_on_the_worker_history():
    job = TrialJob(
        individual=1,
        world="none",
        net=seed_net("oscillator"),
        scenario="flat",
        trial=0,
        steps=50,
        warmup=0,
        noise=0.02,
        seed=11,
    )
    first = run_job(job)
    run_job(TrialJob(**{**job.__dict__, "seed": 99}))
    assert run_job(job) == first


def test_store_refuses_a_directory_without_run_state(tmp_path):
    from nets.errors import InputError

    with pytest.raises(InputError, match="not a run directory"):
        RunStore.open(tmp_path)


def test_pybullet_rail_run_is_identical_for_one_and_two_workers(tmp_path):
    text = (
        "world: rail:hind\nscenarios: [flat]\nsteps: 20\nwarmup: 5\ngenerations: 2\n"
        "population: {size: 4, min_size: 2}\n"
    )
    path = tmp_path / "rail.yaml"
    path.write_text(text)
    evolve(path, tmp_path / "one", jobs=1)
    evolve(path, tmp_path / "two", jobs=2)
    assert log_without_seconds(tmp_path / "one") == log_without_seconds(tmp_path / "two")
    header = (tmp_path / "one" / "replay-trace.csv").read_text().splitlines()[0]
    assert "body_x" in header and "neuron:" in header


def test_ctrl_c_stops_cleanly_with_checkpoint_and_exit_0(tmp_path):
    path = tmp_path / "endless.yaml"
    path.write_text(CONFIG.format(seed=1, generations="null"))
    out = tmp_path / "run"
    process = start_evolve(path, out, capture=True)
    wait_for_generations(out, 2)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert "Traceback" not in err
    events = (out / "events.log").read_text()
    assert "interrupted; last complete generation" in events
    done = len(log_without_seconds(out))
    state = resume(out, generations=done + 1)
    assert state.generation == done


@pytest.mark.parametrize("stop", ["SIGTERM", "SIGINT-while-ignored"])
def test_sigterm_and_an_inherited_ignored_sigint_stop_a_run_as_ctrl_c_does(tmp_path, stop):
    """Batch schedulers stop jobs with SIGTERM; shells start background jobs with SIGINT
    ignored: both still stop the run at its last checkpoint, exit 0, resumable."""
    path = tmp_path / "endless.yaml"
    path.write_text(CONFIG.format(seed=1, generations="null"))
    out = tmp_path / "run"
    ignore = lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)  # noqa: E731
    process = subprocess.Popen(
        [sys.executable, "-m", "evo.cli", "evolve", str(path), "--out", str(out), "--no-progress"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=ignore if stop != "SIGTERM" else None,
    )
    wait_for_generations(out, 2)
    process.send_signal(signal.SIGTERM if stop == "SIGTERM" else signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert "interrupted; last complete generation" in (out / "events.log").read_text()
    done = len(log_without_seconds(out))
    assert resume(out, generations=done + 1).generation == done


def test_resume_with_new_limit_updates_control_yaml(tmp_path):
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=2), out)
    resume(out, generations=3)
    assert "generations: 3" in (out / "control.yaml").read_text()


def test_control_edits_made_while_stopped_survive_a_resume_with_a_new_limit(tmp_path):
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=2), out)
    control = out / "control.yaml"
    text = control.read_text()
    assert "synapse: 0.0" in text
    control.write_text(text.replace("synapse: 0.0", "synapse: 0.01"))
    state = resume(out, generations=3)
    assert "synapse: 0.01" in control.read_text() and "generations: 3" in control.read_text()
    assert state.config.cost.synapse == 0.01
    assert "cost.synapse: 0.0 -> 0.01" in (out / "events.log").read_text()


def test_overwrite_replaces_an_earlier_run_but_never_other_directories(tmp_path):
    from nets.errors import InputError

    out = tmp_path / "run"
    evolve(config(tmp_path, generations=1), out)
    state = evolve(config(tmp_path, generations=2), out, overwrite=True)
    assert state.generation == 1 and len(log_without_seconds(out)) == 2
    other = tmp_path / "other"
    other.mkdir()
    (other / "notes.txt").write_text("mine")
    with pytest.raises(InputError, match="already exists"):
        evolve(config(tmp_path, generations=1), other, overwrite=True)
    assert (other / "notes.txt").exists()


def test_mode_schedule_freezes_the_structure_from_its_generation_on(tmp_path):
    """``mode: {0: structure, 4: parameters}``: children born before generation 4 change
    size, those born from 4 on keep their parent's hidden neurons and synapses exactly."""
    import csv

    extra = "mode: {0: structure, 4: parameters}\n"
    out = tmp_path / "run"
    evolve(config(tmp_path, generations=9, extra=extra), out)
    rows = list(csv.DictReader((out / "lineage.csv").open()))
    size = {r["id"]: (r["hidden"], r["synapses"]) for r in rows}
    born = [(int(r["born"]), size[r["id"]] != size[r["parent"]]) for r in rows if r["parent"]]
    assert any(changed for generation, changed in born if generation < 4)
    late = [changed for generation, changed in born if generation >= 4]
    assert late and not any(late)


def test_keep_nets_writes_each_generations_best_nets_ranked_and_changes_nothing_else(tmp_path):
    from nets import load_net

    evolve(config(tmp_path, generations=2), tmp_path / "one")
    evolve(config(tmp_path, generations=2, extra="keep_nets: 4\n"), tmp_path / "four")
    assert not (tmp_path / "one" / "best" / "top").exists()
    assert log_without_seconds(tmp_path / "one") == log_without_seconds(tmp_path / "four")
    for generation in (0, 1):
        folder = tmp_path / "four" / "best" / "top" / f"gen-{generation:05d}"
        ranked = [load_net(folder / f"rank-{k:02d}.yaml") for k in (1, 2, 3, 4)]
        assert sorted(p.name for p in folder.iterdir()) == [f"rank-0{k}.yaml" for k in (1, 2, 3, 4)]
        fitness = [net.meta["fitness"] for net in ranked]
        assert fitness == sorted(fitness, reverse=True)
        best = load_net(tmp_path / "four" / "best" / f"gen-{generation:05d}.yaml")
        assert (ranked[0].neurons, ranked[0].synapses) == (best.neurons, best.synapses)
        assert len({net.meta["individual"] for net in ranked}) == 4
