"""Bullet's ray-vs-plane hit fraction, reproduced bit for bit (compiled with numba).

pybullet (double precision) casts a ray against a ``GEOM_PLANE`` body by building two
triangles around the ray's bounding box and intersecting them (``btStaticPlaneShape::
processAllTriangles`` and ``btTriangleRaycastCallback::processTriangle``). For an upward
plane (normal +z, constant 0) on a body at (0, 0, level) with no rotation, every term of
that arithmetic that is not an exact zero is repeated here in the same order, so the
fraction is the one ``rayTestBatch`` returns (tests/test_sim_foot_sensor.py checks it
against the real call over many rays). Casting costs about 2 us a ray through
``rayTestBatch``; this costs a fraction of that, and the foot sensor needs only the
nearest ray of a fan. numba compiles plain IEEE double arithmetic in the order written
(no fused multiply-add, no reordering), so the compiled function gives the same bits as
the same formula in Python floats.
"""

from __future__ import annotations

import math

import numba


@numba.njit(cache=True, error_model="numpy")
def plane_hit_fraction(
    sx: float, sy: float, sz: float, ex: float, ey: float, ez: float, level: float
) -> float:
    """Fraction along start (sx, sy, sz) -> end (ex, ey, ez) where the ray meets the plane
    z = ``level``, or 1.0 for a miss (Bullet reports a miss as 1.0; a hit exactly at the
    end is a miss too)."""
    # world -> plane body frame: only z moves (the basis is the identity)
    sz = sz - level
    ez = ez - level
    # the ray's bounding box: its centre and the length of its half diagonal
    low_x, high_x = (ex, sx) if ex < sx else (sx, ex)
    low_y, high_y = (ey, sy) if ey < sy else (sy, ey)
    low_z, high_z = (ez, sz) if ez < sz else (sz, ez)
    half_x = (high_x - low_x) * 0.5
    half_y = (high_y - low_y) * 0.5
    half_z = (high_z - low_z) * 0.5
    radius = math.sqrt(half_x * half_x + half_y * half_y + half_z * half_z)
    centre_x = (high_x + low_x) * 0.5
    centre_y = (high_y + low_y) * 0.5
    # z of the (unnormalised) triangle normal: the triangles' x and y edge products
    normal = ((centre_x - radius) - (centre_x + radius)) * (
        (centre_y + radius) - (centre_y - radius)
    )
    above = normal * sz
    below = normal * ez
    if above * below >= 0.0:
        return 1.0  # both ends on one side
    fraction = above / (above - below)
    return fraction if fraction < 1.0 else 1.0
