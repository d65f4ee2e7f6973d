"""The executor (the thesis' "Hinton"): runs a net in a world and measures the trial.

One net step is: sense -> net.step -> act -> ``physics_steps_per_net_step`` physics steps
(100 Hz physics, a net update at 10 Hz by default). Fitness terms count only after a
warm-up; a physics blow-up (NaN, runaway velocities, parts below the ground) ends the
trial as failed instead of raising. All randomness (terrain draws, sensor and motor noise)
comes from the ``seed`` given, so a trial's result depends on nothing else.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numba
import numpy as np

from nets import CompiledNet, Net, compile_net
from nets.errors import InputError
from scenarios import ResolvedScenario, Scenario, load_scenario
from sim._pybullet import pybullet as p
from sim.gait import GaitReport, gait_of_stance, touchdowns
from sim.stance import detect_stance
from sim.trace import Trace
from sim.trial_log import TrialLog
from sim.world import World, shared_world

MAX_JOINT_VELOCITY = 50.0
"""rad/s; beyond this (servos manage 1.2) the physics has blown up."""
BELOW_GROUND = 0.05
"""A foot or the body this far (ul) below the lowest terrain level has fallen through."""
STUCK_DISTANCE = 0.005
"""A trial moving less than this (ul) forward or backward counts as stuck."""
PACE = 1.2
"""Steps per second: the fastest walking pace ``paced_distance`` pays in full (the top of
the thesis robot's stepping band; its servos swing the TC joint across its range at most
about 0.6 times a second)."""
SLOWEST_PACE = 0.4
"""Steps per second below which ``paced_distance`` pays only step_frequency / SLOWEST_PACE
of the distance (the bottom of the stepping band): distance made with (almost) no steps is
dragged, slid or shaken forward, not walked (evolution found a fore leg that vibrates with
its foot down: 0.09-0.18 steps/s, duty factor 0.99, 0.062 ul/s, paid in full before)."""
FALLEN_HEIGHT = 0.5
"""The hexapod has fallen when its body sinks below this fraction of its start height."""

Seed = int | np.random.SeedSequence | np.random.Generator | None


@dataclass(kw_only=True)
class TrialResult:
    """Fitness terms and, if recorded, traces of one trial."""

    world: str
    scenario: ResolvedScenario
    steps: int
    warmup: int
    net_dt: float
    """Seconds per net step."""
    forward_distance: float = 0.0
    """Body x at the end minus body x after the warm-up (ul)."""
    mean_speed: float = 0.0
    """forward_distance over the counted time (ul/s)."""
    energy: float = 0.0
    """Sum over joints and counted net steps of |torque x joint velocity| x net_dt."""
    oscillation: float = 0.0
    """Mean over joints of the standard deviation of the mapped joint angle (0..1)."""
    jerk: float = 0.0
    """Mean absolute second difference of the net's motor outputs per step."""
    smooth_oscillation: float = 0.0
    """oscillation / (1 + 10 jerk): high for large, smooth joint movements (thesis 2.1.4)."""
    body_height: float = 0.0
    """Mean body height over the counted steps."""
    support: float = 0.0
    """Mean over the counted steps of body height / standing height, capped at 1: how well
    the legs carry the body (1 = never below the height of a mid-posture stance). Unlike
    body_height it gives nothing for lifting the body higher than standing."""
    carried_distance: float = 0.0
    """Forward distance with each net step's advance weighted by that step's support
    squared: distance made while the legs carry the body (a body dragged at 40 % of its
    standing height earns 16 %)."""
    fallen: bool = False
    stuck: bool = False
    failed: bool = False
    """The physics or the net blew up; the trial stopped early (evaluation scores a failed
    trial NaN, and an individual with one fails)."""
    failure: str = ""
    steps_run: int = 0
    foot_contact_fraction: dict[str, float] = field(default_factory=dict)
    """Per leg label: the fraction of counted steps with the foot touching terrain."""
    step_frequency: float = 0.0
    """Steps (touchdowns) per second, mean over legs (:mod:`sim.stance` on the foot
    readings of every physics step, :func:`sim.gait.step_frequency`)."""
    stride_length: float = 0.0
    """Body advance per step (ul): forward_distance over the mean number of touchdowns
    per leg (0 without steps)."""
    duty_factor: float = 0.0
    """Share of the counted time in stance, mean over legs."""
    joint_amplitude: float = 0.0
    """Share of each joint's range the trial used (max - min of its angle over the
    counted steps, over the range), mean over joints."""
    tc_amplitude: float = 0.0
    """joint_amplitude of the thorax-coxa (forward-backward) joints alone."""
    paced_distance: float = 0.0
    """carried_distance discounted for stepping faster than PACE, times
    ``min(1, (PACE / step_frequency)^2)``, or slower than SLOWEST_PACE, times
    ``step_frequency / SLOWEST_PACE`` (no steps: nothing). Quick twitches of the joints, and
    a foot shaken on the ground, make distance too; this pays only for walking while the
    body is carried. On the rail at its default stop the body never sinks below its
    standing height, so there it is the forward distance; with a lower stop
    (``rail_clearance`` < 0) a leg earns it only by holding the body up in stance."""
    alternation: float = 0.0
    """Share of the time neighbouring legs are in opposite phases (:func:`sim.gait.alternation`;
    0 for a single leg)."""
    alternation_beyond_chance: float = 0.0
    """alternation less what legs with unrelated phases score
    (:func:`sim.gait.alternation`; 0 for a single leg)."""
    frequency_spread: float = 0.0
    """Spread of the legs' step frequencies (:func:`sim.gait.frequency_spread`; 0 for a
    single leg); a penalty that pulls the legs to one rate."""
    gait: GaitReport | None = None
    """Per-leg stepping statistics and coordination indices of the counted steps."""
    stance: np.ndarray | None = None
    """Stance per physics step of the counted steps and per leg (what the gait counts)."""
    trace: Trace | None = None

    @property
    def fitness_terms(self) -> dict[str, float]:
        """Every scalar term, for the evolution's weighted fitness."""
        return {
            "forward_distance": self.forward_distance,
            "mean_speed": self.mean_speed,
            "energy": self.energy,
            "oscillation": self.oscillation,
            "jerk": self.jerk,
            "smooth_oscillation": self.smooth_oscillation,
            "body_height": self.body_height,
            "support": self.support,
            "carried_distance": self.carried_distance,
            "step_frequency": self.step_frequency,
            "stride_length": self.stride_length,
            "duty_factor": self.duty_factor,
            "joint_amplitude": self.joint_amplitude,
            "tc_amplitude": self.tc_amplitude,
            "paced_distance": self.paced_distance,
            "alternation": self.alternation,
            "alternation_beyond_chance": self.alternation_beyond_chance,
            "frequency_spread": self.frequency_spread,
            "fallen": float(self.fallen),
            "stuck": float(self.stuck),
            "failed": float(self.failed),
        }

    def as_dict(self) -> dict:
        """JSON-ready summary (no traces)."""
        return {
            "world": self.world,
            "scenario": self.scenario.as_dict(),
            "steps": self.steps,
            "warmup": self.warmup,
            "steps_run": self.steps_run,
            "forward_distance": self.forward_distance,
            "mean_speed": self.mean_speed,
            "failed": self.failed,
            "failure": self.failure,
            "fitness_terms": self.fitness_terms,
            "foot_contact_fraction": dict(self.foot_contact_fraction),
            "gait": None if self.gait is None else self.gait.as_dict(),
        }


def trial_rng(seed: Seed) -> np.random.Generator:
    """The trial's Generator from an int, a SeedSequence or a Generator (used as is)."""
    return np.random.default_rng(seed)


def child_seed(seed: int | np.random.SeedSequence, index: int) -> np.random.SeedSequence:
    """The index-th child of a seed, the same however often it is asked for."""
    sequence = seed if isinstance(seed, np.random.SeedSequence) else np.random.SeedSequence(seed)
    return np.random.SeedSequence(sequence.entropy, spawn_key=(*sequence.spawn_key, index))


def check_interface(net: Net, world: World) -> None:
    """A net for a world needs as many inputs as sensors and outputs as motors."""
    n_in, n_out = len(net.inputs), len(net.outputs)
    if n_in != world.n_sensors or n_out != world.n_motors:
        raise InputError(
            f"net {net.name or '(unnamed)'!r} has {n_in} inputs and {n_out} outputs, but "
            f"world {world.name} has {world.n_sensors} sensors and {world.n_motors} motors"
        )


def run_trial(
    net: Net | CompiledNet,
    world: World | str,
    scenario: Scenario | ResolvedScenario | str | None = None,
    steps: int = 1000,
    seed: Seed = 0,
    *,
    warmup: int = 20,
    physics_steps_per_net_step: int | None = None,
    noise: float | None = 0.02,
    record: bool = False,
    on_step=None,
) -> TrialResult:
    """Run one trial and return its fitness terms (and traces if ``record``).

    ``world`` may be a name ('rail:hind', 'hexapod'): the process-wide world is reused.
    ``physics_steps_per_net_step`` None takes the world's (its morphology's control period
    over the physics step: 10 for the thesis robot, 2 for AMOS).
    ``noise`` None keeps the world's default. ``on_step(world, t)`` is called after each
    net step (rendering frames); leave it None in evolution.
    """
    _check_steps(steps, warmup)
    if isinstance(world, str):
        world = shared_world(world)
    compiled = net if isinstance(net, CompiledNet) else compile_net(net)
    check_interface(compiled.net, world)
    update = world.update

    def control(t: int) -> np.ndarray:
        return update(compiled)  # sense -> net step -> act, one compiled call and a servo call

    recorded = compiled if record else None
    return _run(
        control,
        world,
        scenario,
        steps,
        seed,
        warmup,
        physics_steps_per_net_step,
        noise,
        recorded,
        on_step,
        compiled.reset,
    )


def _check_steps(steps: int, warmup: int) -> None:
    if steps <= 0 or warmup < 0 or warmup >= steps:
        raise InputError(f"need steps > warmup >= 0, got steps {steps}, warmup {warmup}")


def run_pattern(
    pattern: Callable[[int], np.ndarray],
    world: World | str,
    scenario: Scenario | ResolvedScenario | str | None = None,
    steps: int = 1000,
    seed: Seed = 0,
    *,
    warmup: int = 20,
    noise: float | None = 0.02,
) -> TrialResult:
    """An open-loop motor pattern (``pattern(t)``: the motor vector of net step ``t``, as
    in :mod:`sim.patterns`) measured exactly as a net's trial is: the physical reference for
    what a gait's figures can reach in a world."""
    _check_steps(steps, warmup)
    if isinstance(world, str):
        world = shared_world(world)
    act = world.act

    def control(t: int) -> np.ndarray:
        motors = np.asarray(pattern(t), dtype=np.float64)
        act(motors)
        return motors

    return _run(control, world, scenario, steps, seed, warmup, None, noise, None, None, None)


def _run(
    control: Callable[[int], np.ndarray],
    world: World,
    scenario: Scenario | ResolvedScenario | str | None,
    steps: int,
    seed: Seed,
    warmup: int,
    physics_steps_per_net_step: int | None,
    noise: float | None,
    recorded: CompiledNet | None,
    on_step,
    reset_controller: Callable[[], None] | None,
) -> TrialResult:
    """One trial of ``control`` (motor vector of step t, already sent to the servos)."""
    if physics_steps_per_net_step is None:
        physics_steps_per_net_step = world.physics_steps_per_net_step
    if isinstance(scenario, str):
        scenario = load_scenario(scenario)
    rng = trial_rng(seed)
    world.reset(scenario, rng, noise=noise)
    if reset_controller is not None:
        reset_controller()
    assert world.scenario is not None and world.terrain is not None
    result = TrialResult(
        world=world.name,
        scenario=world.scenario,
        steps=steps,
        warmup=warmup,
        net_dt=world.options.time_step * physics_steps_per_net_step,
    )
    trace = Trace.allocate(world, recorded, steps) if recorded is not None else None
    try:
        _loop(control, world, result, trace, recorded, physics_steps_per_net_step, on_step)
    except p.error as err:  # a broken simulation is a failed trial, never a crash
        result.failed, result.failure = True, f"pybullet error: {err}"
    if result.failed:
        world.discard_scene()  # nothing of a blown-up scene may reach the next trial
    if trace is not None:
        trace.time[:] = (np.arange(steps) + 1) * result.net_dt
        result.trace = trace.trimmed(result.steps_run)
    return result


def _loop(
    control: Callable[[int], np.ndarray],
    world: World,
    result: TrialResult,
    trace: Trace | None,
    recorded: CompiledNet | None,
    physics_steps: int,
    on_step,
) -> None:
    recording = TrialRecording.start(world, result.steps, physics_steps)
    advance, keep = world.step, recording.keep
    logged = 0
    for t in range(result.steps):
        motors = control(t)
        if not _finite(motors):  # a NaN target would blow the physics up: the net failed
            result.failed = True
            result.failure = NET_FAILURE
            break
        advance(physics_steps)
        if not keep(t):  # a blown-up step is not kept
            result.failed = True
            result.failure = recording.failure(world)
            break
        logged = t + 1
        if trace is not None:
            trace.record(t, world, recorded, motors)
        if on_step is not None:
            on_step(world, t)
    result.steps_run = t + 1
    world.log_readings(None)
    recording.measure(world, result, logged)
    if trace is not None:
        trace.fine_readings = recording.readings[: logged * physics_steps]
        trace.fine_dt = world.options.time_step


@dataclass
class TrialRecording:
    """What a trial keeps of its steps (the :class:`TrialLog` rows, the foot readings of
    every physics step) and the fitness terms measured from them: the executor's loop
    and a step-by-step driver (the Gymnasium environment) share it."""

    log: TrialLog
    readings: np.ndarray
    """Foot readings after every physics step (physics steps x legs)."""
    keep: Callable[[int], bool]
    """``keep(t)``: log net step ``t`` from the world's state; False if the physics blew up."""
    lowest: float
    """Height (ul) at or below which a foot or the body has fallen through the ground."""
    physics_steps: int

    @classmethod
    def start(cls, world: World, steps: int, physics_steps: int) -> TrialRecording:
        """Rows for ``steps`` net steps of a freshly reset world; its foot readings logged."""
        lowest = world.terrain.lowest - BELOW_GROUND  # type: ignore[union-attr]
        log = TrialLog(
            steps,
            world.n_motors,
            world.n_motors,
            len(world.legs),
            max_velocity=MAX_JOINT_VELOCITY,
            lowest=lowest,
        )
        log.start(world.body_position)
        readings = np.zeros((steps * physics_steps, len(world.legs)))
        world.log_readings(readings)
        keep = log.keeper(world.state, world.net_motors, world.foot_contacts)
        return cls(log, readings, keep, lowest, physics_steps)

    def measure(self, world: World, result: TrialResult, logged: int) -> None:
        """Every fitness term of ``result`` from the first ``logged`` steps (its
        ``steps_run`` set); may be called again after more steps."""
        counted = max(1, result.steps_run - result.warmup)
        sums = self.log.sums(result.warmup, logged, world.standing_height)
        result.energy = sums.energy
        _finish(
            world,
            result,
            sums.start_x,
            counted,
            sums.angle_sum,
            sums.angle_sq,
            sums.contact_steps,
            sums.jerk_sum,
            sums.height_sum,
        )
        result.support = sums.support_sum / counted
        result.carried_distance = sums.carried
        angles = self.log.angles[min(result.warmup, logged) : logged]
        _gait_terms(world, result, angles, self.readings, self.physics_steps)

    def failure(self, world: World) -> str:
        """Why a step was not kept: non-finite state, runaway joints or a fall through."""
        if not np.all(np.isfinite(world.joint_velocities)) or not np.all(
            np.isfinite(world.body_position)
        ):
            return "the physics went non-finite (NaN)"
        if np.abs(world.joint_velocities).max() >= MAX_JOINT_VELOCITY:
            return f"joint velocity beyond {MAX_JOINT_VELOCITY:g} rad/s"
        return "robot fell through the ground"


def _gait_terms(
    world: World, result: TrialResult, angles: np.ndarray, readings: np.ndarray, physics_steps: int
) -> None:
    """Stepping, stride, duty factor and joint amplitudes of the counted steps."""
    first = min(result.warmup, result.steps_run) * physics_steps
    fine = readings[first : first + len(angles) * physics_steps]
    dt = world.options.time_step
    result.stance = detect_stance(fine / world.morph.foot.sensor_full_reading, dt)
    labels = tuple(spec.label for spec in world.legs)
    result.gait = gait_of_stance(result.stance, labels, dt)
    frequencies = list(result.gait.step_frequency.values())
    result.step_frequency = float(np.mean(frequencies)) if frequencies else 0.0
    result.duty_factor = float(np.mean(list(result.gait.duty_factor.values()))) if labels else 0.0
    steps_per_leg = float(
        np.mean([len(touchdowns(result.stance[:, k])) for k in range(len(labels))])
    )
    result.stride_length = result.forward_distance / steps_per_leg if steps_per_leg else 0.0
    pace = pace_factor(result.step_frequency)
    result.paced_distance = result.carried_distance * pace
    result.alternation = result.gait.alternation or 0.0
    result.alternation_beyond_chance = result.gait.alternation_beyond_chance or 0.0
    result.frequency_spread = result.gait.frequency_spread or 0.0
    if len(angles):
        used = (angles.max(axis=0) - angles.min(axis=0)) / (world.joint_high - world.joint_low)
        result.joint_amplitude = float(np.mean(used))
        tc = [k for k, slot in enumerate(world.joint_slots) if slot is not None and slot[1] == 0]
        result.tc_amplitude = float(np.mean(used[tc])) if tc else 0.0


def pace_factor(step_frequency: float) -> float:
    """Share of the distance ``paced_distance`` pays at ``step_frequency`` steps per second:
    1 within [SLOWEST_PACE, PACE], falling linearly to 0 below, as (PACE / f)^2 above."""
    if step_frequency <= 0:
        return 0.0
    if step_frequency < SLOWEST_PACE:
        return step_frequency / SLOWEST_PACE
    return min(1.0, (PACE / step_frequency) ** 2)


NET_FAILURE = "the net's outputs went non-finite (NaN)"
"""Failure text of a trial stopped because the net, not the physics, produced NaN."""


@numba.njit(cache=True)
def _finite(values: np.ndarray) -> bool:
    """No NaN among ``values`` (an infinite output is clipped to the servo range, as any)."""
    for value in values:
        if value != value:
            return False
    return True


def _finish(
    world: World,
    result: TrialResult,
    start_x: float,
    counted: int,
    angle_sum: np.ndarray,
    angle_sq: np.ndarray,
    contact_steps: np.ndarray,
    jerk_sum: float,
    height_sum: float,
) -> None:
    result.energy = float(result.energy) * result.net_dt
    result.forward_distance = float(world.body_position[0] - start_x)
    result.mean_speed = result.forward_distance / (counted * result.net_dt)
    span = world.joint_high - world.joint_low
    mean = angle_sum / counted
    variance = np.maximum(angle_sq / counted - mean * mean, 0.0)
    # std of the angle mapped to [-1, 1] is 2 std / span; halved so full swings give ~1
    result.oscillation = float(np.mean(np.sqrt(variance) * 2.0 / span))
    result.jerk = float(jerk_sum) / (counted * world.n_motors)
    result.smooth_oscillation = result.oscillation / (1.0 + 10.0 * result.jerk)
    result.body_height = height_sum / counted
    result.stuck = abs(result.forward_distance) < STUCK_DISTANCE
    if world.kind == "hexapod":
        start = getattr(world, "start_height", 0.0)
        upright = _upright(world.body_orientation)
        result.fallen = bool(world.body_position[2] < FALLEN_HEIGHT * start or upright < 0.5)
    labels = [spec.label for spec in world.legs]
    result.foot_contact_fraction = {
        label: float(steps / counted) for label, steps in zip(labels, contact_steps, strict=True)
    }
    if result.failed:
        result.stuck = True


def _upright(quaternion: np.ndarray) -> float:
    """z component of the body's up axis: 1 upright, 0 on its side, -1 upside down."""
    x, y, _z, _w = quaternion
    return float(1.0 - 2.0 * (x * x + y * y))


def run_trials(
    net: Net,
    world: World | str,
    scenarios: Sequence[Scenario | ResolvedScenario | str | None],
    steps: int = 1000,
    seed: int | np.random.SeedSequence = 0,
    **options,
) -> list[TrialResult]:
    """One trial per scenario, consecutively, each on a freshly reset world.

    Trial i gets the i-th child of ``seed`` (see :func:`child_seed`), so adding a
    scenario at the end does not change the earlier trials.
    """
    compiled = compile_net(net)
    return [
        run_trial(compiled, world, scenario, steps, child_seed(seed, i), **options)
        for i, scenario in enumerate(scenarios)
    ]
