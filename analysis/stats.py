"""How sure a comparison is. Unpaired, for two methods or configs over their own seeds:
the difference of medians with a bootstrap interval and Vargha and Delaney's A12 (the
chance that a seed of one beats a seed of the other), the effect size usual in
evolutionary computation. Paired, for a manipulation tried on the same trials as the
intact net (common random numbers): the mean difference with a bootstrap interval.

The bootstrap draws from a fixed seed, so a table written twice from the same runs says
the same. Used by ``ens3 analyse`` and by the benchmarks.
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


@dataclass(frozen=True)
class PairedDifference:
    """Mean and sd of ``after - before`` over paired trials, with a bootstrap interval."""

    mean: float
    sd: float
    low: float
    high: float
    n: int

    @property
    def clear(self) -> bool:
        """Whether the interval excludes zero: an effect larger than the trials' noise."""
        return self.low > 0 or self.high < 0

    def describe(self, digits: int = 4) -> str:
        """'+0.0312 [+0.0104, +0.0520]' (mean difference, 95 % interval)."""
        return f"{self.mean:+.{digits}f} [{self.low:+.{digits}f}, {self.high:+.{digits}f}]"


def paired_difference(before: list[float], after: list[float]) -> PairedDifference:
    """``after - before`` per pair: its mean, sd and percentile-bootstrap interval of the
    mean (pairs with a non-finite value are dropped; one pair gives a zero-width interval)."""
    pairs = [(a, b) for a, b in zip(before, after, strict=True) if math.isfinite(a + b)]
    if not pairs:
        return PairedDifference(math.nan, math.nan, math.nan, math.nan, 0)
    diff = np.asarray([b - a for a, b in pairs], float)
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    means = rng.choice(diff, size=(BOOTSTRAP_SAMPLES, len(diff))).mean(axis=1)
    tail = (1.0 - CONFIDENCE) / 2 * 100
    low, high = np.percentile(means, [tail, 100 - tail])
    sd = float(diff.std(ddof=1)) if len(diff) > 1 else 0.0
    return PairedDifference(float(diff.mean()), sd, float(low), float(high), len(diff))
