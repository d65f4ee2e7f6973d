"""World options given by users (config ``world_options``, ``--world-option KEY=VALUE``),
checked against :class:`sim.world.WorldOptions` before any world is built."""

from __future__ import annotations

import typing
from collections.abc import Iterable, Mapping
from typing import Any

from nets.errors import InputError, suggest
from nets.seeds import parse_params
from sim.world import WorldOptions


def check_world_options(options: Mapping[str, Any]) -> dict[str, Any]:
    """World options checked against :class:`sim.world.WorldOptions`: known names, values
    of the field's type (InputError naming the option otherwise). ``gui`` is not allowed:
    runs and evaluations are headless."""
    types = typing.get_type_hints(WorldOptions)
    allowed = [name for name in types if name != "gui"]
    out: dict[str, Any] = {}
    for name, value in options.items():
        name = str(name)
        if name not in allowed:
            raise InputError(
                f"unknown world option {name!r}{suggest(name, allowed)}; "
                f"expected one of {', '.join(allowed)}"
            )
        kind = types[name]
        numeric = kind in (float, int, float | None)
        if value is None and kind == float | None:
            out[name] = None
        elif numeric and isinstance(value, (int, float)) and not isinstance(value, bool):
            out[name] = int(value) if kind is int else float(value)
        elif kind is bool and isinstance(value, bool):
            out[name] = value
        elif kind is str and isinstance(value, str):
            out[name] = value
        else:
            expected = {bool: "true or false", str: "text", int: "an integer"}.get(kind, "a number")
            raise InputError(f"world option {name}: expected {expected}, got {value!r}")
    return out


def parse_world_options(items: Iterable[str]) -> dict[str, Any]:
    """``--world-option KEY=VALUE`` strings as checked world options."""
    return check_world_options(parse_params(list(items), flag="--world-option"))
