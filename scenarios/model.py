"""Scenario data: terrain features whose parameters may be random, and their resolution.

A :class:`Scenario` is what a YAML file says: features with parameters that are numbers or
distributions. :meth:`Scenario.resolve` draws every distribution from the trial's
``numpy.random.Generator`` and returns a :class:`ResolvedScenario`, plain numbers only,
which fully determines the terrain (random terrain such as rough ground gets a drawn
integer ``seed``), so equal resolved scenarios build identical terrain.

Positions ``x`` are distances ahead of the robot's frontmost foot at the start, so one
scenario file fits both the rail and the hexapod.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

FEATURE_PARAMS: dict[str, dict[str, float]] = {
    "obstacles": {
        "x": 0.03,  # first obstacle's near edge ahead of the frontmost foot
        "count": 4,  # number of obstacles
        "spacing": 0.06,  # near edge to near edge
        "height": 0.01,
        "length": 0.02,  # extent along the walking direction
        "width": 0.6,  # extent across; wide enough for the hexapod
    },
    "block": {"x": 0.04, "height": 0.04, "length": 0.12, "width": 0.6},
    "step": {
        "x": 0.04,
        "height": 0.02,  # positive: step up; negative: step down
        "length": 10.0,  # how far the new level continues
        "width": 0.6,
    },
    "gap": {"x": 0.04, "width": 0.04, "depth": 0.3},
    "rough": {
        "x": 0.02,
        "length": 2.0,
        "width": 0.6,
        "cell": 0.02,  # grid spacing of the height field
        "height": 0.012,  # cell heights are uniform in [0, height]
    },
}
"""Every feature type with each parameter's default (thesis units, ul)."""

PARAM_RANGES: dict[str, tuple[float, float]] = {
    "x": (-10.0, 100.0),
    "count": (0, 1000),
    "spacing": (0.001, 100.0),
    "height": (0.0, 1.0),
    "length": (0.001, 1000.0),
    "width": (0.001, 100.0),
    "depth": (0.001, 10.0),
    "cell": (0.002, 1.0),
    "seed": (0, 2**31 - 1),
    "friction": (0.0, 10.0),
}
"""Allowed values of every parameter (ul, or counts): a scenario is built of bodies, so
sizes are positive and a few thousand bodies at most; heights beyond 1 ul dwarf the
robot (a leg is 0.16 ul). A step's height may also be negative (a step down), and a
rough patch holds at most MAX_ROUGH_CELLS cells. Values drawn from a normal distribution
are clipped into the range."""
SIGNED_PARAMS = {("step", "height")}
"""(feature, parameter) pairs whose range is symmetric about zero."""
MAX_ROUGH_CELLS = 100_000
"""Cells of one rough patch (length / cell x width / cell): each is a body."""


def param_range(kind: str, name: str) -> tuple[float, float]:
    low, high = PARAM_RANGES[name]
    return (-high, high) if (kind, name) in SIGNED_PARAMS else (low, high)


INTEGER_PARAMS = {"count"}
OPTIONAL_PARAMS = {"rough": ("seed",)}
"""Parameters without a default: rough ground draws its seed from the trial unless fixed."""
ROUGH_SEED_BOUND = 2**31 - 1


@dataclass(frozen=True)
class Normal:
    """A gaussian parameter: mean and standard deviation."""

    mean: float
    sd: float

    def sample(self, rng: np.random.Generator) -> float:
        return float(rng.normal(self.mean, self.sd))

    def describe(self) -> str:
        return f"normal(mean {self.mean:g}, sd {self.sd:g})"


@dataclass(frozen=True)
class Uniform:
    """A parameter uniform in [low, high]."""

    low: float
    high: float

    def sample(self, rng: np.random.Generator) -> float:
        return float(rng.uniform(self.low, self.high))

    def describe(self) -> str:
        return f"uniform({self.low:g}, {self.high:g})"


@dataclass(frozen=True)
class Choice:
    """A parameter taking one of several values with given probabilities."""

    choices: tuple[float, ...]
    p: tuple[float, ...]

    def sample(self, rng: np.random.Generator) -> float:
        return float(self.choices[int(rng.choice(len(self.choices), p=self.p))])

    def describe(self) -> str:
        pairs = ", ".join(f"{c:g} (p {q:g})" for c, q in zip(self.choices, self.p, strict=True))
        return f"one of {pairs}"


Param = float | Normal | Uniform | Choice


def sample_param(value: Param, rng: np.random.Generator) -> float:
    return float(value) if isinstance(value, (int, float)) else value.sample(rng)


def describe_param(value: Param) -> str:
    return f"{value:g}" if isinstance(value, (int, float)) else value.describe()


@dataclass(frozen=True, kw_only=True)
class Feature:
    """One terrain feature as written: its type and (possibly random) parameters."""

    kind: str
    params: dict[str, Param]


@dataclass(frozen=True, kw_only=True)
class ResolvedFeature:
    """A feature with plain numbers only (defaults filled in, distributions drawn)."""

    kind: str
    params: dict[str, float]

    def __getitem__(self, key: str) -> float:
        return self.params[key]


@dataclass(frozen=True, kw_only=True)
class ResolvedScenario:
    """Everything a terrain builder needs, plain numbers: compare with == to reuse terrain."""

    name: str
    friction: float
    features: tuple[ResolvedFeature, ...]

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "friction": self.friction,
            "features": [{"type": f.kind, **f.params} for f in self.features],
        }


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """A terrain scenario (thesis Fig. 14) with fixed or random parameters."""

    name: str
    description: str = ""
    friction: Param = 1.0
    """Ground friction (Bullet multiplies it with the foot's friction)."""
    features: tuple[Feature, ...] = ()
    source: str = ""
    figure: str = field(default="", compare=False)
    """Which panel of thesis Fig. 14 this scenario follows."""

    def resolve(self, rng: np.random.Generator) -> ResolvedScenario:
        """Draw every random parameter from ``rng`` (in file order) and fill in defaults."""
        features = []
        for feature in self.features:
            params: dict[str, float] = {}
            for key, default in FEATURE_PARAMS[feature.kind].items():
                low, high = param_range(feature.kind, key)
                value = min(high, max(low, sample_param(feature.params.get(key, default), rng)))
                params[key] = float(round(value)) if key in INTEGER_PARAMS else value
            if feature.kind == "rough":
                fixed = feature.params.get("seed")
                seed = rng.integers(ROUGH_SEED_BOUND) if fixed is None else fixed
                params["seed"] = float(seed)
            features.append(ResolvedFeature(kind=feature.kind, params=params))
        friction = sample_param(self.friction, rng)
        return ResolvedScenario(name=self.name, friction=friction, features=tuple(features))

    @property
    def is_random(self) -> bool:
        values = [self.friction] + [v for f in self.features for v in f.params.values()]
        unseeded = any(f.kind == "rough" and "seed" not in f.params for f in self.features)
        return unseeded or any(not isinstance(v, (int, float)) for v in values)


FLAT = Scenario(name="flat", description="Flat ground.")
"""The default scenario, also used when no scenario file is given."""
