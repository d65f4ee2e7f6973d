"""A net on the bench: no body, inputs held at chosen values, other neurons clamped.

Hysteresis sweeps and dynamics runs both drive a compiled net this way. A *setting* maps
a neuron (id or label) to a value: an input neuron gets it as its sensor value at every
step; any other neuron has its output clamped to it (stimulation).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from nets.assignments import parse_assignments
from nets.errors import InputError
from nets.model import Net
from nets.runtime import CompiledNet, compile_net

NeuronRef = int | str
Settings = Mapping[NeuronRef, float]


class Bench:
    """A compiled net whose sensor vector and clamps come from settings."""

    def __init__(self, net: Net, settings: Settings | None = None) -> None:
        self.net = net
        self.controller: CompiledNet = compile_net(net)
        self._sensor_slot = {n.id: i for i, n in enumerate(net.inputs)}
        self.sensors = np.zeros(len(net.inputs))
        for ref, value in (settings or {}).items():
            self.hold(ref, value)

    def hold(self, ref: NeuronRef, value: float) -> None:
        """Hold ``ref`` at ``value``: the sensor value of an input, else a clamp."""
        neuron = self.net.neuron(ref)
        if not np.isfinite(value):
            raise InputError(f"value of neuron {ref!r} must be a finite number, got {value!r}")
        if neuron.id in self._sensor_slot:
            self.sensors[self._sensor_slot[neuron.id]] = float(value)
        else:
            self.controller.clamp(neuron.id, float(value))

    def run(self, steps: int) -> None:
        """Advance ``steps`` updates with the current settings."""
        for _ in range(steps):
            self.controller.step(self.sensors)

    def record(self, steps: int) -> np.ndarray:
        """Advance ``steps`` updates; return every neuron's output after each (steps x n)."""
        trace = np.empty((steps, len(self.net.neurons)))
        for t in range(steps):
            self.controller.step(self.sensors)
            trace[t] = self.controller.outputs
        return trace

    def index(self, ref: NeuronRef) -> int:
        """Column of neuron ``ref`` in :attr:`outputs` and in recorded traces."""
        return self.net.index_of(ref)

    @property
    def outputs(self) -> np.ndarray:
        """Every neuron's output now, in ``net.neurons`` order."""
        return self.controller.outputs


def neuron_name(net: Net, ref: NeuronRef) -> str:
    """The label of a neuron if it has one, else its id, as text."""
    neuron = net.neuron(ref)
    return neuron.label or str(neuron.id)


def parse_settings(pairs: list[str] | None, option: str = "--set") -> dict[str, float]:
    """``ID_OR_LABEL=VALUE`` strings from the CLI as settings (refs kept as text)."""
    return parse_assignments(pairs, option, numbers=True, form="ID_OR_LABEL=VALUE")
