"""The thesis' foot contact sensor: a short-range infrared distance sensor under the foot.

Modelled as a fan of rays in a cone around the tibia's axis, starting at the centre of
the foot cap. Each ray that meets terrain within ``radius + range`` gives a closeness
1 - (distance beyond the foot surface) / range; the reading is ``full_reading`` times the
largest closeness: 0 with nothing within range, ``full_reading`` (0.5) at full contact.
Over bare ground the reading is computed exactly as the rays would give it; elsewhere the
feet's rays are cast in one ``rayTestBatch`` call per net step.
"""

from __future__ import annotations

import math
from bisect import bisect_right
from collections.abc import Sequence

import numpy as np

from sim._pybullet import pybullet as p
from sim.morphology import Morphology
from sim.plane_ray import plane_hit_fraction
from sim.robot import TERRAIN_GROUP

SOLID_SLACK = 0.005
"""ul beyond a box's or height field's bounding box where its feet still cast rays. Bullet
reported no ray hit farther than 3e-5 from a box (50,000 random rays); this is 150 times that."""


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
    """Ray fans of all feet of one robot; :meth:`read` gives one reading per foot.

    Over bare ground (the terrain's plane, farther than ``length + SOLID_SLACK`` in x from
    every box and height field) a foot's reading is computed, not cast: the nearest ray of
    the fan meets the plane first, and :func:`~sim.plane_ray.plane_hit_fraction` repeats
    Bullet's arithmetic for it, so the reading is bit for bit the one the rays give. Feet
    near other terrain bodies cast their rays (Bullet's ray test against boxes is an
    iterative convex cast, not worth imitating).

    The fan is turned into world axes in plain float arithmetic, in a fixed order: a numpy
    matrix product goes through BLAS, whose rounding depends on the CPU's kernel (FMA or
    not: OpenBLAS' Haswell and Sandybridge kernels give different bits), so readings, and
    trials, would differ between machines; it also cost 7 us per net step, cold after
    stepSimulation, on one foot."""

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
        self._offset = float(self.centre[2])
        """z of the cap centre in the tibia frame (the centre lies on the tibia's axis)."""
        self._rays = [tuple(ray) for ray in (self.directions * self.length).tolist()]
        """Every ray scaled to its length, in the tibia frame."""
        self._scale = self.length / self.range
        # rays whose end lies this close (ul) above the lowest end may be the nearest hit
        self._tie = 1e-9 * self.length
        self.set_terrain(0.0, float("inf"), [])

    def set_terrain(
        self,
        floor: float,
        top: float,
        solids: Sequence[tuple[Sequence[float], Sequence[float]]],
    ) -> None:
        """The terrain the rays can meet: the plane's level ``floor``, the highest point
        ``top`` and the bounding boxes (min, max corners) of every other terrain body."""
        self._floor = floor
        self._reach = top + self.length
        margin = self.length + SOLID_SLACK
        zones: list[list[float]] = []
        for low, high in sorted(solids, key=lambda box: box[0][0]):
            start, end = low[0] - margin, high[0] + margin
            if zones and start <= zones[-1][1]:
                zones[-1][1] = max(zones[-1][1], end)
            else:
                zones.append([start, end])
        self._zone_starts = [zone[0] for zone in zones]
        self._zone_ends = [zone[1] for zone in zones]

    def read(
        self,
        positions: Sequence[Sequence[float]],
        matrices: Sequence[Sequence[float]],
        out: np.ndarray,
        *,
        cast_all: bool = False,
    ) -> None:
        """Fill ``out`` with each foot's reading from tibia link frames: positions (x, y, z)
        and row-major rotation matrices (9 numbers, as ``getMatrixFromQuaternion`` gives
        them). A foot whose cap centre is more than the ray length above the terrain's top
        reads 0 without casting (what the rays would give). ``cast_all`` casts every ray of
        every foot (the reference the shortcuts must equal)."""
        reach = float("inf") if cast_all else self._reach
        offset = self._offset
        cast: list[tuple[int, tuple[float, float, float], Sequence[float]]] = []
        for foot, ((px, py, pz), matrix) in enumerate(zip(positions, matrices, strict=True)):
            cz = pz + matrix[8] * offset
            if not cz <= reach:
                out[foot] = 0.0
                continue
            centre = (px + matrix[2] * offset, py + matrix[5] * offset, cz)
            if cast_all or self._near_solid(centre[0]):
                cast.append((foot, centre, matrix))
                continue
            reading = self._over_plane(centre, matrix)
            if reading is None:
                cast.append((foot, centre, matrix))
            else:
                out[foot] = reading
        if cast:
            self._cast(cast, out)

    def _near_solid(self, x: float) -> bool:
        k = bisect_right(self._zone_starts, x) - 1
        return k >= 0 and x <= self._zone_ends[k]

    def _over_plane(
        self, centre: tuple[float, float, float], matrix: Sequence[float]
    ) -> float | None:
        """The reading of a foot whose rays can meet only the plane, or None when its centre
        lies exactly on the plane (then the rays are cast)."""
        cz = centre[2]
        floor = self._floor
        _, _, _, _, _, _, m20, m21, m22 = matrix
        drops = [m20 * x + m21 * y + m22 * z for x, y, z in self._rays]
        height = cz - floor
        # The ray that meets the plane first: from above, the one ending lowest; from below
        # (a foot sunk deeper than its radius), the one ending highest. Near-ties are all
        # computed exactly.
        if height > 0.0:
            lowest = min(drops)
            if (cz + lowest) - floor > 0.0:
                return 0.0  # even the lowest ray ends above the plane: every ray misses
            tie = lowest + self._tie
            rays = [ray for ray, drop in enumerate(drops) if drop <= tie]
        elif height < 0.0:
            highest = max(drops)
            if (cz + highest) - floor < 0.0:
                return 0.0  # even the highest ray ends below the plane: every ray misses
            tie = highest - self._tie
            rays = [ray for ray, drop in enumerate(drops) if drop >= tie]
        else:
            return None
        fraction = 1.0
        for ray in rays:
            end = _ray_end(centre, matrix, self._rays[ray])
            fraction = min(fraction, plane_hit_fraction(centre, end, floor))
        closeness = (1.0 - fraction) * self._scale
        return self.full * (closeness if closeness < 1.0 else 1.0)

    def _cast(self, feet: list, out: np.ndarray) -> None:
        """Cast the rays of ``feet`` (foot, cap centre, rotation matrix) in one call."""
        rays = self.n_rays
        starts = [centre for _, centre, _ in feet for _ in range(rays)]
        ends = [_ray_end(centre, matrix, ray) for _, centre, matrix in feet for ray in self._rays]
        hits = p.rayTestBatch(
            starts,
            ends,
            collisionFilterMask=TERRAIN_GROUP,
            numThreads=1,  # 0 (all threads) measured slower at 42 rays: 46 vs 39 us
            physicsClientId=self.client,
        )
        # Closeness falls with the hit fraction (a miss reports 1.0, i.e. closeness 0), so
        # the nearest ray of each foot gives its reading.
        fractions = [hit[2] for hit in hits]
        scale, full = self._scale, self.full
        for k, (foot, _, _) in enumerate(feet):
            closeness = (1.0 - min(fractions[k * rays : (k + 1) * rays])) * scale
            out[foot] = full * (closeness if closeness < 1.0 else 1.0)


def _ray_end(
    centre: tuple[float, float, float], matrix: Sequence[float], ray: tuple[float, float, float]
) -> tuple[float, float, float]:
    """Where a ray (tibia frame) from the cap centre ends in world axes; the one formula
    both the cast and the computed readings use."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = matrix
    x, y, z = ray
    return (
        centre[0] + (m00 * x + m01 * y + m02 * z),
        centre[1] + (m10 * x + m11 * y + m12 * z),
        centre[2] + (m20 * x + m21 * y + m22 * z),
    )
