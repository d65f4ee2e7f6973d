"""A net as a dynamical system under constant inputs: fixed point, cycle, transient.

The net runs from its reset state with every setting held (see :mod:`analysis.bench`).
The second half of the run is taken as the attractor. It is a *fixed point* if no
output moves more than ``tolerance`` there, *periodic* with period p if the state
returns within ``tolerance`` after p steps, and *irregular* otherwise (quasi-periodic,
as most two-neuron tanh oscillators are, chaotic, or not yet settled). For any
oscillation the mean period is also measured, from the rising crossings of the middle of
the most active neuron's range, so quasi-periodic oscillators get a period too.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analysis.bench import Bench, NeuronRef, Settings, neuron_name
from analysis.parameters import Axis
from nets.errors import InputError
from nets.model import Net

FIXED_POINT, PERIODIC, IRREGULAR = "fixed point", "periodic", "irregular"


@dataclass(frozen=True, kw_only=True)
class Attractor:
    """Where a net's outputs end up under constant inputs."""

    kind: str
    """``"fixed point"``, ``"periodic"`` or ``"irregular"``."""
    period: int | None
    """Exact return time in steps (1 for a fixed point); ``None`` if irregular."""
    mean_period: float | None
    """Mean steps between rising midline crossings of the most active neuron; ``None``
    for a fixed point or when fewer than two crossings are seen."""
    transient: int | None
    """Steps from reset until the state repeats with ``period``; ``None`` if irregular."""
    names: tuple[str, ...]
    """Neuron names (label or id), the order of the arrays below."""
    low: np.ndarray
    """Each neuron's lowest output on the attractor."""
    high: np.ndarray
    """Each neuron's highest output on the attractor."""
    state: np.ndarray
    """Each neuron's output after the last step."""

    def range_of(self, ref: NeuronRef) -> tuple[float, float]:
        """(low, high) of one neuron on the attractor."""
        k = self.names.index(str(ref)) if str(ref) in self.names else None
        if k is None:
            raise InputError(f"no neuron {ref!r}; neurons: {', '.join(self.names)}")
        return float(self.low[k]), float(self.high[k])

    def as_dict(self) -> dict[str, Any]:
        """Plain data for JSON output."""
        return {
            "kind": self.kind,
            "period": self.period,
            "mean_period": self.mean_period,
            "transient": self.transient,
            "low": dict(zip(self.names, self.low.tolist(), strict=True)),
            "high": dict(zip(self.names, self.high.tolist(), strict=True)),
            "state": dict(zip(self.names, self.state.tolist(), strict=True)),
        }


def run_constant(net: Net, *, settings: Settings | None = None, steps: int = 1000) -> np.ndarray:
    """Every neuron's output after each of ``steps`` updates from reset (steps x n)."""
    if steps < 1:
        raise InputError(f"steps must be at least 1, got {steps}")
    return Bench(net, settings).record(steps)


def attractor(
    net: Net,
    *,
    settings: Settings | None = None,
    steps: int = 2000,
    tolerance: float = 1e-6,
) -> Attractor:
    """Run ``steps`` updates under constant ``settings`` and describe the attractor."""
    if steps < 8:
        raise InputError(f"steps must be at least 8 to find an attractor, got {steps}")
    trace = run_constant(net, settings=settings, steps=steps)
    names = tuple(neuron_name(net, n.id) for n in net.neurons)
    return describe_trace(trace, names=names, tolerance=tolerance)


def describe_trace(
    trace: np.ndarray, *, names: Sequence[str] | None = None, tolerance: float = 1e-6
) -> Attractor:
    """Classify a recorded run (steps x neurons), taking its second half as the attractor."""
    trace = np.asarray(trace, dtype=float)
    if trace.ndim != 2 or trace.shape[0] < 8:
        raise InputError(f"need a trace of at least 8 steps x neurons, got shape {trace.shape}")
    names = tuple(names) if names is not None else tuple(str(i) for i in range(trace.shape[1]))
    tail = trace[trace.shape[0] // 2 :]
    low, high = tail.min(axis=0), tail.max(axis=0)
    period = _exact_period(tail, tolerance)
    if period is None:
        kind, transient = IRREGULAR, None
    else:
        kind = FIXED_POINT if period == 1 else PERIODIC
        transient = _transient(trace, period, tolerance)
    mean_period = None if kind == FIXED_POINT else _mean_period(tail, low, high)
    return Attractor(
        kind=kind,
        period=period,
        mean_period=mean_period,
        transient=transient,
        names=names,
        low=low,
        high=high,
        state=trace[-1].copy(),
    )


def _exact_period(tail: np.ndarray, tolerance: float) -> int | None:
    """Smallest p whose shift maps the tail onto itself (p up to half the tail)."""
    for p in range(1, tail.shape[0] // 2 + 1):
        if np.max(np.abs(tail[p:] - tail[:-p])) <= tolerance:
            return p
    return None


def _transient(trace: np.ndarray, period: int, tolerance: float) -> int:
    """Steps before the run starts repeating with ``period`` (within ``tolerance``)."""
    moving = np.max(np.abs(trace[period:] - trace[:-period]), axis=1) > tolerance
    late = np.flatnonzero(moving)
    return 0 if late.size == 0 else int(late[-1]) + 1


def _mean_period(tail: np.ndarray, low: np.ndarray, high: np.ndarray) -> float | None:
    """Mean time between rising crossings of the midline of the widest-ranging neuron."""
    k = int(np.argmax(high - low))
    if high[k] - low[k] <= 0.0:
        return None
    x = tail[:, k] - (low[k] + high[k]) / 2.0
    rising = np.flatnonzero((x[:-1] < 0.0) & (x[1:] >= 0.0))
    if rising.size < 2:
        return None
    times = rising + (-x[rising]) / (x[rising + 1] - x[rising])  # interpolated crossings
    return float(np.mean(np.diff(times)))


# ---- one-parameter scans ------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class Scan:
    """Attractors of a net as one parameter is varied."""

    parameter: str
    values: np.ndarray
    neuron: str
    """The neuron whose output range is reported in ``low`` and ``high``."""
    attractors: tuple[Attractor, ...]

    @property
    def periods(self) -> np.ndarray:
        """Mean period at each value (NaN for fixed points and no oscillation)."""
        return np.array(
            [np.nan if a.mean_period is None else a.mean_period for a in self.attractors]
        )

    @property
    def low(self) -> np.ndarray:
        return np.array([a.range_of(self.neuron)[0] for a in self.attractors])

    @property
    def high(self) -> np.ndarray:
        return np.array([a.range_of(self.neuron)[1] for a in self.attractors])

    @property
    def kinds(self) -> tuple[str, ...]:
        return tuple(a.kind for a in self.attractors)


def scan(
    net: Net,
    axis: Axis,
    *,
    neuron: NeuronRef,
    settings: Settings | None = None,
    steps: int = 2000,
    tolerance: float = 1e-6,
) -> Scan:
    """The attractor at every value of ``axis`` (a weight, a bias, a held input ...)."""
    name = neuron_name(net, neuron)
    found = []
    for value in axis.values:
        varied, varied_settings = axis.vary(net, dict(settings or {}), value)
        found.append(attractor(varied, settings=varied_settings, steps=steps, tolerance=tolerance))
    return Scan(
        parameter=axis.name, values=np.array(axis.values), neuron=name, attractors=tuple(found)
    )
