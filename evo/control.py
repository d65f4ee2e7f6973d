"""Live changes: ``control.yaml`` in the run directory, applied at the next generation.

The file starts out holding every live key with its value at the start of the run. The
user edits it while the run goes on; at the start of each generation the run reads it,
and if its text changed, parses it onto the run's starting config (so a key deleted from
the file falls back to the config file's value), logs every changed key and goes on
with the new values. A file that does not parse is reported and ignored.
"""

from __future__ import annotations

from dataclasses import fields, is_dataclass
from pathlib import Path
from typing import Any

from evo.config import RunConfig
from evo.configfile import parse_config_text
from evo.options import iter_options
from evo.schedule import Schedule
from nets.errors import InputError
from nets.yamlio import dump_yaml

HEADER = """\
# Live changes to this run. Edit and save: the next generation applies the new values
# and events.log records them. Values may be schedules ({generation: value}).
# Keys removed here fall back to the config file's values.
"""


def live_data(config: RunConfig) -> dict[str, Any]:
    """The live keys of ``config`` as nested plain data (YAML-ready)."""
    data: dict[str, Any] = {}
    for option in iter_options():
        if not option.live:
            continue
        value = get_key(config, option.key)
        node = data
        *parents, leaf = option.key.split(".")
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = plain(value)
    return data


def control_text(config: RunConfig) -> str:
    return HEADER + dump_yaml(live_data(config))


def get_key(config: Any, dotted: str) -> Any:
    value = config
    for part in dotted.split("."):
        value = getattr(value, part)
    return value


def plain(value: Any) -> Any:
    if isinstance(value, Schedule):
        return value.to_data()
    if isinstance(value, dict):
        return {k: plain(v) for k, v in value.items()}
    if isinstance(value, tuple):
        return [plain(v) for v in value]
    if is_dataclass(value) and not isinstance(value, type):
        return {f.name: plain(getattr(value, f.name)) for f in fields(value)}
    return value


def apply_control(path: Path, base: RunConfig) -> RunConfig:
    """The config that ``control.yaml`` at ``path`` makes of ``base`` (InputError if bad)."""
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as err:
        raise InputError(f"cannot read: {err}", file=path) from None
    return parse_config_text(text, path, base=base, live_only=True)


def changes(old: RunConfig, new: RunConfig) -> list[str]:
    """'key: old -> new' for every leaf key whose value differs."""
    lines = []
    for option in iter_options():
        before, after = get_key(old, option.key), get_key(new, option.key)
        if before != after:
            lines.append(f"{option.key}: {_show(before)} -> {_show(after)}")
    return lines


def _show(value: Any) -> str:
    return str(plain(value)) if not isinstance(value, Schedule) else str(value)
