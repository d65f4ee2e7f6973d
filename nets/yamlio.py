"""YAML reading that remembers line numbers, so errors can point at the offending line.

:func:`load_yaml` returns plain Python data built from :class:`LineDict` and
:class:`LineList`, which behave like ``dict`` and ``list`` but know the 1-based line of
each key or item. Every YAML file of the project (nets, configs, scenarios,
morphologies) is read through here.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from nets.errors import InputError
from nets.errors import suggest as suggest  # re-exported: the hint helper lives in errors
from nets.files import read_text


class LineDict(dict):
    """A dict that knows the line of each key (``lines[key]``) and of itself (``line``)."""

    line: int | None = None

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.lines: dict[Any, int] = {}

    def line_of(self, key: Any) -> int | None:
        return self.lines.get(key, self.line)


class LineList(list):
    """A list that knows the line of each item (``lines[i]``) and of itself (``line``)."""

    line: int | None = None

    def __init__(self, *args: Any) -> None:
        super().__init__(*args)
        self.lines: list[int] = []

    def line_of(self, index: int) -> int | None:
        return self.lines[index] if 0 <= index < len(self.lines) else self.line


class _LineLoader(yaml.SafeLoader):
    """SafeLoader that builds LineDict/LineList with 1-based line numbers, and refuses
    aliases: a few lines of aliases to aliases expand to gigabytes (a "billion laughs"),
    and no net, config or scenario needs them."""

    def compose_node(self, parent, index):  # noqa: ANN001 - PyYAML's signature
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise InputError(
                f"YAML alias *{event.anchor} not allowed here; write the value out",
                line=event.start_mark.line + 1,
            )
        return super().compose_node(parent, index)


def _construct_mapping(loader: _LineLoader, node: yaml.MappingNode) -> LineDict:
    loader.flatten_mapping(node)
    result = LineDict()
    result.line = node.start_mark.line + 1
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if key in result:
            raise InputError(f"duplicate key {key!r}", line=key_node.start_mark.line + 1)
        result[key] = loader.construct_object(value_node, deep=True)
        result.lines[key] = key_node.start_mark.line + 1
    return result


def _construct_sequence(loader: _LineLoader, node: yaml.SequenceNode) -> LineList:
    result = LineList(loader.construct_object(child, deep=True) for child in node.value)
    result.line = node.start_mark.line + 1
    result.lines = [child.start_mark.line + 1 for child in node.value]
    return result


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)
_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_sequence)


def parse_yaml(text: str, source: str | Path = "<string>") -> Any:
    """Parse YAML text; syntax errors become an InputError naming source and line."""
    try:
        return yaml.load(text, Loader=_LineLoader)  # noqa: S506 - SafeLoader subclass
    except InputError as err:
        raise err.located(file=source) from None
    except yaml.MarkedYAMLError as err:
        mark = err.problem_mark or err.context_mark
        line = mark.line + 1 if mark is not None else None
        problem = err.problem or err.context or "invalid YAML"
        raise InputError(f"YAML syntax error: {problem}", file=source, line=line) from None
    except yaml.YAMLError as err:
        raise InputError(f"YAML error: {err}", file=source) from None


def load_yaml(path: str | Path, what: str = "file") -> Any:
    """Read and parse a YAML file; a missing or unreadable file is an InputError."""
    return parse_yaml(read_text(path, what), path)


def line_of(container: Any, key: Any) -> int | None:
    """Line of ``key`` inside a LineDict/LineList, or None for plain containers."""
    finder = getattr(container, "line_of", None)
    return finder(key) if finder is not None else None


def dump_yaml(data: Any) -> str:
    """Dump plain data as block-style YAML, keys in insertion order."""
    return yaml.safe_dump(data, sort_keys=False, default_flow_style=False, allow_unicode=True)
