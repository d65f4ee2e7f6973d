"""Figures without pyplot: no global figure state, the Agg renderer, files of exact size."""

from __future__ import annotations

import io
from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from nets.errors import InputError
from nets.files import write_atomic

POSITIVE = "#c0392b"
"""Colour of excitatory synapses (and of positive values in general)."""
NEGATIVE = "#2166ac"
"""Colour of inhibitory synapses."""


def new_figure(width: float, height: float, *, dpi: int = 100) -> Figure:
    """A figure of ``width`` x ``height`` inches on an Agg canvas (pixels = inches x dpi)."""
    figure = Figure(figsize=(width, height), dpi=dpi, layout="constrained")
    FigureCanvasAgg(figure)
    return figure


def save_figure(figure: Figure, path: str | Path) -> Path:
    """Write ``figure`` to ``path`` at its own size and dpi (format from the suffix),
    atomically, so a viewer refreshing a run's plot never reads half a file."""
    path = Path(path)
    kind = figure_format(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=kind, dpi=figure.dpi)
    return write_atomic(path, buffer.getvalue())


def figure_format(path: str | Path) -> str:
    """The image format a figure file's suffix names (none: png); an InputError naming the
    file otherwise. Commands call it before long work so a typo does not cost the run."""
    kind = Path(path).suffix.lstrip(".").lower() or "png"
    formats = FigureCanvasAgg.get_supported_filetypes()
    if kind not in formats:
        raise InputError(
            f"cannot write a figure as .{kind}; expected one of {', '.join(sorted(formats))}",
            file=path,
        )
    return kind


def check_gif_path(path: str | Path) -> Path:
    """``path`` if it names a .gif file; an InputError naming it otherwise."""
    path = Path(path)
    if path.suffix.lower() != ".gif":
        raise InputError("an animation is written as GIF; expected a .gif file name", file=path)
    return path


def save_gif(frames: Sequence[np.ndarray], path: str | Path, seconds_per_frame: float) -> Path:
    """Write RGB frames (height x width x 3, uint8) as a looping GIF, atomically."""
    from PIL import Image

    path = check_gif_path(path)
    if not frames:
        raise ValueError("no frames to write")
    images = [Image.fromarray(frame) for frame in frames]
    buffer = io.BytesIO()
    images[0].save(
        buffer,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        loop=0,
        duration=max(20, int(1000 * seconds_per_frame)),
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_atomic(path, buffer.getvalue())


def figure_pixels(figure: Figure) -> np.ndarray:
    """The figure as drawn now, as an RGB array (a frame for :func:`save_gif`)."""
    figure.canvas.draw()
    return np.asarray(figure.canvas.buffer_rgba())[..., :3].copy()


def png_bytes(figure: Figure) -> bytes:
    """The figure as PNG data (for notebooks: ``IPython.display.Image(png_bytes(fig))``)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=figure.dpi)
    return buffer.getvalue()
