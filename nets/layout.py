"""A net's runtime state packed into two flat buffers, the form the compiled kernel reads.

One float64 buffer (history, weights, biases, activations, override values) and one int64
buffer (a header of sizes and section offsets, then synapse sources, target groups,
transfer codes and neuron index lists). Two state arguments keep the kernel's call
overhead low; numpy views into the buffers give the runtime named access.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nets.model import Net

# header slots of the int buffer: state and sizes ...
NOW, STEPS, N_NEURONS, LENGTH, N_INPUTS, N_OUTPUTS, N_OVERRIDES, N_GROUPS = range(8)
# ... offsets of the int sections ...
GROUP_START, GROUP_TARGETS, SOURCES, TRANSFER, INPUTS, OUTPUTS, OVERRIDE_AT = range(8, 15)
# ... and offsets of the float sections
HISTORY, WEIGHTS, BIAS, ACTIVATION, OVERRIDE_VALUE = range(15, 20)
HEADER = 20

GROUP = 4
"""Targets summed side by side: four independent sums hide the latency of each addition."""

TRANSFER_CODES = {"tanh": 0, "linear": 1, "step": 2, "clip": 3, "relu": 4, "sigmoid": 5}
"""Kernel code of each transfer function in :data:`nets.transfer.TRANSFER_FUNCTIONS`."""
NO_TRANSFER = -1
"""Code of input neurons: their output is the sensor value, nothing is computed."""


@dataclass(frozen=True)
class Layout:
    """The two buffers of one net and where each synapse's weight sits in them."""

    floats: np.ndarray
    ints: np.ndarray
    synapse_at: dict[tuple[int, int, int], int]
    """(source index, target index, delay) -> position in the weight section."""
    entries: int
    """Size of the weight and source sections: the synapses plus padding."""

    def floats_of(self, section: int, size: int) -> np.ndarray:
        """A view of ``size`` floats starting at the offset stored in header ``section``."""
        start = int(self.ints[section])
        return self.floats[start : start + size]

    def ints_of(self, section: int, size: int) -> np.ndarray:
        """A view of ``size`` ints starting at the offset stored in header ``section``."""
        start = int(self.ints[section])
        return self.ints[start : start + size]


def pack(net: Net) -> Layout:
    """Lay out ``net`` for the kernel: outputs zero, no overrides, at time step 0.

    Each activation sums its bias, then its synapses in the net's order (by source, then
    delay): the per-synapse rule, whatever the grouping of targets."""
    n = len(net.neurons)
    width = n + 1  # a history row: the n outputs and a 0 that padding entries read
    index = {neuron.id: i for i, neuron in enumerate(net.neurons)}
    longest = max((s.delay for s in net.synapses), default=0)
    # at least two rows, so the previous step's sensor values stay readable (outputs)
    length = max(2, longest + 1)

    # The history is a ring of `length` rows kept twice over: row r at r and r + length.
    # At time row `now`, o(t - d) is row now + length - d, always in range, so a synapse
    # reads at (row of now) + (length - d) * width + source: one offset, fixed per synapse.
    incoming: dict[int, list[tuple[int, int, float]]] = {
        i: [] for i, x in enumerate(net.neurons) if x.role != "input"
    }
    for k, s in enumerate(net.synapses):
        offset = (length - s.delay) * width + index[s.source]
        incoming[index[s.target]].append((k, offset, s.weight))
    groups, starts, sources, weights, position = _groups(incoming, n, len(net.synapses))

    transfer = [
        NO_TRANSFER if x.role == "input" else TRANSFER_CODES[x.transfer] for x in net.neurons
    ]
    inputs = [index[x.id] for x in net.inputs]
    outputs = [index[x.id] for x in net.outputs]
    int_sections = [starts, groups, sources, transfer, inputs, outputs, [0] * n]
    float_sizes = [2 * length * width, len(weights), n + 1, n + 1, n]
    ints = np.zeros(HEADER + sum(len(s) for s in int_sections), dtype=np.int64)
    floats = np.zeros(sum(float_sizes))
    header = [N_NEURONS, LENGTH, N_INPUTS, N_OUTPUTS, N_GROUPS]
    ints[header] = n, length, len(inputs), len(outputs), len(groups) // GROUP
    start = HEADER
    for slot, section in zip(range(GROUP_START, OVERRIDE_AT + 1), int_sections, strict=True):
        ints[slot] = start
        ints[start : start + len(section)] = section
        start += len(section)
    start = 0
    for slot, size in zip(range(HISTORY, OVERRIDE_VALUE + 1), float_sizes, strict=True):
        ints[slot] = start
        start += size

    synapse_at = {
        (index[s.source], index[s.target], s.delay): position[k] for k, s in enumerate(net.synapses)
    }
    layout = Layout(floats=floats, ints=ints, synapse_at=synapse_at, entries=len(weights))
    layout.floats_of(WEIGHTS, len(weights))[:] = weights
    layout.floats_of(BIAS, n)[:] = [0.0 if x.role == "input" else x.bias for x in net.neurons]
    return layout


def _groups(
    incoming: dict[int, list[tuple[int, int, float]]], n: int, n_synapses: int
) -> tuple[list[int], list[int], list[int], list[float], list[int]]:
    """Targets in groups of :data:`GROUP`, their synapses interleaved entry by entry.

    Entry e of a group holds one synapse of each of its targets, lane by lane. Targets go
    by decreasing synapse count so groups need little padding; a padding entry (weight
    -0.0 on the row's constant 0) adds -0.0, which leaves every sum exactly as it was, and
    a padding lane targets the spare slot ``n``. Returns the group targets, the groups'
    first entries (and the end), each entry's source offset and weight, and the entry of
    each synapse."""
    order = sorted(incoming, key=lambda i: (-len(incoming[i]), i))
    order += [n] * (-len(order) % GROUP)
    lanes = {**incoming, n: []}
    starts, sources, weights = [0], [], []
    position = [0] * n_synapses
    for g in range(0, len(order), GROUP):
        members = order[g : g + GROUP]
        for k in range(max(len(lanes[i]) for i in members)):
            for i in members:
                if k < len(lanes[i]):
                    synapse, offset, weight = lanes[i][k]
                    position[synapse] = len(sources)
                else:
                    offset, weight = n, -0.0
                sources.append(offset)
                weights.append(weight)
        starts.append(len(sources))
    return order, starts, sources, weights, position
