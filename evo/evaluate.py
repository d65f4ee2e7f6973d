"""Evaluation: trials as plain-data jobs, run in parallel, folded into fitness values.

Every trial is a :class:`TrialJob` (world name, net, scenario, lengths, noise, seed) sent
to the module-level :func:`run_job` - on the calling process (``jobs=1``), on loky worker
processes (default) or on a dask / ray cluster through joblib's backends. A trial's seed
comes from :func:`trial_seed` (run seed, generation, individual id, scenario index, trial
index), so results do not depend on which worker ran it or in what order.

A trial that raises comes back as an error message. Workers cannot change results or
hang a run: a worker that dies, or a trial that makes no progress for the trial timeout
(a stopped or stuck worker), ends its round of jobs, and exactly the jobs left without a
report run again on fresh workers, each counted once (:meth:`Evaluator._guarded`); a
trial without progress is retried once, then failed. Deaths, cancellations and retries
are logged (events.log in a run). Either way the run goes on.
"""

from __future__ import annotations

import contextlib
import math
import os
import re
import time
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from evo.streams import Stream
from evo.tasks import option_items, task_for
from nets import Net
from nets.errors import InputError

TRIAL_STREAM = Stream.TRIAL
"""First word of a trial's seed key; other streams (selection, variation) use others."""
BACKENDS = ("loky", "dask", "ray")
BACKEND_PACKAGES = {"dask": ("distributed", "ens3[cluster]"), "ray": ("ray", "ray")}
"""Per optional backend: the module it needs and what to install for it."""
TIMEOUT_FLOOR = 60.0
"""Seconds the automatic trial timeout never goes below: a fresh worker's first trial also
imports pybullet and the compiled net code and builds its world (1-6 s measured alone,
about 35 s for the first generation of two workers starting on two busy cores), and after
a cancellation every worker is a fresh one."""
TIMEOUT_FACTOR = 10.0
"""The automatic trial timeout is this many times the slowest trial reported so far."""
ATTEMPTS = 2
"""Runs a trial gets before it is failed, when it made no progress (or killed its worker)."""


def check_backend_installed(backend: str) -> None:
    """InputError naming what to install when ``backend``'s package is missing."""
    import importlib.util

    module, install = BACKEND_PACKAGES[backend]
    if importlib.util.find_spec(module) is None:
        raise InputError(
            f"the {backend} backend needs the {module} package: pip install '{install}'",
            key="--backend",
        )


def trial_seed(run_seed: int, generation: int, individual: int, scenario: int, trial: int) -> int:
    """The seed of one trial, derived from its coordinates only."""
    sequence = np.random.SeedSequence(
        [run_seed, TRIAL_STREAM, generation, individual, scenario, trial]
    )
    return int(sequence.generate_state(1, np.uint32)[0])


@dataclass(frozen=True)
class TrialJob:
    """One trial as plain data: everything a worker needs, nothing it has to look up."""

    individual: int
    world: str
    net: Net
    scenario: str
    trial: int
    steps: int
    warmup: int
    noise: float
    seed: int
    world_options: tuple[tuple[str, Any], ...] = ()
    """World settings as sorted (name, value) pairs (hashable: the worker's task cache key)."""


@dataclass(frozen=True, kw_only=True)
class TrialSettings:
    """What every trial of one evaluation shares: world, scenarios, lengths, noise.

    Built once from a run config (:meth:`of`) or from a command's options, and handed to
    :func:`trial_jobs`, so no caller spells the block out again."""

    world: str
    scenarios: tuple[str, ...]
    """Every net runs ``trials`` trials in each of these (in this order)."""
    trials: int
    steps: int
    """Counted net updates per trial, after the warm-up."""
    warmup: int
    noise: float
    world_options: tuple[tuple[str, Any], ...] = ()
    """World settings as sorted (name, value) pairs (:func:`evo.tasks.option_items`)."""

    @classmethod
    def of(cls, config: Any) -> TrialSettings:
        """The trial settings of a run config (``config``: a :class:`~evo.config.RunConfig`
        resolved for one generation, see :meth:`~evo.config.RunConfig.at`)."""
        return cls(
            world=config.world,
            scenarios=tuple(config.scenarios),
            trials=config.trials,
            steps=config.steps,
            warmup=config.warmup,
            noise=config.noise,
            world_options=option_items(config.world_options),
        )

    @property
    def per_net(self) -> int:
        """Trials one net costs: scenarios x trials."""
        return len(self.scenarios) * self.trials


def trial_jobs(
    nets: Sequence[tuple[int, Net]],
    settings: TrialSettings,
    seed_of: Callable[[int, int, int], int],
) -> list[TrialJob]:
    """Every trial of ``(individual, net)`` pairs: nets x scenarios x trials, in that order,
    each seeded by ``seed_of(individual, scenario index, trial)``."""
    return [
        TrialJob(
            individual=individual,
            world=settings.world,
            net=net,
            scenario=scenario,
            trial=trial,
            steps=settings.steps,
            warmup=settings.warmup,
            noise=settings.noise,
            seed=seed_of(individual, s, trial),
            world_options=settings.world_options,
        )
        for individual, net in nets
        for s, scenario in enumerate(settings.scenarios)
        for trial in range(settings.trials)
    ]


@dataclass(frozen=True)
class TrialReport:
    """A trial's fitness terms, or the error that stopped it."""

    individual: int
    scenario: str
    trial: int
    terms: dict[str, float] | None
    error: str | None = None
    seconds: float = field(default=0.0, compare=False)
    """Wall time the worker spent on the trial (for the automatic trial timeout)."""


def run_job(job: TrialJob) -> TrialReport:
    """Worker entry point: run one trial on this worker's (cached) world."""
    started = time.perf_counter()
    try:
        outcome = task_for(job.world, job.world_options).run_trial(
            job.net,
            job.scenario,
            steps=job.steps,
            warmup=job.warmup,
            noise=job.noise,
            seed=job.seed,
        )
        bad = [k for k, v in outcome.terms.items() if not math.isfinite(v)]
        if bad:
            raise FloatingPointError(f"non-finite fitness terms: {', '.join(bad)}")
        return TrialReport(
            job.individual,
            job.scenario,
            job.trial,
            outcome.terms,
            seconds=time.perf_counter() - started,
        )
    except Exception as err:  # noqa: BLE001 - reported as a failed trial, run goes on
        last = traceback.extract_tb(err.__traceback__)[-1:]
        where = f" ({last[0].filename}:{last[0].lineno})" if last else ""
        return TrialReport(
            job.individual,
            job.scenario,
            job.trial,
            None,
            f"{type(err).__name__}: {err}{where}",
            seconds=time.perf_counter() - started,
        )


def fitness_of(
    reports: Sequence[TrialReport], weights: Mapping[str, float]
) -> tuple[float, dict[str, float], str | None]:
    """(raw fitness, mean terms, error) of one individual from its trial reports.

    raw fitness = mean over scenarios x trials of sum_k weight_k * term_k; the size costs
    selection adds are :meth:`evo.config.Cost.charged`'s.
    """
    errors = [f"{r.scenario} trial {r.trial}: {r.error}" for r in reports if r.error]
    if errors or not reports:
        return math.nan, {}, "; ".join(errors) or "no trials"
    names = sorted({k for r in reports for k in r.terms})  # type: ignore[union-attr]
    means = {k: float(np.mean([r.terms.get(k, 0.0) for r in reports])) for k in names}  # type: ignore[union-attr]
    missing = [k for k in weights if k not in means]
    if missing:
        return math.nan, means, f"trial reported no term {', '.join(missing)}"
    return float(sum(w * means[k] for k, w in weights.items())), means, None


class Evaluator:
    """Runs trial jobs with joblib: sequential, loky (default), dask or ray.

    Use as a context manager; the worker pool (and the worlds cached in it) lives across
    generations. Every job gets exactly one report, in job order, whatever happens to
    the workers: each round of jobs runs on its own ``joblib.Parallel``, and a round that
    a dead worker or a trial without progress ends is followed by rounds of exactly the
    jobs it left without a report (see :meth:`_guarded`).
    """

    def __init__(
        self,
        jobs: int = 1,
        backend: str = "loky",
        scheduler: str | None = None,
        *,
        trial_timeout: float | None = None,
    ) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}")
        self.jobs = jobs
        self.backend = backend
        self.scheduler = scheduler
        self.trial_timeout = trial_timeout
        """Seconds a trial may go without progress before it is cancelled (None: automatic,
        see :meth:`timeout`; the run loop sets the config's ``trial_timeout``)."""
        self.work: Callable[[TrialJob], TrialReport] = run_job
        """What a worker does with a job (a module-level function: it is pickled)."""
        self.log: Callable[[str], None] = lambda message: None
        self._stack = contextlib.ExitStack()
        self._n_jobs: int | None = None
        """joblib's n_jobs while the pool is up; None: trials run in this process."""
        self._slowest = 0.0
        self._relaunches = 0

    def __enter__(self) -> Evaluator:
        if self.jobs == 1 and self.backend == "loky":
            return self
        import joblib

        if self.backend in ("dask", "ray"):
            check_backend_installed(self.backend)
        if self.backend == "dask":
            from distributed import Client

            client = Client(self.scheduler) if self.scheduler else Client(processes=False)
            self._stack.callback(client.close)
            self._stack.enter_context(joblib.parallel_config(backend="dask"))
            self._n_jobs = -1 if self.jobs == 1 else self.jobs
        elif self.backend == "ray":
            from ray.util.joblib import register_ray

            register_ray()
            self._stack.enter_context(joblib.parallel_config(backend="ray"))
            self._n_jobs = -1 if self.jobs == 1 else self.jobs
        else:
            from evo.workers import quiet_resource_trackers, tracker_relaunches, watch_parent

            quiet_resource_trackers()
            self._relaunches = tracker_relaunches()
            self._stack.enter_context(
                joblib.parallel_config(
                    backend="loky", initializer=watch_parent, initargs=(os.getpid(),)
                )
            )
            self._n_jobs = self.jobs
        return self

    def __exit__(self, *exc: object) -> None:
        self._n_jobs = None
        self._stack.close()

    def timeout(self) -> float:
        """Seconds the oldest unreported trial may go without a report before it is
        cancelled: ``trial_timeout`` if set, else max(:data:`TIMEOUT_FLOOR`,
        :data:`TIMEOUT_FACTOR` x the slowest trial reported so far)."""
        if self.trial_timeout is not None:
            return float(self.trial_timeout)
        return max(TIMEOUT_FLOOR, TIMEOUT_FACTOR * self._slowest)

    def run(self, jobs: Sequence[TrialJob]) -> Iterator[TrialReport]:
        """Reports in job order, one per job, yielded as they arrive (for the progress bar)."""
        if self._n_jobs is None:
            for job in jobs:
                yield self.work(job)
            return
        yield from self._guarded(list(enumerate(jobs)), {})

    def _guarded(
        self, pending: list[tuple[int, TrialJob]], attempts: dict[int, int]
    ) -> Iterator[TrialReport]:
        """Reports of ``pending`` (index, job) pairs in order, each exactly once.

        A round ends early when a worker dies or the oldest unreported trial makes no
        progress for :meth:`timeout` seconds (joblib then kills the local workers); the
        jobs still without a report run again in new rounds. A trial without progress is
        retried once, then failed; after a death the missing jobs are split in halves, so a
        job that kills every worker it runs on ends up alone, and is failed the second time.
        """
        while pending:
            timeout = self.timeout()
            failure, reported = None, 0
            with contextlib.closing(self._round([job for _, job in pending], timeout)) as out:
                while reported < len(pending):
                    try:
                        report = next(out)
                    except Exception as err:  # noqa: BLE001 - a worker died or hung, a cluster failed
                        failure = err
                        break
                    self._check_report(report, pending[reported][1])
                    reported += 1
                    self._slowest = max(self._slowest, report.seconds)
                    yield report
            self._note_tracker_relaunch()
            if failure is None:
                return
            pending = pending[reported:]
            stuck, cause = _failure(failure, timeout)
            index, job = pending[0]
            if not stuck and len(pending) > 1:
                half = len(pending) // 2
                self.log(f"{cause}; the {len(pending)} trials without a report run again")
                yield from self._guarded(pending[:half], attempts)
                yield from self._guarded(pending[half:], attempts)
                return
            attempts[index] = attempts.get(index, 0) + 1
            trial = f"individual {job.individual}: {job.scenario} trial {job.trial}"
            if attempts[index] < ATTEMPTS:
                after = f" with the {len(pending) - 1} trials after it" if len(pending) > 1 else ""
                self.log(f"{trial}: {cause}; {'cancelled, ' if stuck else ''}run again{after}")
                continue
            message = f"{cause} ({ATTEMPTS} attempts)"
            self.log(f"{trial}: failed: {message}")
            yield TrialReport(job.individual, job.scenario, job.trial, None, message)
            pending = pending[1:]

    def _round(self, jobs: list[TrialJob], timeout: float) -> Iterator[TrialReport]:
        """The reports of ``jobs``, in order, from a ``joblib.Parallel`` of their own."""
        import joblib

        parallel = joblib.Parallel(
            n_jobs=self._n_jobs, return_as="generator", batch_size=1, timeout=timeout
        )
        return parallel(joblib.delayed(self.work)(job) for job in jobs)

    @staticmethod
    def _check_report(report: TrialReport, job: TrialJob) -> None:
        """A report that is not the expected job's is a bug, never a result to count."""
        if (report.individual, report.scenario, report.trial) != (
            job.individual,
            job.scenario,
            job.trial,
        ):
            raise RuntimeError(f"report {report} does not belong to job {job}")

    def _note_tracker_relaunch(self) -> None:
        """An events.log line when loky's resource tracker had to be started again."""
        if self.backend != "loky":
            return
        from evo.workers import tracker_relaunches

        count = tracker_relaunches()
        if count > self._relaunches:
            self.log("a resource tracker of the worker pool died and was started again")
            self._relaunches = count


def _failure(err: Exception, timeout: float) -> tuple[bool, str]:
    """Whether a round ended for want of progress (joblib's timeout), and why, in one line."""
    import multiprocessing

    if isinstance(err, (TimeoutError, multiprocessing.TimeoutError)):
        return True, f"no progress for {timeout:g} s"
    text = str(err)
    codes = re.search(r"exit codes of the workers are (.+)", text)
    if codes:
        return False, f"a worker died (exit code {codes.group(1).strip()})"
    first = text.strip().splitlines()[0][:200] if text.strip() else ""
    return False, f"worker failed: {type(err).__name__}" + (f": {first}" if first else "")
