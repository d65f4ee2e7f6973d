"""Piecewise-constant schedules over generations, for numeric and choice config keys.

``{0: 0.3, 50: 0.1}`` or ``[[0, 0.3], [50, 0.1]]`` means 0.3 from generation 0 and 0.1
from generation 50 on (the thesis lowered mutation and raised the forward-movement
weight as evolution went on); ``{0: structure, 300: parameters}`` freezes the structure
from generation 300 on, as EvoSun runs often ended. Before the first listed generation
the first value holds.
"""

from __future__ import annotations

import bisect
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Schedule:
    """Sorted (generation, value) steps; ``at(g)`` is the value of the last step <= g."""

    points: tuple[tuple[int, Any], ...]

    def __post_init__(self) -> None:
        if not self.points:
            raise ValueError("a schedule needs at least one (generation, value) point")
        object.__setattr__(self, "points", tuple(sorted(self.points)))

    def at(self, generation: int) -> Any:
        starts = [g for g, _ in self.points]
        index = max(bisect.bisect_right(starts, generation) - 1, 0)
        return self.points[index][1]

    def to_data(self) -> dict[int, Any]:
        """The plain mapping form, as written in YAML."""
        return {g: v for g, v in self.points}

    def __str__(self) -> str:
        return "{" + ", ".join(f"{g}: {v}" for g, v in self.points) + "}"


def value_at(value: object, generation: int) -> object:
    """``value.at(generation)`` for a schedule, the value itself otherwise."""
    return value.at(generation) if isinstance(value, Schedule) else value
