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
from collections.abc import Sequence

import numba
import numpy as np

from sim._pybullet import pybullet as p
from sim.buffers import rows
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


@numba.njit(cache=True, error_model="numpy")
def rotation_matrix(qx: float, qy: float, qz: float, qw: float) -> tuple[float, ...]:
    """Row-major rotation matrix of an xyzw quaternion, in Bullet's arithmetic
    (``b3Matrix3x3::setRotation``, which ``getMatrixFromQuaternion`` runs): the same bits
    as that call, for any quaternion, normalised or not."""
    d = qx * qx + qy * qy + qz * qz + qw * qw
    s = 2.0 / d
    xs, ys, zs = qx * s, qy * s, qz * s
    wx, wy, wz = qw * xs, qw * ys, qw * zs
    xx, xy, xz = qx * xs, qx * ys, qx * zs
    yy, yz, zz = qy * ys, qy * zs, qz * zs
    return (
        1.0 - (yy + zz), xy - wz, xz + wy,
        xy + wz, 1.0 - (xx + zz), yz - wx,
        xz - wy, yz + wx, 1.0 - (xx + yy),
    )  # fmt: skip


class FootSensors:
    """Ray fans of all feet of one robot; :meth:`read` gives one reading per foot.

    Over bare ground (the terrain's plane, farther than ``length + SOLID_SLACK`` in x from
    every box and height field) a foot's reading is computed, not cast: the nearest ray of
    the fan meets the plane first, and :func:`~sim.plane_ray.plane_hit_fraction` repeats
    Bullet's arithmetic for it, so the reading is bit for bit the one the rays give. Feet
    near other terrain bodies cast their rays (Bullet's ray test against boxes is an
    iterative convex cast, not worth imitating).

    The work on the link frames (rotation matrices, cap centres, the fan in world axes, the
    plane readings) is one compiled function, :func:`read_feet`, in plain float arithmetic in
    a fixed order: a numpy matrix product would go through BLAS, whose rounding depends on
    the CPU's kernel (FMA or not: OpenBLAS' Haswell and Sandybridge kernels give different
    bits), so readings, and trials, would differ between machines. In Python the same work
    cost 8 us per net step on one foot and 45 us on six, cold after stepSimulation."""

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
        self._scale = self.length / self.range
        self._sensor = np.zeros(sensor_size(n_feet, self.n_rays))
        """What :func:`read_feet` reads and writes besides the frames, in one buffer
        (:func:`sensor_views`)."""
        self._params, self._centres, self._matrices, self._rays = sensor_views(self._sensor, n_feet)
        """The kernel's scalars, in PARAMS order (floor and reach set by set_terrain); per
        foot, written by read_feet: cap centre and rotation matrix; every ray scaled to its
        length, in the tibia frame."""
        self._rays[:] = self.directions * self.length
        self._params[OFFSET] = self.centre[2]  # the cap centre lies on the tibia's axis
        self._params[TIE] = 1e-9 * self.length
        self._params[SCALE] = self._scale
        self._params[FULL] = self.full
        self._cast_feet = np.zeros(n_feet, dtype=np.bool_)
        """Per foot, written by read_feet: whether its rays must be cast."""
        self._ends = np.zeros((n_feet, self.n_rays, 3))
        self.set_terrain(0.0, float("inf"), [])

    def set_terrain(
        self,
        floor: float,
        top: float,
        solids: Sequence[tuple[Sequence[float], Sequence[float]]],
    ) -> None:
        """The terrain the rays can meet: the plane's level ``floor``, the highest point
        ``top`` and the bounding boxes (min, max corners) of every other terrain body."""
        self._params[FLOOR] = floor
        self._params[REACH] = top + self.length
        margin = self.length + SOLID_SLACK
        zones: list[list[float]] = []
        for low, high in sorted(solids, key=lambda box: box[0][0]):
            start, end = low[0] - margin, high[0] + margin
            if zones and start <= zones[-1][1]:
                zones[-1][1] = max(zones[-1][1], end)
            else:
                zones.append([start, end])
        self._zones = np.array(zones, dtype=float).reshape(-1, 2).T.copy()
        """Row 0 the start, row 1 the end (x) of each zone where feet cast, sorted."""
        self.kernel_args = (self._sensor, self._zones, self._cast_feet)
        """What :func:`read_feet` needs after the frames, the flag and the readings."""

    def read(self, frames: np.ndarray, out: np.ndarray, *, cast_all: bool = False) -> None:
        """Fill ``out`` with each foot's reading from the tibia link frames ``frames``: one
        row per foot, position (x, y, z) then orientation quaternion (x, y, z, w), as
        ``World.foot_frames`` holds them. A foot whose cap centre is more than the ray length
        above the terrain's top reads 0 without casting (what the rays would give).
        ``cast_all`` casts every ray of every foot (the reference the shortcuts must equal)."""
        if read_feet(frames, cast_all, out, *self.kernel_args):
            self.cast_marked(out)

    def cast_marked(self, out: np.ndarray) -> None:
        """Readings of the feet :func:`read_feet` marked, by casting their rays in one call."""
        feet = np.flatnonzero(self._cast_feet)
        rays = self.n_rays
        _ray_ends(self._centres, self._matrices, self._rays, self._ends)
        hits = p.rayTestBatch(
            np.repeat(self._centres[feet], rays, axis=0).tolist(),
            self._ends[feet].reshape(-1, 3).tolist(),
            collisionFilterMask=TERRAIN_GROUP,
            numThreads=1,  # 0 (all threads) measured slower at 42 rays: 46 vs 39 us
            physicsClientId=self.client,
        )
        # Closeness falls with the hit fraction (a miss reports 1.0, i.e. closeness 0), so
        # the nearest ray of each foot gives its reading.
        fractions = [hit[2] for hit in hits]
        scale, full = self._scale, self.full
        for k, foot in enumerate(feet.tolist()):
            closeness = (1.0 - min(fractions[k * rays : (k + 1) * rays])) * scale
            out[foot] = full * (closeness if closeness < 1.0 else 1.0)


CAST = -1.0
"""What :func:`_over_plane` returns for a foot whose rays must be cast (readings are >= 0)."""
PARAMS = ("offset", "floor", "reach", "tie", "scale", "full")
"""The scalars of :func:`read_feet`, in one array: z of the cap centre in the tibia frame,
the plane's level, the highest z a cap centre can have and still reach terrain, the
distance (ul) within which ray ends count as tied for lowest, range to closeness, and the
full reading."""
OFFSET, FLOOR, REACH, TIE, SCALE, FULL = range(len(PARAMS))
N_PARAMS = len(PARAMS)


def sensor_size(n_feet: int, n_rays: int) -> int:
    """Length of the buffer :func:`read_feet` works in, for these feet and rays per foot."""
    return N_PARAMS + 12 * n_feet + 3 * n_rays


@numba.njit(cache=True)
def sensor_views(
    sensor: np.ndarray, n_feet: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """The sensor buffer's parts, as views: the scalars (PARAMS order), the cap centres
    (feet, 3), the rotation matrices (feet, 9, row-major) and the rays (rays, 3)."""
    centres = N_PARAMS
    matrices = centres + 3 * n_feet
    rays = matrices + 9 * n_feet
    return (
        sensor[:centres],
        rows(sensor, centres, n_feet, 3),
        rows(sensor, matrices, n_feet, 9),
        rows(sensor, rays, (sensor.shape[0] - rays) // 3, 3),
    )


@numba.njit(cache=True, error_model="numpy")
def read_feet(
    frames: np.ndarray,
    cast_all: bool,
    out: np.ndarray,
    sensor: np.ndarray,
    zones: np.ndarray,
    cast: np.ndarray,
) -> int:
    """Readings of the feet whose rays can meet only the plane; the others are marked in
    ``cast`` (their count is returned). Writes each foot's cap centre and rotation matrix
    into the sensor buffer (:func:`sensor_views`). ``cast_all`` marks every foot (the cast
    reference)."""
    params, centres, matrices, rays = sensor_views(sensor, frames.shape[0])
    offset, floor, tie = params[OFFSET], params[FLOOR], params[TIE]
    reach = np.inf if cast_all else params[REACH]
    scale, full = params[SCALE], params[FULL]
    n_cast = 0
    for foot in range(frames.shape[0]):
        px, py, pz, qx, qy, qz, qw = frames[foot]
        matrix = rotation_matrix(qx, qy, qz, qw)
        for k in range(9):
            matrices[foot, k] = matrix[k]
        cx = px + matrix[2] * offset
        cy = py + matrix[5] * offset
        cz = pz + matrix[8] * offset
        centres[foot, 0], centres[foot, 1], centres[foot, 2] = cx, cy, cz
        cast[foot] = False
        if not cz <= reach:
            out[foot] = 0.0
            continue
        reading = CAST
        if not (cast_all or _near_solid(zones, cx)):
            reading = _over_plane(cx, cy, cz, matrix, rays, floor, tie, scale, full)
        if reading == CAST:
            cast[foot] = True
            n_cast += 1
        else:
            out[foot] = reading
    return n_cast


@numba.njit(cache=True, inline="always")
def _near_solid(zones: np.ndarray, x: float) -> bool:
    k = np.searchsorted(zones[0], x, side="right") - 1
    return k >= 0 and x <= zones[1, k]


@numba.njit(cache=True, error_model="numpy", inline="always")
def _over_plane(
    cx: float,
    cy: float,
    cz: float,
    matrix: tuple[float, ...],
    rays: np.ndarray,
    floor: float,
    tie: float,
    scale: float,
    full: float,
) -> float:
    """The reading of a foot whose rays can meet only the plane, or CAST when its centre
    lies exactly on the plane (then the rays are cast)."""
    m20, m21, m22 = matrix[6], matrix[7], matrix[8]
    n = rays.shape[0]
    drops = np.empty(n)
    for ray in range(n):
        drops[ray] = m20 * rays[ray, 0] + m21 * rays[ray, 1] + m22 * rays[ray, 2]
    height = cz - floor
    # The ray that meets the plane first: from above, the one ending lowest; from below
    # (a foot sunk deeper than its radius), the one ending highest. Near-ties are all
    # computed exactly.
    if height > 0.0:
        lowest = drops[0]
        for ray in range(1, n):
            if drops[ray] < lowest:
                lowest = drops[ray]
        if (cz + lowest) - floor > 0.0:
            return 0.0  # even the lowest ray ends above the plane: every ray misses
        limit, below = lowest + tie, True
    elif height < 0.0:
        highest = drops[0]
        for ray in range(1, n):
            if drops[ray] > highest:
                highest = drops[ray]
        if (cz + highest) - floor < 0.0:
            return 0.0  # even the highest ray ends below the plane: every ray misses
        limit, below = highest - tie, False
    else:
        return CAST
    fraction = 1.0
    for ray in range(n):
        if (drops[ray] <= limit) if below else (drops[ray] >= limit):
            ex, ey, ez = _ray_end(cx, cy, cz, matrix, rays[ray])
            hit = plane_hit_fraction(cx, cy, cz, ex, ey, ez, floor)
            if hit < fraction:
                fraction = hit
    closeness = (1.0 - fraction) * scale
    return full * (closeness if closeness < 1.0 else 1.0)


@numba.njit(cache=True, error_model="numpy")
def _ray_ends(centres: np.ndarray, matrices: np.ndarray, rays: np.ndarray, out: np.ndarray) -> None:
    """Where each foot's rays end in world axes, (feet, rays, 3): the cast rays."""
    for foot in range(centres.shape[0]):
        cx, cy, cz = centres[foot]
        m = matrices[foot]
        matrix = (m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8])
        for ray in range(rays.shape[0]):
            out[foot, ray, 0], out[foot, ray, 1], out[foot, ray, 2] = _ray_end(
                cx, cy, cz, matrix, rays[ray]
            )


@numba.njit(cache=True, error_model="numpy", inline="always")
def _ray_end(
    cx: float, cy: float, cz: float, matrix: tuple[float, ...], ray: np.ndarray
) -> tuple[float, float, float]:
    """Where a ray (tibia frame) from the cap centre ends in world axes; the one formula
    both the cast and the computed readings use."""
    m00, m01, m02, m10, m11, m12, m20, m21, m22 = matrix
    x, y, z = ray[0], ray[1], ray[2]
    return (
        cx + (m00 * x + m01 * y + m02 * z),
        cy + (m10 * x + m11 * y + m12 * z),
        cz + (m20 * x + m21 * y + m22 * z),
    )
