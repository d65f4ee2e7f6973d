"""Evaluation: trials as plain-data jobs, run in parallel, folded into fitness values.

Every trial is a :class:`TrialJob` (world name, net, scenario, lengths, noise, seed) sent
to the module-level :func:`run_job` - on the calling process (``jobs=1``), on loky worker
processes (default) or on a dask / ray cluster through joblib's backends. A trial's seed
comes from :func:`trial_seed` (run seed, generation, individual id, scenario index, trial
index), so results do not depend on which worker ran it or in what order.

A trial that raises comes back as an error message; a worker that dies takes down its
batch, which is then retried in halves until the offending job is alone and marked
failed. Either way the individual is failed, a log line says why, and the run goes on.
"""

from __future__ import annotations

import contextlib
import math
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from evo.streams import Stream
from evo.tasks import task_for
from nets import Net
from nets.errors import InputError

TRIAL_STREAM = Stream.TRIAL
"""First word of a trial's seed key; other streams (selection, variation) use others."""
BACKENDS = ("loky", "dask", "ray")
BACKEND_PACKAGES = {"dask": ("distributed", "ens3[cluster]"), "ray": ("ray", "ray")}
"""Per optional backend: the module it needs and what to install for it."""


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


def trial_jobs(
    nets: Sequence[tuple[int, Net]],
    *,
    world: str,
    scenarios: Sequence[str],
    trials: int,
    steps: int,
    warmup: int,
    noise: float,
    seed_of: Callable[[int, int, int], int],
    world_options: tuple[tuple[str, Any], ...] = (),
) -> list[TrialJob]:
    """Every trial of ``(individual, net)`` pairs: nets x scenarios x trials, in that order,
    each seeded by ``seed_of(individual, scenario index, trial)``."""
    return [
        TrialJob(
            individual=individual,
            world=world,
            net=net,
            scenario=scenario,
            trial=trial,
            steps=steps,
            warmup=warmup,
            noise=noise,
            seed=seed_of(individual, s, trial),
            world_options=world_options,
        )
        for individual, net in nets
        for s, scenario in enumerate(scenarios)
        for trial in range(trials)
    ]


@dataclass(frozen=True)
class TrialReport:
    """A trial's fitness terms, or the error that stopped it."""

    individual: int
    scenario: str
    trial: int
    terms: dict[str, float] | None
    error: str | None = None


def run_job(job: TrialJob) -> TrialReport:
    """Worker entry point: run one trial on this worker's (cached) world."""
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
        return TrialReport(job.individual, job.scenario, job.trial, outcome.terms)
    except Exception as err:  # noqa: BLE001 - reported as a failed trial, run goes on
        last = traceback.extract_tb(err.__traceback__)[-1:]
        where = f" ({last[0].filename}:{last[0].lineno})" if last else ""
        return TrialReport(
            job.individual, job.scenario, job.trial, None, f"{type(err).__name__}: {err}{where}"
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

    Use as a context manager; the worker pool (and the worlds cached in it) lives
    across generations.
    """

    def __init__(self, jobs: int = 1, backend: str = "loky", scheduler: str | None = None) -> None:
        if backend not in BACKENDS:
            raise ValueError(f"unknown backend {backend!r}")
        self.jobs = jobs
        self.backend = backend
        self.scheduler = scheduler
        self._stack = contextlib.ExitStack()
        self._parallel: Any = None
        self.log: Callable[[str], None] = lambda message: None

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
            n_jobs = -1 if self.jobs == 1 else self.jobs
        elif self.backend == "ray":
            from ray.util.joblib import register_ray

            register_ray()
            self._stack.enter_context(joblib.parallel_config(backend="ray"))
            n_jobs = -1 if self.jobs == 1 else self.jobs
        else:
            n_jobs = self.jobs
        self._parallel = self._stack.enter_context(
            joblib.Parallel(n_jobs=n_jobs, return_as="generator", batch_size=1)
        )
        return self

    def __exit__(self, *exc: object) -> None:
        self._parallel = None
        self._stack.close()

    def run(self, jobs: Sequence[TrialJob]) -> Iterator[TrialReport]:
        """Reports in job order, yielded as they arrive (for the progress bar)."""
        if self._parallel is None:
            for job in jobs:
                yield run_job(job)
            return
        yield from self._run_guarded(list(jobs))

    def _run_guarded(self, jobs: list[TrialJob]) -> Iterator[TrialReport]:
        import joblib

        done: list[TrialReport] = []
        try:
            for report in self._parallel(joblib.delayed(run_job)(job) for job in jobs):
                done.append(report)
                yield report
        except (KeyboardInterrupt, GeneratorExit):
            raise
        except Exception as err:  # noqa: BLE001 - a worker died or the cluster failed
            rest = jobs[len(done) :]
            if len(rest) == 1:
                job = rest[0]
                message = f"worker failed: {type(err).__name__}: {err}"
                self.log(
                    f"individual {job.individual}: {job.scenario} trial {job.trial}: {message}"
                )
                yield TrialReport(job.individual, job.scenario, job.trial, None, message)
                return
            half = len(rest) // 2
            yield from self._run_guarded(rest[:half])
            yield from self._run_guarded(rest[half:])
