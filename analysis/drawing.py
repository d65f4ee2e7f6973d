"""Pictures of nets and runs: the net as a graph (PNG), its activity over a run (GIF),
traces of every neuron over time, and fitness curves of run directories.

The graph puts input neurons at the bottom, hidden neurons in the middle and output
neurons at the top. Synapses are red when excitatory and blue when inhibitory, their
width grows with |w|, delayed synapses are dashed, and a self-loop is drawn on its
neuron's outer side. Only matplotlib's Agg renderer is used (no graphviz, no display).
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
from matplotlib.patches import Circle, FancyArrowPatch
from matplotlib.path import Path as BezierPath

from analysis._figure import (
    NEGATIVE,
    POSITIVE,
    figure_pixels,
    new_figure,
    save_figure,
    save_gif,
)
from nets.errors import InputError
from nets.model import Net

NODE_RADIUS = 0.22
ROW_GAP = 1.4
ROLE_COLOURS = {"input": "#d9f0d3", "hidden": "#eeeeee", "output": "#fde0c5"}
ACTIVITY = colormaps["coolwarm"]
ACTIVITY_RANGE = Normalize(vmin=-1.0, vmax=1.0)


# ---- the net as a graph -------------------------------------------------------------
def layout(net: Net) -> dict[int, tuple[float, float]]:
    """Node positions: inputs on row 0, hidden rows above, outputs on the top row."""
    inputs, hidden, outputs = net.inputs, net.hidden, net.outputs
    per_row = max(len(inputs), len(outputs), 6)
    hidden_rows = [hidden[i : i + per_row] for i in range(0, len(hidden), per_row)]
    rows = [inputs, *hidden_rows, outputs]
    width = max((len(row) for row in rows), default=1)
    positions: dict[int, tuple[float, float]] = {}
    for level, row in enumerate(rows):
        offset = (width - len(row)) / 2.0
        for i, neuron in enumerate(row):
            positions[neuron.id] = (offset + i, level * ROW_GAP)
    return positions


def draw_net(
    net: Net,
    *,
    path: str | Path | None = None,
    size: tuple[float, float] | None = None,
    dpi: int = 100,
    weights: bool | None = None,
    activity: Sequence[float] | None = None,
    title: str | None = None,
) -> Figure:
    """The net as a graph; written to ``path`` (PNG) if given.

    ``weights`` writes each synapse's weight next to it (default: for nets of at most
    16 synapses); ``activity`` colours neurons by output (one value per neuron, in
    ``net.neurons`` order), blue -1 to red +1."""
    figure = new_figure(*(size or _default_size(net)), dpi=dpi)
    ax = figure.add_subplot()
    nodes = _draw_graph(net, ax, weights=len(net.synapses) <= 16 if weights is None else weights)
    if activity is not None:
        _colour_nodes(net, nodes, activity)
    ax.set_title(title if title is not None else (net.name or "net"))
    if path is not None:
        save_figure(figure, path)
    return figure


def _default_size(net: Net) -> tuple[float, float]:
    positions = layout(net).values()
    columns = max((x for x, _ in positions), default=0.0) + 1
    rows = max((y for _, y in positions), default=0.0) / ROW_GAP + 1
    return (max(4.0, 1.1 * columns + 1.0), max(3.0, 1.3 * rows + 1.0))


def _draw_graph(net: Net, ax: Axes, *, weights: bool) -> dict[int, Circle]:
    positions = layout(net)
    nodes: dict[int, Circle] = {}
    for neuron in net.neurons:
        x, y = positions[neuron.id]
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
        if neuron.label:
            below = neuron.role == "input"
            ax.text(
                x,
                y + (-1 if below else 1) * (NODE_RADIUS + 0.08),
                neuron.label,
                ha="center",
                va="top" if below else "bottom",
                fontsize=7,
                zorder=4,
            )
    xs = [x for x, _ in positions.values()] or [0.0]
    middle = (min(xs) + max(xs)) / 2.0
    strongest = max((abs(s.weight) for s in net.synapses), default=1.0) or 1.0
    keys = {(s.source, s.target) for s in net.synapses}
    for synapse in net.synapses:
        colour = POSITIVE if synapse.weight >= 0 else NEGATIVE
        style = {
            "color": colour,
            "lw": 0.6 + 3.0 * abs(synapse.weight) / strongest,
            "linestyle": "--" if synapse.delay else "-",
            "arrowstyle": "-|>,head_length=0.5,head_width=0.3",
            "mutation_scale": 10,
            "zorder": 2,
        }
        if synapse.source == synapse.target:
            x, y = positions[synapse.source]
            side = -1.0 if x < middle - 1e-9 else 1.0
            where = _draw_self_loop(ax, (x, y), side, style)
        else:
            a, b = np.array(positions[synapse.source]), np.array(positions[synapse.target])
            same_row = a[1] == b[1]
            rad = 0.25 if (synapse.target, synapse.source) in keys else 0.12
            if same_row and abs(a[0] - b[0]) > 1.0:
                rad = 0.35
            arrow = FancyArrowPatch(
                tuple(a),
                tuple(b),
                connectionstyle=f"arc3,rad={rad}",
                patchA=nodes[synapse.source],
                patchB=nodes[synapse.target],
                shrinkA=1,
                shrinkB=1,
                **style,
            )
            ax.add_patch(arrow)
            d = b - a
            where = (a + b) / 2.0 + rad / 2.0 * np.array([d[1], -d[0]])
        if weights:
            text = f"{synapse.weight:.3g}" + (f" d{synapse.delay}" if synapse.delay else "")
            ax.text(
                *where,
                text,
                fontsize=6.5,
                color=colour,
                ha="center",
                va="center",
                zorder=5,
                bbox={"boxstyle": "round,pad=0.1", "fc": "white", "ec": "none", "alpha": 0.8},
            )
    ys = [y for _, y in positions.values()] or [0.0]
    ax.set_xlim(min(xs) - 0.8, max(xs) + 0.8)
    ax.set_ylim(min(ys) - 0.7, max(ys) + 0.9)
    ax.set_aspect("equal")
    ax.axis("off")
    return nodes


def _draw_self_loop(
    ax: Axes, centre: tuple[float, float], side: float, style: dict[str, Any]
) -> np.ndarray:
    """A cubic loop on the node's outer side (``side`` +1 right, -1 left), leaving 30
    degrees above the horizontal and returning 30 degrees below it."""
    x, y = centre
    r = NODE_RADIUS
    dx, dy = side * r * math.cos(math.radians(30)), r * math.sin(math.radians(30))
    start, end = (x + dx, y + dy), (x + dx, y - dy)
    loop = BezierPath(
        [start, (x + side * 0.8, y + 0.45), (x + side * 0.8, y - 0.45), end],
        [BezierPath.MOVETO, BezierPath.CURVE4, BezierPath.CURVE4, BezierPath.CURVE4],
    )
    ax.add_patch(FancyArrowPatch(path=loop, **style))
    return np.array([x + side * 0.62, y])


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
) -> Path:
    """A GIF of the net whose neurons are coloured by output at each recorded step.

    ``trace`` is steps x neurons in ``net.neurons`` order (a replay's or ``run_constant``'s
    output); every ``stride``-th step becomes a frame."""
    trace = np.asarray(trace, dtype=float)
    if trace.ndim != 2 or trace.shape[1] != len(net.neurons) or trace.shape[0] == 0:
        raise InputError(
            f"trace must be steps x {len(net.neurons)} neurons, got shape {trace.shape}"
        )
    if stride < 1 or fps < 1:
        raise InputError(f"stride and fps must be at least 1, got {stride} and {fps}")
    figure = new_figure(*(size or _default_size(net)), dpi=dpi)
    ax = figure.add_subplot()
    nodes = _draw_graph(net, ax, weights=False)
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
