"""The AMOS II modular neural network (MNN) as an ordinary net (Xiong et al. 2015 Fig. 2;
numbers from ``shared/reference/amos_mnn.md``).

Modules, in the net's labels:

- steering inputs ``I1`` (stop), ``I2`` (forward +1 / backward -1), ``I3``/``I4`` (left /
  right side: -1 forward, +1 reversed): constant neurons (linear, bias = value, no
  synapses in), so a stimulation experiment can also clamp them during a run;
- CPG ``C1``, ``C2``: the SO(2)-type oscillator, self weights 1.4, cross weights
  +-(0.18 + mi); ``mi`` sets the gait (0.02-0.05 wave, 0.05-0.15 tetrapod, 0.16-0.18
  tripod); ``I1`` = 1 inhibits both and stops it;
- PCPG ``P1``, ``P2`` (CPG post-processing): ``S1``/``S2`` are step neurons marking the
  +1 state (C >= 0.85); ``P1``/``P2`` are clip neurons with self weight 1 that ramp up by
  2/up_len per step in the +1 state and down by 2/down_len in the -1 state. The original
  counts the steps of the last phases online; here up_len and down_len are measured from
  the CPG at build time, which gives the same ramps for the fixed ``mi`` of a seed (the
  clip at +-1 re-aligns the ramp every half cycle, so rounding never accumulates);
- PSN ``psn0`` .. ``psn11`` (phase switching), VRNs ``vrnL0`` .. ``vrnL6`` and
  ``vrnR0`` .. ``vrnR6`` (velocity regulation, x*y approximated by A, B, C);
- premotor ``TR``, ``TL``, ``C``, ``Fm``, ``F``;
- motor neurons in AMOS order ``TR1 TR2 TR3 TL1 TL2 TL3 CR1..3 CL1..3 FR1..3 FL1..3 BJ``
  (1 = front), clip neurons fed through delay lines (tau = 16, tau_L = 48). A falling
  delayed CTr value is replaced by -1: ``fallCR1`` etc. are step neurons that compare
  the delayed signal with the one a step older, and inhibit their CTr motor neuron into
  its -1 clip. ``FR``/``FL`` use the FTi sign factors ``-I4``/``-I3`` of the reference,
  taken from the steering parameters at build time. All delay lines carry one extra
  step so the falling detectors can look one step back.
"""

from __future__ import annotations

import numpy as np

from nets.errors import InputError
from nets.model import Net, Neuron, Synapse
from nets.worlds import interface_for

A, B, C = 1.7246, -2.48285, -1.7246
TAU, TAU_L = 16, 48
CPG_BIAS = 0.01

# delay (in steps) of each motor neuron's source signal, from the reference's table
TC_DELAYS = {
    "TR1": 2 * TAU,
    "TR2": TAU,
    "TR3": 0,
    "TL1": TAU_L + 2 * TAU,
    "TL2": TAU_L + TAU,
    "TL3": TAU_L,
}
CTR_DELAYS = {"CR1": 34, "CR2": 17, "CR3": 0, "CL1": 82, "CL2": 65, "CL3": 48}
MOTOR_ORDER = (
    "TR1",
    "TR2",
    "TR3",
    "TL1",
    "TL2",
    "TL3",
    "CR1",
    "CR2",
    "CR3",
    "CL1",
    "CL2",
    "CL3",
    "FR1",
    "FR2",
    "FR3",
    "FL1",
    "FL2",
    "FL3",
    "BJ",
)

MODULES = (
    ("sensors", r".+-angle|[RL][123]\.foot"),
    ("steering", r"I[1-4]"),
    ("CPG", r"C[12]"),
    ("PCPG", r"[SP][12]"),
    ("PSN", r"psn\d+"),
    ("VRN", r"vrn[LR]\d"),
    ("premotor", r"TR|TL|C|Fm|F"),
    ("falling CTr", r"fallC[RL][123]"),
    ("motor neurons", r"[TCF][RL][123]|BJ"),
)
"""The MNN's modules in signal order, each a regular expression its labels match in full
(sensors only with a world); ``ens3 net draw`` groups the net by them."""


def cpg_phase_lengths(mi: float, steps: int = 3000) -> tuple[float, float]:
    """Mean lengths (steps) of the CPG output's +1 phase (o >= 0.85) and -1 phase."""
    w = 0.18 + mi
    weights = np.array([[1.4, w], [-w, 1.4]])
    o = np.array([0.1, 0.1])
    trace = np.empty(steps)
    for t in range(steps):
        o = np.tanh(weights @ o + CPG_BIAS)
        trace[t] = o[0]
    state = trace[steps // 3 :] >= 0.85
    changes = np.flatnonzero(np.diff(state.astype(int)))
    if len(changes) < 4:
        raise ValueError(f"the CPG does not oscillate at mi={mi}")
    lengths = np.diff(changes)
    first_is_up = state[changes[0] + 1]
    up = lengths[0::2] if first_is_up else lengths[1::2]
    down = lengths[1::2] if first_is_up else lengths[0::2]
    return float(up.mean()), float(down.mean())


class _Builder:
    """Collects neurons by label and synapses by label pairs."""

    def __init__(self, protected: bool = True) -> None:
        self.protected = protected
        self.neurons: list[Neuron] = []
        self.synapses: list[Synapse] = []
        self.ids: dict[str, int] = {}

    def neuron(
        self, label: str, role: str = "hidden", bias: float = 0.0, transfer: str = "tanh"
    ) -> None:
        self.ids[label] = len(self.neurons) + 1
        self.neurons.append(
            Neuron(self.ids[label], role, label, float(bias), transfer, self.protected)
        )

    def link(self, source: str, target: str, weight: float, delay: int = 0) -> None:
        self.synapses.append(
            Synapse(self.ids[source], self.ids[target], float(weight), delay, self.protected)
        )


def amos_mnn(
    mi: float = 0.1,
    i1: float = 0.0,
    i2: float = 1.0,
    i3: float = -1.0,
    i4: float = -1.0,
    world: str = "",
    protected: bool = True,
) -> Net:
    """The MNN at modulatory input ``mi`` with steering inputs I1..I4 (see module doc).

    The MNN is open loop: it has no input neurons. ``world`` (e.g. 'hexapod:amos') adds
    one unconnected input neuron per sensor of that world, labelled like the sensors and
    numbered after every other neuron, so the net runs there (and evolution may connect
    them); the outputs must match the world's motors, i.e. the AMOS order.

    ``protected`` False leaves neurons and synapses unprotected, so an evolution in
    'parameters' mode (weights and biases only, no structural operators) can tune them
    while the structure stays the MNN's (``configs/amos_seed.yaml``)."""
    up_len, down_len = cpg_phase_lengths(mi)
    b = _Builder(protected)
    for label in MOTOR_ORDER:  # outputs first: ids 1..19 in AMOS joint order
        b.neuron(label, "output", transfer="clip")
    for label, value in (("I1", i1), ("I2", i2), ("I3", i3), ("I4", i4)):
        b.neuron(label, bias=value, transfer="linear")

    b.neuron("C1", bias=CPG_BIAS)
    b.neuron("C2", bias=CPG_BIAS)
    w = 0.18 + mi
    b.link("C1", "C1", 1.4)
    b.link("C2", "C2", 1.4)
    b.link("C2", "C1", w)
    b.link("C1", "C2", -w)
    b.link("I1", "C1", -5.0)
    b.link("I1", "C2", -5.0)

    for k in (1, 2):
        b.neuron(f"S{k}", bias=-0.85, transfer="step")
        b.link(f"C{k}", f"S{k}", 1.0)
        b.neuron(f"P{k}", bias=-2.0 / down_len, transfer="clip")
        b.link(f"P{k}", f"P{k}", 1.0)
        b.link(f"S{k}", f"P{k}", 2.0 / up_len + 2.0 / down_len)

    psn_bias = {0: 1.0, 6: 0.5, 7: 0.5, 8: 0.5, 9: 0.5, 10: -1.35, 11: -1.35}
    for k in range(12):
        b.neuron(f"psn{k}", bias=psn_bias.get(k, 0.0))
    for post, pre, weight in (
        (2, 0, -5),
        (3, 1, -5),
        (4, 0, -5),
        (5, 1, -5),
        (6, 2, 0.5),
        (7, 3, 0.5),
        (8, 4, 0.5),
        (9, 5, 0.5),
        (10, 6, 3),
        (10, 7, 3),
        (11, 8, 3),
        (11, 9, 3),
    ):
        b.link(f"psn{pre}", f"psn{post}", weight)
    b.link("I2", "psn0", -1.0)
    b.link("I2", "psn1", 1.0)
    for post, pcpg in ((2, "P1"), (3, "P2"), (4, "P2"), (5, "P1")):
        b.link(pcpg, f"psn{post}", 0.5)

    for side, steer in (("L", "I3"), ("R", "I4")):
        v = f"vrn{side}"
        for k in range(7):
            b.neuron(f"{v}{k}", bias=B if 2 <= k <= 5 else 0.0)
        b.link("psn11", f"{v}0", 1.75)
        b.link(steer, f"{v}1", 5.0)
        for post, (wx, wy) in {2: (A, A), 3: (C, C), 4: (A, C), 5: (C, A)}.items():
            b.link(f"{v}0", f"{v}{post}", wx)
            b.link(f"{v}1", f"{v}{post}", wy)
        for pre, weight in ((2, 0.5), (3, 0.5), (4, -0.5), (5, -0.5)):
            b.link(f"{v}{pre}", f"{v}6", weight)

    b.neuron("TR")
    b.link("vrnR6", "TR", -2.5)
    b.neuron("TL")
    b.link("vrnL6", "TL", -2.5)
    b.neuron("C", bias=-0.5)
    b.link("psn11", "C", 5.0)
    b.neuron("Fm", bias=-0.5)
    b.link("psn10", "Fm", 5.0)
    b.neuron("F", bias=-0.5)
    b.link("psn11", "F", -5.0)

    for motor, delay in TC_DELAYS.items():
        b.link("TR" if motor.startswith("TR") else "TL", motor, 1.0, delay + 1)
    for motor, delay in CTR_DELAYS.items():
        fall = f"fall{motor}"
        b.neuron(fall, transfer="step")
        b.link("C", fall, 1.0, delay + 1)  # one step older ...
        b.link("C", fall, -1.0, delay)  # ... minus the newer: > 0 while falling
        b.link("C", motor, 1.0, delay + 1)
        b.link(fall, motor, -3.0)  # pushes the clip to -1 while falling
    fti = (
        ("FR1", "F", -1.5 * -i4, 32),
        ("FR2", "Fm", -1.2, 15),
        ("FR3", "F", 1.5 * -i4, 0),
        ("FL1", "F", -1.5 * -i3, 80),
        ("FL2", "Fm", -1.2, 63),
        ("FL3", "F", 1.5 * -i3, 48),
    )
    for motor, source, weight, delay in fti:
        b.link(source, motor, weight, delay + 1)
    b.neurons[b.ids["BJ"] - 1] = Neuron(b.ids["BJ"], "output", "BJ", -0.05, "clip", protected)
    if world:
        sensors, motors = interface_for(world)
        if tuple(motors) != MOTOR_ORDER:
            raise InputError(
                f"world {world!r} has motors {', '.join(motors)}, not the AMOS order "
                f"{' '.join(MOTOR_ORDER)}; use a world with the AMOS layout (hexapod:amos)",
                key="world",
            )
        for label in sensors:
            b.neuron(label, "input", transfer="linear")

    return Net(
        neurons=tuple(b.neurons),
        synapses=tuple(b.synapses),
        name="amos-mnn",
        description=f"AMOS II modular neural network, mi={mi} (CPG, PCPG, PSN, VRNs, delays)",
        meta={
            "seed": "amos-mnn",
            "params": {
                **{"mi": mi, "i1": i1, "i2": i2, "i3": i3, "i4": i4},
                **{"world": world, "protected": protected},
            },
            "pcpg_phase_lengths": {"up": up_len, "down": down_len},
        },
    )
