"""How sure a comparison of two methods over seeds is: the difference of medians with a
bootstrap interval, and Vargha and Delaney's A12 (the chance that a seed of one method
beats a seed of the other), the effect size usual in evolutionary computation.

Both are unpaired: each method runs on its own seeds. The bootstrap draws from a fixed
seed, so a table written twice from the same runs says the same.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

BOOTSTRAP_SAMPLES = 10_000
BOOTSTRAP_SEED = 20261213
CONFIDENCE = 0.95


@dataclass(frozen=True)
class Comparison:
    """``a`` against ``b``: median(a) - median(b), its bootstrap interval, and A12(a, b)."""

    difference: float
    low: float
    high: float
    a12: float

    @property
    def clear(self) -> bool:
        """Whether the interval excludes zero: a difference the seeds can tell apart."""
        return self.low > 0 or self.high < 0

    def describe(self, digits: int = 3) -> str:
        """'+0.006 [-0.081, +0.094], A12 0.52' (difference, 95 % interval, A12)."""
        return (
            f"{self.difference:+.{digits}f} [{self.low:+.{digits}f}, {self.high:+.{digits}f}], "
            f"A12 {self.a12:.2f}"
        )


def a12(a: list[float], b: list[float]) -> float:
    """Vargha-Delaney A12: P(a seed of ``a`` scores above one of ``b``), ties counting half."""
    if not a or not b:
        return math.nan
    x, y = np.asarray(a, float)[:, None], np.asarray(b, float)[None, :]
    return float(((x > y) + 0.5 * (x == y)).mean())


def compare_medians(a: list[float], b: list[float]) -> Comparison:
    """median(a) - median(b) with a percentile-bootstrap interval (seeds resampled with
    replacement within each method) and A12; non-finite values are dropped."""
    xa = np.asarray([v for v in a if math.isfinite(v)], float)
    xb = np.asarray([v for v in b if math.isfinite(v)], float)
    if not len(xa) or not len(xb):
        return Comparison(math.nan, math.nan, math.nan, math.nan)
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    da = np.median(rng.choice(xa, size=(BOOTSTRAP_SAMPLES, len(xa))), axis=1)
    db = np.median(rng.choice(xb, size=(BOOTSTRAP_SAMPLES, len(xb))), axis=1)
    tail = (1.0 - CONFIDENCE) / 2 * 100
    low, high = np.percentile(da - db, [tail, 100 - tail])
    difference = float(np.median(xa) - np.median(xb))
    return Comparison(difference, float(low), float(high), a12(list(xa), list(xb)))
