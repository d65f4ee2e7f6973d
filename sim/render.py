"""Headless frames with pybullet's software renderer (TinyRenderer); analysis writes them."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sim._pybullet import pybullet as p


@dataclass(kw_only=True)
class GifRecorder:
    """Renders a frame every ``every`` net steps, following the body; writes an animated GIF."""

    width: int = 320
    height: int = 240
    every: int = 2
    """Net steps per frame (the default 2 gives 5 frames per simulated second)."""
    distance: float = 0.45
    frames: list[np.ndarray] = field(default_factory=list)

    def __call__(self, world, t: int) -> None:
        if t % self.every:
            return
        x, _, z = world.body_position
        target = [x, 0.0, max(z - 0.03, 0.0)]
        eye = [x + 0.5 * self.distance, -self.distance, z + 0.5 * self.distance]
        view = p.computeViewMatrix(eye, target, [0, 0, 1], physicsClientId=world.client)
        projection = p.computeProjectionMatrixFOV(
            40, self.width / self.height, 0.01, 5.0, physicsClientId=world.client
        )
        image = p.getCameraImage(
            self.width,
            self.height,
            view,
            projection,
            renderer=p.ER_TINY_RENDERER,
            physicsClientId=world.client,
        )
        rgba = np.reshape(np.asarray(image[2], dtype=np.uint8), (self.height, self.width, 4))
        self.frames.append(rgba[..., :3].copy())
