"""Loose ground (world option ``ground: loose``): a pit of loose gravel over the flat
scenario's area.

The pit floor (the terrain's plane, moved down by one grain diameter) is covered by one
layer of free spheres (coarse gravel, 4 cm) on a jittered grid with small gaps, and the
ground around the pit is four static slabs level with the grain tops (z = 0), so the
robot starts as on flat ground. A foot lands on grains that roll and slide away under it
and jostle their neighbours.

Cost: the grains do not touch each other at rest, so each grain is its own simulation
island and Bullet puts it to sleep (:data:`SLEEP`); only the grains near the feet (and
the ones they push) take part in the solver. A bed of touching grains (several layers)
was one island that never slept and cost 0.14 s per physics step with 2,560 grains.

Reproducibility: the layout (:func:`grain_positions`) is computed once per parameter set
from a fixed seed; the bodies are recreated on every reset of a world (the world resets
its simulation), because Bullet keeps contact caches of bodies that are only moved back,
and a trial on a reused world must equal one on a fresh world bit for bit.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from sim._pybullet import pybullet as p
from sim.robot import ROBOT_GROUP, TERRAIN_GROUP
from sim.terrain import EXTENT, Terrain


@dataclass(frozen=True, kw_only=True)
class LooseBed:
    """Geometry and material of the gravel pit (m, kg)."""

    radius: float = 0.02
    """Grain radius: coarse gravel of 4 cm."""
    spacing: float = 2.3
    """Grid pitch in grain radii (> 2 + 2 x jitter: resting grains never touch)."""
    jitter: float = 0.1
    """Uniform jitter of each grain's grid position, in grain radii, per axis."""
    x_range: tuple[float, float] = (-0.4, 2.0)
    """Pit extent along x from the robot's start (its rear feet at about -0.25; the
    fastest MNN gait walks 1.4 m in the 14 s of a ``ens3 cot`` trial)."""
    width: float = 0.5
    density: float = 2600.0
    """Rock, kg/m^3 (a 4 cm grain weighs 87 g)."""
    friction: float = 0.8
    rolling_friction: float = 0.002
    """Rolling resistance (m): angular gravel rolls far less than a marble."""
    seed: int = 0


SLEEP = p.ACTIVATION_STATE_ENABLE_SLEEPING | p.ACTIVATION_STATE_SLEEP


@lru_cache(maxsize=8)
def grain_positions(bed: LooseBed, origin_x: float) -> tuple[tuple[float, float, float], ...]:
    """Centres of the grains resting on the pit floor, a fixed layout per bed."""
    r = bed.radius
    pitch = bed.spacing * r
    x0, x1 = origin_x + bed.x_range[0], origin_x + bed.x_range[1]
    nx = int((x1 - x0) // pitch)
    ny = int(bed.width // pitch)
    rng = np.random.Generator(np.random.PCG64(bed.seed))
    jitter = rng.uniform(-bed.jitter * r, bed.jitter * r, size=(nx, ny, 2))
    xs = x0 + (np.arange(nx) + 0.5) * pitch
    ys = -0.5 * ny * pitch + (np.arange(ny) + 0.5) * pitch
    gx, gy = np.meshgrid(xs, ys, indexing="ij")
    gx, gy = gx + jitter[..., 0], gy + jitter[..., 1]
    z = -r  # floor at -2r, grain tops at 0
    return tuple((float(x), float(y), z) for x, y in zip(gx.ravel(), gy.ravel(), strict=True))


def pit_extent(bed: LooseBed, origin_x: float) -> tuple[float, float, float, float]:
    """(x0, x1, y0, y1) of the grid the grains fill."""
    r = bed.radius
    pitch = bed.spacing * r
    x0 = origin_x + bed.x_range[0]
    nx = int((bed.x_range[1] - bed.x_range[0]) // pitch)
    ny = int(bed.width // pitch)
    return x0, x0 + nx * pitch, -0.5 * ny * pitch, 0.5 * ny * pitch


def add_loose_bed(terrain: Terrain, bed: LooseBed | None = None) -> list[int]:
    """Turn the flat ``terrain`` into a gravel pit; returns the grain bodies.

    Moves the plane down by one grain diameter, adds the slabs around the pit and the
    grains, and updates the terrain's profile, top and solids (the foot sensors cast rays
    over the pit and meet the grains)."""
    bed = bed or LooseBed()
    c = terrain.client
    if terrain.scenario.features:
        from nets.errors import InputError

        raise InputError(
            f"ground 'loose' is built over the flat scenario only, not {terrain.scenario.name!r}",
            key="ground",
        )
    r = bed.radius
    depth = 2.0 * r
    plane = terrain.bodies[0]
    p.resetBasePositionAndOrientation(plane, (0.0, 0.0, -depth), (0, 0, 0, 1), physicsClientId=c)
    x0, x1, y0, y1 = pit_extent(bed, terrain.origin_x)
    side = 0.5 * (EXTENT - max(abs(y0), abs(y1)))
    slabs = [  # (centre x, centre y, half x, half y): behind, ahead, right, left
        (0.5 * (x0 - EXTENT), 0.0, 0.5 * (x0 + EXTENT), EXTENT),
        (0.5 * (x1 + EXTENT), 0.0, 0.5 * (EXTENT - x1), EXTENT),
        (0.5 * (x0 + x1), y0 - side, 0.5 * (x1 - x0), side),
        (0.5 * (x0 + x1), y1 + side, 0.5 * (x1 - x0), side),
    ]
    solids = []
    for cx, cy, hx, hy in slabs:
        shape = p.createCollisionShape(
            p.GEOM_BOX, halfExtents=[hx, hy, 0.5 * depth], physicsClientId=c
        )
        terrain.shapes.append(shape)
        body = p.createMultiBody(0.0, shape, -1, [cx, cy, -0.5 * depth], physicsClientId=c)
        terrain.bodies.append(body)
        _terrain_body(body, terrain.scenario.friction, c)
        solids.append(p.getAABB(body, physicsClientId=c))
    sphere = p.createCollisionShape(p.GEOM_SPHERE, radius=r, physicsClientId=c)
    terrain.shapes.append(sphere)
    mass = bed.density * 4.0 / 3.0 * np.pi * r**3
    grains = p.createMultiBody(
        float(mass),
        sphere,
        -1,
        batchPositions=[list(xyz) for xyz in grain_positions(bed, terrain.origin_x)],
        useMaximalCoordinates=True,
        physicsClientId=c,
    )
    for grain in grains:
        _terrain_body(grain, bed.friction, c)
        p.changeDynamics(
            grain,
            -1,
            rollingFriction=bed.rolling_friction,
            activationState=SLEEP,
            physicsClientId=c,
        )
    terrain.bodies.extend(grains)
    terrain.profile = [(-EXTENT, EXTENT, -depth)]
    terrain.top = max(terrain.top, 0.0)
    terrain.solids = [*terrain.solids, *solids, ((x0, y0, -depth), (x1, y1, 0.0))]
    return list(grains)


def _terrain_body(body: int, friction: float, client: int) -> None:
    """Collide with the robot and the terrain, and be seen by the foot sensors' rays."""
    p.setCollisionFilterGroupMask(
        body, -1, TERRAIN_GROUP, ROBOT_GROUP | TERRAIN_GROUP, physicsClientId=client
    )
    p.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=client)
