"""Builds the robot from pybullet primitives (no URDF): a body and capsule legs.

Each leg is three links (trochanter, femur, tibia) behind the joints TC, CTr, FTi. A
leg's frame has x' pointing outward along its resting orientation, z' up; the joint axes
are chosen so that positive angles are the thesis' positive directions on both sides
(backward, up, outside). The body is either the free base (hexapod) or a link that slides
on prismatic x and z joints of a fixed anchor (rail).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nets.interface import JOINTS
from sim._pybullet import pybullet as p
from sim.morphology import Morphology

ROBOT_GROUP = 4
"""Collision group of robot links; the foot sensor rays only see the other groups."""
TERRAIN_GROUP = 1


@dataclass(frozen=True, kw_only=True)
class LegSpec:
    """One leg to build: its label (R1..L3 or 'leg'), type and side."""

    label: str
    leg_type: str
    right: bool


@dataclass(frozen=True, kw_only=True)
class RailMount:
    """The rail: the body slides on x (with friction) and z (with a lower stop)."""

    body_mass: float
    carriage_mass: float
    stop_height: float
    """Lowest height of the body centre: the body rests here when the foot is lifted."""
    top_height: float


@dataclass(frozen=True)
class RobotHandle:
    """Indices of one built robot inside its pybullet client."""

    body_id: int
    body_link: int
    """Link index of the body (-1 when the body is the free base)."""
    leg_joints: tuple[int, ...]
    """Joint indices in leg order, TC, CTr, FTi per leg."""
    feet: tuple[int, ...]
    """Link index of each leg's tibia (the foot), in leg order."""
    slider_joints: tuple[int, ...]
    """Rail only: the x and z prismatic joints."""
    backbone_joint: int = -1
    """The backbone hinge (AMOS), -1 when the body is one piece."""


class ShapeCache:
    """Collision shapes created once per client and reused by every rebuild (no leak)."""

    def __init__(self, client: int) -> None:
        self.client = client
        self._shapes: dict[tuple, int] = {}

    def capsule(self, radius: float, height: float, position, orientation) -> int:
        key = ("capsule", radius, height, tuple(position), tuple(orientation))
        if key not in self._shapes:
            self._shapes[key] = p.createCollisionShape(
                p.GEOM_CAPSULE,
                radius=radius,
                height=height,
                collisionFramePosition=list(position),
                collisionFrameOrientation=list(orientation),
                physicsClientId=self.client,
            )
        return self._shapes[key]

    def box(self, half_extents: tuple[float, float, float], position=(0.0, 0.0, 0.0)) -> int:
        key = ("box", tuple(half_extents), tuple(position))
        if key not in self._shapes:
            self._shapes[key] = p.createCollisionShape(
                p.GEOM_BOX,
                halfExtents=list(half_extents),
                collisionFramePosition=list(position),
                physicsClientId=self.client,
            )
        return self._shapes[key]


def leg_outward(morph: Morphology, spec: LegSpec) -> tuple[float, float]:
    """Horizontal unit vector of the leg's resting direction."""
    psi = morph.legs[spec.leg_type].orientation
    side = -1.0 if spec.right else 1.0
    return (-math.sin(psi), side * math.cos(psi))


def leg_attach(morph: Morphology, spec: LegSpec) -> tuple[float, float, float]:
    x, y, z = morph.legs[spec.leg_type].attach
    return (x, y if spec.right else -y, z)


def foot_offset(morph: Morphology) -> float:
    """Distance from the FTi joint to the centre of the foot's end cap."""
    tibia = morph.segments["tibia"]
    return tibia.length - tibia.radius


def foot_point(morph: Morphology, spec: LegSpec, angles: tuple[float, float, float]) -> np.ndarray:
    """Forward kinematics: centre of the foot cap in the body frame for joint angles."""
    tc, ctr, fti = angles
    l_tr = morph.segments["trochanter"].length
    l_fe = morph.segments["femur"].length
    l_ti = foot_offset(morph)
    # In the leg's vertical plane: r outward, z up. Femur elevation ctr; tibia hangs at
    # a right angle to the femur, turned outward by fti.
    r = l_tr + l_fe * math.cos(ctr) + l_ti * math.sin(ctr + fti)
    z = l_fe * math.sin(ctr) - l_ti * math.cos(ctr + fti)
    ox, oy = leg_outward(morph, spec)
    # TC turns the leg plane; positive = backward on both sides.
    yaw = math.atan2(oy, ox) + (-tc if spec.right else tc)
    ax, ay, az = leg_attach(morph, spec)
    return np.array([ax + r * math.cos(yaw), ay + r * math.sin(yaw), az + z])


def mid_posture(morph: Morphology, spec: LegSpec) -> tuple[float, float, float]:
    """Joint angles for motor values 0: the middle of each range."""
    ranges = morph.legs[spec.leg_type].ranges
    return tuple(0.5 * (ranges[j][0] + ranges[j][1]) for j in JOINTS)  # type: ignore[return-value]


def build_robot(
    client: int,
    shapes: ShapeCache,
    morph: Morphology,
    legs: tuple[LegSpec, ...],
    *,
    base_position: tuple[float, float, float],
    rail: RailMount | None = None,
) -> RobotHandle:
    """Create the robot in ``client`` with every leg in its mid posture."""
    seg = morph.segments
    half = tuple(0.5 * s for s in morph.body_size)
    body_shape = shapes.box(half, morph.body_centre)  # type: ignore[arg-type]
    along_x = p.getQuaternionFromEuler([0.0, math.pi / 2, 0.0])
    identity = (0.0, 0.0, 0.0, 1.0)
    troch = shapes.capsule(
        seg["trochanter"].radius,
        seg["trochanter"].length,
        (0.5 * seg["trochanter"].length, 0, 0),
        along_x,
    )
    femur = shapes.capsule(
        seg["femur"].radius, seg["femur"].length, (0.5 * seg["femur"].length, 0, 0), along_x
    )
    tibia_height = foot_offset(morph)
    tibia = shapes.capsule(seg["tibia"].radius, tibia_height, (0, 0, -0.5 * tibia_height), identity)

    masses: list[float] = []
    collisions: list[int] = []
    positions: list[tuple[float, float, float]] = []
    orientations: list[tuple[float, ...]] = []
    inertial: list[tuple[float, float, float]] = []
    parents: list[int] = []
    types: list[int] = []
    axes: list[tuple[float, float, float]] = []

    def add(mass, shape, pos, orn, com, parent, joint_type, axis) -> int:
        masses.append(mass)
        collisions.append(shape)
        positions.append(pos)
        orientations.append(orn)
        inertial.append(com)
        parents.append(parent)
        types.append(joint_type)
        axes.append(axis)
        return len(masses) - 1  # link index; as a parent it is this + 1

    if rail is not None:
        carriage = add(
            rail.carriage_mass, -1, (0, 0, 0), identity, (0, 0, 0), 0, p.JOINT_PRISMATIC, (1, 0, 0)
        )
        body_link = add(
            rail.body_mass,
            body_shape,
            (0, 0, 0),
            identity,
            (0, 0, 0),
            carriage + 1,
            p.JOINT_PRISMATIC,
            (0, 0, 1),
        )
        body_parent = body_link + 1
        sliders: tuple[int, ...] = (carriage, body_link)
    else:
        body_link = -1
        body_parent = 0
        sliders = ()

    backbone_joint = -1
    bone = morph.backbone
    if bone is not None:
        front_centre = (0.5 * bone.size[0], 0.0, 0.0)
        backbone_joint = add(
            bone.mass,
            shapes.box(tuple(0.5 * v for v in bone.size), front_centre),  # type: ignore[arg-type]
            bone.hinge,
            identity,
            front_centre,
            body_parent,
            p.JOINT_REVOLUTE,
            (0.0, -1.0, 0.0),  # up positive
        )

    # pybullet stores links depth first: children of the front segment must follow it
    # directly, or the link indices it reports differ from the order they were given in.
    order = sorted(
        range(len(legs)), key=lambda k: not (bone is not None and legs[k].leg_type == "fore")
    )
    built: dict[int, tuple[int, ...]] = {}
    for k in order:
        spec = legs[k]
        parent, attach = body_parent, leg_attach(morph, spec)
        if bone is not None and spec.leg_type == "fore":  # fore legs ride on the front segment
            parent = backbone_joint + 1
            attach = tuple(a - h for a, h in zip(attach, bone.hinge, strict=True))
        ox, oy = leg_outward(morph, spec)
        frame = p.getQuaternionFromEuler([0.0, 0.0, math.atan2(oy, ox)])
        tc_axis = (0.0, 0.0, -1.0) if spec.right else (0.0, 0.0, 1.0)
        up_axis = (0.0, -1.0, 0.0)
        l_tr, l_fe = seg["trochanter"].length, seg["femur"].length
        chain = (  # segment, shape, its joint in the parent's frame, centre of mass, axis
            ("trochanter", troch, attach, frame, (0.5 * l_tr, 0, 0), tc_axis),
            ("femur", femur, (l_tr, 0, 0), identity, (0.5 * l_fe, 0, 0), up_axis),
            ("tibia", tibia, (l_fe, 0, 0), identity, (0, 0, -0.5 * tibia_height), up_axis),
        )
        joints = []  # TC, CTr, FTi: each segment hangs on the one before
        for name, shape, position, orientation, centre, axis in chain:
            mass = seg[name].mass
            joints.append(
                add(mass, shape, position, orientation, centre, parent, p.JOINT_REVOLUTE, axis)
            )
            parent = joints[-1] + 1
        built[k] = tuple(joints)
    leg_joints = [joint for k in range(len(legs)) for joint in built[k]]
    feet = [built[k][2] for k in range(len(legs))]

    if rail is not None:
        base_mass, base_shape = 0.0, -1
    else:
        base_mass, base_shape = morph.body_mass, body_shape
    body_id = p.createMultiBody(
        baseMass=base_mass,
        baseCollisionShapeIndex=base_shape,
        baseVisualShapeIndex=-1,
        basePosition=list(base_position),
        baseOrientation=list(identity),
        baseInertialFramePosition=list(morph.body_centre),
        linkMasses=masses,
        linkCollisionShapeIndices=collisions,
        linkVisualShapeIndices=[-1] * len(masses),
        linkPositions=[list(x) for x in positions],
        linkOrientations=[list(x) for x in orientations],
        linkInertialFramePositions=[list(x) for x in inertial],
        linkInertialFrameOrientations=[list(identity)] * len(masses),
        linkParentIndices=parents,
        linkJointTypes=types,
        linkJointAxis=[list(x) for x in axes],
        physicsClientId=client,
    )
    for link in range(-1, len(masses)):
        p.setCollisionFilterGroupMask(
            body_id, link, ROBOT_GROUP, TERRAIN_GROUP, physicsClientId=client
        )
    return RobotHandle(
        body_id=body_id,
        body_link=body_link,
        leg_joints=tuple(leg_joints),
        feet=tuple(feet),
        slider_joints=sliders,
        backbone_joint=backbone_joint,
    )
