"""The net update written out one synapse at a time: the definition of the dynamics.

:class:`ReferenceNet` steps a :class:`~nets.model.Net` with plain Python floats, a dict
per time step and :mod:`math`, in the order the compiled runtime (:mod:`nets.runtime`,
:mod:`nets.kernel`) does it. It is slow and meant to be read; the kernel tests hold the
compiled runtime to it bit for bit over random nets. One call ``step(x)``, with the sensor
vector ``x`` measured at time t:

1. the input neurons' outputs o(t) become ``x`` (one value per input, in id order, or one
   value for all); clamped and silenced neurons override o(t);
2. every other neuron's activation is its bias plus, synapse by synapse in the net's
   order, weight times the source's output ``delay`` steps back:
   ``a_i(t+1) = b_i + sum_j w_ij o_j(t - d_ij)``, all read from o(t) and older, so the
   update is synchronous (before the first step every past output is the reset value);
3. its output is its transfer function of that: ``o_i(t+1) = f_i(a_i(t+1))``;
4. clamped neurons take their value and silenced neurons 0 (a silenced synapse weighs 0);
5. the output neurons' o(t+1), in id order, are returned: the motor vector.

Input neurons have no bias, transfer function or incoming synapses; their output only
ever is the sensor value (or their clamp).
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable, Sequence

import numpy as np

from nets.errors import InputError
from nets.model import Net


def _sigmoid(a: float) -> float:
    """1 / (1 + e^-a), with the C library's e^-a = inf where Python's math overflows."""
    try:
        decay = math.exp(-a)
    except OverflowError:
        decay = math.inf
    return 1.0 / (1.0 + decay)


SCALAR_TRANSFER: dict[str, Callable[[float], float]] = {
    "tanh": math.tanh,
    "linear": lambda a: a,
    "step": lambda a: 1.0 if a > 0.0 else 0.0,
    "clip": lambda a: 1.0 if a > 1.0 else (-1.0 if a < -1.0 else a),
    "relu": lambda a: a if a > 0.0 or a != a else 0.0,  # NaN stays NaN, as numpy's maximum
    "sigmoid": _sigmoid,
}
"""o = f(a) for one neuron, each transfer function of :data:`nets.transfer.TRANSFER_FUNCTIONS`."""


class ReferenceNet:
    """A net stepped by the plain per-synapse rule, with the runtime's clamps and lesions."""

    def __init__(self, net: Net) -> None:
        self.net = net
        self.incoming = {n.id: [s for s in net.synapses if s.target == n.id] for n in net.neurons}
        """Each neuron's synapses, in the net's order (the order their terms are summed)."""
        self.depth = 1 + max((s.delay for s in net.synapses), default=0)
        """Time steps kept: o(t) back to o(t - longest delay)."""
        self.clamped: dict[int, float] = {}
        self.silenced_neurons: set[int] = set()
        self.silenced_synapses: set[tuple[int, int, int]] = set()
        self.reset()

    def reset(self, outputs: Sequence[float] | None = None) -> None:
        """Forget all state: every past output 0, or ``outputs`` (in ``net.neurons`` order)."""
        values = [0.0] * len(self.net.neurons) if outputs is None else list(outputs)
        start = {n.id: float(v) for n, v in zip(self.net.neurons, values, strict=True)}
        self.history: deque[dict[int, float]] = deque(
            (dict(start) for _ in range(self.depth)), maxlen=self.depth
        )
        """Outputs by neuron id, one dict per time step: history[-1 - d] is o(t - d)."""
        self.history[-1].update(self.overrides())
        self.last_activation = dict.fromkeys(self.net.ids, 0.0)
        self.steps_taken = 0

    def step(self, inputs: Sequence[float] | float = ()) -> np.ndarray:
        """Advance one time step with the sensor values ``inputs``; return the motor outputs."""
        sensors = self.sensor_values(inputs)
        now = self.history[-1]
        for neuron, value in zip(self.net.inputs, sensors, strict=True):
            now[neuron.id] = value
        now.update(self.overrides())

        following = dict(now)  # input neurons keep theirs until the next sensor values
        for neuron in self.net.neurons:
            if neuron.role == "input":
                continue
            a = neuron.bias
            for s in self.incoming[neuron.id]:
                weight = 0.0 if s.key in self.silenced_synapses else s.weight
                a += weight * self.history[-1 - s.delay][s.source]
            self.last_activation[neuron.id] = a
            following[neuron.id] = SCALAR_TRANSFER[neuron.transfer](a)
        following.update(self.overrides())

        self.history.append(following)  # the oldest step falls out of the deque
        self.steps_taken += 1
        return np.array([following[n.id] for n in self.net.outputs])

    def sensor_values(self, inputs: Sequence[float] | float) -> list[float]:
        """One float per input neuron: ``inputs`` as given, or its single value repeated."""
        values = [float(v) for v in np.ravel(inputs)]
        n_inputs = len(self.net.inputs)
        if len(values) == 1:
            values *= n_inputs
        if len(values) != n_inputs:
            raise ValueError(f"{len(values)} sensor values for {n_inputs} input neurons")
        return values

    def overrides(self) -> dict[int, float]:
        """Neuron id -> the output it is held at: clamps, and 0 for silenced neurons."""
        return {**self.clamped, **dict.fromkeys(self.silenced_neurons, 0.0)}

    @property
    def outputs(self) -> np.ndarray:
        """Every neuron's current output o(t), in ``net.neurons`` order."""
        return np.array([self.history[-1][i] for i in self.net.ids])

    @property
    def activations(self) -> np.ndarray:
        """Every neuron's last activation a(t), in ``net.neurons`` order (inputs: 0)."""
        return np.array([self.last_activation[i] for i in self.net.ids])

    def output_of(self, ref: int | str) -> float:
        """Current output of one neuron, by id or label."""
        return float(self.outputs[self.net.index_of(ref)])

    def clamp(self, ref: int | str, value: float | None) -> None:
        """Hold a neuron's output at ``value`` (stimulation); ``None`` releases it."""
        neuron_id = self.net.neurons[self.net.index_of(ref)].id
        if value is None:
            self.clamped.pop(neuron_id, None)
        else:
            self.clamped[neuron_id] = float(value)

    def silence_neuron(self, ref: int | str, silenced: bool = True) -> None:
        """Lesion a neuron: its output is 0 (so it influences nobody), until un-silenced."""
        neuron_id = self.net.neurons[self.net.index_of(ref)].id
        if silenced:
            self.silenced_neurons.add(neuron_id)
        else:
            self.silenced_neurons.discard(neuron_id)

    def silence_synapse(
        self, source: int | str, target: int | str, delay: int | None = None, silenced: bool = True
    ) -> None:
        """Lesion a synapse (all delays if ``delay`` is None): it weighs 0 until restored."""
        s, t = (self.net.neurons[self.net.index_of(ref)].id for ref in (source, target))
        keys = {x.key for x in self.incoming[t] if x.source == s and delay in (None, x.delay)}
        if not keys:
            raise InputError(f"no synapse {source} -> {target}")
        if silenced:
            self.silenced_synapses |= keys
        else:
            self.silenced_synapses -= keys

    def restore(self) -> None:
        """Undo every clamp and lesion (the state of the neurons is kept)."""
        self.clamped.clear()
        self.silenced_neurons.clear()
        self.silenced_synapses.clear()
