"""The empty net and the two-neuron oscillator (thesis Fig. 11 left and Fig. 12)."""

from __future__ import annotations

from nets.model import Net, Neuron, Synapse
from nets.worlds import interface_for


def io_neurons(world: str = "rail") -> tuple[Neuron, ...]:
    """Input neurons 1..n (the world's sensors), then output neurons (its motors)."""
    sensors, motors = interface_for(world)
    neurons = [Neuron(i + 1, "input", label) for i, label in enumerate(sensors)]
    neurons += [Neuron(len(sensors) + i + 1, "output", label) for i, label in enumerate(motors)]
    return tuple(neurons)


def empty(world: str = "rail") -> Net:
    """Only the world's input and output neurons, no synapses: evolution starts from zero."""
    return Net(
        neurons=io_neurons(world),
        name="empty",
        description=f"input and output neurons of a {world} world, no synapses",
        meta={"seed": "empty", "params": {"world": world}},
    )


def oscillator(
    self_8: float = 1.4,
    self_9: float = 1.6,
    cross: float = 0.35,
    motor_weight: float = 1.0,
    kick: float = 0.01,
) -> Net:
    """Hidden neurons 8 and 9 oscillate by themselves (self weights > 1, antisymmetric cross
    weights: an unstable focus inside a limit cycle, period about 48 steps); 8 drives the TC
    motor, 9 the CTr motor, so the leg steps blindly. The small bias ``kick`` on neuron 8
    moves the origin off the fixed point, so the oscillation starts from a reset net."""
    neurons = io_neurons("rail") + (
        Neuron(8, "hidden", "osc-8", bias=kick),
        Neuron(9, "hidden", "osc-9"),
    )
    synapses = (
        Synapse(8, 8, self_8),
        Synapse(9, 9, self_9),
        Synapse(9, 8, cross),
        Synapse(8, 9, -cross),
        Synapse(8, 5, motor_weight),
        Synapse(9, 6, motor_weight),
    )
    return Net(
        neurons=neurons,
        synapses=synapses,
        name="oscillator",
        description="two-neuron oscillator (neurons 8, 9) driving TC and CTr, no sensory feedback",
        meta={
            "seed": "oscillator",
            "params": {
                "self_8": self_8,
                "self_9": self_9,
                "cross": cross,
                "motor_weight": motor_weight,
                "kick": kick,
            },
        },
    )
