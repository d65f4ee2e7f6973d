"""The Grinke et al. (2015) hysteresis pair: two tanh neurons with self-excitation b and
mutual inhibition c, each driven by one input (supplement section 2)."""

from __future__ import annotations

from nets.model import Net, Neuron, Synapse


def hysteresis_pair(b: float = 2.4, c: float = -3.5, input_weight: float = 1.0) -> Net:
    """I1 -> O1 and I2 -> O2 with ``input_weight``; O1, O2 self weight b, cross weight c."""
    neurons = (
        Neuron(1, "input", "I1"),
        Neuron(2, "input", "I2"),
        Neuron(3, "output", "O1"),
        Neuron(4, "output", "O2"),
    )
    synapses = (
        Synapse(1, 3, input_weight),
        Synapse(2, 4, input_weight),
        Synapse(3, 3, b),
        Synapse(4, 4, b),
        Synapse(4, 3, c),
        Synapse(3, 4, c),
    )
    return Net(
        neurons=neurons,
        synapses=synapses,
        name="hysteresis-pair",
        description=f"two-neuron hysteresis, self-excitation b={b}, mutual inhibition c={c}",
        meta={"seed": "hysteresis-pair", "params": {"b": b, "c": c, "input_weight": input_weight}},
    )
