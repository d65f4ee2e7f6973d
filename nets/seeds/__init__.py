"""Seed nets: named starting points for evolution and analysis.

Each seed is a function of a few parameters returning a :class:`~nets.model.Net`, and a
shipped YAML file holding its default version (``nets/seeds/<name>.yaml``), which
``python -m nets.seeds`` regenerates. ``seed:NAME`` on the CLI refers to them.
"""

from __future__ import annotations

import inspect
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nets.errors import InputError
from nets.model import Net
from nets.seeds import amos, basic, coupling, hysteresis, stick_insect
from nets.yamlio import suggest

SEED_DIR = Path(__file__).parent


@dataclass(frozen=True)
class SeedSpec:
    """A seed's name, builder function and one-line description."""

    name: str
    build: Callable[..., Net]
    description: str

    @property
    def defaults(self) -> dict[str, Any]:
        """Parameter names and default values, read from the builder's signature."""
        return {
            name: p.default
            for name, p in inspect.signature(self.build).parameters.items()
            if p.default is not inspect.Parameter.empty
        }

    @property
    def shipped_file(self) -> Path:
        return SEED_DIR / f"{self.name}.yaml"


SEEDS: dict[str, SeedSpec] = {
    spec.name: spec
    for spec in (
        SeedSpec(
            "empty", basic.empty, "input and output neurons only, no synapses (thesis Fig. 11 left)"
        ),
        SeedSpec(
            "oscillator",
            basic.oscillator,
            "two-neuron oscillator driving the motors, no sensory feedback (thesis Fig. 12)",
        ),
        SeedSpec(
            "stick-insect",
            stick_insect.stick_insect,
            "swing/stance state net after the stick-insect leg model (thesis Fig. 11 right)",
        ),
        SeedSpec(
            "hysteresis-pair",
            hysteresis.hysteresis_pair,
            "Grinke et al. 2015 two-neuron hysteresis: self-excitation b, mutual inhibition c",
        ),
        SeedSpec(
            "amos-mnn",
            amos.amos_mnn,
            "AMOS II modular neural network: CPG, PSN, VRNs, delay lines; mi sets the gait",
        ),
        SeedSpec(
            "coupling-none",
            coupling.coupling_none,
            "coupling net for 'ens3 assemble' without coupling synapses",
        ),
        SeedSpec(
            "coupling-ipsilateral",
            coupling.coupling_ipsilateral,
            "coupling net: foot contact to the ipsilateral neighbours' interface neurons",
        ),
    )
}


def seed_spec(name: str) -> SeedSpec:
    if name not in SEEDS:
        raise InputError(
            f"unknown seed {name!r}{suggest(name, list(SEEDS))}; known seeds: {', '.join(SEEDS)}"
        )
    return SEEDS[name]


def seed_net(name: str, **params: Any) -> Net:
    """Build seed ``name`` with parameters (unknown names or wrong types are InputErrors)."""
    spec = seed_spec(name)
    defaults = spec.defaults
    for key, value in params.items():
        if key not in defaults:
            raise InputError(
                f"seed {name!r} has no parameter {key!r}{suggest(key, list(defaults))}"
                f"; parameters: {', '.join(defaults) or 'none'}",
                key=key,
            )
        params[key] = _coerce(name, key, value, defaults[key])
    return spec.build(**params)


def _coerce(seed: str, key: str, value: Any, default: Any) -> Any:
    expected = type(default)
    if isinstance(default, bool):
        if isinstance(value, bool):
            return value
    elif isinstance(default, (int, float)) and not isinstance(value, bool):
        if isinstance(value, (int, float)):
            return expected(value) if expected is float or float(value).is_integer() else value
    elif isinstance(default, str):
        return str(value)
    elif default is None:
        return value
    raise InputError(
        f"seed {seed!r} parameter {key!r}: expected {expected.__name__}, got {value!r}", key=key
    )


def write_shipped_files(seeds: Mapping[str, SeedSpec] | None = None) -> list[Path]:
    """Regenerate the shipped YAML file of every seed from its builder's defaults."""
    from nets.netfile import save_net

    return [save_net(spec.build(), spec.shipped_file) for spec in (seeds or SEEDS).values()]
