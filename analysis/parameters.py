"""Parameters to vary in scans and grids: a weight, a bias, a held value, a seed parameter.

A :data:`Variation` takes a net, its settings (see :mod:`analysis.bench`) and a value and
returns the net and settings with the parameter set to that value. Variations are pure:
the net passed in is never changed, so one base net serves a whole grid.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from analysis.bench import NeuronRef, Settings
from nets.edit import set_bias, set_weight
from nets.errors import InputError
from nets.model import Net
from nets.seeds import seed_net

Variation = Callable[[Net, Settings, float], tuple[Net, dict[NeuronRef, float]]]


def weight(source: NeuronRef, target: NeuronRef, delay: int = 0) -> Variation:
    """Vary the weight of the existing synapse ``source -> target``."""

    def vary(net: Net, settings: Settings, value: float) -> tuple[Net, dict[NeuronRef, float]]:
        return set_weight(net, source, target, value, delay), dict(settings)

    return vary


def bias(ref: NeuronRef) -> Variation:
    """Vary the bias of neuron ``ref``."""

    def vary(net: Net, settings: Settings, value: float) -> tuple[Net, dict[NeuronRef, float]]:
        return set_bias(net, ref, value), dict(settings)

    return vary


def held(ref: NeuronRef) -> Variation:
    """Vary the value ``ref`` is held at (an input's sensor value, or a clamp)."""

    def vary(net: Net, settings: Settings, value: float) -> tuple[Net, dict[NeuronRef, float]]:
        net.neuron(ref)  # fail early on an unknown neuron
        return net, {**settings, ref: value}

    return vary


def seed_parameter(name: str) -> Variation:
    """Vary a parameter of the seed the net was built from (read from ``net.meta``).

    Useful where one parameter sets several weights, e.g. the hysteresis pair's ``c``
    (both inhibitory synapses) or the oscillator's antisymmetric ``cross``."""

    def vary(net: Net, settings: Settings, value: float) -> tuple[Net, dict[NeuronRef, float]]:
        seed = net.meta.get("seed")
        if not seed:
            raise InputError(f"net {net.name or '?'} was not built from a seed; cannot vary {name}")
        params = {**dict(net.meta.get("params", {})), name: value}
        return seed_net(seed, **params), dict(settings)

    return vary


@dataclass(frozen=True, kw_only=True)
class Axis:
    """One varied parameter: its name (for plots), its values and how to apply them."""

    name: str
    """Shown on plots and in tables, e.g. ``"c"`` or ``"I2"``."""
    values: Sequence[float] = field(default_factory=tuple)
    """The parameter values, in the order they are visited."""
    vary: Variation
    """Sets the parameter on a net and its settings."""

    def __post_init__(self) -> None:
        values = tuple(float(v) for v in self.values)
        if not values:
            raise InputError(f"axis {self.name!r} has no values")
        if not all(np.isfinite(values)):
            raise InputError(f"axis {self.name!r}: values must be finite numbers")
        object.__setattr__(self, "values", values)
