"""The ENS3 generation loop: reproduce + vary, evaluate, select, log, checkpoint.

One generation g, in EvoSun's order::

    control.yaml changes applied          (live keys, logged)
    population = reproduce(select(previous population), varied)     (g > 0; per island)
    evaluate every individual, parents included (fitness is noisy)
    log row, best net, lineage; checkpoint                          (atomic)

All randomness derives from the run seed: selection from (seed, g), each child's
variation from (seed, g, child id), each trial from (seed, g, individual, scenario,
trial). No generator state is carried between generations, so a resumed run continues
exactly as the uninterrupted one would have.
"""

from __future__ import annotations

import copy
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

from evo.config import RunConfig
from evo.control import apply_control, changes, control_text
from evo.evaluate import (
    Evaluator,
    TrialJob,
    TrialReport,
    TrialSettings,
    fitness_of,
    trial_jobs,
    trial_seed,
)
from evo.islands import breed, island_best, on_islands
from evo.policies import BREED, RESTART, TUNE, OnEvaluation, Policies, PolicyState, uses_policies
from evo.population import Individual, initial_population
from evo.prune import PruneResult, config_scorer, prune_net
from evo.setup import Prepared, check_semantics
from evo.store import RunState, RunStore
from evo.tasks import task_terms, weights_of
from nets import Net
from nets.errors import InputError

PLOT_INTERVAL = 20.0
"""Seconds between redraws of fitness.png during a run (always drawn at the end)."""


def start_run(prepared: Prepared, out: str | Path) -> tuple[RunStore, RunState]:
    """Create the run directory for a validated config (InputError if ``out`` is taken)."""
    RunStore.check_new(out)
    store = RunStore(out)
    state = RunState(
        config=prepared.config, base_config=prepared.config, seeds=list(prepared.seeds)
    )
    if uses_policies(prepared.config):
        state.policy = PolicyState()
    text = control_text(prepared.config)
    state.control_text = text
    store.create(state, prepared.config_text, text)
    return store, state


def generation_jobs(
    population: list[Individual], config: RunConfig, generation: int
) -> list[TrialJob]:
    """Every trial of a generation: individuals x scenarios x trials, seeded by their
    coordinates (the evaluation the loop runs, and the benchmark times)."""
    return trial_jobs(
        [(ind.id, ind.net) for ind in population],
        TrialSettings.of(config),
        lambda individual, s, trial: trial_seed(config.seed, generation, individual, s, trial),
    )


class Evolution:
    """Runs generations of one run directory until the limit, a stop, or Ctrl-C."""

    unit = "individual"
    """What the evaluated entries of ``state.population`` are called in events.log."""

    def __init__(
        self,
        store: RunStore,
        state: RunState,
        evaluator: Evaluator,
        *,
        progress: bool = True,
        echo: Callable[[str], None] | None = None,
        report: bool = True,
        on_evaluation: OnEvaluation | None = None,
    ) -> None:
        self.store = store
        self.state = state
        self.evaluator = evaluator
        self.progress = progress
        self.report = report
        """Whether the run draws fitness.png and replays its best net at the end."""
        self.policies = (
            Policies(state, on_evaluation) if getattr(state, "policy", None) is not None else None
        )
        """The search policies (budget, cost switch-on, restarts, ...); None: none."""
        self.latest: dict[int, float] = {}
        """The last evaluation's raw fitness per evaluated individual (before averaging)."""
        self.echo = echo or (lambda line: print(line, file=sys.stderr, flush=True))
        self.evaluator.log = self.event
        self.terms, _ = task_terms(state.config.world)
        self._last_plot = 0.0
        self.seconds_evaluating = 0.0
        self.seconds_total = 0.0
        self._timed: list[float] = []
        """Seconds of each generation recorded in this session (for the ETA)."""

    # ---- the loop ------------------------------------------------------------------
    def run(self) -> RunState:
        """Run to the generation limit; Ctrl-C stops after the last complete checkpoint."""
        state = self.state
        policy = getattr(state, "policy", None)
        if not state.finished and policy is not None and policy.before_end is not None:
            state.policy = policy.before_end  # resumed after its end: from before the pruning
        try:
            while not state.finished:
                generation = state.generation + 1
                self.apply_control(generation)
                limit = state.config.generations
                spent = self.policies is not None and self.policies.spent(generation)
                if spent or (limit is not None and generation >= limit):
                    state.finished = True
                    self.event(f"finished after generation {state.generation}{self._used()}")
                    self.prune_best()
                    self.write_logs()
                    self.store.save_checkpoint(state)
                    break
                self.step(generation)
        except KeyboardInterrupt:
            self.echo("")
            self.event(f"interrupted; last complete generation {state.generation}")
            self.write_logs()
        self.finish()
        return state

    def step(self, generation: int) -> None:
        """Make, evaluate and record one generation (then checkpoint)."""
        started = time.perf_counter()
        state = self.state
        policies = self.policies
        plan = BREED if policies is None else policies.plan(self, generation)
        config = state.config.at(generation)
        if policies is not None:
            config = policies.configure(config)
        vectors = None
        if generation == 0 or plan == RESTART:
            population = initial_population(
                state.seeds, config, generation=generation, first_id=state.next_id
            )
            state.next_id = max(ind.id for ind in population) + 1
        elif plan == TUNE:
            assert policies is not None
            population, vectors = policies.tuning_members(generation, state.next_id)
            state.next_id += len(population)
        else:
            population, state.next_id, migrations = breed(
                state.population, generation, state.next_id, config
            )
            for migration in migrations:
                self.event(f"generation {generation}: {migration}")
        if policies is not None:  # the last generation: only the nets that still fit
            due = [ind.id for ind in due_for_trials(population, config)]
            dropped = set(due[policies.fits(len(due)) :])
            population = [ind for ind in population if ind.id not in dropped]
        bred = len(population)
        evaluated_at = time.perf_counter()
        population, evaluations = self.evaluate(population, config, generation)
        self.seconds_evaluating += time.perf_counter() - evaluated_at
        if policies is not None:
            policies.evaluated(population, self.latest, generation)
            if vectors is not None and bred == len(vectors):  # not cut short by the budget
                policies.tell(vectors, population, self.latest)
        state.population = population
        state.generation = generation
        self.record(generation, config, evaluations, time.perf_counter() - started)
        self.store.save_checkpoint(state)
        self.seconds_total += time.perf_counter() - started

    # ---- pruning ----------------------------------------------------------------------
    def prune_best(self) -> PruneResult | None:
        """Prune the last generation's best net (``prune`` config section) into
        best-pruned.yaml; None if pruning is off or there is no best. Under search policies:
        prune the best net recorded (``prune.share``) and write the run's result."""
        if self.policies is not None:
            return self.prune_recorded()
        config = self.state.config.at(self.state.generation)
        if config.prune.evaluations <= 0:
            return None
        result = self.prune(config.prune.evaluations, config)
        if result is None:
            return None
        best, pruned = result
        run = self.store.path.name
        net = replace(
            pruned.net,
            name=f"{run}-gen{self.state.generation}-pruned",
            description=(
                f"best of generation {self.state.generation} of run {run} "
                f"({self.state.config.world}, seed {self.state.config.seed}), pruned"
            ),
            meta={
                **best.net.meta,
                "run": run,
                "config": str(self.store / "config.yaml"),
                "world": self.state.config.world,
                "generation": self.state.generation,
                "individual": best.id,
                "fitness": pruned.fitness,
                "unpruned_fitness": pruned.reference,
                "unpruned_size": list(pruned.original_size),
                "prune_evaluations": pruned.evaluations,
            },
        )
        from nets import dumps_net
        from nets.files import write_atomic

        write_atomic(self.store / "best-pruned.yaml", dumps_net(net))
        self.event(f"best-pruned.yaml: individual {best.id} {pruned.summary()}")
        return pruned

    def prune_recorded(self) -> PruneResult | None:
        """The pruning that ends a run under search policies (``prune.share``, or
        ``prune.final_share`` after ``prune.before_tuning``) into best-pruned.yaml, and the
        run's result into best-run.yaml: the best net any evaluation scored, or the pruned
        net with its own fitness."""
        assert self.policies is not None
        before = copy.deepcopy(self.state.policy)
        pruned = self.policies.prune_at_end(self)
        policy = self.policies.state
        policy.before_end = before
        best = policy.best
        if pruned is not None and best is not None:
            meta = {
                "fitness": pruned.fitness,
                "unpruned_fitness": pruned.reference,
                "unpruned_size": list(pruned.original_size),
                "prune_evaluations": pruned.evaluations,
            }
            self.write_result("best-pruned.yaml", pruned.net, best.individual, "pruned", meta)
            self.event(f"best-pruned.yaml: individual {best.individual.id} {pruned.summary()}")
        if policy.result_net is not None and best is not None:
            meta = {"fitness": policy.result_fitness, "trials_used": policy.used}
            self.write_result("best-run.yaml", policy.result_net, best.individual, "result", meta)
        return pruned

    def write_result(
        self, name: str, net: Net, ind: Individual, what: str, meta: dict[str, Any]
    ) -> None:
        """Write ``net`` (from ``ind``'s line) as the run's file ``name``."""
        from nets import dumps_net
        from nets.files import write_atomic

        run, config = self.store.path.name, self.state.config
        named = replace(
            net,
            name=f"{run}-{what}",
            description=f"{what} of run {run} ({config.world}, seed {config.seed})",
            meta={
                **net.meta,
                "run": run,
                "config": str(self.store / "config.yaml"),
                "world": config.world,
                "individual": ind.id,
                **meta,
            },
        )
        write_atomic(self.store / name, dumps_net(named))

    def _used(self) -> str:
        """'; 900 of 900 trials used' under a budget (nothing without)."""
        if self.policies is None or self.state.config.budget.trials is None:
            return ""
        return f"; {self.policies.state.used} of {self.state.config.budget.trials} trials used"

    def prune(self, evaluations: int, config: RunConfig) -> tuple[Individual, PruneResult] | None:
        """Prune the population's best net (by fitness) on the trials of its last
        evaluation: those of its birth generation with ``reevaluate: never`` (and with
        'elite' for a net evaluated once), else the last generation's. Its raw fitness is
        the reference, except where it is a mean over several evaluations ('average', and
        'elite' for a net evaluated more than once): then the reference is evaluated on
        those trials (one of ``evaluations``)."""
        state = self.state
        alive = [ind for ind in state.population if not ind.failed]
        if not alive:
            return None
        best = max(alive, key=lambda ind: ind.fitness)
        mode = config.population.reevaluate
        once = mode == "never" or (mode == "elite" and best.evaluations == 1)
        generation = best.born if once else state.generation
        # a single evaluation's score is the reference; a mean over several is no trial set's
        reference = best.raw_fitness if mode == "always" or once else None
        pruned = self.prune_on(
            best,
            generation,
            reference,
            evaluations,
            tolerance=config.prune.tolerance,
            bulk=config.prune.bulk,
        )
        return best, pruned

    def prune_on(
        self,
        ind: Individual,
        generation: int,
        reference: float | None,
        evaluations: int,
        *,
        tolerance: float,
        bulk: bool,
        on_score: Callable[[Net, float], None] | None = None,
    ) -> PruneResult:
        """Prune ``ind``'s net on the trials of its evaluation in ``generation`` (the run
        config's world, scenarios and weights); ``reference``: its score there, if known."""
        score = config_scorer(self.evaluator, self.state.config, generation, ind.id, on_score)
        return prune_net(
            ind.net,
            score,
            evaluations=evaluations,
            tolerance=tolerance,
            bulk=bulk,
            reference=reference,
        )

    # ---- evaluation -------------------------------------------------------------------
    def evaluate(
        self, population: list[Individual], config: RunConfig, generation: int
    ) -> tuple[list[Individual], int]:
        """The population with this generation's fitness, and the number of trials run.

        Who is evaluated follows ``population.reevaluate`` (see :func:`due_for_trials`); an
        individual that is not keeps its raw fitness, charged this generation's costs."""
        mode = config.population.reevaluate
        due = due_for_trials(population, config)
        jobs = generation_jobs(due, config, generation)
        self.evaluator.trial_timeout = config.trial_timeout
        self.evaluator.log = lambda message: self.event(f"generation {generation}: {message}")
        reports: dict[int, list[TrialReport]] = {ind.id: [] for ind in due}
        self.latest = {}
        best = -math.inf
        bar = self._bar(len(jobs), generation)
        per_individual = len(config.scenarios) * config.trials
        by_id = {ind.id: ind for ind in due}
        weights = weights_of(config)
        for report in self.evaluator.run(jobs):
            reports[report.individual].append(report)
            if len(reports[report.individual]) == per_individual and bar is not None:
                ind = by_id[report.individual]
                value, _, _ = self._fitness(ind, reports[report.individual], weights, config)
                value = self.charge(value, ind, config)
                if math.isfinite(value) and value > best:
                    best = value
                    bar.set_postfix_str(f"best {best:.4g}", refresh=False)
            if bar is not None:
                bar.update(1)
        if bar is not None:
            bar.close()
        evaluated = []
        for ind in population:
            if ind.id not in reports:
                evaluated.append(replace(ind, fitness=self.charge(ind.raw_fitness, ind, config)))
                continue
            raw, terms, error = self._fitness(ind, reports[ind.id], weights, config)
            self.latest[ind.id] = raw
            if error:
                self.event(f"generation {generation}: {self.unit} {ind.id} failed: {error}")
                evaluated.append(
                    replace(
                        ind,
                        fitness=math.nan,
                        raw_fitness=math.nan,
                        terms=terms,
                        error=error,
                        evaluations=ind.evaluations + 1,
                    )
                )
                continue
            if mode in ("average", "elite") and ind.evaluations > 0:
                raw, terms = running_mean(ind, raw, terms)
            evaluated.append(
                replace(
                    ind,
                    fitness=self.charge(raw, ind, config),
                    raw_fitness=raw,
                    terms=terms,
                    error=None,
                    evaluations=ind.evaluations + 1,
                )
            )
        return evaluated, len(jobs)

    @staticmethod
    def _fitness(
        ind: Individual, reports: list[TrialReport], weights: dict[str, float], config: RunConfig
    ) -> tuple[float, dict[str, float], str | None]:
        """(raw fitness without size costs, mean terms, error) of one evaluation."""
        return fitness_of(reports, weights)

    @staticmethod
    def charge(raw: float, ind: Individual, config: RunConfig) -> float:
        """The fitness selection sees: ``raw`` minus the individual's size costs."""
        return config.cost.charged(raw, ind.net.size)

    def _bar(self, total: int, generation: int):  # noqa: ANN202 - tqdm or None
        if not self.progress:
            return None
        from tqdm import tqdm

        return tqdm(
            total=total,
            desc=f"gen {generation}",
            unit="trial",
            leave=False,
            file=sys.stderr,
            dynamic_ncols=True,
        )

    # ---- recording -------------------------------------------------------------------
    def record(self, generation: int, config: RunConfig, evaluations: int, seconds: float) -> None:
        state = self.state
        population = state.population
        alive = [ind for ind in population if not ind.failed]
        values = np.array([ind.fitness for ind in alive]) if alive else np.array([math.nan])
        best = max(alive, key=lambda ind: ind.fitness) if alive else None
        row = {
            "generation": generation,
            "population": len(population),
            "best_fitness": float(values.max()),
            "mean_fitness": float(values.mean()),
            "median_fitness": float(np.median(values)),
            "best_hidden": best.net.size[0] if best else None,
            "best_synapses": best.net.size[1] if best else None,
            **size_statistics(population),
            "best_id": best.id if best else None,
            "best_age": best.age(generation) if best else None,
            "failed": len(population) - len(alive),
            "evaluations": evaluations,
            "seconds": round(seconds, 3),
            "island_best": island_summary(population, config.population.islands),
        }
        if best is not None:
            row.update({f"best_{k}": v for k, v in best.terms.items()})
        self.extend_row(row, generation)
        state.log_rows.append(row)
        state.lineage_rows.extend(self.lineage(generation))
        if best is not None:
            self.store.save_best(self.named(best, generation), generation)
            if config.keep_nets > 1:
                ranked = sorted(alive, key=lambda ind: -ind.fitness)[: config.keep_nets]
                for rank, ind in enumerate(ranked, start=1):
                    self.store.save_ranked(self.named(ind, generation, rank), generation, rank)
        self.write_logs()
        size = f"{row['best_hidden']}/{row['best_synapses']}" if best else "-"
        self.echo(
            f"gen {generation:4d}{self._progress(generation, seconds)}  pop {row['population']:3d}"
            f"  best {row['best_fitness']:9.4g}  mean {row['mean_fitness']:9.4g}"
            f"  hidden/synapses {size:>7}  {seconds:6.1f} s{self._eta(generation, seconds)}"
        )
        if self.report and time.monotonic() - self._last_plot > PLOT_INTERVAL:
            self.plot()

    def named(self, ind: Individual, generation: int, rank: int = 1) -> Net:
        """The individual's net named after the run and generation, with where it came from."""
        state = self.state
        place = "best" if rank == 1 else f"rank {rank}"
        return replace(
            ind.net,
            name=f"{self.store.path.name}-gen{generation}" + ("" if rank == 1 else f"-{rank}"),
            description=(
                f"{place} of generation {generation} of run {self.store.path.name} "
                f"({state.config.world}, seed {state.config.seed}), fitness {ind.fitness:.4g}"
            ),
            meta={
                **ind.net.meta,
                "run": self.store.path.name,
                "config": str(self.store / "config.yaml"),
                "world": state.config.world,
                "generation": generation,
                "individual": ind.id,
                "parent": ind.parent,
                "fitness": ind.fitness,
                "terms": dict(ind.terms),
            },
        )

    def _progress(self, generation: int, seconds: float) -> str:
        """'/49': the last generation of the limit (nothing without one)."""
        limit = self.state.config.generations
        return "" if limit is None else f"/{limit - 1}"

    def _eta(self, generation: int, seconds: float) -> str:
        """'  eta 12m': the generations left at this session's mean time per generation."""
        self._timed.append(seconds)
        limit = self.state.config.generations
        if limit is None or generation >= limit - 1:
            return ""
        left = (limit - 1 - generation) * sum(self._timed) / len(self._timed)
        return f"  eta {_duration(left)}"

    def extend_row(self, row: dict, generation: int) -> None:
        """Hook for engines that log more than one population (see evo.coevolution)."""

    def lineage(self, generation: int) -> list[dict]:
        """Lineage rows of the individuals born in ``generation``."""
        return [lineage_row(ind) for ind in self.state.population if ind.born == generation]

    def write_logs(self) -> None:
        """log.csv, lineage.csv and events.log from the run state."""
        self.store.write_logs(self.state, list(self.terms))

    def event(self, message: str) -> None:
        """A line for events.log (written with the next log update) and stderr."""
        self.state.events.append(message)
        self.echo(f"ens3: {message}")

    def apply_control(self, generation: int) -> None:
        """Apply control.yaml if its text changed since it was last read."""
        state = self.state
        try:
            raw = self.store.control.read_bytes()
        except OSError:
            return
        text = raw.decode("utf-8", errors="replace")
        if text == state.control_text:
            return
        state.control_text = text
        if "\ufffd" in text and text.encode("utf-8") != raw:
            self.event(f"generation {generation}: control.yaml ignored: not UTF-8 text")
            return
        try:
            new = apply_control(self.store.control, state.base_config)
            check_semantics(new, file=self.store.control)  # the policy checks included
            if state.policy is None and uses_policies(new):
                raise InputError(
                    "search policies cannot be switched on in a run started without them",
                    file=self.store.control,
                    key="restart.after",
                )
        except InputError as err:
            self.event(f"generation {generation}: control.yaml ignored: {err}")
            return
        for line in changes(state.config, new):
            self.event(f"generation {generation}: control.yaml: {line}")
        state.config = new

    def plot(self) -> None:
        from analysis.drawing import plot_fitness

        plot_fitness([self.store.path], path=self.store / "fitness.png")
        self._last_plot = time.monotonic()

    def finish(self) -> None:
        """Final plot and replay of the best net (after a limit, a stop or Ctrl-C)."""
        if not self.state.log_rows or not self.report:
            return
        self.plot()
        try:
            from evo.replay import write_replay

            write_replay(self.store, self.state)
        except KeyboardInterrupt:
            self.echo("ens3: replay skipped")


def needs_trials(ind: Individual, mode: str) -> bool:
    """Whether ``ind`` is evaluated this generation under ``population.reevaluate`` ``mode``
    regardless of its rank: always, except that with 'never' and 'elite' an individual
    evaluated before (and not failed) keeps its fitness (see :func:`due_for_trials` for
    the elites of 'elite')."""
    return mode not in ("never", "elite") or ind.evaluations == 0 or ind.failed


def elites(population: Sequence[Individual], keep_best: int) -> set[int]:
    """Ids of the ``keep_best`` survivors with the highest fitness (ties: first in order).

    Called before a generation's evaluation, these are the elites the last selection kept
    (``keep_best`` of :func:`evo.selection.select`: they always survive, and no other
    survivor has a higher fitness)."""
    veterans = [
        (k, ind)
        for k, ind in enumerate(population)
        if ind.evaluations > 0 and not ind.failed and math.isfinite(ind.fitness)
    ]
    veterans.sort(key=lambda pair: (-pair[1].fitness, pair[0]))
    return {ind.id for _, ind in veterans[:keep_best]}


def due_for_trials(population: Sequence[Individual], config: RunConfig) -> list[Individual]:
    """The individuals of ``population`` (in its order) evaluated this generation under
    ``population.reevaluate``: :func:`needs_trials`, plus the elites with 'elite' (those of
    every island with ``population.islands``)."""
    mode = config.population.reevaluate
    chosen: set[int] = set()
    if mode == "elite":  # each island's elites (the whole population's without islands)
        for members in on_islands(population, config.population.islands):
            chosen |= elites(members, config.population.keep_best)
    return [ind for ind in population if needs_trials(ind, mode) or ind.id in chosen]


def running_mean(
    ind: Individual, raw: float, terms: dict[str, float]
) -> tuple[float, dict[str, float]]:
    """Raw fitness and terms averaged over the earlier evaluations of ``ind`` and this one."""
    n = ind.evaluations
    mean_terms = {k: (ind.terms.get(k, v) * n + v) / (n + 1) for k, v in terms.items()}
    return (ind.raw_fitness * n + raw) / (n + 1), mean_terms


def island_summary(population: Sequence[Individual], islands: int) -> str | None:
    """Each island's best fitness, space-separated ('nan' for an island without a
    working net); None for a single population."""
    if islands == 1:
        return None
    bests = [island_best(members) for members in on_islands(population, islands)]
    return " ".join("nan" if b is None else f"{b.fitness:.4g}" for b in bests)


def lineage_row(ind: Individual) -> dict:
    """One lineage.csv row: who an individual is, whose child, its size and fitness."""
    return {
        "id": ind.id,
        "parent": ind.parent,
        "born": ind.born,
        "island": ind.island,
        "hidden": ind.net.size[0],
        "synapses": ind.net.size[1],
        "fitness": ind.fitness,
    }


def _duration(seconds: float) -> str:
    """'45 s', '12 min', '3.5 h'."""
    if seconds < 90:
        return f"{seconds:.0f} s"
    if seconds < 5400:
        return f"{seconds / 60:.0f} min"
    return f"{seconds / 3600:.1f} h"


def size_statistics(population: list[Individual]) -> dict[str, float]:
    """Mean and standard deviation of the population's hidden neurons and synapses."""
    sizes = np.array([ind.net.size for ind in population], dtype=float).reshape(-1, 2)
    out = {}
    for k, part in enumerate(("hidden", "synapses")):
        values = sizes[:, k] if len(sizes) else np.array([math.nan])
        out[f"mean_{part}"] = round(float(values.mean()), 3)
        out[f"sd_{part}"] = round(float(values.std()), 3)
    return out
