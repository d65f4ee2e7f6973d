"""Gait figures: the footfall diagram. The statistics (stepping frequency, duty factor,
phase differences, tripod and wave indices) are :mod:`sim.gait`'s, on the stance of the
one detector (:mod:`sim.stance`), re-exported here for analysis code.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from sim.gait import (
    CONTRALATERAL_PAIRS,
    IPSILATERAL_PAIRS,
    TRIPOD,
    WAVE,
    GaitReport,
    analyse_gait,
    coordination_index,
    gait_of_stance,
    phase_difference,
    step_frequency,
    touchdowns,
)

__all__ = [
    "CONTRALATERAL_PAIRS",
    "IPSILATERAL_PAIRS",
    "TRIPOD",
    "WAVE",
    "GaitReport",
    "analyse_gait",
    "coordination_index",
    "gait_of_stance",
    "phase_difference",
    "plot_footfall",
    "step_frequency",
    "touchdowns",
]

FOOTFALL_ORDER = ("L1", "L2", "L3", "R1", "R2", "R3")


def plot_footfall(
    contacts: np.ndarray, legs: Sequence[str], dt: float, path: str | Path, *, title: str = ""
) -> Path:
    """Footfall diagram: a black bar per leg wherever it is in stance (``contacts``:
    samples x legs, every ``dt`` s; a trial's :attr:`~sim.executor.TrialResult.stance`, so
    the diagram draws what the gait statistics count), time on x."""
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
