"""Gymnasium environments of the pybullet worlds (the ``gym`` extra), for reinforcement
learning baselines and other optimisers on the same rail and hexapods.

One environment step is one net step of the executor (:func:`sim.executor.run_trial`),
with the same numbers: the observation is the world's sensor vector (angles mapped to
[-1, 1], foot readings, sensor noise) as a net's inputs receive it, the action is the
motor vector in [-1, 1] (motor noise added, clipped, onto the joints' ranges), then the
world's physics steps (10 on the thesis robot, 2 on AMOS). The trial's fitness terms are
measured as the executor measures them (:class:`sim.executor.TrialRecording`): they count
after ``warmup`` steps, and the reward of a step is the change in the weighted fitness
``sum(weight x term)`` it brought, so an episode's rewards add up to the trial's fitness.
An episode is terminated when the hexapod has fallen (the executor's ``fallen``) or the
physics blew up (reward 0 for that step), truncated after ``warmup + steps`` steps.
``reset(seed=s)`` runs the trial ``run_trial(..., seed=s)`` runs; resets without a seed
go on drawing from the same Generator.

Ids: one per world (``ENV_IDS``), e.g. ``ens3/Rail-hind-v0``, ``ens3/Hexapod-v0``,
``ens3/HexapodAmos-v0``; any world (``hexapod:amos+vaam``) through the ``world`` keyword.
Registered on import: ``gymnasium.make("evo.gymenv:ens3/Hexapod-v0")``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from nets.errors import InputError
from nets.worlds import world_names
from scenarios import load_scenario
from sim._pybullet import pybullet as p
from sim.executor import NET_FAILURE, TrialRecording, TrialResult
from sim.render import FrameRecorder
from sim.world import make_world

try:
    import gymnasium
    from gymnasium import spaces
except ImportError:  # pragma: no cover - the extra is in the test extra
    raise ImportError(
        "the Gymnasium environments need the gym extra: pip install 'ens3[gym]'"
    ) from None

from evo.tasks import check_fitness_terms, task_terms


def env_id(world: str) -> str:
    """The registered id of a world: 'rail:hind' -> 'ens3/Rail-hind-v0', 'hexapod:amos'
    -> 'ens3/HexapodAmos-v0' ('hexapod' is the thesis morphology's)."""
    kind, _, arg = world.partition(":")
    if kind == "rail":
        return f"ens3/Rail-{arg}-v0"
    return f"ens3/Hexapod{'' if arg in ('', 'thesis') else arg.capitalize()}-v0"


def _worlds() -> tuple[str, ...]:
    """Every registered pybullet world (:mod:`nets.worlds`) with its own id: rail legs and
    hexapods ('hexapod:thesis' is 'hexapod')."""
    by_id: dict[str, str] = {}
    for name in world_names(physics=True):
        by_id.setdefault(env_id(name), name)
    return tuple(by_id.values())


class WorldEnv(gymnasium.Env):
    """A world of :mod:`sim.world` as a Gymnasium environment; see the module docstring."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        world: str = "rail:hind",
        *,
        scenario: str = "flat",
        steps: int = 1000,
        warmup: int = 20,
        noise: float = 0.02,
        weights: Mapping[str, float] | None = None,
        world_options: Mapping[str, Any] | None = None,
        render_mode: str | None = None,
        size: tuple[int, int] = (480, 360),
        camera: str = "follow",
    ) -> None:
        if steps <= 0 or warmup < 0:
            raise InputError(f"need steps > 0 and warmup >= 0, got {steps} and {warmup}")
        if noise < 0:
            raise InputError(f"noise is a standard deviation (>= 0), got {noise}")
        if render_mode not in (None, *self.metadata["render_modes"]):
            raise InputError(f"render_mode {render_mode!r}: expected None or 'rgb_array'")
        _, defaults = task_terms(world)
        self.weights = dict(defaults if weights is None else weights)
        """Weight per fitness term: the world's defaults (those of evolution) unless given."""
        check_fitness_terms(world, self.weights, key="weights")
        self.scenario = load_scenario(scenario)
        self.steps, self.warmup, self.noise = steps, warmup, noise
        self.world = make_world(world, **dict(world_options or {}))
        self.render_mode = render_mode
        self._recorder = FrameRecorder(width=size[0], height=size[1], camera=camera)
        self.physics_steps = self.world.physics_steps_per_net_step
        self.net_dt = self.world.options.time_step * self.physics_steps
        self.metadata = {**self.metadata, "render_fps": round(1 / self.net_dt)}
        self.observation_space = spaces.Box(-np.inf, np.inf, (self.world.n_sensors,), np.float64)
        self.action_space = spaces.Box(-1.0, 1.0, (self.world.n_motors,), np.float64)
        self.result: TrialResult | None = None
        """The trial so far: its fitness terms after the last step."""
        self._recording: TrialRecording | None = None
        self._t = self._logged = 0
        self._fitness = 0.0
        self._done = True

    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        """A new trial (the executor's for ``seed``): the robot rebuilt, the first
        observation the sensors the net's first step would read."""
        super().reset(seed=seed)
        world = self.world
        total = self.warmup + self.steps
        world.reset(self.scenario, self.np_random, noise=self.noise)
        assert world.scenario is not None
        self.result = TrialResult(
            world=world.name,
            scenario=world.scenario,
            steps=total,
            warmup=self.warmup,
            net_dt=self.net_dt,
        )
        self._recording = TrialRecording.start(world, total, self.physics_steps)
        self._t = self._logged = 0
        self._fitness = 0.0
        self._done = False
        return world.sense().copy(), self._info()

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        """One net step with ``action`` as the motor outputs: act, physics, measure."""
        if self._done:
            raise RuntimeError("the episode has ended: call reset() first")
        world, result, recording = self.world, self.result, self._recording
        assert result is not None and recording is not None
        observation = world.sense().copy()  # kept if this step fails
        motors = world.net_motors  # what the trial logs as the net's outputs
        motors[:] = action
        failure = NET_FAILURE if np.isnan(motors).any() else ""
        if not failure:
            try:
                world.act(motors)
                world.step(self.physics_steps)
                if not recording.keep(self._t):
                    failure = recording.failure(world)
            except p.error as err:  # a broken simulation ends the episode, never a crash
                failure = f"pybullet error: {err}"
        self._t += 1
        result.steps_run = self._t
        reward = 0.0
        if failure:
            result.failed, result.failure, result.stuck = True, failure, True
            world.discard_scene()  # nothing of a blown-up scene may reach the next trial
        else:
            self._logged = self._t
            observation = world.sense().copy()
        if not failure and self._t > self.warmup:  # terms count after the warm-up
            recording.measure(world, result, self._logged)
            fitness = sum(w * result.fitness_terms[term] for term, w in self.weights.items())
            reward, self._fitness = fitness - self._fitness, fitness
        terminated = result.failed or result.fallen
        truncated = not terminated and self._t == result.steps
        self._done = terminated or truncated
        if self._done:
            world.log_readings(None)
        return observation, float(reward), terminated, truncated, self._info()

    def _info(self) -> dict[str, Any]:
        """The trial so far: its fitness terms and weighted fitness, body position, failure."""
        assert self.result is not None
        return {
            "fitness_terms": self.result.fitness_terms,
            "fitness": self._fitness,
            "body_position": self.world.body_position.copy(),
            "failure": self.result.failure,
        }

    def render(self) -> np.ndarray | None:
        """The robot as the camera sees it now (RGB), with ``render_mode='rgb_array'``."""
        if self.render_mode != "rgb_array":
            return None
        return self._recorder.frame(self.world)

    def close(self) -> None:
        """Disconnect the world's pybullet client."""
        self.world.close()


ENV_IDS: dict[str, str] = {env_id(world): world for world in _worlds()}
"""Registered id -> world."""


def register_envs() -> None:
    """Register every id of ENV_IDS with Gymnasium (again: a no-op)."""
    for name, world in ENV_IDS.items():
        if name not in gymnasium.registry:
            gymnasium.register(name, entry_point=WorldEnv, kwargs={"world": world})


register_envs()
