"""Sensor and motor layouts of the worlds, shared by seed nets, the connector and sim.

A net's input neurons (in id order) receive the world's sensor vector, its output
neurons (in id order) drive the world's motor vector. Joint names follow the insect
convention used by AMOS: TC (thorax-coxa; the thesis' Cx-Tr, forward - / backward +),
CTr (coxa-trochanter; the thesis' Tr-Fe, up + / down -), FTi (femur-tibia; the thesis'
Fe-Ti, inside - / outside +).
"""

from __future__ import annotations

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
    return tuple(label for leg in HEXAPOD_LEGS for label in leg_labels(leg, LEG_SENSORS))


def hexapod_motors() -> tuple[str, ...]:
    """18 motors: for each leg R1..L3 its TC, CTr and FTi motor, leg after leg."""
    return tuple(label for leg in HEXAPOD_LEGS for label in leg_labels(leg, LEG_MOTORS))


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


def amos_motors() -> tuple[str, ...]:
    return AMOS_MOTORS


AMOS_MORPHOLOGIES = ("amos",)
"""Shipped morphologies that use the AMOS layout (their YAML says ``interface: amos``)."""


def interface_for(world: str) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(sensor labels, motor labels) for a world name such as 'rail:hind', 'hexapod' or
    'hexapod:amos' (options after '+', e.g. 'hexapod:amos+vaam', do not change them)."""
    kind, _, arg = world.split("+", 1)[0].partition(":")
    if kind == "rail":
        return LEG_SENSORS, LEG_MOTORS
    if kind == "hexapod":
        if arg in AMOS_MORPHOLOGIES:
            return amos_sensors(), amos_motors()
        return hexapod_sensors(), hexapod_motors()
    from nets.errors import InputError

    raise InputError(f"unknown world {world!r}; expected 'rail:fore|middle|hind' or 'hexapod'")
