"""The NetEvaluator (thesis 2.1.5): nets judged across scenarios without evolution.

Every net runs ``repeats`` trials in every scenario, each trial with fresh noise and a
fresh terrain sample. Trial seeds depend on (seed, scenario, repeat) only, not on the
net, so all nets meet exactly the same terrains and noise: differences between nets are
the nets'. The total of the per-scenario mean fitness is the generalisation score; a net
whose fitness in one scenario stands far from its others has specialised.
"""

from __future__ import annotations

import csv
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evo.evaluate import Evaluator, TrialSettings, trial_jobs
from evo.streams import Stream
from evo.tasks import (
    check_fitness_terms,
    check_world,
    option_items,
    scenario_names,
    task_terms,
)
from nets import Net
from nets.errors import InputError
from nets.worlds import interface_for
from nets.yamlio import suggest

EVALUATION_STREAM = Stream.EVALUATION
"""First word after the run seed in evaluation seed keys, apart from evolution's streams."""


def evaluation_seed(seed: int, scenario: int, repeat: int) -> int:
    """Seed of one evaluation trial: the same for every net (common random numbers)."""
    sequence = np.random.SeedSequence([seed, EVALUATION_STREAM, scenario, repeat])
    return int(sequence.generate_state(1, np.uint32)[0])


@dataclass(frozen=True, kw_only=True)
class ScenarioScore:
    """One net in one scenario: statistics over the repeats."""

    net: str
    scenario: str
    repeats: int
    failed: int
    fitness_mean: float
    fitness_sd: float
    fitness_min: float
    fitness_max: float
    distance_mean: float
    distance_sd: float
    distance_min: float
    distance_max: float


@dataclass(frozen=True, kw_only=True)
class Evaluation:
    """All scores, and each net's generalisation score (sum of scenario means)."""

    scores: tuple[ScenarioScore, ...]
    generalisation: dict[str, float]

    def write_csv(self, path: str | Path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        columns = list(asdict(self.scores[0])) if self.scores else ["net", "scenario"]
        with open(path, "w", newline="", encoding="utf-8") as handle:
            writer = csv.DictWriter(handle, fieldnames=columns)
            writer.writeheader()
            for score in self.scores:
                writer.writerow(asdict(score))
        return path


def check_nets_for_world(nets: Mapping[str, Net], world: str) -> None:
    sensors, motors = interface_for(world)
    for name, net in nets.items():
        if (len(net.inputs), len(net.outputs)) != (len(sensors), len(motors)):
            raise InputError(
                f"net {name}: has {len(net.inputs)} inputs and {len(net.outputs)} outputs; "
                f"world {world} needs {len(sensors)} and {len(motors)}"
            )


def resolve_scenarios(world: str, requested: Sequence[str]) -> tuple[str, ...]:
    """'all' or names, checked against what the world offers."""
    known = scenario_names(world)
    if not requested or list(requested) == ["all"]:
        return known
    for name in requested:
        if name not in known:
            raise InputError(
                f"unknown scenario {name!r}{suggest(name, list(known))}; known: {', '.join(known)}"
            )
    return tuple(requested)


def evaluate_nets(
    nets: Mapping[str, Net],
    world: str,
    *,
    scenarios: Sequence[str] = ("all",),
    repeats: int = 20,
    steps: int = 600,
    warmup: int = 20,
    noise: float = 0.02,
    seed: int = 0,
    weights: Mapping[str, float] | None = None,
    world_options: Mapping[str, Any] | None = None,
    jobs: int = 1,
    backend: str = "loky",
    scheduler: str | None = None,
    progress=None,
) -> Evaluation:
    """Run every net ``repeats`` times in every scenario; fitness = weighted terms."""
    check_world(world)
    check_nets_for_world(nets, world)
    if repeats < 1:
        raise InputError(f"--repeats must be >= 1, got {repeats}")
    names = resolve_scenarios(world, scenarios)
    weights = dict(weights or task_terms(world)[1])
    check_fitness_terms(world, weights)
    net_names = list(nets)
    settings = TrialSettings(
        world=world,
        scenarios=names,
        trials=repeats,
        steps=steps,
        warmup=warmup,
        noise=noise,
        world_options=option_items(world_options or {}),
    )
    jobs_list = trial_jobs(
        [(k, nets[name]) for k, name in enumerate(net_names)],
        settings,
        lambda k, s, r: evaluation_seed(seed, s, r),
    )
    results: dict[tuple[int, str], list] = {}
    with Evaluator(jobs=jobs, backend=backend, scheduler=scheduler) as evaluator:
        for report in evaluator.run(jobs_list):
            results.setdefault((report.individual, report.scenario), []).append(report)
            if progress is not None:
                progress(1)
    scores = []
    for k, name in enumerate(net_names):
        for scenario in names:
            reports = results.get((k, scenario), [])
            good = [r.terms for r in reports if r.terms is not None]
            fitness = np.array([sum(w * t[key] for key, w in weights.items()) for t in good])
            distance = np.array([t.get("forward_distance", np.nan) for t in good])
            scores.append(
                ScenarioScore(
                    net=name,
                    scenario=scenario,
                    repeats=len(reports),
                    failed=len(reports) - len(good),
                    **_stats("fitness", fitness),
                    **_stats("distance", distance),
                )
            )
    generalisation = {
        name: float(sum(s.fitness_mean for s in scores if s.net == name)) for name in net_names
    }
    return Evaluation(scores=tuple(scores), generalisation=generalisation)


def _stats(prefix: str, values: np.ndarray) -> dict[str, float]:
    if values.size == 0:
        nan = float("nan")
        return {f"{prefix}_{k}": nan for k in ("mean", "sd", "min", "max")}
    return {
        f"{prefix}_mean": float(values.mean()),
        f"{prefix}_sd": float(values.std(ddof=1)) if values.size > 1 else 0.0,
        f"{prefix}_min": float(values.min()),
        f"{prefix}_max": float(values.max()),
    }


def format_table(evaluation: Evaluation) -> str:
    """The scores as an aligned text table, then the generalisation score per net."""
    width = max([len("net")] + [len(s.net) for s in evaluation.scores])
    lines = [
        f"{'net':<{width}}  {'scenario':<16} {'fit mean':>9} {'sd':>8} {'min':>9} "
        f"{'max':>9}  {'dist mean':>9} {'sd':>7} {'min':>8} {'max':>8} {'fail':>4}"
    ]
    for s in evaluation.scores:
        lines.append(
            f"{s.net:<{width}}  {s.scenario:<16} {s.fitness_mean:9.4f} {s.fitness_sd:8.4f} "
            f"{s.fitness_min:9.4f} {s.fitness_max:9.4f}  {s.distance_mean:9.4f} "
            f"{s.distance_sd:7.4f} {s.distance_min:8.4f} {s.distance_max:8.4f} {s.failed:>4}"
        )
    lines.append("")
    lines.append("generalisation score (sum over scenarios of the mean fitness):")
    for name, total in evaluation.generalisation.items():
        lines.append(f"  {name:<{width}}  {total:.4f}")
    return "\n".join(lines) + "\n"
