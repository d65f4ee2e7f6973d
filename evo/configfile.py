"""Read run configs (and ``control.yaml`` overlays) from YAML into :class:`RunConfig`.

Validation is driven by the option table: unknown keys get a "did you mean" hint,
values are checked for type, range and choices, numeric keys may be schedules. Every
problem is an :class:`~nets.errors.InputError` naming the file, line and dotted key.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import fields, is_dataclass, replace
from pathlib import Path
from typing import Any

from evo.config import RunConfig, SeedRef
from evo.options import hints
from evo.schedule import Schedule
from nets.errors import InputError
from nets.resolve import SEED_PREFIX
from nets.yamlio import line_of, load_yaml, parse_yaml, suggest


def load_config(path: str | Path, overrides: dict[str, Any] | None = None) -> RunConfig:
    """Read a run config file; ``overrides`` (dotted key -> value) come from the CLI."""
    path = Path(path)
    data = load_yaml(path)
    if data is None:
        data = {}
    config = parse_config(data, file=path, base=RunConfig(), base_dir=path.parent)
    for key, value in (overrides or {}).items():
        config = apply_override(config, key, value, file=path)
    check_consistency(config, file=path)
    return config


def parse_config_text(
    text: str,
    file: str | Path = "<string>",
    base: RunConfig | None = None,
    *,
    live_only: bool = False,
) -> RunConfig:
    """Parse YAML text onto ``base`` (default: all defaults)."""
    data = parse_yaml(text, file) or {}
    config = parse_config(
        data,
        file=file,
        base=base or RunConfig(),
        live_only=live_only,
        base_dir=Path(str(file)).parent,
    )
    check_consistency(config, file=file)
    return config


def parse_config(
    data: Any,
    *,
    file: str | Path,
    base: Any,
    prefix: str = "",
    live_only: bool = False,
    base_dir: Path | None = None,
) -> Any:
    """Overlay the mapping ``data`` on the dataclass instance ``base``; return the new one."""
    cls = type(base)
    if not isinstance(data, dict):
        where = prefix.rstrip(".") or None
        raise InputError(
            f"expected a mapping of keys, got {_show(data)}",
            file=file,
            line=line_of(data, 0),
            key=where,
        )
    names = [f.name for f in fields(cls)]
    types = hints(cls)
    changes: dict[str, Any] = {}
    for key, value in data.items():
        dotted = f"{prefix}{key}"
        line = line_of(data, key)
        if key not in names:
            raise InputError(
                f"unknown key{suggest(str(key), names)}; expected one of {', '.join(names)}",
                file=file,
                line=line,
                key=dotted,
            )
        f = next(f for f in fields(cls) if f.name == key)
        annotation = types[key]
        if is_dataclass(annotation):
            changes[key] = parse_config(
                value,
                file=file,
                base=getattr(base, key),
                prefix=dotted + ".",
                live_only=live_only,
                base_dir=base_dir,
            )
            continue
        if live_only and not f.metadata.get("live", True):
            raise InputError(
                "cannot be changed during a run (only live keys can)",
                file=file,
                line=line,
                key=dotted,
            )
        try:
            changes[key] = convert(value, annotation, f.metadata, base_dir=base_dir)
        except InputError as err:
            raise err.located(file=file, line=line, key=dotted) from None
    return replace(base, **changes)


def convert(value: Any, annotation: Any, meta: Any, *, base_dir: Path | None = None) -> Any:
    """One YAML value to the type of its field, with range and choice checks."""
    if annotation == SeedsType:
        return _seeds(value, base_dir)
    if annotation == tuple[str, ...]:
        items = [value] if isinstance(value, str) else value
        if not isinstance(items, list) or not all(isinstance(v, str) for v in items) or not items:
            raise InputError(f"expected a non-empty list of names, got {_show(value)}")
        return tuple(items)
    if annotation == dict[str, Any]:
        from sim.world_options import check_world_options

        if not isinstance(value, dict):
            raise InputError(f"expected a mapping option: value, got {_show(value)}")
        return check_world_options(value)
    if annotation == dict[str, float]:
        if not isinstance(value, dict):
            raise InputError(f"expected a mapping term: weight, got {_show(value)}")
        out = {}
        for term, weight in value.items():
            try:
                out[str(term)] = _number(weight, float, meta, schedulable=True)
            except InputError as err:
                raise InputError(f"{term}: {err.message}") from None
        return out
    if annotation is bool:
        if not isinstance(value, bool):
            raise InputError(f"expected true or false, got {_show(value)}")
        return value
    if annotation is str:
        schedulable = bool(meta.get("choices")) and meta.get("schedulable", True)
        if schedulable and isinstance(value, (dict, list)):
            return _schedule(value, lambda v: _text(v, meta, schedulable=False))
        return _text(value, meta, schedulable=schedulable)
    if annotation == int | None:
        return None if value is None else _number(value, int, meta, schedulable=False)
    if annotation in (int, float):
        return _number(value, annotation, meta, schedulable=meta.get("schedulable", True))
    raise TypeError(f"no converter for {annotation}")  # a bug in the option table


SeedsType = tuple[SeedRef, ...]


def _text(value: Any, meta: Any, *, schedulable: bool) -> str:
    if not isinstance(value, str):
        extra = " or a schedule {generation: value}" if schedulable else ""
        raise InputError(f"expected text{extra}, got {_show(value)}")
    choices = meta.get("choices")
    if choices and value not in choices:
        raise InputError(
            f"expected one of {', '.join(choices)}, got {value!r}{suggest(value, choices)}"
        )
    return value


def _number(value: Any, kind: type, meta: Any, *, schedulable: bool) -> Any:
    if schedulable and isinstance(value, (dict, list)):
        return _schedule(value, lambda v: _number(v, kind, meta, schedulable=False))
    noun = "an integer" if kind is int else "a number"
    if isinstance(value, str):
        value = _number_text(value)  # YAML 1.1 reads 1e6 (no dot) as text
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        extra = " or a schedule {generation: value}" if schedulable else ""
        raise InputError(f"expected {noun}{extra}, got {_show(value)}")
    if not math.isfinite(value):
        raise InputError(
            f"expected a finite {'integer' if kind is int else 'number'}, got {value!r}"
        )
    if kind is int and not float(value).is_integer():
        raise InputError(f"expected {noun}, got {value!r}")
    value = kind(value)
    low, high = meta.get("min"), meta.get("max")
    if (low is not None and value < low) or (high is not None and value > high):
        bounds = f"between {low:g} and {high:g}" if high is not None else f">= {low:g}"
        shown = f"{value:.6g}" if abs(value) >= 1e9 else repr(value)
        raise InputError(f"expected {noun} {bounds}, got {shown}")
    return value


def _number_text(text: str) -> Any:
    """``'1e6'`` -> 1000000.0 (or 1000000 when whole); other text as it is."""
    try:
        number = float(text)
    except ValueError:
        return text
    return int(number) if number.is_integer() and abs(number) < 2**63 else number


def _schedule(value: Any, check: Callable[[Any], Any]) -> Schedule:
    """A schedule whose values each pass ``check`` (the key's own conversion)."""
    pairs = list(value.items()) if isinstance(value, dict) else value
    points = []
    for pair in pairs:
        if isinstance(pair, list):
            pair = tuple(pair)
        if not (isinstance(pair, tuple) and len(pair) == 2):
            raise InputError(f"schedule entries must be [generation, value], got {_show(pair)}")
        generation, item = pair
        if isinstance(generation, bool) or not isinstance(generation, int) or generation < 0:
            raise InputError(f"schedule generations must be integers >= 0, got {generation!r}")
        points.append((generation, check(item)))
    if not points:
        raise InputError("a schedule needs at least one {generation: value} entry")
    return Schedule(tuple(points))


SEED_KEYS = {"net", "params", "frozen"}


def _seeds(value: Any, base_dir: Path | None) -> tuple[SeedRef, ...]:
    items = [value] if isinstance(value, (str, dict)) else value
    if not isinstance(items, list) or not items:
        raise InputError(f"expected a non-empty list of seed nets, got {_show(value)}")
    refs = []
    for index, item in enumerate(items):
        if isinstance(item, str):
            net, params, frozen = item, {}, False
        elif isinstance(item, dict) and "net" in item and set(item) <= SEED_KEYS:
            net, params = item["net"], item.get("params") or {}
            frozen = item.get("frozen", False)
            if not isinstance(net, str) or not isinstance(params, dict):
                raise InputError(f"item {index}: expected {{net: NAME_OR_FILE, params: {{...}}}}")
            if not isinstance(frozen, bool):
                raise InputError(f"item {index}: frozen: expected true or false, got {frozen!r}")
        elif isinstance(item, dict) and "net" in item:
            unknown = sorted(str(k) for k in set(item) - SEED_KEYS)[0]
            raise InputError(
                f"item {index}: unknown key {unknown!r}{suggest(unknown, sorted(SEED_KEYS))}; "
                f"a seed takes {', '.join(sorted(SEED_KEYS))}"
            )
        else:
            raise InputError(
                f"item {index}: expected 'seed:NAME', a net file or "
                f"{{net: ..., params: {{...}}, frozen: false}}, got {_show(item)}"
            )
        if not net.startswith(SEED_PREFIX) and base_dir is not None:
            net = str((base_dir / net).resolve()) if not Path(net).is_absolute() else net
        refs.append(SeedRef(net=net, params=_plain(params), frozen=frozen))
    return tuple(refs)


def apply_override(config: RunConfig, key: str, value: Any, *, file: str | Path) -> RunConfig:
    """Set one dotted top-level key (as the CLI's --seed and --generations do)."""
    data: dict[str, Any] = {key: value}
    try:
        return parse_config(data, file="command line", base=config)
    except InputError as err:
        raise InputError(err.message, key=f"--{key.replace('_', '-')}") from None


def check_consistency(config: RunConfig, *, file: str | Path) -> None:
    """Checks across keys that the per-key validation cannot make."""
    pop = config.population
    if (
        isinstance(pop.min_size, int)
        and isinstance(pop.max_size, int)
        and pop.min_size > pop.max_size
    ):
        raise InputError(
            f"min_size {pop.min_size} exceeds max_size {pop.max_size}",
            file=file,
            key="population.min_size",
        )


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _show(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    return repr(value)
