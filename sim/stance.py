"""The one stance detector: which foot stands, from its foot sensor readings.

Every gait figure and fitness term (replay, evaluate, cot, footfall diagrams, gait indices,
the gait fitness terms) counts steps with :func:`detect_stance`, on the readings sampled
at the physics rate, so a figure means the same for every body and control rate.

Readings are shares of the full-contact reading (0: nothing within the sensor's range,
1: touching). A foot enters stance when its reading rises above ``on`` (close contact) and
leaves it only when the reading falls to ``off`` (lifted well clear): a stance foot
rocking by a millimetre while the other legs share the load stays in stance, a swinging
foot grazing the ground does not stand. Phases shorter than ``min_phase`` seconds are
flicker and are merged into their neighbours (first short swing gaps, then short stance
blips), whatever the sampling rate.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

STANCE_ON = 0.5
"""A foot enters stance when its reading exceeds this share of the full-contact reading
(the foot within half the sensor's range of the ground)..."""
STANCE_OFF = 0.15
"""...and leaves it only when the reading falls to this share: lifted beyond 85 % of the
range (6.8 mm of the thesis robot's 8 mm, 4.25 mm of AMOS's 5 mm). An AMOS stance foot
rocking up by 4 mm under a shared load stays in stance; the stick-insect seed's swing on
the rail, lifting the foot 7.4 mm, is a step."""
MIN_PHASE = 0.04
"""Seconds: shorter swing or stance phases are flicker. The AMOS MNN's swing lasts 0.07 s
at its fastest gait, so a longer limit would erase real steps."""


@dataclass(frozen=True, kw_only=True)
class StanceDetector:
    """Thresholds of the detector (see the module docstring)."""

    on: float = STANCE_ON
    off: float = STANCE_OFF
    min_phase: float = MIN_PHASE

    def __post_init__(self) -> None:
        if not (0.0 <= self.off < self.on <= 1.0 and self.min_phase >= 0.0):
            raise ValueError(f"need 0 <= off < on <= 1 and min_phase >= 0, got {self}")

    def stance(self, readings: np.ndarray, dt: float) -> np.ndarray:
        """Stance (True) per sample and leg, from readings (samples x legs, or one leg's
        samples) taken every ``dt`` seconds."""
        values = np.asarray(readings, dtype=np.float64)
        flat = values.ndim == 1
        grid = values.reshape(-1, 1) if flat else values
        out = np.zeros(grid.shape, dtype=np.bool_)
        min_samples = int(np.ceil(self.min_phase / dt - 1e-9)) if dt > 0 else 1
        if len(grid):
            _detect(grid, self.on, self.off, max(min_samples, 1), out)
        return out[:, 0] if flat else out


DETECTOR = StanceDetector()
"""The detector every figure and fitness term uses."""


def detect_stance(readings: np.ndarray, dt: float) -> np.ndarray:
    """:data:`DETECTOR`'s stance of ``readings`` sampled every ``dt`` seconds."""
    return DETECTOR.stance(readings, dt)


@numba.njit(cache=True)
def _detect(readings: np.ndarray, on: float, off: float, min_samples: int, out: np.ndarray) -> None:
    """Hysteresis per leg, then phases shorter than ``min_samples`` removed: inner swing
    gaps first (a foot lifting for an instant has not stepped), then inner stance blips
    (a foot brushing the ground has not stood). The first and last phase are kept whatever
    their length: the trial cut them."""
    samples, legs = readings.shape
    for leg in range(legs):
        state = readings[0, leg] > on
        for t in range(samples):
            value = readings[t, leg]
            state = value > off if state else value > on
            out[t, leg] = state
        if min_samples > 1:
            for value in (False, True):
                _fill_short_runs(out[:, leg], value, min_samples)


@numba.njit(cache=True)
def _fill_short_runs(column: np.ndarray, value: bool, min_samples: int) -> None:
    """Inner runs of ``value`` shorter than ``min_samples`` take the other value."""
    n = column.shape[0]
    start = 0
    while start < n:
        stop = start
        while stop < n and column[stop] == column[start]:
            stop += 1
        if column[start] == value and start > 0 and stop < n and stop - start < min_samples:
            for t in range(start, stop):
                column[t] = not value
        start = stop
