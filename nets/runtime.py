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

Weights live in one dense matrix with an n x (n + 1) block per delay (the extra column
carries the biases); ``step`` does one matrix-vector product over the delayed outputs,
read in place from a doubled ring buffer when most delays up to the longest occur, or
gathered when few do, with no Python loop over synapses or delays.
"""

from __future__ import annotations

import numpy as np

from nets.errors import InputError
from nets.model import Net
from nets.transfer import TRANSFER_FUNCTIONS


def _as_slice(index: np.ndarray) -> slice | np.ndarray:
    """A contiguous index array as a slice (cheaper to assign through), else unchanged."""
    if index.size == 0:
        return slice(0, 0)
    if np.array_equal(index, np.arange(index[0], index[0] + index.size)):
        return slice(int(index[0]), int(index[0]) + index.size)
    return index


class CompiledNet:
    """Stateful runtime of one net, with stimulation (clamp) and lesion (silence) hooks."""

    def __init__(self, net: Net) -> None:
        self.net = net
        n = len(net.neurons)
        width = n + 1  # a history row: the n outputs and a constant 1 that carries the biases
        index = {neuron.id: i for i, neuron in enumerate(net.neurons)}
        self.input_index = np.array([index[x.id] for x in net.inputs], dtype=np.intp)
        self.output_index = np.array([index[x.id] for x in net.outputs], dtype=np.intp)
        self._inputs_at = _as_slice(self.input_index)
        self._outputs_at = _as_slice(self.output_index)
        self.bias = np.array([neuron.bias for neuron in net.neurons], dtype=float)
        self.bias[self.input_index] = 0.0

        delays = sorted({s.delay for s in net.synapses}) or [0]
        self.delays = np.array(delays, dtype=np.intp)
        longest = int(self.delays.max())
        # at least two rows, so the new outputs never overwrite the ones being read
        self.history_length = length = max(2, longest + 1)
        self._delay_free = delays == [0]
        # Two layouts for delays. Dense (most delays 0..D present): the history is kept
        # twice over, so the rows of o(t-D) .. o(t) always stand side by side and the
        # product reads them in place; blocks run from delay D down to 0. Sparse (few
        # delays spread wide, like the AMOS delay lines): only the rows of the delays
        # present are gathered; blocks in delay order.
        self._dense_delays = not self._delay_free and 2 * len(delays) >= longest + 1
        if self._dense_delays:
            self._delay_slot = {d: longest - d for d in range(longest + 1)}
        else:
            self._delay_slot = {d: k for k, d in enumerate(delays)}
        blocks = len(set(self._delay_slot.values()))
        self._base_weights = np.zeros((n, blocks * width))
        for syn in net.synapses:
            column = self._delay_slot[syn.delay] * width + index[syn.source]
            self._base_weights[index[syn.target], column] = syn.weight
        self._base_weights[:, self._delay_slot[delays[0]] * width + n] = self.bias
        self.weights = self._base_weights.copy()
        self._n = n
        self._width = width
        rows = (np.arange(length)[:, None] - self.delays[None, :]) % length
        self._delayed_rows = [rows[i] for i in range(length)]  # rows of o(t-d0), o(t-d1), ...
        self._next = [(i + 1) % length for i in range(length)]

        groups: dict[str, list[int]] = {}
        for i, neuron in enumerate(net.neurons):
            if neuron.role != "input":
                groups.setdefault(neuron.transfer, []).append(i)
        self._all_tanh = set(groups) <= {"tanh"}
        self._groups = [
            (TRANSFER_FUNCTIONS[name], _as_slice(np.array(idx, dtype=np.intp)))
            for name, idx in groups.items()
        ]

        self._clamped: dict[int, float] = {}
        self._silenced_neurons: set[int] = set()
        self._override_index = np.zeros(0, dtype=np.intp)
        self._override_value = np.zeros(0)

        self._activation = np.zeros(n)
        self._scratch = np.zeros(n)
        self.history = np.zeros((2 * length if self._dense_delays else length, width))
        self.history[:, n] = 1.0
        # views made once: slicing a row costs as much as the arithmetic done on it
        self._row = [self.history[i] for i in range(length)]
        self._head = [self.history[i, :n] for i in range(length)]
        if self._dense_delays:
            flat = self.history.reshape(-1)
            self._mirror = [self.history[i + length] for i in range(length)]
            # rows now+1 .. now+L of the doubled buffer hold o(t-D) .. o(t), in order
            self._window = [flat[(i + 1) * width : (i + length + 1) * width] for i in range(length)]
        self._now = 0
        self.steps_taken = 0

    # ---- state ---------------------------------------------------------------------
    def reset(self, outputs: np.ndarray | None = None) -> None:
        """Forget all state: outputs (and their history) zero, or set to ``outputs``."""
        self.history[:, : self._n] = 0.0 if outputs is None else np.asarray(outputs, dtype=float)
        self._activation[:] = 0.0
        self._now = 0
        self.steps_taken = 0
        self._apply_overrides(self._head[0])

    @property
    def outputs(self) -> np.ndarray:
        """Every neuron's current output o(t), in ``net.neurons`` order (a copy).

        Input neurons show the sensor values of the last step: ``step`` writes them into
        the history row of their own time only, which keeps the update lean."""
        row = self._head[self._now].copy()
        if self.steps_taken:
            previous = self._head[(self._now - 1) % self.history_length]
            row[self._inputs_at] = previous[self._inputs_at]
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
        """Advance one time step with sensor values ``inputs``; return the motor outputs."""
        now = self._now
        current = self._head[now]
        current[self._inputs_at] = inputs
        overrides = self._override_index.size
        if overrides:
            current[self._override_index] = self._override_value
        activation = self._activation
        if self._delay_free:
            np.dot(self.weights, self._row[now], out=activation)
        elif self._dense_delays:
            self._mirror[now][:] = self._row[now]
            np.dot(self.weights, self._window[now], out=activation)
        else:
            delayed = self.history.take(self._delayed_rows[now], axis=0).ravel()
            np.dot(self.weights, delayed, out=activation)

        nxt = self._next[now]
        new = self._head[nxt]
        if self._all_tanh:
            np.tanh(activation, out=new)
        else:
            for function, at in self._groups:
                new[at] = function(activation[at], self._scratch[at])
        if overrides:
            new[self._override_index] = self._override_value
        self._now = nxt
        self.steps_taken += 1
        return new[self._outputs_at].copy()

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
        slots = list(self._delay_slot.values()) if delay is None else [self._slot_of(delay)]
        found = False
        for k in slots:
            column = k * self._width + s
            if self._base_weights[t, column] != 0.0:
                found = True
            self.weights[t, column] = 0.0 if silenced else self._base_weights[t, column]
        if not found:
            with_delay = "" if delay is None else f" with delay {delay}"
            raise InputError(f"no synapse {source} -> {target}{with_delay}")

    def restore(self) -> None:
        """Undo every clamp and lesion (the state of the neurons is kept)."""
        self.weights[:] = self._base_weights
        self._clamped.clear()
        self._silenced_neurons.clear()
        self._rebuild_overrides()

    def _slot_of(self, delay: int) -> int:
        if delay not in self._delay_slot:
            raise InputError(f"no synapse with delay {delay}")
        return self._delay_slot[delay]

    def _neuron_index(self, ref: int | str) -> int:
        return self.net.index_of(ref)

    def _rebuild_overrides(self) -> None:
        values = dict(self._clamped)
        values.update({i: 0.0 for i in self._silenced_neurons})
        self._override_index = np.array(sorted(values), dtype=np.intp)
        self._override_value = np.array([values[i] for i in sorted(values)], dtype=float)

    def _apply_overrides(self, row: np.ndarray) -> None:
        if self._override_index.size:
            row[self._override_index] = self._override_value


def compile_net(net: Net) -> CompiledNet:
    """Build the fast runtime for ``net`` (the net itself is left unchanged)."""
    return CompiledNet(net)
