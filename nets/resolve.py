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
