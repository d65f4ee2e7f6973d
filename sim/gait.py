"""Gait statistics from stance: stepping frequency, duty factor, phase differences between
legs, and how close the pattern is to a tripod or a wave gait. Stance comes from the one
detector, :mod:`sim.stance`; the fitness terms and every figure use these functions.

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

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from sim.stance import MIN_PHASE, StanceDetector

IPSILATERAL_PAIRS = (("R1", "R2"), ("R2", "R3"), ("L1", "L2"), ("L2", "L3"))
"""(anterior, posterior) neighbours on the same side."""
CONTRALATERAL_PAIRS = (("L1", "R1"), ("L2", "R2"), ("L3", "R3"))
"""(left, right) legs of the same segment."""
STEPPING = 0.4
"""Steps per second from which :func:`alternation` counts a leg as stepping in full (the
slowest walking pace the thesis targets ask for)."""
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
    alternation: float | None = None
    """Share of the time neighbouring legs are in opposite phases (:func:`alternation`)."""
    alternation_beyond_chance: float | None = None
    """Alternation less what unrelated legs would score (:func:`alternation`)."""
    frequency_spread: float | None = None
    """How far the legs' step frequencies differ (:func:`frequency_spread`)."""

    def as_dict(self) -> dict:
        return {
            "step_frequency": self.step_frequency,
            "duty_factor": self.duty_factor,
            "phase": self.phase,
            "tripod_index": self.tripod_index,
            "wave_index": self.wave_index,
            "alternation": self.alternation,
            "alternation_beyond_chance": self.alternation_beyond_chance,
            "frequency_spread": self.frequency_spread,
        }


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


def gait_of_stance(stance: np.ndarray, legs: Sequence[str], dt: float) -> GaitReport:
    """Gait statistics from a samples x legs stance array (:mod:`sim.stance`) sampled
    every ``dt`` seconds."""
    stance = np.asarray(stance, dtype=bool)
    stance = stance[:, None] if stance.ndim == 1 else stance
    legs = tuple(legs)
    frequency, duty = {}, {}
    for k, leg in enumerate(legs):
        frequency[leg] = step_frequency(stance[:, k], dt)
        duty[leg] = float(stance[:, k].mean()) if len(stance) else float("nan")
    phase: dict[str, float] = {}
    column = {leg: k for k, leg in enumerate(legs)}
    for a, b in IPSILATERAL_PAIRS + CONTRALATERAL_PAIRS:
        if a in column and b in column:
            value = phase_difference(stance[:, column[a]], stance[:, column[b]])
            if value is not None:
                phase[f"{a}-{b}"] = value
    shares, beyond_chance = alternation(stance, legs, frequency, duty)
    return GaitReport(
        legs=legs,
        step_frequency=frequency,
        duty_factor=duty,
        phase=phase,
        tripod_index=coordination_index(phase, TRIPOD),
        wave_index=coordination_index(phase, WAVE),
        alternation=shares,
        alternation_beyond_chance=beyond_chance,
        frequency_spread=frequency_spread(frequency),
    )


def frequency_spread(frequency: Mapping[str, float]) -> float | None:
    """Coefficient of variation of the legs' step frequencies (standard deviation over
    mean): 0 when every leg steps at one rate, which a fixed phase relation between legs
    needs; 1 when no leg steps; None for fewer than two legs."""
    values = np.array([value for value in frequency.values() if np.isfinite(value)])
    if len(values) < 2:
        return None
    mean = values.mean()
    return float(values.std() / mean) if mean > 0 else 1.0


def alternation(
    stance: np.ndarray,
    legs: Sequence[str],
    frequency: Mapping[str, float],
    duty: Mapping[str, float],
) -> tuple[float | None, float | None]:
    """(alternation, alternation beyond chance) over the neighbouring pairs (ipsilateral and
    contralateral); (None, None) without such a pair. ``frequency`` and ``duty`` are the
    legs' step frequencies and duty factors (:func:`gait_of_stance` has them already).

    Alternation: the mean of the share of samples in which exactly one of the two legs is
    in stance, scaled for each leg by how much it steps (``min(1, f / STEPPING)``) and how
    evenly it divides its time between swing and stance (``4 d (1 - d)`` for duty factor
    ``d``). 1 when every neighbour swings while the other stands (the tripod at duty factor
    0.5), 0 when neighbours step together or legs stand all the time; low for a body
    resting on one tripod with the other lifted, even if the lifted legs touch down now
    and then (evolution found both); about 0.5 for unrelated legs stepping at duty 0.5.
    Unlike the tripod index it is graded for irregular patterns, so evolution can climb it.

    Beyond chance: per pair (share - chance) / (1 - chance), where chance = d_a (1 - d_b)
    + d_b (1 - d_a) is the share in which exactly one of two independent legs with these
    duty factors stands, weighted and averaged the same way. 1 for the tripod at duty 0.5,
    about 0 for legs stepping at rates of their own, -1 for neighbours in step at duty 0.5:
    it tells coordination from chance, which alternation does not.
    """
    pairs = _neighbour_pairs(stance, legs, frequency, duty)
    if not pairs:
        return None, None
    plain = [weight * share for share, _, weight in pairs]
    gains = [
        weight * (share - chance) / (1.0 - chance) if chance < 1.0 else 0.0
        for share, chance, weight in pairs
    ]
    return float(np.mean(plain)), float(np.mean(gains))


def _neighbour_pairs(
    stance: np.ndarray,
    legs: Sequence[str],
    frequency: Mapping[str, float],
    duty: Mapping[str, float],
) -> list[tuple[float, float, float]]:
    """(share of samples with exactly one leg in stance, that share for independent legs,
    product of the two legs' stepping weights) for each neighbouring pair present."""
    stance = np.asarray(stance, dtype=bool)
    stance = stance[:, None] if stance.ndim == 1 else stance
    if not len(stance):
        return []
    column = {leg: k for k, leg in enumerate(legs)}
    weight = {
        leg: min(1.0, frequency[leg] / STEPPING) * 4.0 * duty[leg] * (1.0 - duty[leg])
        for leg in legs
    }
    return [
        (
            float(np.mean(stance[:, column[a]] ^ stance[:, column[b]])),
            duty[a] * (1.0 - duty[b]) + duty[b] * (1.0 - duty[a]),
            weight[a] * weight[b],
        )
        for a, b in IPSILATERAL_PAIRS + CONTRALATERAL_PAIRS
        if a in column and b in column
    ]


def step_frequency(stance: np.ndarray, dt: float) -> float:
    """Touchdowns per second: over the time between the first and the last touchdown when
    there are two or more, else the touchdowns (0 or 1) over the whole time."""
    downs = touchdowns(stance)
    if len(downs) >= 2:
        return float((len(downs) - 1) / ((downs[-1] - downs[0]) * dt))
    duration = len(stance) * dt
    return float(len(downs) / duration) if duration > 0 else float("nan")


def analyse_gait(
    contacts: np.ndarray, legs: Sequence[str], dt: float, *, min_phase: float = MIN_PHASE
) -> GaitReport:
    """Gait statistics from foot readings or contacts (samples x legs, booleans read as
    1 and 0) sampled every ``dt`` s: :mod:`sim.stance`'s detector, then
    :func:`gait_of_stance`."""
    detector = StanceDetector(min_phase=min_phase)
    return gait_of_stance(detector.stance(np.asarray(contacts, dtype=float), dt), legs, dt)
