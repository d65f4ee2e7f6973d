"""What every method in the comparison shares: task, fitness, budget and the curve record.

All three methods (ENS3, NEAT, CMA-ES) are scored by the same function:
:func:`evaluate_nets` turns nets into :class:`~evo.evaluate.TrialJob` s (seeds from
:func:`~evo.evaluate.trial_seed`), runs them on the project's evaluator and folds the
reports with :func:`~evo.evaluate.fitness_of` (no size costs). One *evaluation* is one
trial: an individual on a task with two scenarios costs two. The :class:`Budget` refuses
any net whose trials would not fit, and the :class:`Recorder` keeps one
:class:`Evaluation` per scored net, so a curve is "best fitness so far against trials
used" with every trial counted.
"""

from __future__ import annotations

import math
import time
import zlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

import numpy as np

from evo.evaluate import (
    Evaluator,
    TrialReport,
    TrialSettings,
    fitness_of,
    trial_jobs,
    trial_seed,
)
from nets import Net

RETEST_GENERATION = 1_000_000
"""Generation coordinate of the held-out re-test trials (no method ever reaches it)."""


@dataclass(frozen=True, kw_only=True)
class BenchTask:
    """One benchmark task: a world, its scenarios, trial lengths, noise and fitness weights."""

    name: str
    """Key used on the command line and in the table."""
    world: str
    """World name as in a run config ('rail:hind', 'hexapod', 'none')."""
    scenarios: tuple[str, ...]
    """Every net is scored on each of these (mean over them)."""
    steps: int = 150
    """Net updates per trial after the warm-up."""
    warmup: int = 20
    """Net updates before fitness is accumulated."""
    trials: int = 1
    """Trials per scenario and net."""
    noise: float = 0.02
    """Gaussian sensor and motor noise (standard deviation)."""
    weights: Mapping[str, float] = field(default_factory=lambda: {"forward_distance": 1.0})
    """Fitness = sum of weight * term, averaged over scenarios and trials."""

    @property
    def trial_settings(self) -> TrialSettings:
        """What every trial of the task shares (world, scenarios, lengths, noise)."""
        shared = ("world", "scenarios", "trials", "steps", "warmup", "noise")
        return TrialSettings(**{name: getattr(self, name) for name in shared})

    @property
    def trials_per_net(self) -> int:
        """Evaluations (trials) one net costs."""
        return self.trial_settings.per_net


TASKS: dict[str, BenchTask] = {
    task.name: task
    for task in (
        BenchTask(
            name="rail:hind",
            world="rail:hind",
            scenarios=("flat", "small-obstacles"),
            weights={"forward_distance": 1.0, "smooth_oscillation": 0.02},
        ),
        BenchTask(
            name="hexapod",
            world="hexapod",
            scenarios=("flat",),
            weights={"forward_distance": 1.0, "smooth_oscillation": 0.02},
        ),
        BenchTask(
            name="none",
            world="none",
            scenarios=("flat", "high-ground"),
            weights={"forward_distance": 1.0, "amplitude": 0.02},
        ),
    )
}
"""The benchmark tasks; the rail weights are configs/quickstart.yaml's, used for all."""


class BudgetExhausted(Exception):
    """Raised out of a peer library's loop when no further net fits in the budget."""


@dataclass
class Budget:
    """A count of trials: ``limit`` in total, ``used`` so far."""

    limit: int
    used: int = 0

    @property
    def remaining(self) -> int:
        return self.limit - self.used

    def nets_that_fit(self, wanted: int, task: BenchTask) -> int:
        """How many of ``wanted`` nets can still be scored on ``task``."""
        return max(0, min(wanted, self.remaining // task.trials_per_net))


@dataclass(frozen=True)
class Evaluation:
    """One scored net: the trials used once it was scored, its fitness and size."""

    trials_used: int
    fitness: float
    hidden: int
    synapses: int


@dataclass
class Recorder:
    """Every evaluation of a run, in order, and the best net seen so far."""

    evaluations: list[Evaluation] = field(default_factory=list)
    best_fitness: float = -math.inf
    best_net: Net | None = None

    def add(self, trials_used: int, net: Net, fitness: float) -> None:
        hidden, synapses = net.size
        self.evaluations.append(Evaluation(trials_used, fitness, hidden, synapses))
        if math.isfinite(fitness) and fitness > self.best_fitness:
            self.best_fitness = fitness
            self.best_net = net

    def settle(self, net: Net, fitness: float) -> None:
        """Report ``net`` (already recorded, with this fitness) as the run's result, even
        if an earlier net scored higher: a method that prunes its best net reports the
        pruned net and the pruned net's own fitness, never the unpruned net's."""
        self.best_fitness = fitness
        self.best_net = net


@dataclass(frozen=True, kw_only=True)
class RunResult:
    """What one method's run on one task with one seed produced."""

    method: str
    task: str
    seed: int
    budget: int
    trials_used: int
    best_fitness: float
    retest_fitness: float
    """Mean fitness of the best net on held-out trials (same seeds for every method)."""
    hidden: int
    synapses: int
    seconds: float
    evaluations: tuple[Evaluation, ...]
    settings: dict[str, Any]
    """The method's settings, as run (for the table's notes)."""

    def best_so_far(self, grid: Sequence[int]) -> list[float]:
        """Best fitness reached with at most each number of trials in ``grid`` (NaN before).

        From the run's last trial on it is the reported ``best_fitness`` (the same for a
        method that reports the best net it saw; a pruned net's own fitness otherwise)."""
        out = []
        best = math.nan
        records = iter(self.evaluations)
        current = next(records, None)
        for point in grid:
            while current is not None and current.trials_used <= point:
                if math.isfinite(current.fitness) and not current.fitness <= best:
                    best = current.fitness
                current = next(records, None)
            if point >= self.trials_used and math.isfinite(self.best_fitness):
                best = self.best_fitness
            out.append(best)
        return out


@dataclass
class Scorer:
    """Scores nets on a task through the project's evaluator, charging the budget."""

    task: BenchTask
    evaluator: Evaluator
    budget: Budget
    run_seed: int
    recorder: Recorder = field(default_factory=Recorder)

    def score(self, nets: Sequence[Net], generation: int, ids: Sequence[int]) -> list[float]:
        """Fitness of the leading nets that fit in the budget (fewer values if it runs out).

        ``ids[k]`` is net k's individual id in the trial seeds of ``generation``.
        """
        count = self.budget.nets_that_fit(len(nets), self.task)
        values = evaluate_nets(
            nets[:count],
            self.task,
            self.evaluator,
            run_seed=self.run_seed,
            generation=generation,
            ids=ids[:count],
        )
        for net, value in zip(nets[:count], values, strict=True):
            self.budget.used += self.task.trials_per_net
            self.recorder.add(self.budget.used, net, value)
        return values


def evaluate_nets(
    nets: Sequence[Net],
    task: BenchTask,
    evaluator: Evaluator,
    *,
    run_seed: int,
    generation: int,
    ids: Sequence[int],
) -> list[float]:
    """Fitness of each net (NaN if a trial failed): the one fitness function of the benchmark."""
    jobs = trial_jobs(
        list(zip(ids, nets, strict=True)),
        task.trial_settings,
        lambda individual, s, trial: trial_seed(run_seed, generation, individual, s, trial),
    )
    reports: dict[int, list[TrialReport]] = {ids[k]: [] for k in range(len(nets))}
    for report in evaluator.run(jobs):
        reports[report.individual].append(report)
    return [fitness_of(reports[ids[k]], task.weights)[0] for k in range(len(nets))]


def retest(
    net: Net | None, task: BenchTask, evaluator: Evaluator, run_seed: int, trials: int
) -> float:
    """Mean fitness of ``net`` over ``trials`` held-out trial sets (NaN without a net)."""
    if net is None or trials < 1:
        return math.nan
    values = [
        evaluate_nets(
            [net], task, evaluator, run_seed=run_seed, generation=RETEST_GENERATION, ids=[k]
        )[0]
        for k in range(trials)
    ]
    return float(np.mean(values))


class Method(Protocol):
    """A method adapter: evolve on a task within a budget, scoring through ``scorer``."""

    name: str

    def settings(self, task: BenchTask) -> dict[str, Any]:
        """The settings it will run ``task`` with (documented in the table)."""
        ...

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        """Evolve until the scorer's budget is used up."""
        ...


def run_method(
    method: Method,
    task: BenchTask,
    *,
    budget: int,
    seed: int,
    evaluator: Evaluator,
    retest_trials: int = 3,
) -> RunResult:
    """One run of ``method`` on ``task``: evolve within ``budget`` trials, then re-test."""
    scorer = Scorer(task=task, evaluator=evaluator, budget=Budget(budget), run_seed=seed)
    started = time.perf_counter()
    method.run(task, scorer, np.random.SeedSequence([seed, zlib_key(method.name)]))
    seconds = time.perf_counter() - started
    best = scorer.recorder.best_net
    hidden, synapses = best.size if best is not None else (0, 0)
    return RunResult(
        method=method.name,
        task=task.name,
        seed=seed,
        budget=budget,
        trials_used=scorer.budget.used,
        best_fitness=scorer.recorder.best_fitness,
        retest_fitness=retest(best, task, evaluator, seed, retest_trials),
        hidden=hidden,
        synapses=synapses,
        seconds=seconds,
        evaluations=tuple(scorer.recorder.evaluations),
        settings=method.settings(task),
    )


def zlib_key(name: str) -> int:
    """A stable integer for a method name (a SeedSequence word; ``hash`` is salted)."""
    return zlib.crc32(name.encode())
