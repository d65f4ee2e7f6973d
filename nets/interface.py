"""Sensor and motor layouts of the worlds, shared by seed nets, the connector and sim.

Which world has which layout is :mod:`nets.worlds`' business (the world registry); this
module only defines the labels and the layouts (:class:`Interface`, :data:`LAYOUTS`).

A net's input neurons (in id order) receive the world's sensor vector, its output
neurons (in id order) drive the world's motor vector. Joint names follow the insect
convention used by AMOS: TC (thorax-coxa; the thesis' Cx-Tr, forward - / backward +),
CTr (coxa-trochanter; the thesis' Tr-Fe, up + / down -), FTi (femur-tibia; the thesis'
Fe-Ti, inside - / outside +).
"""

from __future__ import annotations

from dataclasses import dataclass

JOINTS = ("TC", "CTr", "FTi")
LEG_SENSORS = ("TC-angle", "CTr-angle", "FTi-angle", "foot")
"""Sensor order of one leg: three joint angles in [-1, 1], then foot contact in [0, ~0.5]."""
LEG_MOTORS = ("TC-motor", "CTr-motor", "FTi-motor")
"""Motor order of one leg: target positions in [-1, 1] over each joint's range."""

LEG_TYPES = ("fore", "middle", "hind")
HEXAPOD_LEGS = ("R1", "R2", "R3", "L1", "L2", "L3")
"""Hexapod legs, 1 = front: right fore, middle, hind, then left fore, middle, hind."""
HEXAPOD_LEG_TYPE = {
    "R1": "fore",
    "R2": "middle",
    "R3": "hind",
    "L1": "fore",
    "L2": "middle",
    "L3": "hind",
}


def leg_labels(leg: str | None, names: tuple[str, ...]) -> tuple[str, ...]:
    """Prefix names with a leg ('R1.TC-angle'), or return them unchanged for a single leg."""
    return names if leg is None else tuple(f"{leg}.{name}" for name in names)


def hexapod_sensors() -> tuple[str, ...]:
    """24 sensors: for each leg R1..L3 its three angles and its foot, leg after leg."""
    return LAYOUTS["thesis"].sensors


def hexapod_motors() -> tuple[str, ...]:
    """18 motors: for each leg R1..L3 its TC, CTr and FTi motor, leg after leg."""
    return LAYOUTS["thesis"].motors


AMOS_MOTORS = (
    *(f"T{side}{k}" for side in "RL" for k in (1, 2, 3)),
    *(f"C{side}{k}" for side in "RL" for k in (1, 2, 3)),
    *(f"F{side}{k}" for side in "RL" for k in (1, 2, 3)),
    "BJ",
)
"""The AMOS II motor order (1 = front): TC right then left, CTr, FTi, the backbone joint."""
AMOS_JOINT_TYPE = {"T": "TC", "C": "CTr", "F": "FTi"}


def amos_joint(motor: str) -> tuple[str, str] | None:
    """(leg, joint) of an AMOS motor name ('TR1' -> ('R1', 'TC')); None for 'BJ'."""
    if motor == "BJ":
        return None
    return motor[1:], AMOS_JOINT_TYPE[motor[0]]


def amos_sensors() -> tuple[str, ...]:
    """25 sensors of ``hexapod:amos``: the 19 joint angles in motor order ('TR1-angle' ..
    'BJ-angle', in [-1, 1] over each motor's range), then the feet R1..L3 ('R1.foot')."""
    return tuple(f"{m}-angle" for m in AMOS_MOTORS) + tuple(f"{leg}.foot" for leg in HEXAPOD_LEGS)


@dataclass(frozen=True, kw_only=True)
class Interface:
    """A world's sensor and motor layout: the labels a net's inputs and outputs carry, and
    which joint each motor drives and each angle sensor reads (what ``sim`` builds from)."""

    name: str
    """The layout's name: 'leg' (one rail leg), 'thesis' (leg after leg) or 'amos'."""
    sensors: tuple[str, ...]
    motors: tuple[str, ...]
    joints: tuple[tuple[int, int] | None, ...]
    """Per motor, (leg index, joint index in JOINTS), or None for the backbone joint."""
    readings: tuple[int, ...]
    """Index in ``sensors`` of every motor's joint angle (motor order), then of every
    leg's foot reading (leg order)."""


def legwise_interface(name: str, legs: tuple[str | None, ...]) -> Interface:
    """Leg after leg, each with its three angles and its foot, then its three motors
    (``legs == (None,)``: one leg, unprefixed labels)."""
    n = len(LEG_SENSORS)
    return Interface(
        name=name,
        sensors=tuple(label for leg in legs for label in leg_labels(leg, LEG_SENSORS)),
        motors=tuple(label for leg in legs for label in leg_labels(leg, LEG_MOTORS)),
        joints=tuple((k, j) for k in range(len(legs)) for j in range(len(JOINTS))),
        readings=tuple(
            [n * k + j for k in range(len(legs)) for j in range(len(JOINTS))]
            + [n * k + n - 1 for k in range(len(legs))]
        ),
    )


def amos_interface() -> Interface:
    """AMOS II order: every joint angle in motor order, then the feet R1..L3."""
    joints = []
    for motor in AMOS_MOTORS:
        leg_joint = amos_joint(motor)
        joints.append(
            None
            if leg_joint is None
            else (HEXAPOD_LEGS.index(leg_joint[0]), JOINTS.index(leg_joint[1]))
        )
    sensors = amos_sensors()
    return Interface(
        name="amos",
        sensors=sensors,
        motors=AMOS_MOTORS,
        joints=tuple(joints),
        readings=tuple(range(len(sensors))),
    )


LEG_INTERFACE = legwise_interface("leg", (None,))
"""One leg on the rail (and the physics-free leg): 4 sensors, 3 motors."""
LAYOUTS: dict[str, Interface] = {
    "thesis": legwise_interface("thesis", HEXAPOD_LEGS),
    "amos": amos_interface(),
}
"""The hexapod layouts a morphology file can name with its ``interface`` key."""
