"""How a net walks: open-loop rhythm, closed-loop phases, hysteresis elements, sensors.

The thesis' analyses of evolved controllers asked four questions of every net; this
module asks them in one call, :func:`analyse_mechanism`, and counts the answers over many
nets, :func:`summarise`.

(a) **Open loop.** The net runs with its sensors held (no body) for ``open_steps``
    updates and its attractor is classified (:func:`analysis.dynamics.describe_trace`,
    second half of the run). The sensors are held at zero and at their means over the
    counted steps of the intact trial, from the reset state; and at ``snapshots``
    recorded moments evenly spaced over the counted steps, each starting from the
    trial's own neuron state at that moment (deafferentation in mid-walk). The net
    *oscillates* under a condition when its attractor is not a fixed point and some
    non-input neuron still swings by at least ``min_amplitude`` over that second half
    (a spiral that has not yet settled, or a flicker of 1e-6, does not count) with a
    period of at least ``min_period`` (2.5) net steps: the period-2 alternation a
    negative self-loop makes in discrete time is reported but is no rhythm. The period
    is the exact period in net steps if the attractor is periodic, else the mean period
    from midline crossings. Under *recorded*, the net oscillates if it does at any
    snapshot.
(b) **Closed loop.** In the intact trial (repeat 0) the period of the reference motor
    (the thorax-coxa motor with the clearest rhythm, i.e. the highest autocorrelation
    peak; the first one if none has a rhythm) is the lag of the highest autocorrelation peak after
    the autocorrelation first turns negative (counted steps only; ``None`` if that peak
    is below 0.3 or the motor is flat). Each other motor's phase is the lag, as a share
    of the period in [0, 1), at which its correlation with the reference peaks (it lags
    the reference by that share); ``coherence`` is that peak correlation (near 1: a
    marked phase relation). Step frequency and forward distance are the trial's.
(c) **Hysteresis elements.** Every non-input neuron with positive self-feedback whose
    effective loop gain (summed self weight times the transfer function's steepest
    slope: 1 for tanh and clip, 1/4 for sigmoid) exceeds 1 can be bistable. The neuron
    is taken out alone (its bias and self synapses kept) and the sum of its other
    inputs is swept up and down (:func:`analysis.hysteresis.sweep`); switch points and
    width are measured on that sweep, in units of that input sum. In the trial the
    same input sum is computed from the recorded outputs (exact, synapse delays
    included); the element is *used* when it crosses both switch points (goes above
    the up switch and below the down switch). Neurons with a positive self-loop of gain
    <= 1 are listed without a loop (``width`` None): their loop cannot open.
(d) **Sensor dependence.** Each sensor (or, on nets with more than eight sensors, each
    kind of sensor over all legs: ``TC-angle``, ``foot`` ...) is *held at its mean* of
    the intact trial of the same seed (the information is removed, the average drive
    kept) for ``repeats`` trials, repeat r on trial seed ``seed + r`` for intact and
    lesioned alike. The paired changes of forward distance and step frequency are
    given as mean and interval mean +- 1.96 sd / sqrt(n) (no interval for n = 1). The
    net *depends* on a sensor when, for either quantity, the interval excludes 0 and
    the mean change is at least ``min_effect`` (10 %) of the intact mean.
(e) **Loop through body and environment.** In the intact trial, the reference TC
    motor's command is read against its own joint's angle sensor: the angles at which
    the command turns from backward to forward (crosses 0 upward) and back. A reflex
    that switched on that angle alone would turn both ways at one angle, give or take
    the angle's travel in one net step (the loop's delay). A difference of more than
    ``BODY_LOOP_STEPS`` steps of travel is a hysteresis the net does not hold in a
    self-loop: the turn is set by other sensors and the body (the foot touching down,
    the leg lifted), as the thesis put it, by the interaction of motors, environment
    and sensors.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any

import numpy as np

from analysis.dynamics import FIXED_POINT, describe_trace
from analysis.experiments import Clamp, Trial, run_manipulated
from analysis.hysteresis import SweepConfig, single_neuron, sweep
from nets.errors import InputError
from nets.model import Net
from nets.runtime import compile_net

LOOP_GAIN = {"tanh": 1.0, "clip": 1.0, "sigmoid": 0.25}
"""Steepest slope of each transfer function that can make a bistable self-loop."""
MIN_PERIOD = 2.5
"""Shortest open-loop period (net steps) that counts as a rhythm: not the period-2 flicker."""
MIN_PERIOD_PEAK = 0.3
"""Smallest autocorrelation peak that counts as a closed-loop rhythm."""
MAX_SENSORS_ONE_BY_ONE = 8
"""Nets with more sensors are lesioned by sensor kind (all legs at once)."""
ZERO, MEAN, RECORDED = "zero", "mean", "recorded"
BODY_LOOP_STEPS = 2.0
"""Switch-angle difference, in net steps of the angle's travel, above which the command-
position relation is a loop through body and environment, not the loop's delay."""


# ---- results -------------------------------------------------------------------------
class _Record:
    """A result record whose JSON form is its fields in order (:func:`_fields_dict`)."""

    def as_dict(self) -> dict[str, Any]:
        return _fields_dict(self)


@dataclass(frozen=True, kw_only=True)
class BodyLoop(_Record):
    """(e) A motor's command against its joint's angle in the trial: where it turns."""

    motor: str
    sensor: str
    switch_up: float | None = None
    """Median angle (sensor value) at which the command crosses 0 upward."""
    switch_down: float | None = None
    travel: float | None = None
    """Median change of the angle per net step near the switches (the loop's delay)."""
    width_steps: float | None = None
    """|switch_up - switch_down| in units of ``travel``; None with fewer than two turns
    each way."""

    @property
    def is_loop(self) -> bool:
        """Wider than the delay explains: a hysteresis through body and environment."""
        return self.width_steps is not None and self.width_steps > BODY_LOOP_STEPS

    def as_dict(self) -> dict[str, Any]:
        return _fields_dict(self, is_loop=self.is_loop)


@dataclass(frozen=True, kw_only=True)
class OpenLoop(_Record):
    """The attractor with the sensors held under one condition."""

    condition: str
    """``"zero"``, ``"mean"`` or ``"recorded@T"`` (held at the sensors of net step T)."""
    kind: str
    """``"fixed point"``, ``"periodic"`` or ``"irregular"``."""
    period: float | None
    """Exact period (periodic) or mean period (irregular), net steps; None for a fixed
    point or when no period could be measured."""
    amplitude: float
    """Largest output range of a non-input neuron on the attractor."""
    oscillates: bool


@dataclass(frozen=True, kw_only=True)
class ClosedLoop(_Record):
    """Rhythm and phase relations of the intact trial (repeat 0)."""

    reference: str
    """Motor the period and phases refer to (the TC motor with the clearest rhythm)."""
    period: float | None
    """Period of the reference motor in net steps (None: no rhythm found)."""
    period_seconds: float | None
    step_frequency: float
    """Touchdowns per second, mean over legs."""
    touchdowns_per_cycle: float | None
    """step_frequency times the motor period: 1 when every motor cycle is one step."""
    forward_distance: float
    phases: Mapping[str, float | None]
    """Per motor: lag behind the reference as a share of the period, in [0, 1)."""
    coherence: Mapping[str, float | None]
    """Per motor: the correlation with the reference at that lag."""
    failed: bool


@dataclass(frozen=True, kw_only=True)
class HysteresisElement(_Record):
    """One neuron with positive self-feedback and the loop it makes alone."""

    neuron: str
    self_weight: float
    """Sum of the weights of its self synapses (every delay)."""
    gain: float
    """self_weight times the transfer function's steepest slope; the loop opens above 1."""
    switch_up: float | None = None
    """Sum of the other inputs at which the output jumps up (rising input)."""
    switch_down: float | None = None
    width: float | None = None
    """switch_up - switch_down; None if the loop does not open."""
    trial_low: float | None = None
    """Lowest and highest sum of other inputs in the trial's counted steps."""
    trial_high: float | None = None
    used: bool | None = None
    """The trial's input crosses both switch points (None without a trial or a loop)."""

    @property
    def is_element(self) -> bool:
        """A hysteresis element: the loop opens and was measured (width > 0)."""
        return self.width is not None and self.width > 0


@dataclass(frozen=True, kw_only=True)
class SensorEffect(_Record):
    """Paired change of stepping when one sensor (or kind) is held at its trial mean."""

    sensor: str
    neurons: tuple[int, ...]
    """Input neurons held together."""
    distance_change: float
    distance_interval: tuple[float, float] | None
    frequency_change: float
    frequency_interval: tuple[float, float] | None
    depends: bool
    failed: int = 0
    """Lesioned trials that failed (physics blow-up)."""


@dataclass(frozen=True, kw_only=True)
class Mechanism:
    """The four answers for one net in one world (closed loop and sensors need a world)."""

    name: str
    world: str | None
    hidden: int
    synapses: int
    open_loop: tuple[OpenLoop, ...]
    closed_loop: ClosedLoop | None
    hysteresis: tuple[HysteresisElement, ...]
    sensors: tuple[SensorEffect, ...]
    body_loop: BodyLoop | None = None
    """(e); None without a trial or without a TC motor and its angle sensor."""
    settings: Mapping[str, Any] = field(default_factory=dict)
    """steps, warmup, repeats, seed, scenario, snapshots, open_steps."""

    def oscillates(self, condition: str) -> bool | None:
        """Oscillation under ``zero``, ``mean`` or ``recorded`` (any snapshot); None if
        the condition was not run (no world)."""
        found = [o for o in self.open_loop if o.condition.partition("@")[0] == condition]
        return any(o.oscillates for o in found) if found else None

    @property
    def open_loop_class(self) -> str:
        """``"all"``, ``"some"`` or ``"none"``: under how many of the held conditions run
        (zero, mean, recorded) the net oscillates on its own."""
        runs = [self.oscillates(c) for c in (ZERO, MEAN, RECORDED)]
        runs = [r for r in runs if r is not None]
        if all(runs):
            return "all"
        return "some" if any(runs) else "none"

    @property
    def elements(self) -> tuple[HysteresisElement, ...]:
        """The self-loops that open (measured width > 0)."""
        return tuple(h for h in self.hysteresis if h.is_element)

    @property
    def uses_hysteresis(self) -> bool:
        return any(h.used for h in self.elements)

    @property
    def holds_hysteresis(self) -> bool:
        """A neural hysteresis element or a loop through body and environment."""
        return bool(self.elements) or (self.body_loop is not None and self.body_loop.is_loop)

    @property
    def dependencies(self) -> tuple[str, ...]:
        return tuple(s.sensor for s in self.sensors if s.depends)

    def as_dict(self) -> dict[str, Any]:
        return {
            "name": self.name,
            "world": self.world,
            "hidden": self.hidden,
            "synapses": self.synapses,
            "open_loop_class": self.open_loop_class,
            "open_loop": [o.as_dict() for o in self.open_loop],
            "closed_loop": None if self.closed_loop is None else self.closed_loop.as_dict(),
            "hysteresis": [h.as_dict() for h in self.hysteresis],
            "uses_hysteresis": self.uses_hysteresis,
            "sensors": [s.as_dict() for s in self.sensors],
            "depends_on": list(self.dependencies),
            "body_loop": None if self.body_loop is None else self.body_loop.as_dict(),
            "holds_hysteresis": self.holds_hysteresis,
            "settings": dict(self.settings),
        }


# ---- the analysis ----------------------------------------------------------------------
def world_of(net: Net, path: str | Path | None = None) -> str | None:
    """The world a net was made for, if recorded: ``meta.world``, ``meta.evolved.world``,
    ``meta.params.world`` (a seed's parameter), else the ``world`` of a run's
    ``config.yaml`` beside the net file ``path``; None if none says."""
    meta = net.meta
    for found in (
        meta.get("world"),
        _get(meta.get("evolved"), "world"),
        _get(meta.get("params"), "world"),
    ):
        if isinstance(found, str) and found:
            return found
    if path is not None:
        config = Path(path).parent / "config.yaml"
        if config.is_file():
            from nets.yamlio import load_yaml

            world = _get(load_yaml(config, "run config"), "world")
            if isinstance(world, str) and world:
                return world
    return None


def analyse_mechanism(
    net: Net,
    world: str | None = None,
    *,
    scenario: str | None = "flat",
    steps: int = 500,
    warmup: int = 20,
    repeats: int = 3,
    seed: int = 0,
    snapshots: int = 5,
    open_steps: int = 2000,
    min_amplitude: float = 0.05,
    min_period: float = MIN_PERIOD,
    min_effect: float = 0.1,
    noise: float | None = 0.02,
) -> Mechanism:
    """Open loop, closed loop, hysteresis elements and sensor dependence of ``net`` in
    ``world`` (see the module docstring for every definition). Without a world only the
    open loop at zero and the hysteresis loops are measured."""
    if repeats < 1:
        raise InputError(f"repeats must be at least 1, got {repeats}")
    if snapshots < 0:
        raise InputError(f"snapshots must be at least 0, got {snapshots}")
    if open_steps < 8:
        raise InputError(f"open_steps must be at least 8, got {open_steps}")
    settings = {
        "scenario": scenario,
        "steps": steps,
        "warmup": warmup,
        "repeats": repeats,
        "seed": seed,
        "snapshots": snapshots,
        "open_steps": open_steps,
        "min_amplitude": min_amplitude,
        "min_period": min_period,
    }
    zero = np.zeros(len(net.inputs))
    limits = {"steps": open_steps, "min_amplitude": min_amplitude, "min_period": min_period}
    open_loop = [held_open_loop(net, zero, ZERO, **limits)]
    if world is None:
        return _mechanism(
            net,
            None,
            settings,
            open_loop,
            closed_loop=None,
            hysteresis=tuple(hysteresis_elements(net)),
            sensors=(),
        )
    from sim.world import pybullet_world

    pybullet_world(world)
    trials = [
        Trial(
            world=world, scenario=scenario, steps=steps, seed=seed + r, warmup=warmup, noise=noise
        )
        for r in range(repeats)
    ]
    intact = [run_manipulated(net, trial, record=True) for trial in trials]
    trace = intact[0].trace
    counted = slice(min(warmup, len(trace.time) - 1), len(trace.time))
    inputs = [net.index_of(n.id) for n in net.inputs]
    means = trace.neurons[counted, inputs].mean(axis=0)
    open_loop.append(held_open_loop(net, means, MEAN, **limits))
    start, stop = counted.start, len(trace.time)
    moments = np.linspace(start, stop - 1, snapshots).round().astype(int) if snapshots else []
    for t in dict.fromkeys(int(m) for m in moments):
        open_loop.append(
            held_open_loop(
                net, trace.neurons[t, inputs], f"{RECORDED}@{t}", state=trace.neurons[t], **limits
            )
        )
    return _mechanism(
        net,
        world,
        settings,
        open_loop,
        closed_loop=(closed := closed_loop(intact[0], warmup)),
        body_loop=body_loop(trace, closed.reference, warmup),
        hysteresis=tuple(hysteresis_elements(net, trace=trace, warmup=warmup)),
        sensors=tuple(sensor_dependence(net, trials, intact, min_effect=min_effect, warmup=warmup)),
    )


def _mechanism(
    net: Net,
    world: str | None,
    settings: Mapping[str, Any],
    open_loop: Sequence[OpenLoop],
    **answers: Any,
) -> Mechanism:
    """The Mechanism of ``net`` in ``world``: its name and size, the settings, the open
    loop and the other ``answers`` (with or without a world alike)."""
    hidden, synapses = net.size
    return Mechanism(
        name=net.name or "(unnamed)",
        world=world,
        hidden=hidden,
        synapses=synapses,
        open_loop=tuple(open_loop),
        settings=settings,
        **answers,
    )


def held_open_loop(
    net: Net,
    sensors: np.ndarray,
    condition: str,
    steps: int = 2000,
    min_amplitude: float = 0.05,
    *,
    min_period: float = MIN_PERIOD,
    state: np.ndarray | None = None,
) -> OpenLoop:
    """Run ``net`` with its sensor vector held at ``sensors`` for ``steps`` updates, from
    reset or from the neuron outputs ``state`` (``net.neurons`` order), and classify."""
    controller = compile_net(net)
    controller.reset(None if state is None else np.asarray(state, dtype=float))
    held = np.asarray(sensors, dtype=float)
    trace = np.empty((steps, len(net.neurons)))
    for t in range(steps):
        controller.step(held)
        trace[t] = controller.outputs
    free = [net.index_of(n.id) for n in net.neurons if n.role != "input"]
    found = describe_trace(trace[:, free]) if free else None
    if found is None:  # a net of input neurons only
        return OpenLoop(
            condition=condition, kind=FIXED_POINT, period=None, amplitude=0.0, oscillates=False
        )
    amplitude = float(np.max(found.high - found.low))
    period = None
    if found.kind != FIXED_POINT:
        period = float(found.period) if found.period is not None else found.mean_period
    oscillates = (
        found.kind != FIXED_POINT
        and amplitude >= min_amplitude
        and period is not None
        and period >= min_period
    )
    return OpenLoop(
        condition=condition,
        kind=found.kind,
        period=period,
        amplitude=amplitude,
        oscillates=oscillates,
    )


def closed_loop(result: Any, warmup: int) -> ClosedLoop:
    """Period and phase relations of a recorded ``TrialResult`` (counted steps)."""
    trace = result.trace
    motors = trace.motors[min(warmup, max(0, len(trace.time) - 8)) :]
    labels = tuple(trace.motor_labels)
    candidates = [k for k, label in enumerate(labels) if "TC" in label] or [0]
    rhythms = {k: rhythm(motors[:, k]) for k in candidates}
    timed = [k for k in candidates if rhythms[k][0] is not None]
    ref = max(timed, key=lambda k: rhythms[k][1]) if timed else candidates[0]
    period = rhythms[ref][0]
    phases: dict[str, float | None] = {}
    coherence: dict[str, float | None] = {}
    for k, label in enumerate(labels):
        phases[label], coherence[label] = (
            phase_lag(motors[:, ref], motors[:, k], period) if period else (None, None)
        )
    seconds = None if period is None else period * result.net_dt
    return ClosedLoop(
        reference=labels[ref],
        period=period,
        period_seconds=seconds,
        step_frequency=float(result.step_frequency),
        touchdowns_per_cycle=None if seconds is None else float(result.step_frequency) * seconds,
        forward_distance=float(result.forward_distance),
        phases=phases,
        coherence=coherence,
        failed=bool(result.failed),
    )


def body_loop(trace: Any, motor: str, warmup: int) -> BodyLoop | None:
    """(e) for ``motor`` (a TC motor) and its joint's angle sensor in a recorded trace."""
    sensor = motor.replace("motor", "angle")
    if "TC" not in motor or sensor not in trace.sensor_labels:
        return None
    start = min(warmup, max(0, len(trace.time) - 8))
    command = trace.motors[start:, list(trace.motor_labels).index(motor)]
    angle = trace.sensors[start:, list(trace.sensor_labels).index(sensor)]
    up = np.flatnonzero((command[:-1] < 0) & (command[1:] >= 0)) + 1
    down = np.flatnonzero((command[:-1] >= 0) & (command[1:] < 0)) + 1
    if len(up) < 2 or len(down) < 2:
        return BodyLoop(motor=motor, sensor=sensor)
    turns = np.concatenate([up, down])
    travel = float(np.median(np.abs(angle[turns] - angle[turns - 1])))
    switch_up, switch_down = float(np.median(angle[up])), float(np.median(angle[down]))
    width = abs(switch_up - switch_down) / travel if travel > 0 else math.inf
    return BodyLoop(
        motor=motor,
        sensor=sensor,
        switch_up=switch_up,
        switch_down=switch_down,
        travel=travel,
        width_steps=float(width),
    )


def rhythm_period(signal: np.ndarray, *, min_peak: float = MIN_PERIOD_PEAK) -> float | None:
    """Period in samples: the lag of the highest autocorrelation peak after the
    autocorrelation first turns negative (parabola-refined); None if flat or weak."""
    return rhythm(signal, min_peak=min_peak)[0]


def rhythm(signal: np.ndarray, *, min_peak: float = MIN_PERIOD_PEAK) -> tuple[float | None, float]:
    """(:func:`rhythm_period`, the autocorrelation at that peak; 0 without a rhythm)."""
    x = np.asarray(signal, dtype=float)
    x = x - x.mean()
    n = len(x)
    energy = float(x @ x)
    if n < 8 or energy <= 1e-9 * n or np.std(x) < 1e-3:
        return None, 0.0
    r = np.correlate(x, x, "full")[n - 1 :] / energy
    negative = np.flatnonzero(r < 0.0)
    if negative.size == 0:
        return None, 0.0
    lo, hi = int(negative[0]), n // 2
    if hi <= lo + 1:
        return None, 0.0
    k = lo + int(np.argmax(r[lo:hi]))
    if r[k] < min_peak or k in (lo, hi - 1):
        return None, 0.0
    a, b, c = r[k - 1], r[k], r[k + 1]
    denominator = a - 2 * b + c
    shift = 0.5 * (a - c) / denominator if denominator != 0 else 0.0
    return float(k + shift), float(r[k])


def phase_lag(
    reference: np.ndarray, other: np.ndarray, period: float
) -> tuple[float | None, float | None]:
    """(lag of ``other`` behind ``reference`` as a share of ``period`` in [0, 1), the
    correlation at that lag); (None, None) if ``other`` is flat."""
    reference, other = np.asarray(reference, float), np.asarray(other, float)
    if np.std(other) < 1e-3 or np.std(reference) < 1e-3:
        return None, None
    lags = range(max(1, int(round(period))))
    best, best_lag = -2.0, 0
    for lag in lags:
        a, b = reference[: len(reference) - lag], other[lag:]
        if len(a) < 4 or np.std(a) < 1e-9 or np.std(b) < 1e-9:
            continue
        value = float(np.corrcoef(a, b)[0, 1])
        if value > best:
            best, best_lag = value, lag
    if best < -1.0:
        return None, None
    return (best_lag / period) % 1.0, best


def hysteresis_elements(
    net: Net,
    *,
    trace: Any = None,
    warmup: int = 0,
    points: int = 401,
    hold: int = 50,
) -> list[HysteresisElement]:
    """Every non-input neuron with a positive self-loop, its loop alone and (with a
    recorded ``trace``) whether the trial's other-input sum crosses both switches."""
    found = []
    for neuron in net.neurons:
        if neuron.role == "input":
            continue
        self_weight = sum(s.weight for s in net.synapses if s.source == s.target == neuron.id)
        if self_weight <= 0:
            continue
        gain = self_weight * LOOP_GAIN.get(neuron.transfer, 0.0)
        name = net.display_name(neuron.id)
        if gain <= 1.0:
            found.append(HysteresisElement(neuron=name, self_weight=self_weight, gain=gain))
            continue
        alone = single_neuron(self_weight, bias=neuron.bias)
        alone = Net(
            neurons=(alone.neurons[0], replace(alone.neurons[1], transfer=neuron.transfer)),
            synapses=alone.synapses,
            name=f"{name}-alone",
        )
        reach = abs(self_weight) + abs(neuron.bias) + 1.0
        loop = sweep(
            alone,
            input="I",
            outputs=["O"],
            config=SweepConfig(lo=-reach, hi=reach, points=points, hold=hold),
        ).loop(min_jump=0.3)
        width = loop.width if loop.width is not None and loop.width > 0 else None
        low = high = used = None
        if trace is not None:
            drive = other_inputs(net, neuron.id, trace.neurons)[min(warmup, len(trace.time) - 1) :]
            low, high = float(drive.min()), float(drive.max())
            if width is not None:
                used = bool(high > loop.switch_up and low < loop.switch_down)
        found.append(
            HysteresisElement(
                neuron=name,
                self_weight=self_weight,
                gain=gain,
                switch_up=loop.switch_up if width is not None else None,
                switch_down=loop.switch_down if width is not None else None,
                width=width,
                trial_low=low,
                trial_high=high,
                used=used,
            )
        )
    return found


def other_inputs(net: Net, neuron_id: int, outputs: np.ndarray) -> np.ndarray:
    """Per net step t, the sum of the weighted inputs of ``neuron_id`` from every other
    neuron (bias and self synapses excluded), as the update of step t sums them.

    ``outputs`` is a recorded ``trace.neurons`` (row t: inputs seen at t, other neurons'
    outputs after step t), so the update of step t reads other neurons at row t - 1 - d
    and input neurons at row t - d for a synapse of delay d (zero before the start)."""
    outputs = np.asarray(outputs, dtype=float)
    steps = outputs.shape[0]
    total = np.zeros(steps)
    for synapse in net.synapses:
        if synapse.target != neuron_id or synapse.source == neuron_id:
            continue
        column = outputs[:, net.index_of(synapse.source)]
        shift = synapse.delay + (0 if net.neuron(synapse.source).role == "input" else 1)
        shifted = np.zeros(steps)
        if shift < steps:
            shifted[shift:] = column[: steps - shift]
        total += synapse.weight * shifted
    return total


def sensor_groups(net: Net, labels: Sequence[str]) -> dict[str, tuple[int, ...]]:
    """Input neurons to hold together: one per sensor, or one group per sensor kind over
    the legs (``R1.foot`` ... ``L3.foot`` -> ``foot``) on nets with many sensors."""
    ids = [n.id for n in net.inputs]
    if len(ids) <= MAX_SENSORS_ONE_BY_ONE:
        return {label: (i,) for label, i in zip(labels, ids, strict=True)}
    groups: dict[str, list[int]] = {}
    for label, i in zip(labels, ids, strict=True):
        kind = re.sub(r"[RL]\d", "", re.sub(r"^[RL]\d\.", "", label))
        groups.setdefault(kind, []).append(i)
    return {kind: tuple(members) for kind, members in groups.items()}


def sensor_dependence(
    net: Net,
    trials: Sequence[Trial],
    intact: Sequence[Any],
    *,
    min_effect: float = 0.1,
    warmup: int = 20,
) -> list[SensorEffect]:
    """Hold each sensor group at its mean of the intact trial of the same seed, on every
    trial, and compare distance and step frequency pairwise (module docstring, (d))."""
    labels = intact[0].trace.sensor_labels
    effects = []
    base_distance = np.array([r.forward_distance for r in intact])
    base_frequency = np.array([r.step_frequency for r in intact])
    for sensor, members in sensor_groups(net, labels).items():
        distance, frequency, failed = [], [], 0
        for trial, reference in zip(trials, intact, strict=True):
            neurons = reference.trace.neurons[min(warmup, len(reference.trace.time) - 1) :]
            clamps = [
                Clamp(neuron=i, value=float(neurons[:, net.index_of(i)].mean())) for i in members
            ]
            result = run_manipulated(net, trial, clamps=clamps)
            failed += int(result.failed)
            distance.append(result.forward_distance - reference.forward_distance)
            frequency.append(result.step_frequency - reference.step_frequency)
        d_mean, d_interval = _mean_interval(distance)
        f_mean, f_interval = _mean_interval(frequency)
        depends = _matters(d_mean, d_interval, base_distance, min_effect) or _matters(
            f_mean, f_interval, base_frequency, min_effect
        )
        effects.append(
            SensorEffect(
                sensor=sensor,
                neurons=members,
                distance_change=d_mean,
                distance_interval=d_interval,
                frequency_change=f_mean,
                frequency_interval=f_interval,
                depends=depends,
                failed=failed,
            )
        )
    return effects


# ---- many nets -------------------------------------------------------------------------
@dataclass(frozen=True, kw_only=True)
class Summary(_Record):
    """The thesis-style counts over many nets."""

    nets: int
    open_loop: Mapping[str, int]
    """How many oscillate on their own under ``all`` held conditions, ``some``, ``none``."""
    with_element: int
    """Nets holding a neural hysteresis element (a self-loop that opens, width > 0)."""
    using_element: int
    """Nets whose trial input crosses both switch points of one of their elements."""
    with_element_in_trial: int
    """Nets holding an element that had a trial (the ones ``using_element`` counts from)."""
    with_body_loop: int
    """Nets whose TC command turns at angles further apart than the loop's delay explains
    (module docstring, (e))."""
    holding_hysteresis: int
    """Nets with a neural hysteresis element or such a loop through body and environment."""
    stepping: int
    """Nets with a closed-loop rhythm (a period found) in their trial."""
    closed_loop: int
    """Nets that had a trial (a world); the others were held at zero only."""
    sensor_dependent: int
    """Nets that depend on at least one sensor (module docstring, (d))."""
    hidden: tuple[float, int, int]
    """Hidden neurons: median, min, max."""
    synapses: tuple[float, int, int]


def summarise(mechanisms: Sequence[Mechanism]) -> Summary:
    """Count the answers over ``mechanisms`` (at least one)."""
    if not mechanisms:
        raise InputError("no nets to summarise")
    classes = [m.open_loop_class for m in mechanisms]
    with_trial = [m for m in mechanisms if m.closed_loop is not None]
    return Summary(
        nets=len(mechanisms),
        open_loop={c: classes.count(c) for c in ("all", "some", "none")},
        with_element=sum(bool(m.elements) for m in mechanisms),
        using_element=sum(m.uses_hysteresis for m in mechanisms),
        with_element_in_trial=sum(bool(m.elements) for m in with_trial),
        with_body_loop=sum(m.body_loop is not None and m.body_loop.is_loop for m in mechanisms),
        holding_hysteresis=sum(m.holds_hysteresis for m in mechanisms),
        stepping=sum(m.closed_loop.period is not None for m in with_trial),
        closed_loop=len(with_trial),
        sensor_dependent=sum(bool(m.dependencies) for m in mechanisms),
        hidden=_spread([m.hidden for m in mechanisms]),
        synapses=_spread([m.synapses for m in mechanisms]),
    )


def format_summary(summary: Summary) -> str:
    """The summary as text, one finding a line, with the thesis' claim it tests."""
    n, counts = summary.nets, summary.open_loop
    hidden, synapses = summary.hidden, summary.synapses
    untried = n - summary.closed_loop
    zero_only = f" ({untried} without a world: held at zero only)" if untried else ""
    lines = [
        f"nets: {n}",
        f"open loop (sensors held): {counts['all']} oscillate under every held condition, "
        f"{counts['some']} under some, {counts['none']} under none{zero_only} "
        f"(thesis: most need their sensors, reflex oscillators)",
        f"hysteresis element (self-loop gain > 1, loop measured): {summary.with_element} of {n}; "
        f"the trial crosses both switch points in {summary.using_element} of the "
        f"{summary.with_element_in_trial} with a trial "
        f"(thesis: every net has one, or a hysteresis through body and environment)",
        f"hysteresis through body and environment (the TC command turns at angles more than "
        f"{BODY_LOOP_STEPS:g} steps of travel apart): {summary.with_body_loop} of "
        f"{summary.closed_loop} with a trial; a neural element or such a loop: "
        f"{summary.holding_hysteresis} of {n} (thesis: all)",
        f"closed-loop rhythm: {summary.stepping} of {summary.closed_loop} with a trial; "
        f"depend on a sensor: {summary.sensor_dependent} of {summary.closed_loop}",
        f"size: hidden neurons median {hidden[0]:g} (range {hidden[1]}-{hidden[2]}), "
        f"synapses median {synapses[0]:g} (range {synapses[1]}-{synapses[2]})",
    ]
    return "\n".join(lines)


def format_line(mechanism: Mechanism) -> str:
    """One line per net for a table over many nets."""
    m = mechanism
    recorded = [o for o in m.open_loop if o.condition.startswith(RECORDED)]
    shown = []
    for condition in (ZERO, MEAN):
        entry = next((o for o in m.open_loop if o.condition == condition), None)
        if entry is not None:
            shown.append(f"{condition} {_steps(entry.period) if entry.oscillates else '-'}")
    if recorded:
        shown.append(f"rec {sum(o.oscillates for o in recorded)}/{len(recorded)}")
    closed = "-"
    if m.closed_loop is not None:
        c = m.closed_loop
        closed = f"{_steps(c.period)} steps, {c.step_frequency:.2f} Hz, {c.forward_distance:.2f} ul"
    used = "-" if m.closed_loop is None else sum(bool(h.used) for h in m.elements)
    loop = m.body_loop
    body = "-" if loop is None or loop.width_steps is None else f"{loop.width_steps:.1f} steps"
    return (
        f"{m.name}  [{m.world or 'no world'}]  size {m.hidden}/{m.synapses}  "
        f"open: {', '.join(shown)} ({m.open_loop_class})  closed: {closed}  "
        f"hysteresis: {len(m.elements)} (used {used})  body loop: {body}  "
        f"depends on: {', '.join(m.dependencies) or '-'}"
    )


def format_report(mechanism: Mechanism) -> str:
    """The full report of one net."""
    m = mechanism
    lines = [
        f"net {m.name} in {m.world or '(no world: open loop at zero and loops only)'}, "
        f"{m.hidden} hidden neuron(s), {m.synapses} synapses",
        f"open loop (sensors held, {m.settings.get('open_steps')} steps): {m.open_loop_class}",
    ]
    for o in m.open_loop:
        if o.oscillates:
            period = f"oscillates, period {_steps(o.period)} steps"
        elif o.period is not None:
            period = f"period {_steps(o.period)} steps, no rhythm (too short or too small)"
        else:
            period = "no oscillation"
        lines.append(f"  {o.condition:<14} {o.kind:<12} {period}, amplitude {o.amplitude:.3g}")
    if m.closed_loop is not None:
        c = m.closed_loop
        seconds = "" if c.period_seconds is None else f" ({c.period_seconds:.3g} s)"
        failed = ", FAILED" if c.failed else ""
        per_cycle = (
            ""
            if c.touchdowns_per_cycle is None
            else f" ({c.touchdowns_per_cycle:.2g} touchdowns per cycle)"
        )
        lines.append(
            f"closed loop: period {_steps(c.period)} steps{seconds} of {c.reference}, "
            f"step frequency {c.step_frequency:.3g} Hz{per_cycle}, forward distance "
            f"{c.forward_distance:.3g} ul{failed}"
        )
        for label, phase in c.phases.items():
            if label == c.reference:
                continue
            shown = "-" if phase is None else f"{phase:.2f}"
            strength = c.coherence[label]
            coh = "" if strength is None else f" (correlation {strength:.2f})"
            lines.append(f"  {label:<14} phase {shown}{coh}")
    lines.append(f"hysteresis: {len(m.elements)} element(s) among {len(m.hysteresis)} self-loops")
    for h in m.hysteresis:
        if h.width is None:
            lines.append(
                f"  {h.neuron:<14} self {h.self_weight:.3g}, gain {h.gain:.3g} <= 1: no loop"
            )
            continue
        trial = ""
        if h.trial_low is not None:
            verdict = "crosses both" if h.used else "does not cross both"
            trial = f"; trial input {h.trial_low:.3g}..{h.trial_high:.3g} {verdict}"
        lines.append(
            f"  {h.neuron:<14} self {h.self_weight:.3g}: switch up {h.switch_up:.3g}, "
            f"down {h.switch_down:.3g}, width {h.width:.3g}{trial}"
        )
    loop = m.body_loop
    if loop is not None and loop.width_steps is not None:
        verdict = "a loop through body and environment" if loop.is_loop else "the delay only"
        lines.append(
            f"body loop: {loop.motor} turns forward at {loop.sensor} {loop.switch_up:.3g}, "
            f"back at {loop.switch_down:.3g}: {loop.width_steps:.1f} steps of travel "
            f"({loop.travel:.3g} per step), {verdict}"
        )
    if m.sensors:
        lines.append(
            f"sensors held at their trial mean ({m.settings.get('repeats')} repeats, "
            "change +- 95 % interval):"
        )
        for s in m.sensors:
            mark = "  depends" if s.depends else ""
            failed = f"  ({s.failed} failed)" if s.failed else ""
            lines.append(
                f"  {s.sensor:<14} distance {_change(s.distance_change, s.distance_interval)}, "
                f"step frequency {_change(s.frequency_change, s.frequency_interval)}"
                f"{mark}{failed}"
            )
    return "\n".join(lines)


# ---- helpers -----------------------------------------------------------------------------
def _get(mapping: Any, key: str) -> Any:
    return mapping.get(key) if isinstance(mapping, Mapping) else None


def _mean_interval(values: Sequence[float]) -> tuple[float, tuple[float, float] | None]:
    x = np.asarray(values, dtype=float)
    mean = float(np.mean(x))
    if len(x) < 2:
        return mean, None
    half = 1.96 * float(np.std(x, ddof=1)) / math.sqrt(len(x))
    return mean, (mean - half, mean + half)


def _matters(
    mean: float, interval: tuple[float, float] | None, base: np.ndarray, min_effect: float
) -> bool:
    if interval is None or not (interval[0] > 0 or interval[1] < 0):
        return False
    return abs(mean) >= min_effect * abs(float(np.mean(base)))


def _spread(values: Sequence[int]) -> tuple[float, int, int]:
    return float(np.median(values)), int(min(values)), int(max(values))


def _fields_dict(record: Any, **extra: Any) -> dict[str, Any]:
    """A result record as JSON-ready plain data: its fields in order (mappings as dicts,
    tuples as lists), then ``extra``."""

    def plain(value: Any) -> Any:
        if isinstance(value, Mapping):
            return dict(value)
        return list(value) if isinstance(value, tuple) else value

    return {f.name: plain(getattr(record, f.name)) for f in fields(record)} | extra


def _steps(period: float | None) -> str:
    return "-" if period is None else f"{period:.3g}"


def _change(mean: float, interval: tuple[float, float] | None) -> str:
    if interval is None:
        return f"{mean:+.3g}"
    return f"{mean:+.3g} [{interval[0]:+.3g}, {interval[1]:+.3g}]"
