"""The thesis' foot contact sensor: a short-range infrared distance sensor under the foot.

Modelled as a fan of rays in a cone around the tibia's axis, starting at the centre of
the foot cap. Each ray that meets terrain within ``radius + range`` gives a closeness
1 - (distance beyond the foot surface) / range; the reading is ``full_reading`` times the
largest closeness: 0 with nothing within range, ``full_reading`` (0.5) at full contact.
All feet are cast in one ``rayTestBatch`` call per net step.
"""

from __future__ import annotations

import math

import numpy as np
import pybullet as p

from sim.morphology import Morphology
from sim.robot import TERRAIN_GROUP


def cone_directions(opening: float, rings: int = 2, per_ring: int = 6) -> np.ndarray:
    """Unit vectors of the fan in the tibia frame (its axis points down, -z)."""
    directions = [(0.0, 0.0, -1.0)]
    for ring in range(1, rings + 1):
        tilt = 0.5 * opening * ring / rings
        count = per_ring * ring
        for k in range(count):
            phi = 2 * math.pi * k / count
            directions.append(
                (math.sin(tilt) * math.cos(phi), math.sin(tilt) * math.sin(phi), -math.cos(tilt))
            )
    return np.array(directions)


def quaternions_to_matrices(quaternions: np.ndarray) -> np.ndarray:
    """(n, 4) xyzw quaternions -> (n, 3, 3) rotation matrices."""
    x, y, z, w = quaternions.T
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)], -1),
            np.stack([2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)], -1),
            np.stack([2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)], -1),
        ],
        axis=1,
    )


class FootSensors:
    """Ray fans of all feet of one robot; :meth:`read` gives one reading per foot."""

    def __init__(self, client: int, morph: Morphology, n_feet: int) -> None:
        self.client = client
        tibia = morph.segments["tibia"]
        self.centre = np.array([0.0, 0.0, -(tibia.length - tibia.radius)])
        self.radius = tibia.radius
        self.range = morph.foot.sensor_range
        self.full = morph.foot.sensor_full_reading
        self.directions = cone_directions(morph.foot.sensor_opening)
        self.length = self.radius + self.range
        self.n_feet = n_feet
        self.n_rays = len(self.directions)
        self._fraction = np.empty(n_feet * self.n_rays)

    def read(self, positions: np.ndarray, orientations: np.ndarray, out: np.ndarray) -> None:
        """Fill ``out`` with each foot's reading from tibia link frames (n, 3) and (n, 4)."""
        rot = quaternions_to_matrices(orientations)
        centres = positions + rot @ self.centre
        rays = np.einsum("nij,rj->nri", rot, self.directions) * self.length
        starts = np.repeat(centres, self.n_rays, axis=0)
        ends = starts + rays.reshape(-1, 3)
        hits = p.rayTestBatch(
            starts.tolist(),
            ends.tolist(),
            collisionFilterMask=TERRAIN_GROUP,
            physicsClientId=self.client,
        )
        fraction = self._fraction
        for i, hit in enumerate(hits):
            fraction[i] = hit[2] if hit[0] >= 0 else 1.0
        beyond = fraction * self.length - self.radius
        closeness = np.clip(1.0 - beyond / self.range, 0.0, 1.0)
        closeness[fraction >= 1.0] = 0.0
        np.max(closeness.reshape(self.n_feet, self.n_rays), axis=1, out=out)
        out *= self.full
