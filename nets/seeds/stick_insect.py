"""A swing/stance state net in the spirit of thesis Fig. 11 (right).

Layout as in the figure: sensors 1..4, a first hidden layer 8..11 (one neuron per
sensor), a second hidden layer 12..15, motors 5..7. The thesis gives no weights; these
are designed, not evolved (defaults tuned by a 60-sample random search on rail:hind):

- 8..10 copy the three joint angles (tanh of the angle); 11 turns the foot sensor
  (0 = air, ~0.5 = contact) into a signed contact signal, tanh(4 * foot - 1).
- 12 is the state neuron: self-excitation 1.2 makes it bistable (a hysteresis), so it
  stays in stance (o < 0) or swing (o > 0) until the TC angle crosses a switching point:
  near the posterior extreme (TC-angle -> +1) it flips to swing, near the anterior
  extreme to stance. Foot contact pushes towards stance, so a touchdown ends a swing.
- 13..15 turn the state into motor commands: stance retracts (TC +) with the leg down
  (CTr -), swing protracts (TC -) with the leg lifted (CTr +); FTi follows weakly.
"""

from __future__ import annotations

from nets.model import Net, Neuron, Synapse
from nets.seeds.basic import io_neurons


def stick_insect(
    state_self: float = 1.2,
    angle_to_state: float = 1.4,
    contact_to_state: float = -1.3,
    drive: float = 2.3,
    motor_gain: float = 1.4,
) -> Net:
    """Build the net; the parameters are the state neuron's and the drives' weights."""
    hidden = (
        Neuron(8, "hidden", "TC-copy"),
        Neuron(9, "hidden", "CTr-copy"),
        Neuron(10, "hidden", "FTi-copy"),
        Neuron(11, "hidden", "contact", bias=-1.0),
        Neuron(12, "hidden", "swing-state"),
        Neuron(13, "hidden", "TC-drive"),
        Neuron(14, "hidden", "CTr-drive"),
        Neuron(15, "hidden", "FTi-drive"),
    )
    synapses = (
        Synapse(1, 8, 1.0),
        Synapse(2, 9, 1.0),
        Synapse(3, 10, 1.0),
        Synapse(4, 11, 4.0),
        Synapse(12, 12, state_self),
        Synapse(8, 12, angle_to_state),
        Synapse(11, 12, contact_to_state),
        Synapse(12, 13, -drive),
        Synapse(12, 14, drive),
        Synapse(12, 15, 0.5 * drive),
        Synapse(13, 5, motor_gain),
        Synapse(14, 6, motor_gain),
        Synapse(15, 7, 0.5 * motor_gain),
    )
    return Net(
        neurons=io_neurons("rail") + hidden,
        synapses=synapses,
        name="stick-insect",
        description="swing/stance hysteresis driven by TC angle and foot contact (thesis Fig. 11)",
        meta={
            "seed": "stick-insect",
            "params": {
                "state_self": state_self,
                "angle_to_state": angle_to_state,
                "contact_to_state": contact_to_state,
                "drive": drive,
                "motor_gain": motor_gain,
            },
        },
    )
