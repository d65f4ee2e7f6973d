"""ENS3 variation operators: pure functions ``(net, params, rng) -> net``.

Each operator returns a new :class:`~nets.Net` and never touches protected neurons or
synapses. The rules follow EvoSun (``/shared/reference/ens3.md``):

* weight / bias change: with probability p, ``x += N(0, sigma)``; if ``|x + delta|``
  would exceed the limit L, ``|x|`` shrinks by ``|delta|`` instead (the sign of x is kept,
  so a negative bias never jumps to +L - the defect of the original is not repeated);
* insert synapse: every missing allowed (source, target) pair with probability p,
  weight ``N(0, sigma)``;
* insert neuron: one draw per existing neuron with probability p (up to ``max_hidden``);
  the new hidden neuron links to and from every other neuron with probability
  ``connectivity`` (allowed pairs only) and is dropped if it ends up isolated;
* delete synapse: every mutable synapse with probability p; hidden neurons left without
  any synapse to or from another neuron are removed with it;
* delete neuron: every mutable hidden neuron with probability p.

Restrictions forbid classes of synapses for every operator that creates synapses:
nothing out of input neurons (no sensory feedback), no self-connections, no input ->
output shortcuts. A protected neuron receives no new incoming synapses (its module stays
as it was), but new synapses may read from it. A caller may narrow this further with an
``allowed`` predicate ``(source, target) -> bool`` (a :data:`SynapseRule`): co-evolution
uses it to give the coupling net only the sensor -> interface synapses its coupling mode
permits; a rule that admits no synapse to or from hidden neurons also keeps the net
free of hidden neurons, because an inserted neuron left without synapses is dropped.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from evo.config import (
    BiasChange,
    DeleteNeuron,
    DeleteSynapse,
    InsertNeuron,
    InsertSynapse,
    Restrictions,
    Variation,
    WeightChange,
)
from nets import Net, Neuron, Synapse
from nets.edit import next_id, remove_neurons

SynapseRule = Callable[[Neuron, Neuron], bool]
"""An extra condition ``(source, target) -> bool`` on the synapses evolution may create."""

MODES = ("structure", "parameters")
"""``structure``: every operator; ``parameters``: weight and bias change only."""


def limited_change(value: float, delta: float, limit: float) -> float:
    """EvoSun's limit rule: add delta unless that leaves [-limit, limit]; else shrink |value|."""
    if abs(value + delta) <= limit:
        return value + delta
    sign = 1.0 if value >= 0 else -1.0
    return float(np.clip(sign * (abs(value) - abs(delta)), -limit, limit))


def change_weights(net: Net, params: WeightChange, rng: np.random.Generator) -> Net:
    """Perturb each unprotected synapse's weight with probability ``params.probability``."""
    synapses = []
    for synapse in net.synapses:
        if not synapse.protected and rng.random() < params.probability:
            delta = rng.normal(0.0, params.sigma)
            synapse = replace(synapse, weight=limited_change(synapse.weight, delta, params.limit))
        synapses.append(synapse)
    return replace(net, synapses=tuple(synapses))


def change_biases(net: Net, params: BiasChange, rng: np.random.Generator) -> Net:
    """Perturb each unprotected non-input neuron's bias with probability ``params.probability``."""
    neurons = []
    for neuron in net.neurons:
        if neuron.role != "input" and not neuron.protected and rng.random() < params.probability:
            delta = rng.normal(0.0, params.sigma)
            neuron = replace(neuron, bias=limited_change(neuron.bias, delta, params.limit))
        neurons.append(neuron)
    return replace(net, neurons=tuple(neurons))


def synapse_allowed(
    source: Neuron, target: Neuron, restrictions: Restrictions, allowed: SynapseRule | None = None
) -> bool:
    """Whether evolution may create the synapse source -> target."""
    if target.role == "input" or target.protected:
        return False
    if allowed is not None and not allowed(source, target):
        return False
    if source.id == target.id and restrictions.no_self_connections:
        return False
    if source.role == "input":
        if restrictions.no_sensor_feedback:
            return False
        if target.role == "output" and restrictions.no_sensor_to_motor:
            return False
    return True


def insert_synapses(
    net: Net,
    params: InsertSynapse,
    restrictions: Restrictions,
    rng: np.random.Generator,
    allowed: SynapseRule | None = None,
) -> Net:
    """Add each missing allowed synapse (delay 0) with probability ``params.probability``."""
    existing = {(s.source, s.target) for s in net.synapses if s.delay == 0}
    added = []
    for target in net.neurons:
        for source in net.neurons:
            if (source.id, target.id) in existing or not synapse_allowed(
                source, target, restrictions, allowed
            ):
                continue
            if rng.random() < params.probability:
                added.append(Synapse(source.id, target.id, float(rng.normal(0.0, params.sigma))))
    return replace(net, synapses=net.synapses + tuple(added)) if added else net


def insert_neurons(
    net: Net,
    params: InsertNeuron,
    restrictions: Restrictions,
    rng: np.random.Generator,
    allowed: SynapseRule | None = None,
) -> Net:
    """One draw per existing neuron: maybe add a hidden neuron wired at random to the others."""
    draws = int((rng.random(len(net.neurons)) < params.probability).sum())
    for _ in range(draws):
        if len(net.hidden) >= params.max_hidden:
            break
        new = Neuron(next_id(net), "hidden")
        added = []
        for other in net.neurons:
            if (
                synapse_allowed(other, new, restrictions, allowed)
                and rng.random() < params.connectivity
            ):
                added.append(Synapse(other.id, new.id, float(rng.normal(0.0, params.sigma))))
            if (
                synapse_allowed(new, other, restrictions, allowed)
                and rng.random() < params.connectivity
            ):
                added.append(Synapse(new.id, other.id, float(rng.normal(0.0, params.sigma))))
        if added:
            net = replace(net, neurons=net.neurons + (new,), synapses=net.synapses + tuple(added))
    return net


def delete_synapses(net: Net, params: DeleteSynapse, rng: np.random.Generator) -> Net:
    """Remove each unprotected synapse with probability p, then hidden neurons left isolated."""
    kept = tuple(s for s in net.synapses if s.protected or rng.random() >= params.probability)
    if len(kept) == len(net.synapses):
        return net
    return remove_isolated(replace(net, synapses=kept))


def remove_isolated(net: Net) -> Net:
    """Drop unprotected hidden neurons that no synapse joins to another neuron."""
    linked = {s.source for s in net.synapses if s.source != s.target}
    linked |= {s.target for s in net.synapses if s.source != s.target}
    doomed = {n.id for n in net.hidden if not n.protected and n.id not in linked}
    if not doomed:
        return net
    return remove_neurons(net, doomed)


def delete_neurons(net: Net, params: DeleteNeuron, rng: np.random.Generator) -> Net:
    """Remove each unprotected hidden neuron (and its synapses) with probability p."""
    doomed = {n.id for n in net.hidden if not n.protected and rng.random() < params.probability}
    protected_touching = any(
        s.protected and (s.source in doomed or s.target in doomed) for s in net.synapses
    )
    if protected_touching:  # a protected synapse keeps both of its neurons
        keep = {i for s in net.synapses if s.protected for i in (s.source, s.target)}
        doomed -= keep
    if not doomed:
        return net
    return remove_neurons(net, doomed)


def vary(
    net: Net,
    params: Variation,
    restrictions: Restrictions,
    mode: str,
    rng: np.random.Generator,
    allowed: SynapseRule | None = None,
) -> Net:
    """One ENS3 variation step: structural operators (mode ``structure``), then parameters.

    ``allowed`` narrows the synapses the insert operators may create (see the module doc)."""
    if mode not in MODES:
        raise ValueError(f"unknown mode {mode!r}")
    if mode == "structure":
        net = delete_neurons(net, params.delete_neuron, rng)
        net = delete_synapses(net, params.delete_synapse, rng)
        net = insert_neurons(net, params.insert_neuron, restrictions, rng, allowed)
        net = insert_synapses(net, params.insert_synapse, restrictions, rng, allowed)
    net = change_weights(net, params.weight, rng)
    return change_biases(net, params.bias, rng)
