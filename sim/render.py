"""Headless frames with pybullet's software renderer (TinyRenderer); analysis writes them.

A camera tracks the body and frames the whole robot: its distance is set, on the first
frame, from the sphere around the robot's bounding box (every link), so a rail leg, the
thesis hexapod and the larger AMOS body all fill the picture without being cut off.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from nets.errors import InputError
from nets.yamlio import suggest
from sim._pybullet import pybullet as p

CAMERAS = {"follow": (35.0, -30.0), "side": (0.0, -8.0), "top": (0.0, -89.0)}
"""Camera name -> (yaw, pitch) in degrees, pybullet's convention (yaw 0 looks along +y
from the -y side, the right side of the robot; pitch below 0 looks down). 'follow' is a
three-quarter view from the front right and above, 'side' the right side at body height,
'top' straight down; all three track the body as it walks."""
FIELD_OF_VIEW = 40.0
"""Vertical field of view in degrees."""
BODY_COLOUR = (0.85, 0.45, 0.15, 1.0)
LEG_COLOUR = (0.25, 0.27, 0.32, 1.0)
"""The robot is built without colours (white, like the ground's tiles); frames paint the
body orange and the legs dark so that the robot stands out from every side."""
MARGIN = 1.0
"""Distance beyond the one at which the robot's bounding sphere just fits the picture."""
FRAME_SECONDS = 0.04
"""Simulated seconds per video frame at least (25 frames a second at most)."""
SIZE_LIMITS = (16, 4096)
"""Smallest and largest frame width and height in pixels."""


def check_camera(name: str) -> str:
    """``name`` if it is a known camera; an InputError naming the choices otherwise."""
    if name not in CAMERAS:
        choices = list(CAMERAS)
        raise InputError(
            f"unknown camera {name!r}{suggest(name, choices)}; expected {'|'.join(choices)}",
            key="--camera",
        )
    return name


def parse_size(text: str) -> tuple[int, int]:
    """(width, height) from 'WxH' (640x480); an InputError for anything else."""
    low, high = SIZE_LIMITS
    width, sep, height = str(text).lower().partition("x")
    if not (sep and width.isdigit() and height.isdigit()):
        raise InputError(f"--size: expected WIDTHxHEIGHT such as 640x480, got {text!r}")
    size = int(width), int(height)
    if not all(low <= n <= high for n in size):
        raise InputError(f"--size: width and height must be {low} to {high} pixels, got {text}")
    return size


def frame_every(world) -> int:
    """Net steps per frame: every net step at the thesis' 10 Hz, every second one at
    AMOS' 50 Hz (FRAME_SECONDS)."""
    net_dt = world.options.time_step * world.physics_steps_per_net_step
    return max(1, round(FRAME_SECONDS / net_dt))


@dataclass(kw_only=True)
class FrameRecorder:
    """Renders a frame every ``every`` net steps (an ``on_step`` of the executor)."""

    width: int = 480
    height: int = 360
    every: int = 1
    """Net steps per frame."""
    camera: str = "follow"
    frames: list[np.ndarray] = field(default_factory=list)
    sink: Callable[[np.ndarray], None] | None = None
    """Where each frame goes (a video file's append); None: into ``frames``."""
    radius: float | None = None
    """Radius of the sphere that must fit the picture (ul); None: measured on the first
    frame from the robot's bounding box."""
    offset: np.ndarray | None = None
    """Where the camera looks, from the body position (ul); None: the bounding box's
    centre on the first frame."""
    painted: object = None
    """The robot (``world.robot``) last painted; a reset builds a new, unpainted one."""

    def __post_init__(self) -> None:
        check_camera(self.camera)

    def __call__(self, world, t: int) -> None:
        if t % self.every == 0:
            (self.sink or self.frames.append)(self.frame(world))

    def frame(self, world) -> np.ndarray:
        """The world as the camera sees it now, RGB (height x width x 3, uint8)."""
        if self.radius is None or self.offset is None:
            centre, radius = robot_extent(world)
            self.radius = radius if self.radius is None else self.radius
            self.offset = centre - world.body_position if self.offset is None else self.offset
        if world.robot is not self.painted:
            paint(world)
            self.painted = world.robot
        target = (world.body_position + self.offset).tolist()
        yaw, pitch = CAMERAS[self.camera]
        c = world.client
        view = p.computeViewMatrixFromYawPitchRoll(
            target, self.distance(), yaw, pitch, 0.0, 2, physicsClientId=c
        )
        projection = p.computeProjectionMatrixFOV(
            FIELD_OF_VIEW, self.width / self.height, 0.01, 20.0, physicsClientId=c
        )
        image = p.getCameraImage(
            self.width,
            self.height,
            view,
            projection,
            renderer=p.ER_TINY_RENDERER,
            shadow=1,
            physicsClientId=c,
        )
        rgba = np.reshape(np.asarray(image[2], dtype=np.uint8), (self.height, self.width, 4))
        return rgba[..., :3].copy()

    def distance(self) -> float:
        """Camera distance at which the sphere of ``radius`` fits both ways, with a margin."""
        half_vertical = math.radians(FIELD_OF_VIEW / 2)
        half_horizontal = math.atan(math.tan(half_vertical) * self.width / self.height)
        assert self.radius is not None
        return MARGIN * self.radius / math.sin(min(half_vertical, half_horizontal))


def robot_extent(world) -> tuple[np.ndarray, float]:
    """Centre of the robot's bounding box over every link, and the radius of its sphere."""
    body, c = world.robot.body_id, world.client
    links = range(-1, p.getNumJoints(body, physicsClientId=c))
    boxes = [p.getAABB(body, link, physicsClientId=c) for link in links]
    low = np.min([box[0] for box in boxes], axis=0)
    high = np.max([box[1] for box in boxes], axis=0)
    return (low + high) / 2, float(np.linalg.norm(high - low) / 2)


def paint(world) -> None:
    """Colour the robot's body and legs (visual only: the physics does not see it)."""
    robot, c = world.robot, world.client
    legs = set(robot.leg_joints)
    for link in range(-1, p.getNumJoints(robot.body_id, physicsClientId=c)):
        colour = LEG_COLOUR if link in legs else BODY_COLOUR
        p.changeVisualShape(robot.body_id, link, rgbaColor=colour, physicsClientId=c)
