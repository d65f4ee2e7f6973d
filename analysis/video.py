"""Videos of rendered frames: MP4 through imageio's ffmpeg plugin (the ``video`` extra,
whose ``imageio-ffmpeg`` wheel ships the encoder: nothing is downloaded at run time), or
an animated GIF.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np

from analysis._figure import save_gif
from nets.errors import InputError
from nets.files import file_mode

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


class VideoFile:
    """A video written frame by frame, complete on :meth:`close` (atomically: a reader sees
    no file or the whole video). MP4 frames go to the encoder as they come (1000 frames of
    480x360 would hold half a gigabyte); GIF frames are kept until the end."""

    def __init__(self, path: str | Path, size: tuple[int, int], fps: float) -> None:
        self.path = check_video_path(path, size)
        self.fps = fps
        self.frames: list[np.ndarray] = []
        self._partial: Path | None = None
        self._writer = None
        if self.path.suffix.lower() == ".mp4":
            import imageio.v2 as imageio

            self.path.parent.mkdir(parents=True, exist_ok=True)
            fd, name = tempfile.mkstemp(
                dir=self.path.parent, prefix=f".{self.path.name}.", suffix=".mp4"
            )
            os.close(fd)
            self._partial = Path(name)
            self._writer = imageio.get_writer(
                name,
                format="FFMPEG",
                fps=fps,
                codec="libx264",
                pixelformat="yuv420p",
                macro_block_size=2,  # sizes are even: never rescaled
                ffmpeg_log_level="error",
            )

    def append(self, frame: np.ndarray) -> None:
        """One more RGB frame (height x width x 3, uint8)."""
        if self._writer is None:
            self.frames.append(frame)
        else:
            self._writer.append_data(frame)

    def close(self) -> Path:
        """Finish the file and put it in place (its mode following the umask)."""
        if self._writer is None:
            return save_gif(self.frames, self.path, 1.0 / self.fps)
        assert self._partial is not None
        self._writer.close()
        os.chmod(self._partial, file_mode())
        os.replace(self._partial, self.path)
        return self.path

    def abort(self) -> None:
        """Drop what was written: no file appears."""
        if self._writer is not None:
            self._writer.close()
        if self._partial is not None:
            self._partial.unlink(missing_ok=True)
