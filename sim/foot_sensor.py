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

from sim._pybullet import pybullet as p
from sim.morphology import Morphology
from sim.robot import TERRAIN_GROUP


def cone_directions(opening: float, rings: int = 1, per_ring: int = 6) -> np.ndarray:
    """Unit vectors of the fan in the tibia frame (its axis points down, -z).

    One ray along the axis, then ``rings`` rings of ``per_ring * ring`` rays, the last at
    the cone's edge (half the opening angle). The default, 7 rays per foot, costs about
    6 us per foot in ``rayTestBatch`` (0.9 us a ray).
    """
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


def quaternions_to_matrices(quaternions: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """(n, 4) xyzw quaternions -> (n, 3, 3) rotation matrices."""
    x, y, z, w = quaternions.T
    m = np.empty((len(quaternions), 3, 3)) if out is None else out
    m[:, 0, 0] = 1 - 2 * (y * y + z * z)
    m[:, 0, 1] = 2 * (x * y - z * w)
    m[:, 0, 2] = 2 * (x * z + y * w)
    m[:, 1, 0] = 2 * (x * y + z * w)
    m[:, 1, 1] = 1 - 2 * (x * x + z * z)
    m[:, 1, 2] = 2 * (y * z - x * w)
    m[:, 2, 0] = 2 * (x * z - y * w)
    m[:, 2, 1] = 2 * (y * z + x * w)
    m[:, 2, 2] = 1 - 2 * (x * x + y * y)
    return m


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
        # columns: the foot centre offset, then every ray scaled to its length
        self._local = np.column_stack([self.centre, self.directions.T * self.length])
        self._count = n_feet * self.n_rays

    def read(
        self,
        positions: np.ndarray,
        rotations: np.ndarray,
        out: np.ndarray,
        top: float = float("inf"),
    ) -> None:
        """Fill ``out`` with each foot's reading from tibia link frames: positions (n, 3)
        and rotation matrices (n, 3, 3). ``top`` is the highest terrain point: a foot whose
        cap centre is more than the ray length above it reads 0 without casting (the same
        reading the rays would give, for a fraction of the cost: rays are most of the
        executor's overhead). Few numpy calls: at 1-6 feet each costs more than the
        arithmetic."""
        rays = self.n_rays
        world = rotations @ self._local  # (n, 3, 1 + rays): centre offset and rays in world
        centres = positions + world[:, :, 0]
        reach = top + self.length
        cast = [foot for foot, z in enumerate(centres[:, 2].tolist()) if z <= reach]
        out[:] = 0.0
        if not cast:
            return
        if len(cast) < self.n_feet:
            world, centres = world[cast], centres[cast]
        ends = (world[:, :, 1:] + centres[:, :, None]).transpose(0, 2, 1).reshape(-1, 3)
        starts = [centre for centre in centres.tolist() for _ in range(rays)]
        hits = p.rayTestBatch(
            starts,
            ends.tolist(),
            collisionFilterMask=TERRAIN_GROUP,
            numThreads=1,  # 0 (all threads) measured slower at 42 rays: 46 vs 39 us
            physicsClientId=self.client,
        )
        # Closeness falls with the hit fraction (a miss reports 1.0, i.e. closeness 0), so
        # the nearest ray of each foot gives its reading.
        fractions = [hit[2] for hit in hits]
        scale, full = self.length / self.range, self.full
        for k, foot in enumerate(cast):
            closeness = (1.0 - min(fractions[k * rays : (k + 1) * rays])) * scale
            out[foot] = full * (closeness if closeness < 1.0 else 1.0)
