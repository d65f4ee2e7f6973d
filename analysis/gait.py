"""Gait analysis from foot contacts: footfall diagram, stepping frequency, duty factor,
phase differences between legs, and how close the pattern is to a tripod or a wave gait.

The phase of a leg is taken at its touchdowns (swing -> stance). For two legs i, j the
phase difference is where, in j's current step cycle, leg i touches down:
``(t_i - t_j) / T_j`` in [0, 1), averaged on the circle.

Both indices compare the observed phase differences of ipsilateral neighbours (the
anterior leg relative to the one behind it) and of contralateral pairs (left relative to
right) with those of an ideal gait, ``index = 1 - 4 * mean circular deviation``: 1 for
the ideal gait, about 0 for unrelated legs, negative for a systematically different gait.
The ideal tripod (L1-R2-L3 alternating with R1-L2-R3) has 0.5 for both kinds of pair; the
ideal wave gait (metachronal, back to front on each side) has 1/6 for ipsilateral
neighbours and 0.5 for contralateral pairs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

IPSILATERAL_PAIRS = (("R1", "R2"), ("R2", "R3"), ("L1", "L2"), ("L2", "L3"))
"""(anterior, posterior) neighbours on the same side."""
CONTRALATERAL_PAIRS = (("L1", "R1"), ("L2", "R2"), ("L3", "R3"))
"""(left, right) legs of the same segment."""
TRIPOD = {"ipsilateral": 0.5, "contralateral": 0.5}
WAVE = {"ipsilateral": 1.0 / 6.0, "contralateral": 0.5}


@dataclass(kw_only=True)
class GaitReport:
    """Per-leg stepping statistics and whole-body coordination indices."""

    legs: tuple[str, ...]
    step_frequency: dict[str, float]
    """Steps (touchdowns) per second, per leg."""
    duty_factor: dict[str, float]
    """Fraction of the time in stance, per leg."""
    phase: dict[str, float] = field(default_factory=dict)
    """Phase differences, keyed 'A-B': where in B's cycle A touches down (0..1)."""
    tripod_index: float | None = None
    wave_index: float | None = None

    def as_dict(self) -> dict:
        return {
            "step_frequency": self.step_frequency,
            "duty_factor": self.duty_factor,
            "phase": self.phase,
            "tripod_index": self.tripod_index,
            "wave_index": self.wave_index,
        }


def _runs(values: np.ndarray) -> list[tuple[int, int, bool]]:
    """(start, stop, value) of each run of equal values."""
    edges = np.flatnonzero(np.diff(values.astype(int))) + 1
    bounds = np.r_[0, edges, len(values)]
    return [(int(a), int(b), bool(values[a])) for a, b in zip(bounds[:-1], bounds[1:], strict=True)]


def debounce(contact: np.ndarray, min_steps: int = 2) -> np.ndarray:
    """Contacts without flicker: swing gaps, then stance blips, shorter than ``min_steps``
    samples are dropped (a foot jittering on the ground is not stepping; a foot brushing
    the ground in swing does not stand on it)."""
    cleaned = np.asarray(contact, dtype=bool).copy()
    if min_steps <= 1 or cleaned.size == 0:
        return cleaned
    for value in (False, True):
        for start, stop, run_value in _runs(cleaned):
            inner = start > 0 and stop < len(cleaned)
            if run_value == value and stop - start < min_steps and inner:
                cleaned[start:stop] = not value
    return cleaned


def touchdowns(contact: np.ndarray) -> np.ndarray:
    """Indices where a leg goes from swing (False) to stance (True)."""
    contact = np.asarray(contact, dtype=bool)
    return np.flatnonzero(~contact[:-1] & contact[1:]) + 1


def phase_difference(contact_a: np.ndarray, contact_b: np.ndarray) -> float | None:
    """Circular mean of where in B's step cycle A touches down, in [0, 1); None if either
    leg makes fewer than two steps."""
    down_a, down_b = touchdowns(contact_a), touchdowns(contact_b)
    if len(down_a) < 1 or len(down_b) < 2:
        return None
    phases = []
    for t in down_a:
        k = np.searchsorted(down_b, t, side="right") - 1
        if k < 0 or k + 1 >= len(down_b):
            continue
        period = down_b[k + 1] - down_b[k]
        phases.append((t - down_b[k]) / period)
    if not phases:
        return None
    angles = 2 * np.pi * np.asarray(phases)
    mean = np.arctan2(np.sin(angles).mean(), np.cos(angles).mean()) / (2 * np.pi)
    return float(mean % 1.0)


def _circular_distance(a: float, b: float) -> float:
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


def coordination_index(phase: dict[str, float], ideal: dict[str, float]) -> float | None:
    """1 - 4 * mean circular deviation of the observed from the ideal phase differences."""
    deviations = []
    for kind, pairs in (("ipsilateral", IPSILATERAL_PAIRS), ("contralateral", CONTRALATERAL_PAIRS)):
        for a, b in pairs:
            observed = phase.get(f"{a}-{b}")
            if observed is not None:
                deviations.append(_circular_distance(observed, ideal[kind]))
    if not deviations:
        return None
    return float(1.0 - 4.0 * np.mean(deviations))


def analyse_gait(
    contacts: np.ndarray, legs: Sequence[str], dt: float, *, min_phase: float = 0.25
) -> GaitReport:
    """Gait statistics from a steps x legs boolean contact array sampled every ``dt`` s.

    Swing or stance phases shorter than ``min_phase`` seconds are flicker (a foot jittering
    under motor noise) and are removed first, see :func:`debounce`."""
    contacts = np.asarray(contacts, dtype=bool)
    min_phase_steps = int(np.ceil(min_phase / dt - 1e-9)) if dt > 0 else 1
    if contacts.ndim == 2 and contacts.size:
        contacts = np.column_stack(
            [debounce(contacts[:, k], min_phase_steps) for k in range(contacts.shape[1])]
        )
    legs = tuple(legs)
    duration = len(contacts) * dt
    frequency, duty = {}, {}
    for k, leg in enumerate(legs):
        downs = touchdowns(contacts[:, k])
        if len(downs) >= 2:
            frequency[leg] = float((len(downs) - 1) / ((downs[-1] - downs[0]) * dt))
        else:
            frequency[leg] = 0.0 if duration else float("nan")
        duty[leg] = float(contacts[:, k].mean()) if len(contacts) else float("nan")
    phase: dict[str, float] = {}
    column = {leg: k for k, leg in enumerate(legs)}
    for a, b in IPSILATERAL_PAIRS + CONTRALATERAL_PAIRS:
        if a in column and b in column:
            value = phase_difference(contacts[:, column[a]], contacts[:, column[b]])
            if value is not None:
                phase[f"{a}-{b}"] = value
    return GaitReport(
        legs=legs,
        step_frequency=frequency,
        duty_factor=duty,
        phase=phase,
        tripod_index=coordination_index(phase, TRIPOD),
        wave_index=coordination_index(phase, WAVE),
    )


FOOTFALL_ORDER = ("L1", "L2", "L3", "R1", "R2", "R3")


def plot_footfall(
    contacts: np.ndarray, legs: Sequence[str], dt: float, path: str | Path, *, title: str = ""
) -> Path:
    """Footfall diagram: a black bar per leg wherever it is in stance, time on x."""
    from analysis._figure import new_figure, save_figure

    legs = tuple(legs)
    order = [leg for leg in FOOTFALL_ORDER if leg in legs] + [
        leg for leg in legs if leg not in FOOTFALL_ORDER
    ]
    contacts = np.asarray(contacts, dtype=bool)
    fig = new_figure(8, 0.45 * len(order) + 1.2)
    ax = fig.add_subplot()
    for row, leg in enumerate(order):
        stance = contacts[:, legs.index(leg)]
        edges = np.flatnonzero(np.diff(np.r_[0, stance.astype(int), 0]))
        bars = [
            (start * dt, (stop - start) * dt)
            for start, stop in zip(edges[::2], edges[1::2], strict=True)
        ]
        ax.broken_barh(bars, (row - 0.35, 0.7), color="black")
    ax.set_yticks(range(len(order)), order)
    ax.set_ylim(len(order) - 0.5, -0.5)
    ax.set_xlim(0, len(contacts) * dt)
    ax.set_xlabel("time [s]")
    ax.set_title(title or "footfall (black: stance)")
    return save_figure(fig, path)
