"""Pictures of nets and runs: the net as a graph (PNG), its activity over a run (GIF),
traces of every neuron over time, and fitness curves of run directories.

The graph's geometry comes from :mod:`analysis.net_layout`: inputs at the bottom, hidden
neurons in the middle, outputs at the top, big nets grouped in framed panels by leg or
module. Synapses are red when excitatory and blue when inhibitory, their width grows with
|w|, delayed synapses are dashed, a self-loop is drawn on its group's outer side, and
synapses between groups are thin curves in orange (excitatory) and purple (inhibitory).
The figure is fitted to the layout's bounds, so nothing runs off the image. Only
matplotlib's Agg renderer is used (no graphviz, no display).
"""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib import colormaps
from matplotlib.axes import Axes
from matplotlib.colors import Normalize
from matplotlib.figure import Figure
from matplotlib.patches import Circle, FancyArrowPatch, FancyBboxPatch
from matplotlib.path import Path as BezierPath

from analysis._figure import (
    NEGATIVE,
    POSITIVE,
    figure_pixels,
    new_figure,
    save_figure,
    save_gif,
)
from analysis.net_layout import (
    LABEL_POINTS,
    NODE_RADIUS,
    TITLE_POINTS,
    NetLayout,
    fit_layout,
    loop_controls,
)
from nets.errors import InputError
from nets.model import Net

ROLE_COLOURS = {"input": "#d9f0d3", "hidden": "#eeeeee", "output": "#fde0c5"}
COUPLING_COLOURS = {True: "#e08214", False: "#8073ac"}
"""Synapses between groups, by sign (True: excitatory)."""
TITLE_INCHES = 0.4
"""Room above the axes for the title."""
ACTIVITY = colormaps["coolwarm"]
ACTIVITY_RANGE = Normalize(vmin=-1.0, vmax=1.0)


# ---- the net as a graph -------------------------------------------------------------
def draw_net(
    net: Net,
    *,
    path: str | Path | None = None,
    size: tuple[float, float] | None = None,
    dpi: int = 100,
    weights: bool | None = None,
    activity: Sequence[float] | None = None,
    title: str | None = None,
    group: str = "auto",
) -> Figure:
    """The net as a graph; written to ``path`` (PNG) if given.

    ``weights`` writes each synapse's weight next to it (default: for nets of at most
    16 synapses); ``activity`` colours neurons by output (one value per neuron, in
    ``net.neurons`` order), blue -1 to red +1; ``group`` is leg, module, none or auto
    (:func:`analysis.net_layout.choose_grouping`); ``size`` defaults to 1.2 inches per
    neuron spacing."""
    show_weights = len(net.synapses) <= 16 if weights is None else weights
    figure, ax, nodes = graph_figure(net, size=size, dpi=dpi, weights=show_weights, group=group)
    if activity is not None:
        _colour_nodes(net, nodes, activity)
    ax.set_title(title if title is not None else (net.name or "net"))
    if path is not None:
        save_figure(figure, path)
    return figure


def graph_figure(
    net: Net,
    *,
    size: tuple[float, float] | None = None,
    dpi: int = 100,
    weights: bool = False,
    group: str = "auto",
) -> tuple[Figure, Axes, dict[int, Circle]]:
    """A figure holding the net's graph, its axes fitted to the layout's bounds below a
    title strip, and the circle of each neuron (to colour by activity)."""
    layout, (width, height) = fit_layout(net, group=group, size=size, title_inches=TITLE_INCHES)
    figure = new_figure(width, height, dpi=dpi)
    figure.set_layout_engine("none")
    ax = figure.add_axes((0.0, 0.0, 1.0, 1.0 - TITLE_INCHES / height))
    nodes = _draw_graph(net, layout, ax, weights=weights)
    bounds = layout.bounds
    ax.set_xlim(bounds.x0, bounds.x1)
    ax.set_ylim(bounds.y0, bounds.y1)
    ax.set_aspect("equal", adjustable="datalim")
    ax.axis("off")
    return figure, ax, nodes


def _draw_graph(net: Net, layout: NetLayout, ax: Axes, *, weights: bool) -> dict[int, Circle]:
    """Frames, neurons, labels and synapses of ``layout`` on ``ax``."""
    for group in layout.groups:
        frame = group.frame
        ax.add_patch(
            FancyBboxPatch(
                (frame.x0, frame.y0),
                frame.width,
                frame.height,
                boxstyle="round,pad=0,rounding_size=0.15",
                facecolor="#f6f6f6",
                edgecolor="#b0b0b0",
                lw=0.8,
                zorder=0,
            )
        )
        ax.text(
            group.title.x0,
            group.title.y0,
            group.name,
            fontsize=TITLE_POINTS,
            fontweight="bold",
            ha="left",
            va="bottom",
            zorder=4,
        )
    nodes: dict[int, Circle] = {}
    for neuron in net.neurons:
        x, y = layout.positions[neuron.id]
        circle = Circle(
            (x, y),
            NODE_RADIUS,
            facecolor=ROLE_COLOURS[neuron.role],
            edgecolor="black",
            lw=1.0,
            zorder=3,
        )
        ax.add_patch(circle)
        nodes[neuron.id] = circle
        ax.text(x, y, str(neuron.id), ha="center", va="center", fontsize=8, zorder=4)
    for nid, text in layout.labels.items():
        box = layout.label_boxes[nid]
        above = layout.label_above[nid]
        ax.text(
            (box.x0 + box.x1) / 2.0,
            box.y0 if above else box.y1,
            text,
            ha="center",
            va="bottom" if above else "top",
            fontsize=LABEL_POINTS,
            zorder=4,
            bbox={"boxstyle": "square,pad=0.05", "fc": "white", "ec": "none", "alpha": 0.7},
        )
    strongest = max((abs(s.weight) for s in net.synapses), default=1.0) or 1.0
    for route in layout.routes:
        synapse = route.synapse
        strength = abs(synapse.weight) / strongest
        if route.coupling:
            colour = COUPLING_COLOURS[synapse.weight >= 0]
            width = 0.4 + 1.2 * strength
        else:
            colour = POSITIVE if synapse.weight >= 0 else NEGATIVE
            width = 0.6 + 3.0 * strength
        style = {
            "color": colour,
            "lw": width,
            "linestyle": "--" if synapse.delay else "-",
            "arrowstyle": "-|>,head_length=0.5,head_width=0.3",
            "mutation_scale": 10,
            "alpha": 0.75 if route.coupling else 1.0,
            "zorder": 1 if route.coupling else 2,
        }
        if route.loop_side:
            controls = loop_controls(layout.positions[synapse.source], route.loop_side)
            codes = [BezierPath.MOVETO] + [BezierPath.CURVE4] * 3
            ax.add_patch(FancyArrowPatch(path=BezierPath(controls, codes), **style))
        else:
            ax.add_patch(
                FancyArrowPatch(
                    layout.positions[synapse.source],
                    layout.positions[synapse.target],
                    connectionstyle=f"arc3,rad={route.rad}",
                    patchA=nodes[synapse.source],
                    patchB=nodes[synapse.target],
                    shrinkA=1,
                    shrinkB=1,
                    **style,
                )
            )
        if weights:
            text = f"{synapse.weight:.3g}" + (f" d{synapse.delay}" if synapse.delay else "")
            ax.text(
                *route.label_point(layout.positions),
                text,
                fontsize=6.5,
                color=colour,
                ha="center",
                va="center",
                zorder=5,
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
            )
    return nodes


def _colour_nodes(net: Net, nodes: Mapping[int, Circle], activity: Sequence[float]) -> None:
    values = np.asarray(activity, dtype=float)
    if values.shape != (len(net.neurons),):
        raise InputError(
            f"activity needs one value per neuron ({len(net.neurons)}), got shape {values.shape}"
        )
    for neuron, value in zip(net.neurons, values, strict=True):
        nodes[neuron.id].set_facecolor(ACTIVITY(ACTIVITY_RANGE(value)))


def read_trace_csv(path: str | Path, net: Net) -> np.ndarray:
    """The neuron outputs of a ``replay --trace`` CSV (its ``neuron:`` columns) as steps x
    neurons, checked against ``net``'s neurons."""
    import csv

    from nets.files import read_text

    rows = list(csv.reader(read_text(path, "trace").splitlines()))
    if not rows:
        raise InputError("the trace is empty", file=path)
    columns = [k for k, name in enumerate(rows[0]) if name.startswith("neuron:")]
    if len(columns) != len(net.neurons):
        raise InputError(
            f"the trace has {len(columns)} neuron columns, the net {len(net.neurons)} neurons; "
            "was it recorded with this net?",
            file=path,
        )
    try:
        return np.array([[float(row[k]) for k in columns] for row in rows[1:]], dtype=float)
    except (ValueError, IndexError):
        raise InputError("the trace has a row that is not numbers", file=path) from None


def animate_activity(
    net: Net,
    trace: np.ndarray,
    path: str | Path,
    *,
    fps: int = 10,
    stride: int = 1,
    size: tuple[float, float] | None = None,
    dpi: int = 80,
    group: str = "auto",
) -> Path:
    """A GIF of the net whose neurons are coloured by output at each recorded step.

    ``trace`` is steps x neurons in ``net.neurons`` order (a replay's or ``run_constant``'s
    output); every ``stride``-th step becomes a frame; ``group`` as in :func:`draw_net`."""
    trace = np.asarray(trace, dtype=float)
    if trace.ndim != 2 or trace.shape[1] != len(net.neurons) or trace.shape[0] == 0:
        raise InputError(
            f"trace must be steps x {len(net.neurons)} neurons, got shape {trace.shape}"
        )
    if stride < 1 or fps < 1:
        raise InputError(f"stride and fps must be at least 1, got {stride} and {fps}")
    figure, ax, nodes = graph_figure(net, size=size, dpi=dpi, group=group)
    clock = ax.set_title("")
    frames = []
    for t in range(0, trace.shape[0], stride):
        _colour_nodes(net, nodes, trace[t])
        clock.set_text(f"{net.name or 'net'}: step {t + 1}")
        frames.append(figure_pixels(figure))
    return save_gif(frames, path, 1.0 / fps)


# ---- traces ----------------------------------------------------------------------------
def trace_signals(
    trace: Any, names: Sequence[str] | None = None
) -> tuple[dict[str, np.ndarray], np.ndarray | None]:
    """Named signals and their time axis from a mapping, an array (steps x signals, with
    ``names``) or a trial trace with ``sensors``/``motors``/``neurons`` arrays and labels."""
    if isinstance(trace, Mapping):
        signals = {str(k): np.asarray(v, dtype=float) for k, v in trace.items()}
        return signals, None
    if hasattr(trace, "neurons") and hasattr(trace, "neuron_labels"):
        signals = {}
        for group in ("sensors", "motors", "neurons"):
            values = getattr(trace, group, None)
            labels = getattr(trace, f"{group[:-1]}_labels", None)
            if values is None or labels is None:
                continue
            for k, label in enumerate(labels):
                signals[f"{group[:-1]} {label}"] = np.asarray(values[:, k], dtype=float)
        time = getattr(trace, "time", None)
        return signals, None if time is None else np.asarray(time, dtype=float)
    array = np.asarray(trace, dtype=float)
    if array.ndim != 2:
        raise InputError(f"a trace array must be steps x signals, got shape {array.shape}")
    labels = list(names) if names is not None else [str(i) for i in range(array.shape[1])]
    if len(labels) != array.shape[1]:
        raise InputError(f"{len(labels)} names for {array.shape[1]} trace columns")
    return {label: array[:, k] for k, label in enumerate(labels)}, None


def plot_traces(
    trace: Any,
    *,
    names: Sequence[str] | None = None,
    path: str | Path | None = None,
    time: Sequence[float] | None = None,
    width: float = 8.0,
    dpi: int = 100,
    title: str | None = None,
    reference: Any = None,
    windows: Sequence[tuple[float, float]] = (),
) -> Figure:
    """Every signal of a run over time, one stacked panel each (see :func:`trace_signals`);
    a ``reference`` trace (the intact run of a stimulation) drawn grey behind each, and
    ``windows`` (start, end on the time axis: a clamp) shaded."""
    signals, own_time = trace_signals(trace, names)
    behind = trace_signals(reference, names)[0] if reference is not None else {}
    if not signals:
        raise InputError("the trace has no signals to plot")
    steps = len(next(iter(signals.values())))
    x = np.asarray(
        time if time is not None else own_time if own_time is not None else np.arange(1, steps + 1),
        dtype=float,
    )
    figure = new_figure(width, max(2.5, 0.55 * len(signals) + 0.8), dpi=dpi)
    axes = figure.subplots(len(signals), 1, sharex=True, squeeze=False)[:, 0]
    group_colours = {"sensor": "#1b9e77", "motor": "#d95f02", "neuron": "#444444"}
    for ax, (name, values) in zip(axes, signals.items(), strict=True):
        colour = group_colours.get(name.split(" ", 1)[0], "#444444")
        for start, end in windows:
            ax.axvspan(start, end, color="#fdd49e", alpha=0.5, lw=0)
        if name in behind:
            ax.plot(x[: len(behind[name])], behind[name], color="#aaaaaa", lw=1.0, ls="--")
        ax.plot(x[: len(values)], values, color=colour, lw=1.0)
        ax.set_ylabel(name, rotation=0, ha="right", va="center", fontsize=7)
        ax.tick_params(labelsize=6)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time (s)" if time is not None or own_time is not None else "step")
    if title:
        figure.suptitle(title)
    if path is not None:
        save_figure(figure, path)
    return figure


# ---- fitness curves of run directories ---------------------------------------------------
def log_rows(run: str | Path, log_name: str = "log.csv") -> tuple[Path, list[dict[str, str]]]:
    """The CSV file of ``run`` (a run directory or the file itself) and its non-blank rows."""
    path = Path(run)
    if path.is_dir():
        path = path / log_name
    if not path.is_file():
        raise InputError(f"no fitness log {path}")
    with path.open(newline="") as handle:
        rows = [
            row for row in csv.DictReader(handle) if any((v or "").strip() for v in row.values())
        ]
    return path, rows


def read_fitness_log(
    run: str | Path,
    *,
    log_name: str = "log.csv",
    generation: str = "generation",
    curves: Sequence[str] = ("best", "mean", "median"),
) -> dict[str, np.ndarray]:
    """Columns of a run's fitness log as arrays: ``generation`` plus each curve found.

    ``run`` is a run directory or the CSV file itself. A curve ``name`` is read from
    the column ``name`` or, failing that, ``name_fitness`` (the run store's spelling);
    curves missing from the file are left out, cells that are not numbers become NaN,
    and without a generation column rows are numbered from 0."""
    path, rows = log_rows(run, log_name)
    columns = set(rows[0]) if rows else set()
    found: dict[str, np.ndarray] = {}
    for curve in curves:
        column = curve if curve in columns else f"{curve}_fitness"
        if column in columns:
            found[curve] = np.array([_number(row.get(column)) for row in rows])
    if not found:
        wanted = ", ".join(curves)
        raise InputError(f"{path}: none of the columns {wanted} (nor *_fitness) found")
    if generation in columns:
        found[generation] = np.array([_number(row.get(generation)) for row in rows])
    else:
        found[generation] = np.arange(len(rows), dtype=float)
    return found


def read_island_bests(run: str | Path, *, log_name: str = "log.csv") -> np.ndarray | None:
    """Each island's best fitness per logged generation (rows x islands) from the
    ``island_best`` column of a run with ``population.islands``; None without islands."""
    _, rows = log_rows(run, log_name)
    cells = [(row.get("island_best") or "").split() for row in rows]
    if not cells or not any(cells):
        return None
    width = max(len(c) for c in cells)
    return np.array([[_number(x) for x in c] + [math.nan] * (width - len(c)) for c in cells])


def _number(text: str | None) -> float:
    try:
        return float(text) if text not in (None, "") else math.nan
    except ValueError:
        return math.nan


def plot_fitness(
    runs: Sequence[str | Path],
    *,
    path: str | Path | None = None,
    log_name: str = "log.csv",
    generation: str = "generation",
    curves: Sequence[str] = ("best", "mean", "median"),
    size: tuple[float, float] = (7.0, 4.0),
    dpi: int = 100,
) -> Figure:
    """Fitness over generations of one or several runs: a colour per run, a line style
    per curve (best solid, mean dashed, median dotted); with islands, each island's best
    as a thin line."""
    if not runs:
        raise InputError("name at least one run directory")
    styles = ["-", "--", ":", "-."]
    palette = colormaps["tab10"]
    figure = new_figure(*size, dpi=dpi)
    ax = figure.add_subplot()
    for i, run in enumerate(runs):
        log = read_fitness_log(run, log_name=log_name, generation=generation, curves=curves)
        name = Path(run).name if Path(run).is_dir() else Path(run).parent.name
        for j, curve in enumerate(c for c in curves if c in log):
            ax.plot(
                log[generation],
                log[curve],
                styles[j % len(styles)],
                color=palette(i % 10),
                lw=1.3,
                label=f"{name} {curve}",
            )
        islands = read_island_bests(run, log_name=log_name)
        if islands is not None:
            for k in range(islands.shape[1]):
                ax.plot(
                    log[generation],
                    islands[:, k],
                    "-",
                    color=palette(i % 10),
                    lw=0.6,
                    alpha=0.5,
                    label=f"{name} best of each island" if k == 0 else None,
                )
    ax.set_xlabel(generation)
    ax.set_ylabel("fitness")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    if path is not None:
        save_figure(figure, path)
    return figure
