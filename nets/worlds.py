"""The world registry: every world's name, interface, kind and build settings in one table.

It lives in ``nets``, the lowest layer, because seed nets and the connector need a world's
sensor and motor labels and ``nets`` imports nothing above it. So an entry
(:class:`WorldSpec`) is plain data: the name, the :class:`~nets.interface.Interface`, the
*kind* and the kind's settings. A kind is how a world is built and scored, and the layer
that can do that owns it: ``sim.world.BUILDERS`` builds the pybullet kinds (``rail``,
``hexapod``) from an entry, ``evo.tasks.TASK_KINDS`` gives every kind (``none`` too, the
physics-free stand-ins) its trial, fitness terms, default weights and scenarios. Adding a
world of a known kind is one :func:`register_world` here; a morphology file is a world by
itself: every ``sim/morphologies/NAME.yaml`` is ``hexapod:NAME``, with the layout its
``interface`` key names (read as plain YAML: ``nets`` does not import ``sim``).

A name may carry options after ``+`` (``hexapod:amos+vaam``): :data:`SUFFIXES`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from nets.errors import InputError, suggest
from nets.files import library_names, library_path
from nets.interface import LAYOUTS, LEG_INTERFACE, LEG_TYPES, Interface
from nets.yamlio import line_of, load_yaml

MORPHOLOGY_DIR = Path(__file__).resolve().parent.parent / "sim" / "morphologies"
"""Where the shipped morphology files are (``sim``'s data; read here only for ``interface``)."""

SUFFIXES = {"vaam": "adds the VAAM compliance layer (AMOS layout only)"}
"""Options a world name may carry after ``+``, each the world option of that name set true."""


@dataclass(frozen=True, kw_only=True)
class WorldSpec:
    """One world: what a net for it looks like, and what its kind needs to build it."""

    name: str
    """What ``--world`` and a config's ``world`` say: 'rail:hind', 'hexapod:amos', 'none'."""
    kind: str
    """How it is built and scored: 'rail', 'hexapod' (pybullet) or 'none' (physics-free)."""
    interface: Interface
    physics: bool = True
    """Whether it is a pybullet scene (replay, analysis, world options); False for the
    physics-free stand-ins, which only evaluate."""
    settings: Mapping[str, Any] = field(default_factory=dict)
    """The kind's build arguments: ``leg_type``, ``morphology``, ``legs`` and ``support``."""
    net_world: str = ""
    """For a physics-free stand-in, the world a seed net built for it records (its
    pybullet twin's interface: 'rail', 'hexapod'); empty: the world itself."""


_REGISTRY: dict[str, WorldSpec] = {}
_SHIPPED: list[bool] = []
"""Non-empty once the shipped worlds are registered (they are read on first use)."""


def register_world(spec: WorldSpec) -> WorldSpec:
    """Add a world (an InputError if its name is taken or carries a '+' option)."""
    _register_shipped()
    if spec.name in _REGISTRY or "+" in spec.name:
        raise InputError(f"world {spec.name!r} is already registered or names an option")
    _REGISTRY[spec.name] = spec
    return spec


def unregister_world(name: str) -> None:
    """Remove a registered world (tests that register one of their own)."""
    _REGISTRY.pop(name, None)


def world_names(*, physics: bool = False) -> tuple[str, ...]:
    """Every registered world name in registration order (``physics``: pybullet ones only)."""
    _register_shipped()
    return tuple(name for name, spec in _REGISTRY.items() if spec.physics or not physics)


def split_world_name(name: str) -> tuple[str, tuple[str, ...]]:
    """('hexapod:amos', ('vaam',)) from 'hexapod:amos+vaam'; an unknown option is an
    InputError."""
    base, *flags = str(name).split("+")
    for flag in filter(None, flags):
        if flag not in SUFFIXES:
            raise InputError(
                f"unknown world suffix +{flag}{suggest(flag, list(SUFFIXES))}; "
                f"expected {', '.join('+' + s for s in SUFFIXES)}",
                key="world",
            )
    return base, tuple(filter(None, flags))


def world_spec(name: str) -> WorldSpec:
    """The registered world of a name (options after '+' allowed), else one InputError
    listing the registered names. ``hexapod:PATH`` takes a morphology file's path too."""
    base, _ = split_world_name(name)
    _register_shipped()
    spec = _REGISTRY.get(base)
    kind, _, morphology = base.partition(":")
    if spec is None and kind == "hexapod" and morphology.endswith((".yaml", ".yml", "/")):
        spec = morphology_world(morphology, name=base)
    if spec is None:
        names = world_names()
        raise InputError(
            f"unknown world {base!r}{suggest(base, names)}; expected one of {', '.join(names)}",
            key="world",
        )
    return spec


def world_help(default: str = "the world the net records", *, physics: bool = False) -> str:
    """The ``--world`` help of every command: the registered names (``physics``: pybullet
    ones only) and the options."""
    options = "; ".join(f"+{s} {text}" for s, text in SUFFIXES.items())
    return f"one of {', '.join(world_names(physics=physics))}; {options}; default: {default}"


def interface_for(world: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(sensor labels, motor labels) of a world ('rail:hind', 'hexapod:amos+vaam'), or of
    the world a seed net records ('rail': any rail leg)."""
    spec = _recorded_world(world) or world_spec(world)
    return spec.interface.sensors, spec.interface.motors


def _recorded_world(world: str) -> WorldSpec | None:
    """The stand-in whose seed nets record ``world`` ('rail'), if that names no world itself."""
    base = split_world_name(world)[0]
    _register_shipped()
    if base in _REGISTRY:
        return None
    return next((spec for spec in _REGISTRY.values() if spec.net_world == base), None)


def seed_world(world: str) -> str:
    """The ``world`` parameter a seed net for ``world`` is built with: the world as named,
    or a physics-free stand-in's pybullet twin ('none' -> 'rail'); 'rail' stays 'rail'."""
    if _recorded_world(world) is not None:
        return world
    return world_spec(world).net_world or world


def morphology_layout(morphology: str | Path) -> Interface:
    """The layout a morphology file's ``interface`` key names (default 'thesis')."""
    path = library_path(MORPHOLOGY_DIR, morphology, "morphology")
    data = load_yaml(path)
    layout = str(data.get("interface", "thesis")) if isinstance(data, dict) else "thesis"
    if layout not in LAYOUTS:
        raise InputError(
            f"unknown interface {layout!r}{suggest(layout, list(LAYOUTS))}; "
            f"expected one of {', '.join(LAYOUTS)}",
            file=path,
            line=line_of(data, "interface"),
            key="interface",
        )
    return LAYOUTS[layout]


def morphology_world(morphology: str | Path, *, name: str) -> WorldSpec:
    """The hexapod world of a morphology (a shipped name or a file)."""
    return WorldSpec(
        name=name,
        kind="hexapod",
        interface=morphology_layout(morphology),
        settings={"morphology": str(morphology)},
    )


def _register_shipped() -> None:
    """Register the shipped worlds on first use (reading the morphology files then): the
    rail legs, the hexapod of every morphology file, and the physics-free stand-ins."""
    if _SHIPPED:
        return
    _SHIPPED.append(True)
    shipped = [
        WorldSpec(
            name=f"rail:{leg}",
            kind="rail",
            interface=LEG_INTERFACE,
            settings={"leg_type": leg, "morphology": "thesis"},
        )
        for leg in LEG_TYPES
    ]
    shipped.append(morphology_world("thesis", name="hexapod"))
    shipped += [morphology_world(m, name=f"hexapod:{m}") for m in library_names(MORPHOLOGY_DIR)]
    for name, legs, support, twin in (("none", 1, 1, "rail"), ("none:hexapod", 6, 3, "hexapod")):
        shipped.append(
            WorldSpec(
                name=name,
                kind="none",
                physics=False,
                interface=LEG_INTERFACE if legs == 1 else LAYOUTS["thesis"],
                settings={"legs": legs, "support": support},
                net_world=twin,
            )
        )
    for spec in shipped:
        _REGISTRY.setdefault(spec.name, spec)
