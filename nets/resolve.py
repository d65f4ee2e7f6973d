"""Resolve the NET arguments of the CLI and configs: a file path or ``seed:NAME``."""

from __future__ import annotations

from typing import Any

from nets.assignments import parse_assignments
from nets.errors import InputError
from nets.model import Net
from nets.netfile import load_net
from nets.seeds import SEEDS, seed_net

SEED_PREFIX = "seed:"


def resolve_net(ref: str, params: list[str] | dict[str, Any] | None = None) -> Net:
    """``seed:NAME`` builds a seed with ``params`` (``key=value`` strings or a dict);
    anything else is read as a net file, which takes no parameters."""
    values = params if isinstance(params, dict) else parse_assignments(params, "--param")
    if ref.startswith(SEED_PREFIX):
        return seed_net(ref[len(SEED_PREFIX) :], **values)
    if values:
        raise InputError(f"--param applies to seed nets only, not to the file {ref!r}")
    try:
        return load_net(ref)
    except InputError as err:
        if ref in SEEDS and err.message.endswith("not found"):
            raise InputError(
                f"{err.message}; did you mean the seed net {SEED_PREFIX}{ref}?", file=err.file
            ) from None
        raise


def recorded_world(net: Net) -> str | None:
    """The world a net says it was made for: ``meta.world`` (evolved nets), the older
    ``meta.evolved.world``, or a seed's ``world`` parameter when it names one world
    (``hexapod:amos``; ``rail`` alone names no leg). None if it records none."""
    meta = net.meta
    evolved = meta.get("evolved")
    params = meta.get("params")
    for candidate in (
        meta.get("world"),
        evolved.get("world") if isinstance(evolved, dict) else None,
        params.get("world") if isinstance(params, dict) else None,
    ):
        if isinstance(candidate, str) and candidate and candidate != "rail":
            return candidate
    return None


def resolve_for_world(
    ref: str,
    params: list[str] | dict[str, Any] | None,
    world: str | None,
    *,
    seed_world: str | None = None,
    fallback: str | None = None,
) -> tuple[Net, str]:
    """The net ``ref`` names and the world to run it in: ``world`` if given (a seed with a
    ``world`` parameter is built for ``seed_world``, default ``world``, unless ``params``
    set one), else the world the net records, else ``fallback`` (an InputError if none)."""
    values = dict(params) if isinstance(params, dict) else parse_assignments(params, "--param")
    if world is not None and ref.startswith(SEED_PREFIX):
        spec = SEEDS.get(ref[len(SEED_PREFIX) :])
        if spec is not None and "world" in spec.defaults and "world" not in values:
            values["world"] = seed_world or world
    net = resolve_net(ref, values)
    chosen = world or recorded_world(net) or fallback
    if chosen is None:
        raise InputError(f"{ref} records no world; name one with --world", key="--world")
    return net, chosen
