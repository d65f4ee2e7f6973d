"""World options given on the command line (``--world-option KEY=VALUE``), checked by
:func:`sim.world.check_world_options` (the one validator, also behind config
``world_options`` and :func:`sim.world.make_world`) before any world is built."""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

from nets.assignments import parse_assignments
from sim.world import check_world_options

__all__ = ["check_world_options", "parse_world_options"]


def parse_world_options(items: Iterable[str]) -> dict[str, Any]:
    """``--world-option KEY=VALUE`` strings as checked world options."""
    return check_world_options(parse_assignments(list(items), "--world-option"))
