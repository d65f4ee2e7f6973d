"""Stimulation and lesion experiments during simulated trials (needs the simulator).

A *lesion* silences a synapse (weight 0) or a neuron (output 0; a silenced input neuron
is a dead sensor) for the whole trial. A *clamp* holds a neuron's output at a value, or
a time course, from step ``start`` up to (not including) ``end``. Every manipulated
trial runs with the same world, scenario and seed as the intact one, so differences in
fitness terms come from the manipulation alone.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from analysis.stats import PairedDifference, paired_difference
from nets.errors import InputError
from nets.model import Net
from nets.runtime import CompiledNet, compile_net


@dataclass(frozen=True, kw_only=True)
class Lesion:
    """Silence one synapse (``source`` -> ``target``, every delay unless ``delay``) or,
    with ``target`` None, the neuron ``source``."""

    source: int | str
    target: int | str | None = None
    delay: int | None = None

    @property
    def label(self) -> str:
        if self.target is None:
            return f"neuron {self.source}"
        suffix = "" if self.delay is None else f" (delay {self.delay})"
        return f"synapse {self.source}->{self.target}{suffix}"

    def apply(self, controller: CompiledNet) -> None:
        if self.target is None:
            controller.silence_neuron(self.source)
        else:
            controller.silence_synapse(self.source, self.target, self.delay)


@dataclass(frozen=True, kw_only=True)
class Clamp:
    """Hold neuron ``neuron`` at ``value`` (a number, or one value per step from
    ``start``) during steps ``start`` <= t < ``end`` (``end`` None: to the trial's end)."""

    neuron: int | str
    value: float | Sequence[float]
    start: int = 0
    end: int | None = None

    def __post_init__(self) -> None:
        if self.start < 0 or (self.end is not None and self.end <= self.start):
            raise InputError(
                f"clamp of {self.neuron}: need 0 <= start < end, got {self.start}:{self.end}"
            )

    def value_at(self, t: int) -> float | None:
        """The clamped value at step ``t``, or None when the clamp is off."""
        if t < self.start or (self.end is not None and t >= self.end):
            return None
        if isinstance(self.value, (int, float)):
            return float(self.value)
        index = t - self.start
        return float(self.value[index]) if index < len(self.value) else None


@dataclass(frozen=True, kw_only=True)
class Trial:
    """Where and how long a net is tried: passed through to ``sim.executor.run_trial``."""

    world: str = "rail:hind"
    """World name, e.g. ``rail:hind`` or ``hexapod``."""
    scenario: str | None = "flat"
    """Scenario name or file (None: the world's default)."""
    steps: int = 500
    """Net steps."""
    seed: int = 0
    """Seed of the trial's randomness (terrain draws, noise): the same for every variant."""
    warmup: int = 20
    """Steps before fitness terms start counting."""
    noise: float | None = 0.02
    """Sensor and motor noise (None: the world's default)."""


def run_manipulated(
    net: Net,
    trial: Trial,
    *,
    lesions: Iterable[Lesion] = (),
    clamps: Iterable[Clamp] = (),
    record: bool = False,
) -> Any:
    """One trial of ``net`` with lesions and clamps applied; returns the ``TrialResult``."""
    from sim.executor import run_trial

    controller = compile_net(net)
    for lesion in lesions:
        lesion.apply(controller)
    clamps = tuple(clamps)
    for clamp in clamps:
        controller.net.neuron(clamp.neuron)  # unknown neurons fail before the trial starts

    def set_clamps(t: int) -> None:
        for clamp in clamps:
            controller.clamp(clamp.neuron, clamp.value_at(t))

    set_clamps(0)
    on_step = (lambda world, t: set_clamps(t + 1)) if clamps else None
    return run_trial(
        controller,
        trial.world,
        trial.scenario,
        trial.steps,
        trial.seed,
        warmup=trial.warmup,
        noise=trial.noise,
        record=record,
        on_step=on_step,
    )


@dataclass(frozen=True, kw_only=True)
class Comparison:
    """An intact and a manipulated trial of the same net on the same seed."""

    intact: Any
    manipulated: Any
    manipulation: str

    @property
    def term_changes(self) -> dict[str, float]:
        """Manipulated minus intact, per fitness term."""
        a, b = self.intact.fitness_terms, self.manipulated.fitness_terms
        return {key: b[key] - a[key] for key in a}


def compare(
    net: Net,
    trial: Trial,
    *,
    lesions: Sequence[Lesion] = (),
    clamps: Sequence[Clamp] = (),
    record: bool = True,
) -> Comparison:
    """Run ``net`` intact and manipulated on the same trial (traces recorded by default)."""
    names = [lesion.label for lesion in lesions] + [f"clamp {c.neuron}" for c in clamps]
    return Comparison(
        intact=run_manipulated(net, trial, record=record),
        manipulated=run_manipulated(net, trial, lesions=lesions, clamps=clamps, record=record),
        manipulation=", ".join(names) or "none",
    )


@dataclass(frozen=True, kw_only=True)
class RepeatedComparison:
    """``net`` intact and manipulated on the same ``repeats`` trials (seeds ``trial.seed``
    .. ``trial.seed + repeats - 1``: common random numbers, so the difference is the
    manipulation's, not the noise's)."""

    manipulation: str
    intact: list[dict[str, float]]
    manipulated: list[dict[str, float]]
    first: Comparison
    """The first pair of trials, traces recorded if asked for."""

    def difference(self, term: str) -> PairedDifference:
        return paired_difference(
            [t[term] for t in self.intact], [t[term] for t in self.manipulated]
        )

    def as_dict(self) -> dict[str, Any]:
        out = {"manipulation": self.manipulation, "repeats": len(self.intact), "terms": {}}
        for term in self.intact[0]:
            d = self.difference(term)
            out["terms"][term] = {
                "intact_mean": float(np.mean([t[term] for t in self.intact])),
                "manipulated_mean": float(np.mean([t[term] for t in self.manipulated])),
                "difference": d.mean,
                "sd": d.sd,
                "low": d.low,
                "high": d.high,
            }
        return out


def compare_repeated(
    net: Net,
    trial: Trial,
    repeats: int,
    *,
    lesions: Sequence[Lesion] = (),
    clamps: Sequence[Clamp] = (),
    record: bool = False,
) -> RepeatedComparison:
    """:func:`compare` on ``repeats`` trials, the trial seed counting up from ``trial``'s."""
    if repeats < 1:
        raise InputError(f"expected an integer >= 1, got {repeats}", key="--repeats")
    runs = [
        compare(
            net,
            replace(trial, seed=trial.seed + r),
            lesions=lesions,
            clamps=clamps,
            record=record and r == 0,
        )
        for r in range(repeats)
    ]
    return RepeatedComparison(
        manipulation=runs[0].manipulation,
        intact=[run.intact.fitness_terms for run in runs],
        manipulated=[run.manipulated.fitness_terms for run in runs],
        first=runs[0],
    )


@dataclass(frozen=True, kw_only=True)
class LesionEffect:
    """One row of a lesion study."""

    lesion: Lesion
    term: str
    intact: float
    lesioned: float
    failed: bool
    terms: dict[str, float] = field(default_factory=dict)
    difference: PairedDifference | None = None
    """With repeats: the paired difference lesioned - intact over the trials."""

    @property
    def effect(self) -> float:
        """Lesioned minus intact value of the ranked term."""
        return self.lesioned - self.intact


def every_synapse(net: Net) -> list[Lesion]:
    return [Lesion(source=s.source, target=s.target, delay=s.delay) for s in net.synapses]


def every_neuron(net: Net) -> list[Lesion]:
    return [Lesion(source=n.id) for n in net.neurons]


def lesion_study(
    net: Net,
    trial: Trial,
    lesions: Sequence[Lesion],
    *,
    term: str = "forward_distance",
    repeats: int = 1,
) -> list[LesionEffect]:
    """Each single lesion on the ``repeats`` trials of the intact net (seeds counting up
    from ``trial.seed``), ranked by the size of the mean change in ``term``."""
    if repeats < 1:
        raise InputError(f"expected an integer >= 1, got {repeats}", key="--repeats")
    trials = [replace(trial, seed=trial.seed + r) for r in range(repeats)]
    intact = [run_manipulated(net, t).fitness_terms for t in trials]
    if term not in intact[0]:
        raise InputError(f"unknown fitness term {term!r}; terms: {', '.join(intact[0])}")
    before = [terms[term] for terms in intact]
    rows = []
    for lesion in lesions:
        results = [run_manipulated(net, t, lesions=[lesion]) for t in trials]
        after = [r.fitness_terms[term] for r in results]
        rows.append(
            LesionEffect(
                lesion=lesion,
                term=term,
                intact=float(np.mean(before)),
                lesioned=float(np.mean(after)),
                failed=any(r.failed for r in results),
                terms={
                    k: float(np.mean([r.fitness_terms[k] for r in results]))
                    for k in results[0].fitness_terms
                },
                difference=paired_difference(before, after) if repeats > 1 else None,
            )
        )
    return sorted(rows, key=lambda row: -abs(row.effect) if math.isfinite(row.effect) else 0.0)


def write_lesion_table(rows: Sequence[LesionEffect], path: str | Path) -> Path:
    """The study as CSV: lesion, the ranked term intact and lesioned, effect, every term."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    terms = list(rows[0].terms) if rows else []
    with path.open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["lesion", "term", "intact", "lesioned", "effect", "failed", *terms])
        for row in rows:
            writer.writerow(
                [
                    row.lesion.label,
                    row.term,
                    row.intact,
                    row.lesioned,
                    row.effect,
                    row.failed,
                    *(row.terms[t] for t in terms),
                ]
            )
    return path


# ---- parsing the CLI's notations ------------------------------------------------------
def parse_lesion(text: str) -> Lesion:
    """``SOURCE->TARGET`` (a synapse, optionally ``@DELAY``) or ``NEURON`` (id or label)."""
    body, _, delay = text.partition("@")
    source, arrow, target = body.partition("->")
    if not source.strip() or (arrow and not target.strip()):
        raise InputError(f"--remove expects SOURCE->TARGET[@DELAY] or NEURON, got {text!r}")
    try:
        parsed_delay = int(delay) if delay else None
    except ValueError:
        raise InputError(f"--remove {text!r}: delay must be an integer") from None
    if not arrow:
        if delay:
            raise InputError(f"--remove {text!r}: a neuron takes no delay")
        return Lesion(source=_ref(source))
    return Lesion(source=_ref(source), target=_ref(target), delay=parsed_delay)


def parse_clamp(text: str) -> Clamp:
    """``NEURON=VALUE[@START:END]`` (END may be empty: to the end of the trial)."""
    ref, sep, rest = text.partition("=")
    value, _, window = rest.partition("@")
    if not sep or not ref.strip():
        raise InputError(f"--clamp expects NEURON=VALUE[@START:END], got {text!r}")
    try:
        number = float(value)
        start, _, end = window.partition(":")
        first = int(start) if start.strip() else 0
        last = int(end) if end.strip() else None
    except ValueError:
        raise InputError(f"--clamp expects NEURON=VALUE[@START:END], got {text!r}") from None
    if not np.isfinite(number):
        raise InputError(f"--clamp {text!r}: value must be finite")
    return Clamp(neuron=_ref(ref), value=number, start=first, end=last)


def _ref(text: str) -> int | str:
    text = text.strip()
    try:
        return int(text)
    except ValueError:
        return text
