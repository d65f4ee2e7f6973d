"""The table of config options, read off the dataclasses in :mod:`evo.config`.

One row per leaf key (``population.size``): its type, default, whether it may change
during a run, and the attribute docstring. ``ens3 evolve --describe-config`` prints this
table; a test checks the README's config reference against it.
"""

from __future__ import annotations

import ast
import inspect
import typing
from dataclasses import MISSING, dataclass, fields, is_dataclass
from functools import cache
from typing import Any

from evo import config as config_module
from evo.config import RunConfig


@dataclass(frozen=True)
class Option:
    """One config key."""

    key: str
    kind: str
    """Type as shown to users: int, number, bool, text, one of ..., list, mapping."""
    default: Any
    doc: str
    live: bool
    schedulable: bool
    minimum: float | None
    maximum: float | None
    choices: tuple[str, ...] | None
    annotation: Any


@cache
def attribute_docs(cls: type) -> dict[str, str]:
    """Attribute docstrings (the string literal right after each annotated field)."""
    tree = ast.parse(inspect.getsource(cls))
    body = tree.body[0].body  # type: ignore[attr-defined]
    docs: dict[str, str] = {}
    for node, following in zip(body, body[1:], strict=False):
        if (
            isinstance(node, ast.AnnAssign)
            and isinstance(node.target, ast.Name)
            and isinstance(following, ast.Expr)
            and isinstance(following.value, ast.Constant)
            and isinstance(following.value.value, str)
        ):
            docs[node.target.id] = " ".join(following.value.value.split())
    return docs


def hints(cls: type) -> dict[str, Any]:
    return typing.get_type_hints(cls, vars(config_module))


def kind_of(annotation: Any, choices: tuple[str, ...] | None) -> str:
    if choices:
        return "one of " + "/".join(choices)
    if annotation is bool:
        return "bool"
    if annotation is int:
        return "int"
    if annotation is float:
        return "number"
    if annotation is str:
        return "text"
    if annotation == int | None:
        return "int or null"
    origin = typing.get_origin(annotation)
    if origin is tuple:
        return "list"
    if origin is dict:
        return "mapping"
    return str(annotation)


def default_of(f: Any) -> Any:
    if f.default is not MISSING:
        return f.default
    if f.default_factory is not MISSING:
        return f.default_factory()
    return None


def iter_options(cls: type = RunConfig, prefix: str = "") -> list[Option]:
    """Leaf options of a config class, depth first, in field order."""
    rows: list[Option] = []
    docs = attribute_docs(cls)
    types = hints(cls)
    for f in fields(cls):
        annotation = types[f.name]
        key = prefix + f.name
        if is_dataclass(annotation):
            rows.extend(iter_options(annotation, key + "."))
            continue
        meta = f.metadata
        rows.append(
            Option(
                key=key,
                kind=kind_of(annotation, meta.get("choices")),
                default=default_of(f),
                doc=docs.get(f.name, ""),
                live=meta.get("live", True),
                schedulable=meta.get("schedulable", True)
                and (annotation in (int, float) or bool(meta.get("choices"))),
                minimum=meta.get("min"),
                maximum=meta.get("max"),
                choices=meta.get("choices"),
                annotation=annotation,
            )
        )
    return rows


def sections(cls: type = RunConfig) -> dict[str, type]:
    """Dotted key -> dataclass for every nested section ('' is the top level)."""
    found = {"": cls}
    types = hints(cls)
    for f in fields(cls):
        if is_dataclass(types[f.name]):
            for key, sub in sections(types[f.name]).items():
                found[f"{f.name}.{key}" if key else f.name] = sub
    return found


def show_default(value: Any) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, tuple):
        return "[" + ", ".join(str(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {v}" for k, v in value.items()) + "}"
    return str(value)


def describe_range(option: Option) -> str:
    if option.minimum is not None and option.maximum is not None:
        return f"{option.minimum:g} .. {option.maximum:g}"
    if option.minimum is not None:
        return f">= {option.minimum:g}"
    return ""


def reference_table() -> str:
    """The config reference as a Markdown table (what README's reference must contain)."""
    lines = [
        "| key | type | default | range | live | meaning |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for o in iter_options():
        kind = o.kind + (", schedule" if o.schedulable else "")
        live = "yes" if o.live else "no"
        doc = o.doc.replace("|", "\\|")
        default = show_default(o.default)
        lines.append(f"| `{o.key}` | {kind} | `{default}` | {describe_range(o)} | {live} | {doc} |")
    return "\n".join(lines) + "\n"
