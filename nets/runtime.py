"""The compiled controller: a fast, stateful runtime for a :class:`~nets.model.Net`.

Update order (ENS3 semantics, synchronous): one call ``step(x)`` with the sensor vector
``x`` measured at time t

1. sets the outputs of the input neurons to ``x`` (their o(t)),
2. computes every activation at once, ``a_i(t+1) = b_i + sum_j w_ij o_j(t - d_ij)``,
   reading outputs from a ring buffer that keeps the last ``max delay + 1`` steps,
3. applies each neuron's transfer function, ``o_i(t+1) = f_i(a_i(t+1))``,
4. overrides clamped neurons (stimulation) and silenced neurons (lesion, output 0),
5. returns the output neurons' o(t+1), in id order: the motor vector.

So a value put on an input at time t (call c) first shows in a neuron k synapses
downstream at time t + k (the return of call c + k - 1): a chain of k synapses delays a
signal by k steps, and a synapse with delay d adds d more. Neuron state persists between
calls until :meth:`CompiledNet.reset`.

The state lives in two flat buffers (:mod:`nets.layout`) and ``step`` is one call of a
numba kernel (:mod:`nets.kernel`) that walks the synapses in the net's order; a delay
costs nothing extra, it only moves where a synapse reads in the history. The update's
definition in plain Python, one synapse at a time, is :mod:`nets.reference`; the kernel
tests hold the two equal bit for bit.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from nets.errors import InputError
from nets.layout import (
    ACTIVATION,
    BIAS,
    HISTORY,
    INPUTS,
    LENGTH,
    N_INPUTS,
    N_OVERRIDES,
    NOW,
    OUTPUTS,
    OVERRIDE_AT,
    OVERRIDE_VALUE,
    STEPS,
    WEIGHTS,
    pack,
)
from nets.model import Net


class CompiledNet:
    """Stateful runtime of one net, with stimulation (clamp) and lesion (silence) hooks."""

    def __init__(self, net: Net) -> None:
        from nets.kernel import step_net  # numba loads on the first compiled net only

        self.net = net
        n = len(net.neurons)
        layout = pack(net)
        self._layout = layout
        self._floats, self._ints = layout.floats, layout.ints
        self.buffers = (layout.floats, layout.ints)
        """The packed state :func:`nets.kernel.step_net` reads and writes, for compiled
        callers that step the net themselves (``sim.control``); keep the arrays, they are
        the net's state."""
        self.input_index = layout.ints_of(INPUTS, len(net.inputs)).astype(np.intp)
        self.output_index = layout.ints_of(OUTPUTS, len(net.outputs)).astype(np.intp)
        self.bias = layout.floats_of(BIAS, n).copy()
        self.delays = np.array(sorted({s.delay for s in net.synapses}) or [0], dtype=np.intp)
        self.history_length = int(layout.ints[LENGTH])
        length = self.history_length
        # the ring, kept twice over (rows r and r + length are the same time step); the
        # last column of a row is a constant 0 that the kernel's padding reads
        rows = layout.floats_of(HISTORY, 2 * length * (n + 1)).reshape(2 * length, n + 1)
        self._history = rows[:, :n]
        self._weights = layout.floats_of(WEIGHTS, layout.entries)
        self._base_weights = self._weights.copy()
        self._activation = layout.floats_of(ACTIVATION, n)
        self._override_at = layout.ints_of(OVERRIDE_AT, n)
        self._override_value = layout.floats_of(OVERRIDE_VALUE, n)
        self._clamped: dict[int, float] = {}
        self._silenced_neurons: set[int] = set()
        self.step = _stepper(step_net, self._floats, self._ints, len(net.outputs))

    def __reduce__(self) -> tuple:
        """Pickle as the net plus the state buffers (the step closure is rebuilt)."""
        state = (self._floats, self._ints, self._clamped, self._silenced_neurons)
        return (_unpickle, (self.net, *state))

    # ---- state ---------------------------------------------------------------------
    @property
    def steps_taken(self) -> int:
        """Number of ``step`` calls since construction or the last reset."""
        return int(self._ints[STEPS])

    def reset(self, outputs: np.ndarray | None = None) -> None:
        """Forget all state: outputs (and their history) zero, or set to ``outputs``."""
        self._history[:] = 0.0 if outputs is None else np.asarray(outputs, dtype=float)
        self._activation[:] = 0.0
        self._ints[NOW] = 0
        self._ints[STEPS] = 0
        count = int(self._ints[N_OVERRIDES])
        self._history[0, self._override_at[:count]] = self._override_value[:count]

    @property
    def outputs(self) -> np.ndarray:
        """Every neuron's current output o(t), in ``net.neurons`` order (a copy).

        Input neurons show the sensor values of the last step: ``step`` writes them into
        the history row of their own time only, which keeps the update lean."""
        now = int(self._ints[NOW])
        row = self._history[now].copy()
        if self.steps_taken:
            previous = self._history[(now - 1) % self.history_length]
            row[self.input_index] = previous[self.input_index]
        return row

    @property
    def activations(self) -> np.ndarray:
        """Every neuron's last activation a(t), in ``net.neurons`` order (a copy)."""
        return self._activation.copy()

    def output_of(self, ref: int | str) -> float:
        """Current output of one neuron, by id or label."""
        return float(self.outputs[self.net.index_of(ref)])

    # ---- the update ----------------------------------------------------------------
    def step(self, inputs: np.ndarray | list[float] | tuple[float, ...] = ()) -> np.ndarray:
        """Advance one time step with sensor values ``inputs``; return the motor outputs.

        Each instance shadows this method with the same function bound as a closure over
        its buffers (:func:`_stepper`), which saves the attribute look-ups of a method."""
        return self.__dict__["step"](inputs)

    # ---- stimulation and lesion -----------------------------------------------------
    def clamp(self, ref: int | str, value: float | None) -> None:
        """Hold a neuron's output at ``value`` (stimulation); ``None`` releases it."""
        i = self._neuron_index(ref)
        if value is None:
            self._clamped.pop(i, None)
        else:
            self._clamped[i] = float(value)
        self._rebuild_overrides()

    def silence_neuron(self, ref: int | str, silenced: bool = True) -> None:
        """Lesion a neuron: its output is 0 and it influences nobody, until un-silenced."""
        i = self._neuron_index(ref)
        if silenced:
            self._silenced_neurons.add(i)
        else:
            self._silenced_neurons.discard(i)
        self._rebuild_overrides()

    def silence_synapse(
        self, source: int | str, target: int | str, delay: int | None = None, silenced: bool = True
    ) -> None:
        """Lesion a synapse (all delays if ``delay`` is None); ``silenced=False`` restores it."""
        s, t = self._neuron_index(source), self._neuron_index(target)
        if delay is not None and delay not in self.delays:
            raise InputError(f"no synapse with delay {delay}")
        delays = self.delays if delay is None else [delay]
        found = [self._layout.synapse_at.get((s, t, int(d))) for d in delays]
        found = [k for k in found if k is not None]
        if not found:
            with_delay = "" if delay is None else f" with delay {delay}"
            raise InputError(f"no synapse {source} -> {target}{with_delay}")
        for k in found:
            self._weights[k] = 0.0 if silenced else self._base_weights[k]

    def restore(self) -> None:
        """Undo every clamp and lesion (the state of the neurons is kept)."""
        self._weights[:] = self._base_weights
        self._clamped.clear()
        self._silenced_neurons.clear()
        self._rebuild_overrides()

    def _neuron_index(self, ref: int | str) -> int:
        return self.net.index_of(ref)

    def _rebuild_overrides(self) -> None:
        values = dict(self._clamped)
        values.update(dict.fromkeys(self._silenced_neurons, 0.0))
        at = sorted(values)
        self._override_at[: len(at)] = at
        self._override_value[: len(at)] = [values[i] for i in at]
        self._ints[N_OVERRIDES] = len(at)


def _stepper(
    kernel: Callable[..., int], floats: np.ndarray, ints: np.ndarray, n_outputs: int
) -> Callable[..., np.ndarray]:
    """``CompiledNet.step`` for one net's buffers: everything it needs is a local name."""
    empty, vector, float64 = np.empty, np.ndarray, np.dtype(np.float64)

    def step(inputs: np.ndarray | list[float] | tuple[float, ...] = ()) -> np.ndarray:
        out = empty(n_outputs)
        if type(inputs) is not vector or inputs.dtype is not float64:
            inputs = np.array(inputs, dtype=float).reshape(-1)  # lists, tuples, other dtypes
        try:
            status = kernel(inputs, floats, ints, out)
        except TypeError:  # a read-only array, or not one-dimensional (slow but rare)
            status = kernel(np.array(inputs, dtype=float).reshape(-1), floats, ints, out)
        if status:
            n_inputs = int(ints[N_INPUTS])
            raise ValueError(f"{np.size(inputs)} sensor values for {n_inputs} input neurons")
        return out

    step.__doc__ = CompiledNet.step.__doc__
    return step


def _unpickle(
    net: Net, floats: np.ndarray, ints: np.ndarray, clamped: dict, silenced: set
) -> CompiledNet:
    """A compiled net with the given state: the inverse of ``CompiledNet.__reduce__``."""
    compiled = CompiledNet(net)
    compiled._floats[:] = floats
    compiled._ints[:] = ints
    compiled._clamped.update(clamped)
    compiled._silenced_neurons.update(silenced)
    return compiled


def compile_net(net: Net) -> CompiledNet:
    """Build the fast runtime for ``net`` (the net itself is left unchanged)."""
    return CompiledNet(net)
