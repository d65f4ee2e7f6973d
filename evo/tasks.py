"""Evaluation tasks: what one trial of a net is, behind a small interface.

A task runs one net for one trial on one scenario and returns the trial's fitness terms.
Two kinds exist:

* :class:`SimTask` - a pybullet world of :mod:`sim` (``rail:fore|middle|hind``,
  ``hexapod``), driven by :func:`sim.executor.run_trial`;
* :class:`KinematicTask` - ``world: none`` (one rail leg) and ``none:hexapod`` (six legs
  carrying one body): no physics at all, a kinematic stand-in (see its docstring). A
  trial takes about a millisecond, so it serves fast tests (co-evolution's too) and quick
  looks at what evolution does with a net's dynamics.

Workers build a task once (per process and thread) with :func:`task_for` and reuse it.
"""

from __future__ import annotations

import threading
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from nets import Net, compile_net
from nets.errors import InputError
from nets.interface import LEG_MOTORS, LEG_SENSORS
from nets.worlds import world_spec
from nets.yamlio import suggest


@dataclass(frozen=True, kw_only=True)
class TrialSpec:
    """How long and how noisy one trial is, and whether its traces are recorded."""

    steps: int
    warmup: int
    noise: float
    seed: int
    record: bool = False


class Task:
    """What the evaluator needs from a world: its fitness terms and one trial of a net
    (each kind implements :meth:`trial`)."""

    terms: tuple[str, ...]
    """Names of the fitness terms a trial returns."""
    default_weights: Mapping[str, float]
    """Fitness weights used when the config's ``fitness`` mapping is empty."""

    def run_trial(
        self,
        net: Net,
        scenario: str,
        *,
        steps: int,
        warmup: int,
        noise: float,
        seed: int,
        record: bool = False,
    ) -> TrialOutcome:
        """One trial of ``net`` on ``scenario``: ``steps`` counted net steps after ``warmup``."""
        spec = TrialSpec(steps=steps, warmup=warmup, noise=noise, seed=seed, record=record)
        return self.trial(net, scenario, spec)

    def trial(self, net: Net, scenario: str, spec: TrialSpec) -> TrialOutcome:
        raise NotImplementedError


@dataclass(frozen=True)
class TrialOutcome:
    """The fitness terms of one trial, and (when recorded) per-step traces."""

    terms: dict[str, float]
    traces: dict[str, list[float]] | None = None


# ---- world: none ---------------------------------------------------------------------
KINEMATIC_GROUND = {"flat": 0.0, "high-ground": 0.3, "low-ground": -0.3}
"""Scenarios of ``world: none``: the CTr angle below which the foot touches the ground."""


class KinematicTask(Task):
    """``world: none`` (one leg) and ``none:hexapod`` (six legs under one body): no physics,
    a kinematic stand-in for tests and for looking at what evolution does with dynamics.

    Each leg has the rail interface (inputs TC, CTr, FTi angle and foot contact; outputs
    the three motors; legs one after another, R1..L3, for the hexapod). Each step the joint
    angles follow the motor commands through a first-order lag (``angle += 0.5 * (motor -
    angle)``); a foot touches the ground while its CTr angle is below the scenario's ground
    level; while it touches, a backward TC movement (positive angle change) pushes the body
    forward by ``STRIDE * change`` and a forward one drags it back. The body advances by
    the mean push of the legs on the ground, but only while at least ``support`` feet are
    down (with fewer it sags and slides back to where it stood): for the hexapod, legs
    stepping all at once go nowhere, and coordination between legs - what coupling is for
    - pays off. Terms:

    * ``forward_distance``: body displacement after warm-up (thesis units, ~m);
    * ``oscillation``: mean absolute change of the motor commands per step;
    * ``amplitude``: mean over motors of the commands' standard deviation.

    Sensors and motors get gaussian noise of standard deviation ``noise``.
    """

    terms = ("forward_distance", "oscillation", "amplitude")
    default_weights: Mapping[str, float] = {"forward_distance": 1.0}
    STRIDE = 0.1
    LAG = 0.5

    def __init__(self, legs: int = 1, support: int = 1) -> None:
        self.legs = legs
        self.support = support

    def trial(self, net: Net, scenario: str, spec: TrialSpec) -> TrialOutcome:
        steps, warmup, noise, record = spec.steps, spec.warmup, spec.noise, spec.record
        rng = np.random.default_rng(spec.seed)
        ground = KINEMATIC_GROUND[scenario]
        controller = compile_net(net)
        controller.reset()
        legs = self.legs
        angles = rng.uniform(-0.1, 0.1, (legs, 3))
        distance = 0.0
        motors_seen = np.zeros((steps, legs * 3))
        names = [*LEG_SENSORS, *LEG_MOTORS] if legs == 1 else []
        traces: dict[str, list[float]] = {name: [] for name in (*names, "x", "stance_legs")}
        for step in range(warmup + steps):
            contact = np.where(angles[:, 1] < ground, 0.5, 0.0)
            sensed = np.clip(angles + rng.normal(0.0, noise, angles.shape), -1, 1)
            sensors = np.column_stack([sensed, contact]).ravel()
            motors = np.clip(
                np.asarray(controller.step(sensors)) + rng.normal(0.0, noise, legs * 3), -1, 1
            )
            change = self.LAG * (motors.reshape(legs, 3) - angles)
            angles = np.clip(angles + change, -1, 1)
            if step >= warmup:
                stance = contact > 0
                if stance.sum() >= self.support:
                    distance += self.STRIDE * float(change[stance, 0].sum()) / legs
                motors_seen[step - warmup] = motors
                if record:
                    for name, value in zip(names, (*sensors, *motors), strict=False):
                        traces[name].append(float(value))
                    traces["x"].append(distance)
                    traces["stance_legs"].append(float(stance.sum()))
        oscillation = float(np.abs(np.diff(motors_seen, axis=0)).mean()) if steps > 1 else 0.0
        amplitude = float(motors_seen.std(axis=0).mean())
        return TrialOutcome(
            terms={
                "forward_distance": distance,
                "oscillation": oscillation,
                "amplitude": amplitude,
            },
            traces=traces if record else None,
        )


# ---- pybullet worlds -----------------------------------------------------------------
class SimTask(Task):
    """A pybullet world of :mod:`sim`, built once, driven by :func:`sim.executor.run_trial`.

    The config's ``steps`` are counted after ``warmup``; the executor counts the warm-up
    inside its ``steps``, so it gets ``warmup + steps``. A trial the executor reports as
    failed (the physics blew up) raises :class:`PhysicsFailure`, which fails the individual.
    """

    def __init__(self, world: str, options: Mapping[str, Any] | None = None) -> None:
        from sim import executor
        from sim.world import make_world

        self._executor = executor
        self._world = make_world(world, **dict(options or {}))
        self._scenarios: dict[str, Any] = {}
        self.terms = sim_terms()
        self.default_weights = {"forward_distance": 1.0}

    def trial(self, net: Net, scenario: str, spec: TrialSpec) -> TrialOutcome:
        if scenario not in self._scenarios:
            from scenarios import load_scenario

            self._scenarios[scenario] = load_scenario(scenario)
        result = self._executor.run_trial(
            net,
            self._world,
            self._scenarios[scenario],
            spec.warmup + spec.steps,
            spec.seed,
            warmup=spec.warmup,
            noise=spec.noise,
            record=spec.record,
        )
        if result.failed:
            raise PhysicsFailure(result.failure or "the physics blew up")
        terms = {k: float(v) for k, v in result.fitness_terms.items()}
        traces = trace_columns(result.trace) if spec.record and result.trace is not None else None
        return TrialOutcome(terms=terms, traces=traces)


class PhysicsFailure(RuntimeError):
    """The executor ended a trial early because the simulation became invalid."""


def trace_columns(trace: Any) -> dict[str, list[float]]:
    """A :class:`sim.trace.Trace` as named columns (its CSV layout, without 'step')."""
    rows = np.column_stack(
        [
            trace.time,
            trace.body_position,
            trace.body_orientation,
            trace.sensors,
            trace.motors,
            trace.neurons,
            trace.foot_contacts.astype(float),
        ]
    )
    names = trace.columns[1:]
    return {name: rows[:, i].tolist() for i, name in enumerate(names)}


def sim_terms() -> tuple[str, ...]:
    """Fitness term names the pybullet executor reports (read off an empty result)."""
    from sim.executor import TrialResult

    empty = TrialResult(world="", scenario=None, steps=0, warmup=0, net_dt=0.0)
    return tuple(empty.fitness_terms)


# ---- the kinds of world (main process, no world is built) ----------------------------
@dataclass(frozen=True, kw_only=True)
class TaskKind:
    """How the worlds of one registry kind (``nets.worlds``) run trials and are scored."""

    build: Callable[[str, Mapping[str, Any]], Task]
    """The task of a world (its name as given, options after '+' included) with its world
    options, built once per worker."""
    terms: Callable[[], tuple[str, ...]]
    """Names of the fitness terms a trial returns."""
    default_weights: Mapping[str, float]
    """Fitness weights used when the config's ``fitness`` mapping is empty."""
    scenarios: Callable[[], tuple[str, ...]]
    """The scenarios a world of this kind offers."""


def _list_scenarios() -> tuple[str, ...]:
    from scenarios import list_scenarios

    return tuple(list_scenarios())


PYBULLET = TaskKind(
    build=SimTask,
    terms=sim_terms,
    default_weights={"forward_distance": 1.0},
    scenarios=_list_scenarios,
)
TASK_KINDS: dict[str, TaskKind] = {
    "rail": PYBULLET,
    "hexapod": PYBULLET,
    "none": TaskKind(
        build=lambda world, options: KinematicTask(**world_spec(world).settings),
        terms=lambda: KinematicTask.terms,
        default_weights=KinematicTask.default_weights,
        scenarios=lambda: tuple(KINEMATIC_GROUND),
    ),
}
"""The trial of each world kind of the registry: a world is one registry entry, its kind
one row here (the pybullet kinds build through ``sim.world.BUILDERS``)."""


def task_kind(world: str) -> TaskKind:
    """The kind of a registered world (an InputError listing the worlds if unknown)."""
    return TASK_KINDS[world_spec(world).kind]


def check_world(world: str) -> None:
    """InputError unless ``world`` names a registered world."""
    task_kind(world)


def task_terms(world: str) -> tuple[tuple[str, ...], Mapping[str, float]]:
    """(term names, default weights) of a world's task, without building the world."""
    kind = task_kind(world)
    return kind.terms(), kind.default_weights


def weights_of(config: Any) -> dict[str, float]:
    """A run config's fitness weights: its own, or its world's defaults if it names none."""
    _, defaults = task_terms(config.world)
    return dict(config.fitness) if config.fitness else dict(defaults)


def check_fitness_terms(
    world: str, used: Iterable[str], *, file: str | Path | None = None, key: str | None = None
) -> None:
    """Refuse a fitness term the world does not report (``key``: the config section)."""
    terms, _ = task_terms(world)
    for term in used:
        if term not in terms:
            raise InputError(
                f"unknown fitness term {term!r}{suggest(term, terms)}; "
                f"the {world!r} world reports {', '.join(terms)}",
                file=file,
                key=f"{key}.{term}" if key else None,
            )


def scenario_names(world: str) -> tuple[str, ...]:
    """The scenarios a world offers."""
    return task_kind(world).scenarios()


_local = threading.local()


def task_for(world: str, options: tuple[tuple[str, Any], ...] = ()) -> Task:
    """The task of a world with its options (:func:`option_items`), built once per worker
    process and thread, then reused."""
    cache = getattr(_local, "tasks", None)
    if cache is None:
        cache = _local.tasks = {}
    key = (world, options)
    if key not in cache:
        cache[key] = task_kind(world).build(world, dict(options))
    return cache[key]


def option_items(options: Mapping[str, Any]) -> tuple[tuple[str, Any], ...]:
    """World options as sorted (name, value) pairs: hashable, and equal for equal options."""
    return tuple(sorted(options.items()))
