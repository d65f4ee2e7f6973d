"""Structural edits on nets, as pure functions returning a new :class:`~nets.model.Net`.

Evolution's variation operators and the connector are built from these.
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from dataclasses import replace

from nets.errors import InputError
from nets.model import Net, Neuron, Synapse


def next_id(net: Net) -> int:
    """The smallest id larger than every id in the net."""
    return max(net.ids, default=0) + 1


def add_neuron(
    net: Net,
    *,
    role: str = "hidden",
    label: str = "",
    bias: float = 0.0,
    transfer: str = "tanh",
    protected: bool = False,
    neuron_id: int | None = None,
) -> tuple[Net, int]:
    """Add a neuron; return the new net and the neuron's id."""
    neuron_id = next_id(net) if neuron_id is None else neuron_id
    neuron = Neuron(neuron_id, role, label, float(bias), transfer, protected)
    return replace(net, neurons=net.neurons + (neuron,)), neuron_id


def remove_neurons(net: Net, refs: Iterable[int | str]) -> Net:
    """Remove neurons (by id or label) together with every synapse touching them."""
    doomed = {net.neuron(ref).id for ref in refs}
    return replace(
        net,
        neurons=tuple(n for n in net.neurons if n.id not in doomed),
        synapses=tuple(
            s for s in net.synapses if s.source not in doomed and s.target not in doomed
        ),
    )


def remove_neuron(net: Net, ref: int | str) -> Net:
    """Remove one neuron and its synapses."""
    return remove_neurons(net, [ref])


def add_synapse(
    net: Net,
    source: int | str,
    target: int | str,
    weight: float,
    *,
    delay: int = 0,
    protected: bool = False,
) -> Net:
    """Add a synapse between existing neurons (by id or label)."""
    s, t = net.neuron(source).id, net.neuron(target).id
    return add_synapses(net, [Synapse(s, t, float(weight), delay, protected)])


def add_synapses(net: Net, synapses: Iterable[Synapse]) -> Net:
    """Add several synapses at once (one validation for all of them)."""
    return replace(net, synapses=net.synapses + tuple(synapses))


def remove_synapse(net: Net, source: int | str, target: int | str, delay: int = 0) -> Net:
    """Remove the synapse source -> target with this delay."""
    s, t = net.neuron(source).id, net.neuron(target).id
    kept = tuple(x for x in net.synapses if x.key != (s, t, delay))
    if len(kept) == len(net.synapses):
        raise InputError(f"no synapse {source} -> {target} with delay {delay}")
    return replace(net, synapses=kept)


def set_weight(
    net: Net, source: int | str, target: int | str, weight: float, delay: int = 0
) -> Net:
    """Change the weight of an existing synapse."""
    s, t = net.neuron(source).id, net.neuron(target).id
    found = False
    synapses = []
    for x in net.synapses:
        if x.key == (s, t, delay):
            x = replace(x, weight=float(weight))
            found = True
        synapses.append(x)
    if not found:
        raise InputError(f"no synapse {source} -> {target} with delay {delay}")
    return replace(net, synapses=tuple(synapses))


def set_bias(net: Net, ref: int | str, bias: float) -> Net:
    """Change a neuron's bias."""
    target = net.neuron(ref).id
    return replace(
        net,
        neurons=tuple(replace(n, bias=float(bias)) if n.id == target else n for n in net.neurons),
    )


def set_protected(net: Net, protected: bool = True) -> Net:
    """Mark every neuron and synapse protected (or not): freeze a hand-made module."""
    return replace(
        net,
        neurons=tuple(replace(n, protected=protected) for n in net.neurons),
        synapses=tuple(replace(s, protected=protected) for s in net.synapses),
    )


def narrow_output(net: Net, ref: int | str, low: float, high: float) -> Net:
    """The output neuron ``ref`` moved onto [low, high] through a relay, its switching kept.

    The output becomes a hidden neuron '<label>-drive' with every synapse, bias and
    transfer it had; the output then follows it through one synapse, with gain and bias
    chosen so that the drive's -1 and +1 give ``low`` and ``high``. The thesis edited
    evolved nets by hand where a principle was found; this is the edit that gives a
    bistable leg a lift its servos complete in a swing (docs/thesis_method.md, section 5).
    The motor follows its drive one net step later."""
    output = net.neuron(ref)
    if output.role != "output":
        raise InputError(f"neuron {ref!r} is {output.role}, expected an output neuron")
    if not -1.0 < low < high < 1.0:
        raise InputError(f"need -1 < low < high < 1 for a tanh output, got [{low}, {high}]")
    a, b = math.atanh(low), math.atanh(high)
    drive = next_id(net)
    label = f"{output.label or output.id}-drive"

    def moved(end: int) -> int:
        return drive if end == output.id else end

    neurons = tuple(
        replace(n, bias=(a + b) / 2, transfer="tanh") if n.id == output.id else n
        for n in net.neurons
    ) + (Neuron(drive, "hidden", label, output.bias, output.transfer),)
    synapses = tuple(
        replace(s, source=moved(s.source), target=moved(s.target)) for s in net.synapses
    ) + (Synapse(drive, output.id, (b - a) / 2),)
    return replace(net, neurons=neurons, synapses=synapses)
