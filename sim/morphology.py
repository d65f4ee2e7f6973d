"""Robot morphologies as data: YAML files under ``sim/morphologies`` read into dataclasses.

A morphology describes one right-side leg per leg type (fore, middle, hind), the body,
the segments shared by all legs, the servos and the foot sensor. The left side is built as
the mirror image. Angles are stored in radians; the YAML gives degrees.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nets.errors import InputError
from nets.files import library_names, library_path
from nets.interface import JOINTS, LAYOUTS, LEG_TYPES
from nets.worlds import MORPHOLOGY_DIR
from nets.yamlio import line_of, load_yaml, suggest

SEGMENTS = ("trochanter", "femur", "tibia")


@dataclass(frozen=True, kw_only=True)
class Segment:
    """A leg segment, built as a capsule."""

    length: float
    """Distance from its proximal joint to the next joint (tibia: to the foot tip)."""
    mass: float
    radius: float


@dataclass(frozen=True, kw_only=True)
class Servo:
    """Position-controlled servo shared by every joint."""

    max_force: float
    max_velocity: float
    position_gain: float
    velocity_gain: float


@dataclass(frozen=True, kw_only=True)
class Foot:
    """Foot friction and the short-range infrared contact sensor under the foot."""

    friction: float
    sensor_range: float
    sensor_opening: float
    """Full opening angle of the sensor cone, radians."""
    sensor_full_reading: float


@dataclass(frozen=True, kw_only=True)
class LegType:
    """What distinguishes fore, middle and hind legs: shoulder, orientation, joint ranges."""

    name: str
    attach: tuple[float, float, float]
    """Shoulder (TC joint) position of the right leg in the body frame."""
    orientation: float
    """Resting yaw of the right leg from the lateral axis, radians, forward negative."""
    ranges: dict[str, tuple[float, float]]
    """Angles (radians, thesis signs) of each joint TC, CTr, FTi at motor values -1 and +1.
    Usually (min, max); a reversed pair (from > to) maps the motor against the thesis
    sign, as AMOS' conventions need (its TC + is forward, the thesis' TC + backward)."""
    limits: dict[str, tuple[float, float]] | None = None
    """Hardware (min, max) limits of each joint, radians, enforced as pybullet joint
    limits; None = no limits beyond the servo targets (the thesis robot)."""


@dataclass(frozen=True, kw_only=True)
class Backbone:
    """A front body segment on a hinge about the lateral axis (AMOS II's backbone joint).

    The fore legs sit on this segment. Its servo is a motor of its own (the last one).
    """

    hinge: tuple[float, float, float]
    """Hinge position in the body frame; the segment reaches forward from it."""
    mass: float
    size: tuple[float, float, float]
    range: tuple[float, float]
    """Angles (radians) at motor values -1 and +1; up positive."""
    max_force: float


@dataclass(frozen=True, kw_only=True)
class Morphology:
    """A whole robot: body, segments, servos, foot and the three leg types."""

    name: str
    description: str
    body_mass: float
    body_size: tuple[float, float, float]
    segments: dict[str, Segment]
    servo: Servo
    foot: Foot
    legs: dict[str, LegType]
    body_centre: tuple[float, float, float] = (0.0, 0.0, 0.0)
    """Centre of the body box in the body frame (the frame the attach points use)."""
    backbone: Backbone | None = None
    control_period: float = 0.1
    """Seconds per net step (the thesis robot: 10 Hz). The executor runs
    ``control_period / time_step`` physics steps per net step unless told otherwise."""
    interface: str = "thesis"
    """Sensor and motor layout of its hexapod, a key of ``nets.interface.LAYOUTS``: 'thesis'
    (leg after leg) or 'amos' (AMOS joint order)."""
    source: str = ""

    @property
    def leg_mass(self) -> float:
        return sum(segment.mass for segment in self.segments.values())

    @property
    def total_mass(self) -> float:
        """Body (with the backbone segment, if any) plus six legs."""
        front = self.backbone.mass if self.backbone is not None else 0.0
        return self.body_mass + front + 6 * self.leg_mass


def list_morphologies() -> list[str]:
    """Names of the morphologies shipped with the package."""
    return library_names(MORPHOLOGY_DIR)


def morphology_path(name_or_path: str | Path) -> Path:
    """The YAML file of a shipped morphology name, or the given path if it is a file."""
    return library_path(MORPHOLOGY_DIR, name_or_path, "morphology")


_CACHE: dict[Path, Morphology] = {}


def load_morphology(name_or_path: str | Path = "thesis") -> Morphology:
    """Read and validate a morphology; a mistake is an InputError with file, key and line."""
    path = morphology_path(name_or_path).resolve()
    if path not in _CACHE:
        _CACHE[path] = parse_morphology(load_yaml(path), path)
    return _CACHE[path]


# ---- parsing -------------------------------------------------------------------------------


class _Reader:
    """Pulls typed values out of YAML mappings and raises located InputErrors."""

    def __init__(self, file: Path) -> None:
        self.file = file

    def error(self, message: str, container: Any, key: Any, path: str) -> InputError:
        return InputError(message, file=self.file, line=line_of(container, key), key=path)

    def mapping(self, data: Any, key: str, path: str, allowed: tuple[str, ...]) -> dict:
        value = data.get(key) if isinstance(data, dict) else None
        if not isinstance(value, dict):
            raise self.error("expected a mapping", data, key, path)
        for name in value:
            if name not in allowed:
                hint = suggest(str(name), allowed)
                raise self.error(
                    f"unknown key{hint}; expected one of {', '.join(allowed)}",
                    value,
                    name,
                    f"{path}.{name}",
                )
        return value

    def number(self, data: dict, key: str, path: str, *, positive: bool = True) -> float:
        if key not in data:
            raise self.error("missing", data, key, path)
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise self.error(f"expected a number, got {value!r}", data, key, path)
        if not math.isfinite(value) or (positive and value <= 0):
            raise self.error(f"expected a positive number, got {value!r}", data, key, path)
        return float(value)

    def numbers(self, data: dict, key: str, path: str, count: int) -> tuple[float, ...]:
        value = data.get(key)
        ok = isinstance(value, list) and len(value) == count
        ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
        if not ok:
            raise self.error(f"expected a list of {count} numbers, got {value!r}", data, key, path)
        return tuple(float(v) for v in value)


_TOP_KEYS = (
    "name",
    "description",
    "body",
    "segments",
    "servo",
    "foot",
    "legs",
    "backbone",
    "interface",
    "control_period",
)
INTERFACES = tuple(LAYOUTS)


def parse_morphology(data: Any, file: Path) -> Morphology:
    """Build a :class:`Morphology` from YAML data read from ``file``."""
    read = _Reader(file)
    if not isinstance(data, dict):
        raise InputError("a morphology file must be a mapping", file=file)
    for key in data:
        if key not in _TOP_KEYS:
            hint = suggest(str(key), _TOP_KEYS)
            raise read.error(
                f"unknown key{hint}; expected one of {', '.join(_TOP_KEYS)}", data, key, str(key)
            )
    body = read.mapping(data, "body", "body", ("mass", "size", "centre"))
    size = read.numbers(body, "size", "body.size", 3)
    if min(size) <= 0:
        raise read.error("sizes must be positive", body, "size", "body.size")
    centre = read.numbers(body, "centre", "body.centre", 3) if "centre" in body else (0, 0, 0)
    backbone = _backbone(read, data) if "backbone" in data else None
    interface = str(data.get("interface", "thesis"))
    if interface not in INTERFACES:
        raise read.error(
            f"unknown interface {interface!r}{suggest(interface, INTERFACES)}; "
            f"expected one of {', '.join(INTERFACES)}",
            data,
            "interface",
            "interface",
        )
    if interface == "amos" and backbone is None:
        raise read.error("the amos interface needs a backbone", data, "interface", "interface")
    segments_data = read.mapping(data, "segments", "segments", SEGMENTS)
    segments = {}
    for name in SEGMENTS:
        seg = read.mapping(segments_data, name, f"segments.{name}", ("length", "mass", "radius"))
        segments[name] = Segment(
            **{k: read.number(seg, k, f"segments.{name}.{k}") for k in ("length", "mass", "radius")}
        )
    servo_keys = ("max_force", "max_velocity", "position_gain", "velocity_gain")
    servo_data = read.mapping(data, "servo", "servo", servo_keys)
    servo = Servo(**{k: read.number(servo_data, k, f"servo.{k}") for k in servo_keys})
    foot_keys = ("friction", "sensor_range", "sensor_opening", "sensor_full_reading")
    foot_data = read.mapping(data, "foot", "foot", foot_keys)
    foot_values = {k: read.number(foot_data, k, f"foot.{k}") for k in foot_keys}
    foot_values["sensor_opening"] = math.radians(foot_values["sensor_opening"])
    legs_data = read.mapping(data, "legs", "legs", LEG_TYPES)
    legs = {name: _leg(read, legs_data, name) for name in LEG_TYPES}
    return Morphology(
        name=str(data.get("name", file.stem)),
        description=str(data.get("description", "")),
        body_mass=read.number(body, "mass", "body.mass"),
        body_size=size,  # type: ignore[arg-type]
        segments=segments,
        servo=servo,
        foot=Foot(**foot_values),
        legs=legs,
        body_centre=tuple(float(v) for v in centre),  # type: ignore[arg-type]
        backbone=backbone,
        interface=interface,
        control_period=(
            read.number(data, "control_period", "control_period")
            if "control_period" in data
            else 0.1
        ),
        source=str(file),
    )


def _backbone(read: _Reader, data: dict) -> Backbone:
    keys = ("hinge", "mass", "size", "range", "max_force")
    bone = read.mapping(data, "backbone", "backbone", keys)
    low, high = read.numbers(bone, "range", "backbone.range", 2)
    return Backbone(
        hinge=read.numbers(bone, "hinge", "backbone.hinge", 3),  # type: ignore[arg-type]
        mass=read.number(bone, "mass", "backbone.mass"),
        size=read.numbers(bone, "size", "backbone.size", 3),  # type: ignore[arg-type]
        range=(math.radians(low), math.radians(high)),
        max_force=read.number(bone, "max_force", "backbone.max_force"),
    )


def _leg(read: _Reader, legs: dict, name: str) -> LegType:
    path = f"legs.{name}"
    leg = read.mapping(legs, name, path, ("attach", "orientation", "ranges", "limits"))
    ranges = _ranges(read, leg, "ranges", path, ordered=False)
    limits = _ranges(read, leg, "limits", path, ordered=True) if "limits" in leg else None
    if limits is not None:
        for joint in JOINTS:
            low, high = limits[joint]
            if not all(low - 1e-9 <= a <= high + 1e-9 for a in ranges[joint]):
                raise read.error(
                    f"range of {joint} lies outside its limits",
                    leg["ranges"],
                    joint,
                    f"{path}.ranges.{joint}",
                )
    return LegType(
        name=name,
        attach=read.numbers(leg, "attach", f"{path}.attach", 3),  # type: ignore[arg-type]
        orientation=math.radians(
            read.number(leg, "orientation", f"{path}.orientation", positive=False)
        ),
        ranges=ranges,
        limits=limits,
    )


def _ranges(
    read: _Reader, leg: dict, key: str, path: str, *, ordered: bool
) -> dict[str, tuple[float, float]]:
    """Per joint [a, b] in degrees -> radians; ``ordered`` demands a < b, else a != b."""
    data = read.mapping(leg, key, f"{path}.{key}", JOINTS)
    result = {}
    for joint in JOINTS:
        low, high = read.numbers(data, joint, f"{path}.{key}.{joint}", 2)
        if (ordered and not low < high) or low == high:
            shape = "[min, max] with min < max" if ordered else "[from, to] with from != to"
            raise read.error(
                f"{key[:-1]} must be {shape}, got [{low}, {high}]",
                data,
                joint,
                f"{path}.{key}.{joint}",
            )
        result[joint] = (math.radians(low), math.radians(high))
    return result
