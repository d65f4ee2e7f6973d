"""Figures without pyplot: no global figure state, the Agg renderer, files of exact size."""

from __future__ import annotations

import io
from pathlib import Path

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
    kind = path.suffix.lstrip(".").lower() or "png"
    formats = figure.canvas.get_supported_filetypes()
    if kind not in formats:
        raise InputError(
            f"cannot write a figure as .{kind}; expected one of {', '.join(sorted(formats))}",
            file=path,
        )
    path.parent.mkdir(parents=True, exist_ok=True)
    buffer = io.BytesIO()
    figure.savefig(buffer, format=kind, dpi=figure.dpi)
    return write_atomic(path, buffer.getvalue())


def png_bytes(figure: Figure) -> bytes:
    """The figure as PNG data (for notebooks: ``IPython.display.Image(png_bytes(fig))``)."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=figure.dpi)
    return buffer.getvalue()
