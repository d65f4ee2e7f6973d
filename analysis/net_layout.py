"""Where a net drawing puts things: neurons, labels, synapse routes and group frames, in
data units (one unit is the spacing of neighbouring neurons), and the box around all of it.

Pure geometry, so tests check a drawing without pixels and the figure is fitted to the
box. Neurons are grouped by leg when labels carry a leg prefix (``R1.TC-motor``: an
assembled hexapod net; six panels placed like the body, right legs on the right, front
legs on top, non-leg neurons in the middle), by module when the net names modules
(``meta.modules``, or the AMOS MNN's labels, :data:`nets.seeds.amos.MODULES`), or not at
all. Inside a group inputs are at the bottom, hidden neurons above, outputs on top. Text
has a size in points, so label boxes depend on the printed scale, ``inches_per_unit``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, replace

import numpy as np

from nets.errors import InputError
from nets.interface import HEXAPOD_LEGS
from nets.model import Net, Neuron, Synapse
from nets.seeds.amos import MODULES as AMOS_MODULES

NODE_RADIUS = 0.22
ROW_GAP = 1.4
LABEL_GAP = 0.08
"""Between a neuron's circle and its label."""
LABEL_POINTS = 7.0
TITLE_POINTS = 9.0
CHAR_WIDTH = 0.62
"""Width of an average character in ems (DejaVu Sans, with a little to spare)."""
LINE_HEIGHT = 1.25
LOOP_REACH = 0.8
"""How far a self-loop's control points lie beside its neuron."""
GROUP_PAD = 0.2
GROUP_GAP = 0.9
"""Between neighbouring group frames."""
BODY_GAP = 1.6
"""Between the left and right legs of a hexapod net (coupling synapses cross it)."""
SHELF_WIDTH = 16.0
"""Module groups are placed in rows of about this width."""
MODULE_ROW = 7
COUPLING_RAD = 0.2
MARGIN = 0.1
INCHES_PER_UNIT = 1.2
"""The default printed scale: room for 7-point labels between neighbouring neurons."""
GROUPINGS = ("auto", "leg", "module", "none")
OTHER = "other"
BODY = "body"


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangle, x0 <= x1 and y0 <= y1."""

    x0: float
    y0: float
    x1: float
    y1: float

    @staticmethod
    def around(points: Iterable[tuple[float, float]]) -> Box:
        """The smallest box holding ``points``."""
        xs, ys = zip(*points, strict=True)
        return Box(min(xs), min(ys), max(xs), max(ys))

    @property
    def width(self) -> float:
        """x1 - x0."""
        return self.x1 - self.x0

    @property
    def height(self) -> float:
        """y1 - y0."""
        return self.y1 - self.y0

    def union(self, *others: Box) -> Box:
        """The smallest box holding this one and ``others``."""
        boxes = (self, *others)
        return Box(
            min(b.x0 for b in boxes),
            min(b.y0 for b in boxes),
            max(b.x1 for b in boxes),
            max(b.y1 for b in boxes),
        )

    def grow(self, pad: float) -> Box:
        """This box with ``pad`` added on every side."""
        return Box(self.x0 - pad, self.y0 - pad, self.x1 + pad, self.y1 + pad)

    def shift(self, dx: float, dy: float) -> Box:
        """This box moved by (dx, dy)."""
        return Box(self.x0 + dx, self.y0 + dy, self.x1 + dx, self.y1 + dy)

    def overlaps(self, other: Box) -> bool:
        """True if the two boxes share interior area."""
        return (
            self.x0 < other.x1 and other.x0 < self.x1 and self.y0 < other.y1 and other.y0 < self.y1
        )

    def contains(self, other: Box, tolerance: float = 1e-9) -> bool:
        """True if ``other`` lies inside this box."""
        return (
            self.x0 - tolerance <= other.x0
            and self.y0 - tolerance <= other.y0
            and other.x1 <= self.x1 + tolerance
            and other.y1 <= self.y1 + tolerance
        )


def text_box(
    anchor: tuple[float, float], text: str, points: float, inches_per_unit: float, *, va: str
) -> Box:
    """The estimated box of ``text`` at ``anchor``: centred in x, ``va`` bottom or top."""
    width = len(text) * CHAR_WIDTH * points / 72.0 / inches_per_unit
    height = LINE_HEIGHT * points / 72.0 / inches_per_unit
    x, y = anchor
    y0 = y if va == "bottom" else y - height
    return Box(x - width / 2.0, y0, x + width / 2.0, y0 + height)


def loop_controls(centre: tuple[float, float], side: float) -> list[tuple[float, float]]:
    """The cubic Bezier of a self-loop on a neuron's ``side`` (+1 right, -1 left): leaving
    30 degrees above the horizontal, returning 30 degrees below it."""
    x, y = centre
    dx, dy = side * NODE_RADIUS * math.cos(math.radians(30)), NODE_RADIUS / 2.0
    reach = x + side * LOOP_REACH
    return [(x + dx, y + dy), (reach, y + 0.45), (reach, y - 0.45), (x + dx, y - dy)]


@dataclass(frozen=True)
class Route:
    """How one synapse is drawn: an arc of curvature ``rad`` (matplotlib's arc3) or, for a
    self-loop, a loop on side ``loop_side`` (+1 right, -1 left); ``coupling`` if it joins
    two groups."""

    synapse: Synapse
    rad: float = 0.0
    loop_side: float = 0.0
    coupling: bool = False

    def points(self, positions: Mapping[int, tuple[float, float]]) -> list[tuple[float, float]]:
        """Points whose box holds the drawn curve: a loop's control polygon, or samples of
        the arc (a quadratic Bezier through the control point arc3 uses)."""
        if self.loop_side:
            return loop_controls(positions[self.synapse.source], self.loop_side)
        a = np.array(positions[self.synapse.source], dtype=float)
        b = np.array(positions[self.synapse.target], dtype=float)
        d = b - a
        control = (a + b) / 2.0 + self.rad * np.array([d[1], -d[0]])
        t = np.linspace(0.0, 1.0, 11)[:, None]
        curve = (1 - t) ** 2 * a + 2 * t * (1 - t) * control + t**2 * b
        return [(float(x), float(y)) for x, y in curve]

    def label_point(self, positions: Mapping[int, tuple[float, float]]) -> tuple[float, float]:
        """Where the synapse's weight is written: beside a loop, the middle of an arc."""
        x, y = positions[self.synapse.source]
        if self.loop_side:
            return (x + self.loop_side * 0.62, y)
        return self.points(positions)[5]


@dataclass(frozen=True)
class Group:
    """A framed set of neurons (a leg, a module) with its title above the frame."""

    name: str
    neurons: tuple[int, ...]
    frame: Box
    title: Box

    @property
    def outer(self) -> Box:
        """Frame and title."""
        return self.frame.union(self.title)

    def shift(self, dx: float, dy: float) -> Group:
        """This group moved by (dx, dy)."""
        return replace(self, frame=self.frame.shift(dx, dy), title=self.title.shift(dx, dy))


@dataclass(frozen=True)
class NetLayout:
    """Everything a net drawing places, in data units, at scale ``inches_per_unit``."""

    grouping: str
    """leg, module or none."""
    positions: dict[int, tuple[float, float]]
    labels: dict[int, str]
    """The text drawn beside each labelled neuron (a leg panel drops the leg prefix)."""
    label_boxes: dict[int, Box]
    label_above: dict[int, bool]
    routes: tuple[Route, ...]
    groups: tuple[Group, ...]
    bounds: Box
    """Holds every node, label, synapse curve, frame and title."""
    inches_per_unit: float

    def node_box(self, neuron_id: int) -> Box:
        """The box of a neuron's circle."""
        x, y = self.positions[neuron_id]
        return Box(x, y, x, y).grow(NODE_RADIUS)


def leg_of(label: str) -> str | None:
    """The leg a label's prefix names (``R1.TC-motor`` -> ``R1``), else None."""
    prefix, dot, _ = label.partition(".")
    return prefix if dot and prefix in HEXAPOD_LEGS else None


def module_names(net: Net) -> dict[int, str] | None:
    """Each neuron's module (``other`` if none): from ``meta.modules`` (name -> labels or
    ids) or, when it covers nine in ten labels, the AMOS MNN's table; None if neither."""
    named = net.meta.get("modules")
    if isinstance(named, Mapping):
        members = {str(m): str(name) for name, ms in named.items() for m in ms}
        return {n.id: members.get(n.label, members.get(str(n.id), OTHER)) for n in net.neurons}
    found = {n.id: _amos_module(n.label) for n in net.neurons}
    labelled = [n for n in net.neurons if n.label]
    known = [m for m in found.values() if m != OTHER]
    if labelled and len(known) >= 0.9 * len(labelled) and len(set(known)) >= 3:
        return found
    return None


def _amos_module(label: str) -> str:
    return next((name for name, pattern in AMOS_MODULES if re.fullmatch(pattern, label)), OTHER)


def choose_grouping(net: Net, group: str = "auto") -> str:
    """``group`` itself, or for ``auto``: module if the net names modules, leg if labels
    name two legs or more, none otherwise."""
    if group not in GROUPINGS:
        raise InputError(f"grouping must be one of {', '.join(GROUPINGS)}, got {group!r}")
    if group != "auto":
        return group
    if module_names(net) is not None:
        return "module"
    legs = {leg_of(n.label) for n in net.neurons} - {None}
    return "leg" if len(legs) >= 2 else "none"


def net_layout(
    net: Net, *, group: str = "auto", inches_per_unit: float = INCHES_PER_UNIT
) -> NetLayout:
    """The drawing's geometry: grouped as ``group`` says (see :func:`choose_grouping`)."""
    grouping = choose_grouping(net, group)
    members = _members(net, grouping)
    group_of = {nid: name for name, ids in members.items() for nid in ids}
    by_id = {n.id: n for n in net.neurons}
    positions: dict[int, tuple[float, float]] = {}
    for ids in members.values():
        positions.update(_rows_layout([by_id[i] for i in ids], packed=grouping == "module"))
    routes = _routes(net, positions, group_of)
    labels = {
        n.id: n.label.partition(".")[2] if grouping == "leg" and leg_of(n.label) else n.label
        for n in net.neurons
        if n.label
    }
    above = {n.id: n.role != "input" for n in net.neurons}
    local = replace(
        _empty(grouping, inches_per_unit),
        positions=positions,
        labels=labels,
        label_above=above,
        routes=routes,
    )
    local = replace(local, label_boxes=_label_boxes(local))
    contents = {name: _content(local, ids, routes) for name, ids in members.items()}
    if grouping == "none":
        box = next(iter(contents.values()), Box(0.0, 0.0, 0.0, 0.0))
        return replace(local, bounds=box.grow(MARGIN))
    groups = {
        name: _framed(name, members[name], contents[name], inches_per_unit) for name in members
    }
    if grouping == "leg":
        offsets = _body_offsets({name: g.outer for name, g in groups.items()})
    else:
        offsets = _shelf_offsets({name: g.outer for name, g in groups.items()})
    return _placed(local, groups, offsets)


def _empty(grouping: str, inches_per_unit: float) -> NetLayout:
    return NetLayout(grouping, {}, {}, {}, {}, (), (), Box(0, 0, 0, 0), inches_per_unit)


def _members(net: Net, grouping: str) -> dict[str, tuple[int, ...]]:
    """Group name -> neuron ids, groups in drawing order (legs as HEXAPOD_LEGS, modules
    in signal order, then the rest)."""
    if grouping == "none":
        return {"net": tuple(n.id for n in net.neurons)}
    if grouping == "leg":
        names = {n.id: leg_of(n.label) or BODY for n in net.neurons}
        order = [*HEXAPOD_LEGS, BODY]
    else:
        names = module_names(net) or {n.id: OTHER for n in net.neurons}
        order = [name for name, _ in AMOS_MODULES]
        order += [m for m in dict.fromkeys(names.values()) if m not in order and m != OTHER]
        order.append(OTHER)
    found = {name: tuple(n.id for n in net.neurons if names[n.id] == name) for name in order}
    return {name: ids for name, ids in found.items() if ids}


def _rows_layout(neurons: Sequence[Neuron], *, packed: bool) -> dict[int, tuple[float, float]]:
    """Positions of one group: inputs on the bottom row, hidden rows above, outputs on top,
    rows centred. ``packed`` (modules) wraps every role at MODULE_ROW neurons, keeping runs
    of like labels (``TR1 TR2 TR3``) on one row; otherwise hidden rows wrap at the width of
    the input and output rows (at least 6)."""
    roles = {role: [n for n in neurons if n.role == role] for role in ("input", "hidden", "output")}
    rows: list[list[Neuron]] = []
    if packed:
        for role_neurons in roles.values():
            rows += _packed_rows(role_neurons, MODULE_ROW)
    else:
        per_row = max(len(roles["input"]), len(roles["output"]), 6)
        hidden = roles["hidden"]
        hidden_rows = [hidden[i : i + per_row] for i in range(0, len(hidden), per_row)]
        rows = [row for row in (roles["input"], *hidden_rows, roles["output"]) if row]
    width = max((len(row) for row in rows), default=1)
    positions: dict[int, tuple[float, float]] = {}
    for level, row in enumerate(rows):
        offset = (width - len(row)) / 2.0
        for i, neuron in enumerate(row):
            positions[neuron.id] = (offset + i, level * ROW_GAP)
    return positions


def _packed_rows(neurons: Sequence[Neuron], width: int) -> list[list[Neuron]]:
    """Runs of labels alike but for their digits, packed into rows of at most ``width``; a
    longer run is split into rows of equal length."""
    runs: list[list[Neuron]] = []
    for neuron in neurons:
        stem = re.sub(r"\d+", "#", neuron.label)
        if runs and re.sub(r"\d+", "#", runs[-1][-1].label) == stem:
            runs[-1].append(neuron)
        else:
            runs.append([neuron])
    rows: list[list[Neuron]] = []
    for run in runs:
        pieces = -(-len(run) // width)
        size = -(-len(run) // pieces)
        for chunk in (run[i : i + size] for i in range(0, len(run), size)):
            if rows and len(rows[-1]) + len(chunk) <= width:
                rows[-1] += chunk
            else:
                rows.append(list(chunk))
    return rows


def _routes(
    net: Net, positions: Mapping[int, tuple[float, float]], group_of: Mapping[int, str]
) -> tuple[Route, ...]:
    """Each synapse's route from the positions inside its groups: a self-loop on the outer
    side of its group, reciprocal pairs and long same-row arcs bent more, synapses between
    groups marked ``coupling``."""
    middles = {}
    for name in set(group_of.values()):
        xs = [positions[i][0] for i, g in group_of.items() if g == name]
        middles[name] = (min(xs) + max(xs)) / 2.0
    keys = {(s.source, s.target) for s in net.synapses}
    routes = []
    for s in net.synapses:
        reciprocal = (s.target, s.source) in keys
        if s.source == s.target:
            x = positions[s.source][0]
            side = -1.0 if x < middles[group_of[s.source]] - 1e-9 else 1.0
            routes.append(Route(s, loop_side=side))
        elif group_of[s.source] != group_of[s.target]:
            routes.append(Route(s, rad=COUPLING_RAD * (1.5 if reciprocal else 1.0), coupling=True))
        else:
            (ax, ay), (bx, by) = positions[s.source], positions[s.target]
            rad = 0.25 if reciprocal else 0.12
            if ay == by and abs(ax - bx) > 1.0:
                rad = 0.35
            routes.append(Route(s, rad=rad))
    return tuple(routes)


def _label_boxes(layout: NetLayout) -> dict[int, Box]:
    """Each label's box: above its neuron, or below for inputs."""
    boxes = {}
    for nid, text in layout.labels.items():
        x, y = layout.positions[nid]
        up = layout.label_above[nid]
        offset = NODE_RADIUS + LABEL_GAP
        anchor = (x, y + offset if up else y - offset)
        va = "bottom" if up else "top"
        boxes[nid] = text_box(anchor, text, LABEL_POINTS, layout.inches_per_unit, va=va)
    return boxes


def _content(layout: NetLayout, ids: Sequence[int], routes: Sequence[Route]) -> Box:
    """The box of a group's nodes, labels and the synapses inside it."""
    members = set(ids)
    boxes = [layout.node_box(i) for i in ids]
    boxes += [layout.label_boxes[i] for i in ids if i in layout.label_boxes]
    for route in routes:
        if not route.coupling and route.synapse.source in members:
            boxes.append(Box.around(route.points(layout.positions)))
    return boxes[0].union(*boxes[1:])


def _framed(name: str, ids: tuple[int, ...], content: Box, inches_per_unit: float) -> Group:
    frame = content.grow(GROUP_PAD)
    title = text_box((0.0, frame.y1), name, TITLE_POINTS, inches_per_unit, va="bottom")
    title = title.shift(frame.x0 + 0.1 - title.x0, 0.0)
    return Group(name, ids, frame, title)


def _body_offsets(outer: Mapping[str, Box]) -> dict[str, tuple[float, float]]:
    """Where each leg panel goes, as the body: L1..L3 on the left, R1..R3 on the right,
    front legs on top, the non-leg neurons between the two sides."""
    cell_w = max(b.width for b in outer.values())
    cell_h = max(b.height for b in outer.values())
    body = outer.get(BODY)
    middle_w = body.width + 2 * GROUP_GAP if body else BODY_GAP
    total_h = 3 * cell_h + 2 * GROUP_GAP
    offsets = {}
    for name, box in outer.items():
        if name == BODY:
            corner = (cell_w + GROUP_GAP, (total_h - box.height) / 2.0)
        else:
            side, index = name[0], int(name[1])
            x = 0.0 if side == "L" else cell_w + middle_w
            y = (3 - index) * (cell_h + GROUP_GAP)
            corner = (x + (cell_w - box.width) / 2.0, y + (cell_h - box.height) / 2.0)
        offsets[name] = (corner[0] - box.x0, corner[1] - box.y0)
    return offsets


def _shelf_offsets(outer: Mapping[str, Box]) -> dict[str, tuple[float, float]]:
    """Where each module goes: in order, left to right on shelves of about SHELF_WIDTH,
    shelves from the bottom up, each centred."""
    limit = max(SHELF_WIDTH, *(b.width for b in outer.values()))
    shelves: list[list[str]] = [[]]
    width = 0.0
    for name, box in outer.items():
        if shelves[-1] and width + GROUP_GAP + box.width > limit:
            shelves.append([])
            width = 0.0
        width += (GROUP_GAP if shelves[-1] else 0.0) + box.width
        shelves[-1].append(name)
    widths = [sum(outer[n].width for n in s) + GROUP_GAP * (len(s) - 1) for s in shelves]
    offsets = {}
    y = 0.0
    for shelf, shelf_width in zip(shelves, widths, strict=True):
        height = max(outer[n].height for n in shelf)
        x = (max(widths) - shelf_width) / 2.0
        for name in shelf:
            box = outer[name]
            offsets[name] = (x - box.x0, y + (height - box.height) / 2.0 - box.y0)
            x += box.width + GROUP_GAP
        y += height + GROUP_GAP
    return offsets


def _placed(
    local: NetLayout, groups: Mapping[str, Group], offsets: Mapping[str, tuple[float, float]]
) -> NetLayout:
    """The layout with each group moved by its offset, and the bounds of it all."""
    positions, label_boxes = {}, {}
    for name, group in groups.items():
        dx, dy = offsets[name]
        for nid in group.neurons:
            x, y = local.positions[nid]
            positions[nid] = (x + dx, y + dy)
            if nid in local.label_boxes:
                label_boxes[nid] = local.label_boxes[nid].shift(dx, dy)
    placed = tuple(g.shift(*offsets[name]) for name, g in groups.items())
    boxes = [g.outer for g in placed]
    boxes += [Box.around(r.points(positions)) for r in local.routes if r.coupling]
    bounds = boxes[0].union(*boxes[1:]).grow(MARGIN)
    return replace(
        local, positions=positions, label_boxes=label_boxes, groups=placed, bounds=bounds
    )


def fit_layout(
    net: Net,
    *,
    group: str = "auto",
    size: tuple[float, float] | None = None,
    title_inches: float = 0.0,
) -> tuple[NetLayout, tuple[float, float]]:
    """The layout and a figure size (inches) that holds it with ``title_inches`` on top:
    INCHES_PER_UNIT (at least 3 x 2.5 inches) or, for a given ``size``, the largest
    scale at which the layout, labels included, fits."""
    if size is None:
        layout = net_layout(net, group=group)
        width = layout.bounds.width * INCHES_PER_UNIT
        height = layout.bounds.height * INCHES_PER_UNIT + title_inches
        return layout, (max(3.0, width), max(2.5, height))
    room_w, room_h = size[0], max(size[1] - title_inches, 0.1)
    scale = INCHES_PER_UNIT
    layout = net_layout(net, group=group, inches_per_unit=scale)
    for _ in range(8):  # labels grow in data units as the scale shrinks: settle on a fit
        fitted = min(room_w / layout.bounds.width, room_h / layout.bounds.height)
        if scale <= fitted < 1.03 * scale:
            break
        scale = 0.99 * fitted
        layout = net_layout(net, group=group, inches_per_unit=scale)
    while min(room_w / layout.bounds.width, room_h / layout.bounds.height) < scale:
        scale *= 0.95
        layout = net_layout(net, group=group, inches_per_unit=scale)
    return layout, size
