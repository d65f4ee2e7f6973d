"""The net model: plain, picklable data describing a variable-topology recurrent net.

A :class:`Net` holds neurons and synapses and nothing else that runs; :func:`nets.compile`
turns it into a fast stateful controller. Nets are immutable: the edit functions in
:mod:`nets.edit` return new nets, so a parent is never changed by its offspring.

Canonical order: neurons sorted by id, synapses by (target, source, delay). Two nets
with the same content are therefore equal whatever order they were built in.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

from nets.errors import InputError, suggest
from nets.transfer import TRANSFER_FUNCTIONS

ROLES = ("input", "output", "hidden")
"""Input neurons carry sensor values, output neurons drive motors, hidden neurons are free."""


@dataclass(frozen=True, slots=True)
class Neuron:
    """One neuron. Input neurons ignore bias and transfer: their output is the sensor value."""

    id: int
    role: str = "hidden"
    label: str = ""
    bias: float = 0.0
    transfer: str = "tanh"
    protected: bool = False
    """Protected neurons are never changed or deleted by evolution."""


@dataclass(frozen=True, slots=True)
class Synapse:
    """A weighted connection; ``delay`` extra steps mean it reads o_source(t - delay)."""

    source: int
    target: int
    weight: float
    delay: int = 0
    protected: bool = False
    """Protected synapses are never changed or deleted by evolution."""

    @property
    def key(self) -> tuple[int, int, int]:
        """(source, target, delay): at most one synapse per key in a net."""
        return (self.source, self.target, self.delay)


def neuron_problems(neurons: Iterable[Neuron]) -> list[tuple[int, str]]:
    """(index, message) for every invalid neuron or duplicate id."""
    problems: list[tuple[int, str]] = []
    seen: set[int] = set()
    for index, neuron in enumerate(neurons):
        if isinstance(neuron.id, bool) or not isinstance(neuron.id, int):
            problems.append((index, f"neuron id must be an integer, got {neuron.id!r}"))
            continue
        if neuron.id in seen:
            problems.append((index, f"duplicate neuron id {neuron.id}"))
        seen.add(neuron.id)
        if neuron.role not in ROLES:
            problems.append((index, f"role must be one of {', '.join(ROLES)}, got {neuron.role!r}"))
        if neuron.transfer not in TRANSFER_FUNCTIONS:
            names = ", ".join(TRANSFER_FUNCTIONS)
            problems.append((index, f"transfer must be one of {names}, got {neuron.transfer!r}"))
        if not _is_finite_number(neuron.bias):
            problems.append((index, f"bias must be a finite number, got {neuron.bias!r}"))
        if not isinstance(neuron.label, str):
            problems.append((index, f"label must be a string, got {neuron.label!r}"))
        elif _looks_like_int(neuron.label):
            problems.append((index, f"label {neuron.label!r} looks like an id; use a name"))
    return problems


def synapse_problems(
    synapses: Iterable[Synapse], neurons_by_id: Mapping[int, Neuron]
) -> list[tuple[int, str]]:
    """(index, message) for every invalid synapse, given the net's neurons."""
    problems: list[tuple[int, str]] = []
    seen: set[tuple[int, int, int]] = set()
    for index, synapse in enumerate(synapses):
        for end in ("source", "target"):
            neuron_id = getattr(synapse, end)
            if neuron_id not in neurons_by_id:
                problems.append((index, f"{end} neuron {neuron_id!r} does not exist"))
        target = neurons_by_id.get(synapse.target)
        if target is not None and target.role == "input":
            problems.append(
                (index, f"synapse into input neuron {synapse.target}: inputs receive no synapses")
            )
        if not _is_finite_number(synapse.weight):
            problems.append((index, f"weight must be a finite number, got {synapse.weight!r}"))
        if (
            isinstance(synapse.delay, bool)
            or not isinstance(synapse.delay, int)
            or synapse.delay < 0
        ):
            problems.append((index, f"delay must be an integer >= 0, got {synapse.delay!r}"))
        if synapse.key in seen:
            ends = f"{synapse.source} -> {synapse.target}"
            problems.append((index, f"duplicate synapse {ends} (delay {synapse.delay})"))
        seen.add(synapse.key)
    return problems


@dataclass(frozen=True)
class Net:
    """Neurons and synapses, validated on construction and kept in canonical order."""

    neurons: tuple[Neuron, ...] = ()
    synapses: tuple[Synapse, ...] = ()
    name: str = ""
    description: str = ""
    meta: Mapping[str, Any] = field(default_factory=dict)
    """Free-form provenance (seed parameters, world, run and generation); kept in YAML."""

    def __post_init__(self) -> None:
        neurons = tuple(sorted(self.neurons, key=lambda n: n.id if isinstance(n.id, int) else 0))
        problems = [message for _, message in neuron_problems(neurons)]
        by_id = {n.id: n for n in neurons}
        problems += [message for _, message in synapse_problems(self.synapses, by_id)]
        if problems:
            raise InputError("invalid net: " + "; ".join(problems))
        synapses = tuple(sorted(self.synapses, key=lambda s: (s.target, s.source, s.delay)))
        object.__setattr__(self, "neurons", neurons)
        object.__setattr__(self, "synapses", synapses)
        object.__setattr__(self, "meta", dict(self.meta))

    # ---- lookups -------------------------------------------------------------------
    @property
    def ids(self) -> tuple[int, ...]:
        return tuple(n.id for n in self.neurons)

    def neuron(self, ref: int | str) -> Neuron:
        """The neuron with this id or (unique) label; InputError if none or ambiguous."""
        return self.neurons[self.index_of(ref)]

    def index_of(self, ref: int | str) -> int:
        """Position of a neuron (by id or unique label) in ``neurons``."""
        if isinstance(ref, str) and _looks_like_int(ref):
            ref = int(ref)
        if isinstance(ref, int) and not isinstance(ref, bool):
            for index, neuron in enumerate(self.neurons):
                if neuron.id == ref:
                    return index
            raise InputError(f"no neuron with id {ref}")
        matches = [i for i, n in enumerate(self.neurons) if n.label == ref]
        if not matches:
            labels = sorted({n.label for n in self.neurons if n.label})
            raise InputError(f"no neuron labelled {ref!r}{suggest(str(ref), labels)}")
        if len(matches) > 1:
            ids = ", ".join(str(self.neurons[i].id) for i in matches)
            raise InputError(f"label {ref!r} is ambiguous (neurons {ids}); use an id")
        return matches[0]

    def with_role(self, role: str) -> tuple[Neuron, ...]:
        return tuple(n for n in self.neurons if n.role == role)

    @property
    def inputs(self) -> tuple[Neuron, ...]:
        """Input neurons in id order: the order of the sensor vector."""
        return self.with_role("input")

    @property
    def outputs(self) -> tuple[Neuron, ...]:
        """Output neurons in id order: the order of the motor vector."""
        return self.with_role("output")

    @property
    def hidden(self) -> tuple[Neuron, ...]:
        return self.with_role("hidden")

    def synapse(self, source: int, target: int, delay: int = 0) -> Synapse | None:
        for s in self.synapses:
            if s.source == source and s.target == target and s.delay == delay:
                return s
        return None

    @property
    def size(self) -> tuple[int, int]:
        """(hidden neurons, synapses): the quantities ENS3's cost terms count."""
        return (len(self.hidden), len(self.synapses))

    def display_name(self, neuron_id: int) -> str:
        """Label if the neuron has one, else its id as text."""
        label = self.neurons[self.index_of(neuron_id)].label
        return label or str(neuron_id)


def _is_finite_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _looks_like_int(text: str) -> bool:
    try:
        int(text)
    except ValueError:
        return False
    return True
