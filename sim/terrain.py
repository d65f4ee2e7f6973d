"""Terrain builders: a resolved scenario becomes static pybullet bodies.

The ground is a profile along x (levels set by steps and gaps) made of an infinite plane
at the lowest level plus boxes reaching up to the higher levels; obstacles and blocks are
boxes standing on the ground; rough ground is a height field. Positions in the scenario
are relative to ``origin_x``, the frontmost foot of the robot at the start.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from scenarios.model import ResolvedFeature, ResolvedScenario
from sim._pybullet import pybullet as p
from sim.robot import ROBOT_GROUP, TERRAIN_GROUP

EXTENT = 20.0
"""The ground reaches this far (ul) forward and backward from the origin."""
GROUND_WIDTH = 2.0


@dataclass
class Terrain:
    """Bodies and shapes of one built terrain, so it can be removed again."""

    client: int
    scenario: ResolvedScenario
    origin_x: float
    bodies: list[int] = field(default_factory=list)
    shapes: list[int] = field(default_factory=list)
    profile: list[tuple[float, float, float]] = field(default_factory=list)
    """(x start, x end, level) of the ground, in world x."""
    top: float = 0.0
    """Height of the highest terrain point (ground level, box top or height-field peak):
    the foot sensors need not cast rays from feet well above it."""
    solids: list[tuple[tuple[float, float, float], tuple[float, float, float]]] = field(
        default_factory=list
    )
    """pybullet's bounding boxes (min, max corners) of every terrain body but the ground
    plane: away from them the foot sensors compute their reading instead of casting."""

    def level_at(self, x: float) -> float:
        for start, end, level in self.profile:
            if start <= x < end:
                return level
        return 0.0

    @property
    def lowest(self) -> float:
        return min(level for _, _, level in self.profile)

    def remove(self) -> None:
        for body in self.bodies:
            p.removeBody(body, physicsClientId=self.client)
        for shape in self.shapes:
            p.removeCollisionShape(shape, physicsClientId=self.client)
        self.bodies.clear()
        self.shapes.clear()


def ground_profile(scenario: ResolvedScenario, origin_x: float) -> list[tuple[float, float, float]]:
    """Ground levels along x from the steps and gaps of a scenario."""
    profile = [(-EXTENT, EXTENT, 0.0)]
    for feature in scenario.features:
        x0 = origin_x + feature["x"]
        if feature.kind == "step":
            profile = _set_level(profile, x0, x0 + feature["length"], feature["height"])
        elif feature.kind == "gap":
            profile = _set_level(profile, x0, x0 + feature["width"], -feature["depth"])
    return profile


def _set_level(profile, start: float, end: float, level: float):
    result = []
    for a, b, old in profile:
        if b <= start or a >= end:
            result.append((a, b, old))
            continue
        if a < start:
            result.append((a, start, old))
        result.append((max(a, start), min(b, end), level))
        if b > end:
            result.append((end, b, old))
    return result


def build_terrain(client: int, scenario: ResolvedScenario, origin_x: float) -> Terrain:
    """Create the terrain of ``scenario`` in ``client``."""
    terrain = Terrain(client=client, scenario=scenario, origin_x=origin_x)
    terrain.profile = ground_profile(scenario, origin_x)
    floor = terrain.lowest
    terrain.top = max(level for _, _, level in terrain.profile)
    plane = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
    terrain.shapes.append(plane)
    _add_static(terrain, plane, (0.0, 0.0, floor))
    for start, end, level in terrain.profile:
        if level > floor:
            _add_box(
                terrain, (start + end) / 2, 0.0, floor, end - start, GROUND_WIDTH, level - floor
            )
    for feature in scenario.features:
        x0 = origin_x + feature["x"]
        if feature.kind == "obstacles":
            for i in range(int(feature["count"])):
                near = x0 + i * feature["spacing"]
                _add_box(
                    terrain,
                    near + feature["length"] / 2,
                    0.0,
                    terrain.level_at(near),
                    feature["length"],
                    feature["width"],
                    feature["height"],
                )
        elif feature.kind == "block":
            _add_box(
                terrain,
                x0 + feature["length"] / 2,
                0.0,
                terrain.level_at(x0),
                feature["length"],
                feature["width"],
                feature["height"],
            )
        elif feature.kind == "rough":
            _add_rough(terrain, feature, x0)
    # bodies[0] is the plane
    terrain.solids = [p.getAABB(body, physicsClientId=client) for body in terrain.bodies[1:]]
    for body in terrain.bodies:
        # The mask must include the group of rays (TERRAIN_GROUP, Bullet's default).
        p.setCollisionFilterGroupMask(
            body, -1, TERRAIN_GROUP, ROBOT_GROUP | TERRAIN_GROUP, physicsClientId=client
        )
        # Friction in its own call: changeDynamics ignores it next to some other options.
        p.changeDynamics(body, -1, lateralFriction=scenario.friction, physicsClientId=client)
    return terrain


def _add_static(terrain: Terrain, shape: int, position: tuple[float, float, float]) -> None:
    body = p.createMultiBody(0.0, shape, -1, list(position), physicsClientId=terrain.client)
    terrain.bodies.append(body)


def _add_box(
    terrain: Terrain, x: float, y: float, bottom: float, length: float, width: float, height: float
) -> None:
    """A box with its bottom face at ``bottom`` centred on (x, y)."""
    if length <= 0 or width <= 0 or height <= 0:
        return
    half = [length / 2, width / 2, height / 2]
    shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=terrain.client)
    terrain.shapes.append(shape)
    terrain.top = max(terrain.top, bottom + height)
    _add_static(terrain, shape, (x, y, bottom + height / 2))


def _add_rough(terrain: Terrain, feature: ResolvedFeature, x0: float) -> None:
    """A height field of cells uniform in [0, height], zero along its border."""
    cell = feature["cell"]
    rows = max(3, math.ceil(feature["length"] / cell) + 1)
    cols = max(3, math.ceil(feature["width"] / cell) + 1)
    rng = np.random.Generator(np.random.PCG64(int(feature["seed"])))
    heights = rng.uniform(0.0, feature["height"], size=(cols, rows))
    heights[0, :] = heights[-1, :] = heights[:, 0] = heights[:, -1] = 0.0
    shape = p.createCollisionShape(
        p.GEOM_HEIGHTFIELD,
        meshScale=[cell, cell, 1.0],
        heightfieldData=heights.ravel().tolist(),  # row-major: index = x + y * rows
        numHeightfieldRows=rows,
        numHeightfieldColumns=cols,
        physicsClientId=terrain.client,
    )
    terrain.shapes.append(shape)
    # pybullet centres a height field between its lowest and highest value.
    centre_z = terrain.level_at(x0) + 0.5 * (heights.min() + heights.max())
    terrain.top = max(terrain.top, terrain.level_at(x0) + float(heights.max()))
    _add_static(terrain, shape, (x0 + 0.5 * (rows - 1) * cell, 0.0, centre_z))
