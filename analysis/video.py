"""Videos of rendered frames: MP4 through imageio's ffmpeg plugin (the ``video`` extra,
whose ``imageio-ffmpeg`` wheel ships the encoder: nothing is downloaded at run time), or
an animated GIF.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from analysis._figure import save_gif
from nets.errors import InputError
from nets.files import write_atomic

VIDEO_FORMATS = (".mp4", ".gif")
VIDEO_EXTRA = "pip install 'ens3[video]' (imageio and imageio-ffmpeg)"


def check_video_path(path: str | Path, size: tuple[int, int]) -> Path:
    """``path`` if a video of frames of ``size`` (width, height) can be written there; an
    InputError naming the file otherwise (unknown format, odd MP4 size, missing extra)."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in VIDEO_FORMATS:
        raise InputError(
            f"cannot write a video as {suffix or 'a file without suffix'}; "
            f"expected {' or '.join(VIDEO_FORMATS)}",
            file=path,
        )
    if suffix == ".mp4":
        if any(n % 2 for n in size):
            raise InputError(
                f"an MP4 (H.264) needs an even width and height, got {size[0]}x{size[1]}",
                file=path,
            )
        try:
            import imageio.v3  # noqa: F401
            import imageio_ffmpeg  # noqa: F401
        except ImportError:
            raise InputError(
                f"writing MP4 needs the video extra: {VIDEO_EXTRA}", file=path
            ) from None
    return path


def save_video(frames: Sequence[np.ndarray], path: str | Path, fps: float) -> Path:
    """Write RGB frames (height x width x 3, uint8) as an MP4 (H.264) or a GIF, by the
    suffix, atomically."""
    if not frames:
        raise ValueError("no frames to write")
    height, width = frames[0].shape[:2]
    path = check_video_path(path, (width, height))
    if path.suffix.lower() == ".gif":
        return save_gif(frames, path, 1.0 / fps)
    import imageio.v3 as iio

    data = iio.imwrite(
        "<bytes>",
        np.stack(frames),
        extension=".mp4",
        plugin="FFMPEG",
        fps=fps,
        codec="libx264",
        pixelformat="yuv420p",
        macro_block_size=2,  # sizes are even: never rescaled
        ffmpeg_log_level="error",
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomic(path, data)
