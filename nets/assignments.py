"""``KEY=VALUE`` strings from the command line: the one parser every option uses."""

from __future__ import annotations

import math
from typing import Any

import yaml

from nets.errors import InputError


def split_assignment(text: str, flag: str, form: str = "key=value") -> tuple[str, str]:
    """``'a = 1'`` -> ``('a', ' 1')``; an InputError naming ``flag`` without a key or '='."""
    key, sep, value = text.partition("=")
    if not sep or not key.strip():
        raise InputError(f"{flag} expects {form}, got {text!r}")
    return key.strip(), value


def parse_assignments(
    pairs: list[str] | tuple[str, ...] | None,
    flag: str,
    *,
    numbers: bool = False,
    form: str = "key=value",
) -> dict[str, Any]:
    """``KEY=VALUE`` strings as a dict in their order. Values are YAML scalars (``-0.04``,
    ``soft``, ``true``, ``1e6`` as a number), or with ``numbers`` finite floats only."""
    out: dict[str, Any] = {}
    for text in pairs or ():
        key, raw = split_assignment(text, flag, form)
        value = _number(raw) if numbers else _scalar(raw)
        if numbers and value is None:
            raise InputError(f"{flag} {key!r}: expected a finite number, got {raw.strip()!r}")
        out[key] = value
    return out


def _scalar(raw: str) -> Any:
    number = _number(raw)
    if number is not None and not raw.strip().lower().startswith(("0x", "0o", "0b")):
        if raw.strip().lstrip("+-").isdigit():
            return int(raw.strip())
        return number
    try:
        value = yaml.safe_load(raw)
    except yaml.YAMLError:
        return raw
    return value if isinstance(value, (str, int, float, bool)) or value is None else raw


def _number(raw: str) -> float | None:
    try:
        value = float(raw)
    except ValueError:
        return None
    return value if math.isfinite(value) else None
