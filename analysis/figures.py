"""Plots of analysis results: hysteresis loops, grids of loops, parameter scans."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
from matplotlib.axes import Axes
from matplotlib.figure import Figure

from analysis._figure import new_figure, save_figure
from analysis.dynamics import Scan
from analysis.hysteresis import HysteresisGrid, Sweep
from nets.errors import InputError

BRANCH_COLOURS = ("#1b9e77", "#d95f02", "#7570b3", "#e7298a", "#66a61e")


def plot_sweep(
    sweep: Sweep,
    ax: Axes,
    *,
    outputs: Sequence[str] | None = None,
    min_jump: float = 0.3,
    legend: bool = True,
) -> Axes:
    """Draw each recorded output's rising branch (solid) and falling branch (dashed),
    with triangles at the switching points (up: ▲, down: ▼)."""
    names = list(outputs) if outputs is not None else list(sweep.recorded)
    for i, name in enumerate(names):
        k = sweep.column(name)
        colour = BRANCH_COLOURS[i % len(BRANCH_COLOURS)]
        ax.plot(sweep.inputs, sweep.up[:, k], "-", color=colour, lw=1.4, label=f"{name} up")
        ax.plot(sweep.inputs, sweep.down[:, k], "--", color=colour, lw=1.4, label=f"{name} down")
        loop = sweep.loop(name, min_jump=min_jump)
        for where, marker in ((loop.switch_up, "^"), (loop.switch_down, "v")):
            if where is not None:
                level = float(np.interp(where, sweep.inputs, sweep.up[:, k] + sweep.down[:, k]))
                ax.plot([where], [level / 2.0], marker, color=colour, ms=6, mec="black", mew=0.5)
    ax.set_xlabel(sweep.swept)
    ax.set_ylim(-1.1, 1.1)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(loc="best", fontsize="small")
    return ax


def sweep_figure(
    sweep: Sweep,
    *,
    path: str | Path | None = None,
    size: tuple[float, float] = (6.0, 4.0),
    dpi: int = 100,
    title: str | None = None,
) -> Figure:
    """One sweep as a figure, written to ``path`` if given."""
    figure = new_figure(*size, dpi=dpi)
    ax = figure.add_subplot()
    plot_sweep(sweep, ax)
    ax.set_ylabel("output")
    held = ", ".join(f"{k} = {v:g}" for k, v in sweep.settings.items())
    ax.set_title(title or f"sweep of {sweep.swept}" + (f" ({held})" if held else ""))
    if path is not None:
        save_figure(figure, path)
    return figure


def grid_figure(
    grid: HysteresisGrid,
    *,
    path: str | Path | None = None,
    outputs: Sequence[str] | None = None,
    panel: tuple[float, float] = (2.4, 1.9),
    dpi: int = 100,
    title: str | None = None,
) -> Figure:
    """The grid of loops: one panel per (row value, column value), as in Grinke et al.'s
    supplementary Fig. 2 (rows: c, columns: I2)."""
    n_rows, n_columns = len(grid.rows.values), len(grid.columns.values)
    figure = new_figure(panel[0] * n_columns, panel[1] * n_rows + 0.4, dpi=dpi)
    axes = figure.subplots(n_rows, n_columns, sharex=True, sharey=True, squeeze=False)
    for r, row_value in enumerate(grid.rows.values):
        for c, column_value in enumerate(grid.columns.values):
            ax = axes[r][c]
            plot_sweep(grid.sweeps[r][c], ax, outputs=outputs, legend=(r, c) == (0, 0))
            if r == 0:
                ax.set_title(f"{grid.columns.name} = {column_value:g}", fontsize="medium")
            if c == 0:
                ax.set_ylabel(f"{grid.rows.name} = {row_value:g}")
            if r < n_rows - 1:
                ax.set_xlabel("")
    if title:
        figure.suptitle(title)
    if path is not None:
        save_figure(figure, path)
    return figure


def scan_figure(
    scan: Scan,
    *,
    measure: str = "period",
    path: str | Path | None = None,
    size: tuple[float, float] = (6.0, 4.0),
    dpi: int = 100,
) -> Figure:
    """Period (``measure="period"``) or the attractor's output range of the scanned
    neuron (``measure="range"``) against the parameter."""
    figure = new_figure(*size, dpi=dpi)
    ax = figure.add_subplot()
    if measure == "period":
        ax.plot(scan.values, scan.periods, "o-", color=BRANCH_COLOURS[0], ms=4)
        ax.set_ylabel("period (steps)")
        ax.set_title("oscillation period (gaps: fixed point)")
    elif measure == "range":
        ax.fill_between(scan.values, scan.low, scan.high, color=BRANCH_COLOURS[1], alpha=0.3)
        ax.plot(scan.values, scan.low, "-", color=BRANCH_COLOURS[1], lw=1)
        ax.plot(scan.values, scan.high, "-", color=BRANCH_COLOURS[1], lw=1)
        ax.set_ylabel(f"output range of {scan.neuron}")
        ax.set_title("attractor's output range")
    else:
        raise InputError(f"measure must be 'period' or 'range', got {measure!r}")
    ax.set_xlabel(scan.parameter)
    ax.grid(alpha=0.3)
    if path is not None:
        save_figure(figure, path)
    return figure
