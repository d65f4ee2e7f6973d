"""YAML net files: human-editable, versioned, lossless.

Layout (version 1)::

    ens3-net: 1
    name: oscillator
    description: two-neuron oscillator of the thesis (Fig. 12)
    neurons:
    - {id: 1, role: input, label: TC-angle}
    - {id: 8, role: hidden, bias: 0.0}
    synapses:
    - {from: 8, to: 8, weight: 1.4}
    - {from: TC-angle, to: 8, weight: -0.5, delay: 2}

One line per neuron and per synapse, so deleting a line deletes exactly that element.
Keys left out take their defaults (role hidden, bias 0, transfer tanh, delay 0,
protected false). ``from``/``to`` take an id or a unique label. Floats are written with
``repr`` precision, so save -> load gives an equal :class:`~nets.model.Net`.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import yaml

from nets.errors import InputError, problems_error
from nets.files import read_text, write_atomic
from nets.model import Net, Neuron, Synapse, neuron_problems, synapse_problems
from nets.yamlio import line_of, parse_yaml, suggest

FORMAT_KEY = "ens3-net"
FORMAT_VERSION = 1
TOP_KEYS = (FORMAT_KEY, "name", "description", "meta", "neurons", "synapses")
NEURON_KEYS = ("id", "role", "label", "bias", "transfer", "protected")
SYNAPSE_KEYS = ("from", "to", "weight", "delay", "protected")


# ---- writing ---------------------------------------------------------------------------
def net_to_dict(net: Net) -> dict[str, Any]:
    """Plain data for a net, omitting keys that hold their default value."""
    neurons = []
    for n in net.neurons:
        entry: dict[str, Any] = {"id": n.id, "role": n.role}
        if n.label:
            entry["label"] = n.label
        if n.role != "input":
            if n.bias != 0.0:
                entry["bias"] = float(n.bias)
            if n.transfer != "tanh":
                entry["transfer"] = n.transfer
        if n.protected:
            entry["protected"] = True
        neurons.append(entry)
    synapses = []
    for s in net.synapses:
        entry = {"from": s.source, "to": s.target, "weight": float(s.weight)}
        if s.delay:
            entry["delay"] = s.delay
        if s.protected:
            entry["protected"] = True
        synapses.append(entry)
    data: dict[str, Any] = {FORMAT_KEY: FORMAT_VERSION}
    if net.name:
        data["name"] = net.name
    if net.description:
        data["description"] = net.description
    if net.meta:
        data["meta"] = _plain(net.meta)
    data["neurons"] = neurons
    data["synapses"] = synapses
    return data


def dumps_net(net: Net) -> str:
    """The YAML text of a net: header block, then one flow-style line per element."""
    data = net_to_dict(net)
    header = {k: v for k, v in data.items() if k not in ("neurons", "synapses")}
    lines = [yaml.safe_dump(header, sort_keys=False, allow_unicode=True, width=100).rstrip()]
    for section in ("neurons", "synapses"):
        items = data[section]
        if not items:
            lines.append(f"{section}: []")
            continue
        lines.append(f"{section}:")
        for item in items:
            flow = yaml.safe_dump(item, default_flow_style=True, sort_keys=False, width=10**6)
            lines.append(f"- {flow.strip()}")
    return "\n".join(lines) + "\n"


def save_net(net: Net, path: str | Path) -> Path:
    """Write a net file atomically (temporary file, then rename)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, dumps_net(net))
    return path


# ---- reading ---------------------------------------------------------------------------
def check_net_text(
    text: str, source: str | Path = "<string>"
) -> tuple[Net | None, list[InputError]]:
    """Parse and validate net YAML; return the net (if valid) and every problem found."""
    data = parse_yaml(text, source)
    problems: list[InputError] = []

    def problem(message: str, line: int | None, key: str | None = None) -> None:
        problems.append(InputError(message, file=source, line=line, key=key))

    if not isinstance(data, dict):
        problem("expected a mapping with 'ens3-net', 'neurons' and 'synapses'", 1)
        return None, problems
    for key in data:
        if key not in TOP_KEYS:
            problem(
                f"unknown key{suggest(str(key), TOP_KEYS)}; expected one of {', '.join(TOP_KEYS)}",
                line_of(data, key),
                str(key),
            )
    version = data.get(FORMAT_KEY)
    if version is None:
        problem(f"missing '{FORMAT_KEY}: {FORMAT_VERSION}' (the format version)", 1)
    elif version != FORMAT_VERSION:
        problem(
            f"unsupported format version {version!r}; this ens3 reads version {FORMAT_VERSION}",
            line_of(data, FORMAT_KEY),
            FORMAT_KEY,
        )
    for key in ("name", "description"):
        if key in data and not isinstance(data[key], str):
            problem("expected a string", line_of(data, key), key)
    meta = data.get("meta", {}) or {}
    if not isinstance(meta, dict):
        problem("expected a mapping", line_of(data, "meta"), "meta")
        meta = {}

    neurons, neuron_lines = _read_neurons(data, problem)
    by_id = {n.id: n for n in neurons}
    labels: dict[str, list[int]] = {}
    for n in neurons:
        if n.label:
            labels.setdefault(n.label, []).append(n.id)
    for index, message in neuron_problems(neurons):
        problem(message, neuron_lines[index], f"neurons[{index}]")

    synapses, synapse_lines = _read_synapses(data, labels, problem)
    for index, message in synapse_problems(synapses, by_id):
        problem(message, synapse_lines[index], f"synapses[{index}]")

    if problems:
        return None, problems
    net = Net(
        neurons=tuple(neurons),
        synapses=tuple(synapses),
        name=data.get("name", "") or "",
        description=data.get("description", "") or "",
        meta=_plain(meta),
    )
    return net, []


_SECTIONS = {
    # list: (required, an example entry, the keys an entry may have)
    "neurons": (True, "{id: 1, role: input}", NEURON_KEYS),
    "synapses": (False, "{from: 1, to: 5, weight: 0.5}", SYNAPSE_KEYS),
}


def _entries(data: dict, section: str, problem) -> Iterator[tuple[dict, int | None, str]]:
    """The entries of the list ``section`` (``neurons``, ``synapses``) that are mappings
    with known keys, each with its line and key; a problem reported for every other one,
    and for a list that is no list (or missing, if required)."""
    required, example, allowed = _SECTIONS[section]
    raw = data.get(section)
    if raw is None:
        if required:
            problem(f"missing '{section}' list", 1, section)
        return
    if not isinstance(raw, list):
        problem(f"expected a list of {section}", line_of(data, section), section)
        return
    for index, item in enumerate(raw):
        line = line_of(raw, index)
        key = f"{section}[{index}]"
        if not isinstance(item, dict):
            problem(f"expected a mapping like {example}", line, key)
        elif _known_keys(item, allowed, line, key, problem):
            yield item, line, key


def _converted(item: dict, converters: dict, line, key, problem) -> tuple[dict[str, Any], bool]:
    """The item's values that ``converters`` (name -> function) read, and whether all of
    them were good (a problem reported for each bad one)."""
    values: dict[str, Any] = {}
    ok = True
    for name, convert in converters.items():
        if name in item:
            try:
                values[name] = convert(item[name])
            except ValueError as err:
                problem(f"{name}: {err}", line, key)
                ok = False
    return values, ok


def _read_neurons(data: dict, problem) -> tuple[list[Neuron], list[int | None]]:
    neurons: list[Neuron] = []
    lines: list[int | None] = []
    for item, line, key in _entries(data, "neurons", problem):
        if "id" not in item:
            problem("missing 'id'", line, key)
            continue
        if "role" not in item:
            problem("missing 'role' (input, output or hidden)", line, key)
            continue
        if isinstance(item["id"], bool) or not isinstance(item["id"], int):
            problem(f"id: expected an integer, got {item['id']!r}", line, key)
            continue
        bad = [
            k
            for k in ("role", "label", "transfer")
            if k in item and item[k] is not None and not isinstance(item[k], str)
        ]
        if bad:
            problem(f"{bad[0]}: expected text, got {item[bad[0]]!r}", line, key)
            continue
        values, ok = _converted(item, {"bias": _number, "protected": _flag}, line, key, problem)
        if not ok:
            continue
        label = item.get("label", "")
        neurons.append(
            Neuron(
                id=item["id"],
                role=item["role"],
                label="" if label is None else label,
                bias=values.get("bias", 0.0),
                transfer=item.get("transfer", "tanh"),
                protected=values.get("protected", False),
            )
        )
        lines.append(line)
    return neurons, lines


def _read_synapses(data: dict, labels: dict[str, list[int]], problem):
    synapses: list[Synapse] = []
    lines: list[int | None] = []
    for item, line, key in _entries(data, "synapses", problem):
        missing = [k for k in ("from", "to", "weight") if k not in item]
        if missing:
            problem(f"missing {', '.join(repr(k) for k in missing)}", line, key)
            continue
        ends = []
        for end in ("from", "to"):
            ref = item[end]
            if isinstance(ref, str):
                ids = labels.get(ref)
                if not ids:
                    problem(
                        f"{end}: no neuron labelled {ref!r}{suggest(ref, list(labels))}", line, key
                    )
                elif len(ids) > 1:
                    problem(
                        f"{end}: label {ref!r} is ambiguous (neurons "
                        f"{', '.join(map(str, ids))}); use an id",
                        line,
                        key,
                    )
                else:
                    ends.append(ids[0])
            elif isinstance(ref, int) and not isinstance(ref, bool):
                ends.append(ref)
            else:
                problem(f"{end}: expected a neuron id or label, got {ref!r}", line, key)
        converters = {"weight": _number, "delay": _delay, "protected": _flag}
        values, _ = _converted(item, converters, line, key, problem)
        if len(ends) == 2:
            # kept even when a value was bad, so structural checks still report its ends
            values.setdefault("weight", 0.0)
            synapses.append(Synapse(source=ends[0], target=ends[1], **values))
            lines.append(line)
    return synapses, lines


def _known_keys(item: dict, allowed: tuple[str, ...], line, key, problem) -> bool:
    unknown = [k for k in item if k not in allowed]
    for k in unknown:
        problem(
            f"unknown key {k!r}{suggest(str(k), allowed)}; expected one of {', '.join(allowed)}",
            line,
            key,
        )
    return not unknown


def _number(value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ValueError(f"expected a number, got {value!r}")
    if not math.isfinite(value):
        raise ValueError(f"expected a finite number, got {value!r}")
    return float(value)


MAX_DELAY = 1000
"""Extra steps a synapse may delay its signal: 100 s at the thesis robot's 10 Hz, far
beyond any trial's memory; every delayed synapse keeps a ring buffer this long."""


def _delay(value: Any) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or not 0 <= value <= MAX_DELAY:
        raise ValueError(f"expected an integer between 0 and {MAX_DELAY}, got {value!r}")
    return value


def _flag(value: Any) -> bool:
    if not isinstance(value, bool):
        raise ValueError(f"expected true or false, got {value!r}")
    return value


def loads_net(text: str, source: str | Path = "<string>") -> Net:
    """Parse net YAML; every problem found is reported in one InputError."""
    net, problems = check_net_text(text, source)
    if problems:
        raise problems_error(problems)
    assert net is not None
    return net


def load_net(path: str | Path) -> Net:
    """Read a net file; a missing file or any problem in it raises InputError."""
    return loads_net(read_text(path, "net file"), path)


def check_net_file(path: str | Path) -> list[InputError]:
    """Every problem in a net file (empty list when it is valid)."""
    try:
        return check_net_text(read_text(path, "net file"), path)[1]
    except InputError as err:
        return [err]


def _plain(value: Any) -> Any:
    """Convert LineDict/LineList/numpy scalars to plain YAML-safe data."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item") and callable(value.item):
        return value.item()
    return value
