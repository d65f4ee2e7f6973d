"""The feet's link frames by forward kinematics, from the base pose and the joint positions.

``getLinkStates`` (without ``computeForwardKinematics``) answers from the link transforms
Bullet cached at the start of the last physics step, before it moved the joints, and its
link frames come back rounded to float32 (pybullet's client computes them in float). This
is the same chain as ``btMultiBody::forwardKinematics`` (every link from its parent's
centre-of-mass frame, the joint's parent frame, the joint's rotation or slide, its own
inertial offset), in double precision, on the positions ``getJointStates`` has just read:
it agrees with Bullet's own recomputed centre-of-mass frames to about 1e-16 and saves the
query (about 5 us per net update on the hexapod, plus unpacking its answer).

The constants come from pybullet (``getJointInfo``, ``getDynamicsInfo``) once per robot
build, one row per link (:data:`COLUMNS`), in link order: a parent precedes its children.
"""

from __future__ import annotations

from collections.abc import Sequence

import numba
import numpy as np

from sim._pybullet import pybullet as p

COLUMNS = ("parent", "slide", "position", "foot", "joint xyz", "joint quaternion xyzw", "axis xyz",
           "inertial xyz", "inertial quaternion xyzw")  # fmt: skip
"""A link's row: parent link (-1: the base), 1.0 for a prismatic joint (else revolute), the
index of its joint position among the joint states read, the foot it is (-1: none), the
joint frame in the parent's centre-of-mass frame, the joint axis (in the joint frame),
and the link's centre of mass in its own frame."""
ROW = 4 + 3 + 4 + 3 + 3 + 4


def link_table(
    client: int, body: int, state_joints: Sequence[int], feet: Sequence[int]
) -> np.ndarray:
    """The kinematic rows (:data:`COLUMNS`) of every link of ``body``; ``state_joints`` are
    the joints whose positions the state read gets, in its order, ``feet`` the foot links."""
    n = p.getNumJoints(body, physicsClientId=client)
    table = np.zeros((n, ROW))
    for link in range(n):
        info = p.getJointInfo(body, link, physicsClientId=client)
        inertial = p.getDynamicsInfo(body, link, physicsClientId=client)
        kind, axis, position, turn, parent = info[2], info[13], info[14], info[15], info[16]
        if kind not in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC) or link not in state_joints:
            raise ValueError(
                f"link {link}: forward kinematics needs a read revolute or slider joint"
            )
        x, y, z, w = turn  # getJointInfo gives the parent-to-joint rotation inverted
        table[link] = (
            parent,
            float(kind == p.JOINT_PRISMATIC),
            list(state_joints).index(link),
            list(feet).index(link) if link in feet else -1,
            *position,
            -x, -y, -z, w,
            *axis,
            *inertial[3],
            *inertial[4],
        )  # fmt: skip
    return table


@numba.njit(cache=True, inline="always")
def _multiply(a: tuple, b: tuple) -> tuple[float, float, float, float]:
    """Quaternion product a b (xyzw)."""
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    )


@numba.njit(cache=True, inline="always")
def _rotate(q: tuple, x: float, y: float, z: float) -> tuple[float, float, float]:
    """The vector (x, y, z) turned by the unit quaternion q."""
    qx, qy, qz, qw = q
    # v + 2 w (u x v) + 2 u x (u x v), u the vector part
    tx = 2.0 * (qy * z - qz * y)
    ty = 2.0 * (qz * x - qx * z)
    tz = 2.0 * (qx * y - qy * x)
    return (
        x + qw * tx + (qy * tz - qz * ty),
        y + qw * ty + (qz * tx - qx * tz),
        z + qw * tz + (qx * ty - qy * tx),
    )


@numba.njit(cache=True, error_model="numpy")
def foot_frames(table: np.ndarray, base: tuple, positions: tuple, frames: np.ndarray) -> None:
    """Write each foot's link frame (position, quaternion xyzw) into ``frames``, from the
    base's centre-of-mass pose ``base`` ((x, y, z), (x, y, z, w)) and the joint positions
    ``positions`` (in :func:`link_table`'s ``state_joints`` order)."""
    origin, turn = base
    scratch = np.empty((table.shape[0], 7))  # each link's centre-of-mass frame
    for link in range(table.shape[0]):
        row = table[link]
        parent = int(row[0])
        if parent < 0:
            px, py, pz = origin[0], origin[1], origin[2]
            pq = (turn[0], turn[1], turn[2], turn[3])
        else:
            px, py, pz = scratch[parent, 0], scratch[parent, 1], scratch[parent, 2]
            pq = (scratch[parent, 3], scratch[parent, 4], scratch[parent, 5], scratch[parent, 6])
        q = positions[int(row[2])]
        dx, dy, dz = _rotate(pq, row[4], row[5], row[6])
        fx, fy, fz = px + dx, py + dy, pz + dz
        fq = _multiply(pq, (row[7], row[8], row[9], row[10]))
        ax, ay, az = row[11], row[12], row[13]
        if row[1] > 0.0:  # slide along the axis
            dx, dy, dz = _rotate(fq, ax * q, ay * q, az * q)
            fx, fy, fz = fx + dx, fy + dy, fz + dz
        else:  # turn about the (unit) axis
            s = np.sin(0.5 * q)
            fq = _multiply(fq, (ax * s, ay * s, az * s, np.cos(0.5 * q)))
        foot = int(row[3])
        if foot >= 0:
            frames[foot, 0], frames[foot, 1], frames[foot, 2] = fx, fy, fz
            frames[foot, 3], frames[foot, 4], frames[foot, 5], frames[foot, 6] = fq
        dx, dy, dz = _rotate(fq, row[14], row[15], row[16])
        cq = _multiply(fq, (row[17], row[18], row[19], row[20]))
        scratch[link, 0], scratch[link, 1], scratch[link, 2] = fx + dx, fy + dy, fz + dz
        scratch[link, 3], scratch[link, 4], scratch[link, 5], scratch[link, 6] = cq
