"""Input-output hysteresis: sweep one input up then down and find the switching points.

The net's state carries over from one sweep value to the next (no reset), so a net with
two stable states for the same input stays on the branch it came from; that memory is
the hysteresis (Grinke et al. 2015, supplement section 2; the thesis' swing/stance
switch). Rule for switching points, per branch and recorded output: the switch is the
largest change of the output between two neighbouring sweep values, located at their
midpoint, provided it is at least ``min_jump``; otherwise the branch has no switch. The
loop width is ``switch_up - switch_down`` when both branches switch. The sweep therefore
locates a switch to within half a sweep step, given a hold long enough for the net to
settle (near a switch the settling slows down, see the notebook).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from analysis.bench import Bench, NeuronRef, Settings, neuron_name
from analysis.parameters import Axis
from nets.errors import InputError
from nets.model import Net, Neuron, Synapse


@dataclass(frozen=True, kw_only=True)
class SweepConfig:
    """Range and pace of a sweep."""

    lo: float = -2.0
    """Lowest value of the swept input (the sweep starts here)."""
    hi: float = 2.0
    """Highest value, where the sweep turns round."""
    points: int = 201
    """Sweep values per branch, evenly spaced from ``lo`` to ``hi``."""
    hold: int = 50
    """Net updates at each value before the outputs are read."""

    def __post_init__(self) -> None:
        if not (math.isfinite(self.lo) and math.isfinite(self.hi)) or self.lo >= self.hi:
            raise InputError(f"sweep range needs lo < hi, got lo={self.lo}, hi={self.hi}")
        if self.points < 2:
            raise InputError(f"a sweep needs at least 2 points, got {self.points}")
        if self.hold < 1:
            raise InputError(f"hold must be at least 1 step, got {self.hold}")

    @property
    def inputs(self) -> np.ndarray:
        return np.linspace(self.lo, self.hi, self.points)

    @property
    def resolution(self) -> float:
        """Distance between neighbouring sweep values."""
        return (self.hi - self.lo) / (self.points - 1)


@dataclass(frozen=True, kw_only=True)
class Loop:
    """Switching points of one recorded output; ``None`` where a branch does not switch."""

    output: str
    switch_up: float | None
    """Input at which the output jumps while the input rises."""
    switch_down: float | None
    """Input at which it jumps back while the input falls."""
    jump_up: float
    """Signed output change at the up switch (the largest change, even if below min_jump)."""
    jump_down: float
    """Signed output change at the down switch, in the sweep's (falling) direction."""
    area: float
    """Area between the branches, the integral of |up - down|: 0 without hysteresis."""

    @property
    def width(self) -> float | None:
        """``switch_up - switch_down``; ``None`` unless both branches switch."""
        if self.switch_up is None or self.switch_down is None:
            return None
        return self.switch_up - self.switch_down


@dataclass(frozen=True, kw_only=True)
class Sweep:
    """Outputs recorded on the way up and on the way down, both in ascending input order."""

    swept: str
    """Name (label or id) of the swept neuron."""
    recorded: tuple[str, ...]
    """Names of the recorded neurons: the columns of ``up`` and ``down``."""
    inputs: np.ndarray
    """Sweep values, ascending (points,)."""
    up: np.ndarray
    """``up[i, k]``: output k after holding ``inputs[i]`` on the rising branch."""
    down: np.ndarray
    """``down[i, k]``: the same on the falling branch (visited from the top)."""
    settings: Mapping[str, float]
    """The other neurons' held values during the sweep."""

    def column(self, output: NeuronRef | None = None) -> int:
        """Column of a recorded output (the first one if ``None``)."""
        if output is None:
            return 0
        name = str(output)
        if name not in self.recorded:
            raise InputError(f"{name!r} was not recorded; recorded: {', '.join(self.recorded)}")
        return self.recorded.index(name)

    def loop(self, output: NeuronRef | None = None, *, min_jump: float = 0.3) -> Loop:
        """Switching points and width of the loop of ``output`` (see the module rule)."""
        k = self.column(output)
        return find_loop(
            self.inputs, self.up[:, k], self.down[:, k], min_jump=min_jump, output=self.recorded[k]
        )

    def as_dict(self, output: NeuronRef | None = None, *, min_jump: float = 0.3) -> dict[str, Any]:
        """The CLI's JSON shape for one output: inputs, branches, switches and width."""
        k = self.column(output)
        loop = self.loop(self.recorded[k], min_jump=min_jump)
        return {
            "inputs": self.inputs.tolist(),
            "up": self.up[:, k].tolist(),
            "down": self.down[:, k].tolist(),
            "switch_up": loop.switch_up,
            "switch_down": loop.switch_down,
            "width": loop.width,
        }


def sweep(
    net: Net,
    *,
    input: NeuronRef,
    outputs: Sequence[NeuronRef],
    config: SweepConfig | None = None,
    settings: Settings | None = None,
) -> Sweep:
    """Sweep neuron ``input`` from ``lo`` to ``hi`` and back, recording ``outputs``.

    ``input`` is usually an input neuron (its sensor value is swept); any other neuron is
    clamped to the sweep value instead, which probes a module inside a controller.
    ``settings`` hold other neurons fixed (inputs not named there are 0)."""
    config = config or SweepConfig()
    settings = dict(settings or {})
    swept = net.neuron(input)
    if not outputs:
        raise InputError("name at least one output to record")
    columns = [net.index_of(ref) for ref in outputs]
    for ref in settings:
        if net.neuron(ref).id == swept.id:
            raise InputError(f"neuron {ref!r} is swept; it cannot also be set")
    bench = Bench(net, settings)
    inputs = config.inputs
    up = np.empty((config.points, len(columns)))
    down = np.empty_like(up)
    for i, value in enumerate(inputs):
        bench.hold(swept.id, value)
        bench.run(config.hold)
        up[i] = bench.outputs[columns]
    for i in range(config.points - 1, -1, -1):
        bench.hold(swept.id, inputs[i])
        bench.run(config.hold)
        down[i] = bench.outputs[columns]
    return Sweep(
        swept=neuron_name(net, swept.id),
        recorded=tuple(neuron_name(net, ref) for ref in outputs),
        inputs=inputs,
        up=up,
        down=down,
        settings={neuron_name(net, ref): float(v) for ref, v in settings.items()},
    )


def find_loop(
    inputs: np.ndarray,
    up: np.ndarray,
    down: np.ndarray,
    *,
    min_jump: float = 0.3,
    output: str = "",
) -> Loop:
    """Switching points of a branch pair given in ascending input order (module rule)."""
    inputs, up, down = (np.asarray(a, dtype=float) for a in (inputs, up, down))
    switch_up, jump_up = _largest_jump(inputs, up, min_jump)
    switch_down, jump_down = _largest_jump(inputs, down, min_jump)
    gap = np.abs(up - down)
    area = float(np.sum((gap[1:] + gap[:-1]) * np.diff(inputs)) / 2.0)
    return Loop(
        output=output,
        switch_up=switch_up,
        switch_down=switch_down,
        jump_up=jump_up,
        jump_down=-jump_down,  # the falling branch is walked from high to low inputs
        area=area,
    )


def _largest_jump(
    inputs: np.ndarray, values: np.ndarray, min_jump: float
) -> tuple[float | None, float]:
    steps = np.diff(values)
    k = int(np.argmax(np.abs(steps)))
    where = float((inputs[k] + inputs[k + 1]) / 2.0)
    return (where if abs(steps[k]) >= min_jump else None), float(steps[k])


# ---- the single self-exciting neuron: switching points in closed form -------------------
def single_neuron(self_weight: float, *, input_weight: float = 1.0, bias: float = 0.0) -> Net:
    """One tanh neuron ``o <- tanh(w o + v I + b)`` with input I: the simplest hysteresis."""
    return Net(
        neurons=(Neuron(1, "input", "I"), Neuron(2, "output", "O", bias=bias)),
        synapses=(Synapse(1, 2, input_weight), Synapse(2, 2, self_weight)),
        name="single-neuron",
        description=f"one tanh neuron, self weight {self_weight}",
    )


def single_neuron_switches(
    self_weight: float, *, input_weight: float = 1.0, bias: float = 0.0
) -> tuple[float, float]:
    """(switch_up, switch_down) of :func:`single_neuron`, exact for w > 1.

    Fixed points solve ``o = tanh(w o + a)``; a pair of them is born or dies where the
    slope ``w (1 - o^2)`` is 1, at ``o* = ±sqrt(1 - 1/w)``, i.e. at the net input
    ``a* = ±(w o* - atanh o*)``. The input is ``a = v I + b``."""
    w = float(self_weight)
    if w <= 1.0:
        raise InputError(f"a single tanh neuron is bistable only for self weight > 1, got {w}")
    if input_weight == 0:
        raise InputError("input weight 0: the input cannot switch the neuron")
    o_star = math.sqrt(1.0 - 1.0 / w)
    a_star = w * o_star - math.atanh(o_star)
    up, down = (a_star - bias) / input_weight, (-a_star - bias) / input_weight
    return (up, down) if input_weight > 0 else (down, up)


# ---- grids of sweeps ----------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class HysteresisGrid:
    """One sweep per (row value, column value): the supplement's Fig. 2 layout."""

    rows: Axis
    columns: Axis
    sweeps: tuple[tuple[Sweep, ...], ...]
    """``sweeps[r][c]`` for ``rows.values[r]``, ``columns.values[c]``."""

    def widths(self, output: NeuronRef | None = None, *, min_jump: float = 0.3) -> np.ndarray:
        """Loop widths (rows x columns), NaN where a branch does not switch."""
        return self._table(lambda s: s.loop(output, min_jump=min_jump).width)

    def switches(
        self, output: NeuronRef | None = None, *, min_jump: float = 0.3
    ) -> tuple[np.ndarray, np.ndarray]:
        """(switch_up, switch_down) tables (rows x columns), NaN where none."""
        up = self._table(lambda s: s.loop(output, min_jump=min_jump).switch_up)
        down = self._table(lambda s: s.loop(output, min_jump=min_jump).switch_down)
        return up, down

    def _table(self, value) -> np.ndarray:
        return np.array(
            [[np.nan if (v := value(s)) is None else v for s in row] for row in self.sweeps]
        )


def hysteresis_grid(
    net: Net,
    *,
    rows: Axis,
    columns: Axis,
    input: NeuronRef,
    outputs: Sequence[NeuronRef],
    config: SweepConfig | None = None,
    settings: Settings | None = None,
) -> HysteresisGrid:
    """Repeat :func:`sweep` for every combination of a row and a column parameter value."""
    base_settings = dict(settings or {})
    table = []
    for r in rows.values:
        row_net, row_settings = rows.vary(net, base_settings, r)
        line = []
        for c in columns.values:
            cell_net, cell_settings = columns.vary(row_net, row_settings, c)
            line.append(
                sweep(cell_net, input=input, outputs=outputs, config=config, settings=cell_settings)
            )
        table.append(tuple(line))
    return HysteresisGrid(rows=rows, columns=columns, sweeps=tuple(table))
