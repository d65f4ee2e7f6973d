"""The worlds a controller lives in: one leg on a rail, or the hexapod, in pybullet DIRECT.

A :class:`World` owns one pybullet client for its lifetime (build once per process, reuse
for every trial). Its surface is what the executor drives:

- ``reset(scenario, rng)`` rebuilds the robot (and, if the terrain differs, the whole
  scene) so a trial never depends on what ran before: pybullet's ``restoreState`` is not
  reproducible, a rebuild is (see ``../shared/reference/pybullet.md``);
- ``sense()`` the sensor vector (``sensor_labels`` order, noisy);
- ``act(motors)`` servo targets from motor values in [-1, 1] (``motor_labels`` order, noisy);
- ``update(net)`` both around one step of a compiled net (what the executor calls);
- ``step(n)`` n physics steps, then the state is read once: ``body_position``,
  ``joint_angles``, ``joint_velocities``, ``joint_torques``, ``foot_contacts``,
  ``foot_readings``, ``feet_z``.

The arithmetic of sense and act runs compiled (``sim.control``), the Python side makes the
pybullet calls.
"""

from __future__ import annotations

import os
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from functools import partial
from typing import Any

import numpy as np

from nets import CompiledNet
from nets.errors import InputError
from nets.interface import HEXAPOD_LEG_TYPE, HEXAPOD_LEGS, JOINTS, LAYOUTS, LEG_INTERFACE, Interface
from nets.worlds import WorldSpec, split_world_name, world_names, world_spec
from nets.yamlio import suggest
from scenarios.model import FLAT, ResolvedScenario, Scenario
from sim._pybullet import pybullet as p
from sim.control import control_size, control_step, control_views, sensor_values, servo_targets
from sim.foot_sensor import FootSensors
from sim.kinematics import link_table
from sim.loose_ground import add_loose_bed
from sim.morphology import Morphology, load_morphology
from sim.robot import (
    LegSpec,
    RailMount,
    RobotHandle,
    ShapeCache,
    build_robot,
    foot_point,
    mid_posture,
)
from sim.state_read import read_readings, read_robot, state_size, state_views
from sim.terrain import Terrain, build_terrain
from sim.vaam import VaamLayer


@dataclass(frozen=True, kw_only=True)
class WorldOptions:
    """Physics and world settings; every option of ``make_world`` lives here."""

    time_step: float = 0.01
    """Physics step in seconds (100 Hz, as in the thesis)."""
    solver_iterations: int = 100
    """Constraint solver iterations. Measured (open-loop step pattern, 150 net steps): 100
    and 200 agree (rail:hind 0.0149 vs 0.0141 ul/s, stance height 0.0700 vs 0.0703);
    50 does not (0.0217 ul/s, 0.0800: the solver hands the servo extra force); at 10 the
    standing hexapod sags 2 mm. 100 is the cheapest count that matches 200."""
    gravity: float = 9.81
    noise: float = 0.02
    """Default sd of the gaussian noise on every sensor and motor value (2 %, thesis)."""
    rail_load: float | None = None
    """Mass carried on the rail; None = the body's tripod share (see :func:`rail_load`)."""
    rail_friction: float = 0.3
    """Coulomb friction force (uf) of the rail against forward/backward motion. Low
    friction lets the body glide on between steps: at 0.05 an evolved hind leg kicked the
    body to 0.155 ul/s and it coasted through every swing (decelerating 0.12 ul/s^2), far
    above what stance alone can give. 0.3 stops a 0.08 ul/s body within about 0.15 s, so
    the body moves essentially only while the foot pushes, as it would between the other
    legs of a walker; the same net then walks 0.079 ul/s (0.6: 0.064)."""
    rail_clearance: float = 0.002
    """Height of the foot above flat ground, in its mid posture, with the body on the stop."""
    carriage_mass: float = 0.05
    """Mass of the rail carriage that moves with the body along x only."""
    friction_anchor: bool = True
    """Anchor foot friction: without it a foot pushing sideways under a saturated servo
    creeps (a rail leg holding a stance posture slid 6 mm/s with 2.2 of 3.2 uf friction)."""
    gui: bool = False
    """Open the pybullet window (needs a display)."""
    vaam: bool = False
    """Put the VAAM compliance layer with dual-rate stiffness learning (``sim.vaam``)
    between the net's motor outputs and the servos; AMOS-interface worlds only. Also
    selected by the name suffix ``+vaam`` (``hexapod:amos+vaam``)."""
    ground: str = "hard"
    """Ground contact: 'hard' (Bullet's rigid contact), 'soft' (compliant: contact
    stiffness SOFT_GROUND_STIFFNESS and damping SOFT_GROUND_DAMPING on every terrain body,
    the AMOS body rides 1.2 cm lower) or 'loose' (a pit of loose gravel over the flat
    scenario's area, ``sim.loose_ground``; rebuilt on every reset)."""


GROUNDS = ("hard", "soft", "loose")
SOFT_GROUND_STIFFNESS = 2.0e3
"""N/m of pybullet's soft contact on 'soft' ground: hexapod:amos (6.7 kg) rides 1.2 cm
lower than on hard ground (body z 0.062 vs 0.074 m). The earlier 2e4 sank it 0.5 mm,
too little to change the foot force profile. (The paper's elastic sponge, 0.523 kN/m,
sank the body 3.4 cm, almost onto its belly.)"""
SOFT_GROUND_DAMPING = 1.0e2
"""N s/m on 'soft' ground."""


def rail_load(morph: Morphology) -> float:
    """Mass on the rail: the body's tripod share, body mass / 3 (0.267 um for the thesis).

    A single leg cannot hold the whole body (0.8 um needs 0.44 uf at Tr-Fe, beyond the 0.3
    servo). In a tripod each stance leg carries a third of the body, plus a third of the
    swinging legs (0.559 um in all); with that full share the mid posture needs 0.296 of
    the 0.3 uf servo and the leg can hardly move. So the rail carries the body's third
    (foot force (0.267 + 0.146) x 9.81 = 4.05 uf, 0.22 uf at Tr-Fe in the mid posture),
    which leaves the servo the margin a tripod leg gets from its neighbours' friction.
    """
    return morph.body_mass / 3


NOISE_ROWS = 128
"""Net updates of sensor and motor noise drawn at a time (one numpy call per 128 updates,
not one per update)."""


class World:
    """A robot and its terrain in one pybullet client; see the module docstring."""

    kind: str = ""
    _sliders = False
    """Whether the first two joint states are the body's x and z (the rail)."""

    def __init__(
        self,
        name: str,
        morph: Morphology,
        legs: tuple[LegSpec, ...],
        options: WorldOptions,
        interface: Interface,
    ) -> None:
        self.name = name
        self.interface = interface
        self.morph = morph
        self.legs = legs
        self.options = options
        self.noise = options.noise
        if options.gui:
            self.client = p.connect(p.GUI)
        else:
            self.client = p.connect(p.DIRECT)
        self.shapes = ShapeCache(self.client)
        self.terrain: Terrain | None = None
        self._reading_log: np.ndarray | None = None
        self._reading_row = 0
        self.robot: RobotHandle | None = None
        self.scenario: ResolvedScenario | None = None
        self.feet_sensors = FootSensors(self.client, morph, len(legs))
        # The motors in motor order: (leg index, joint index), or None for the backbone.
        # Joint state arrays (angles, velocities, torques) follow the same order.
        self.joint_slots: list[tuple[int, int] | None] = list(interface.joints)
        self.sensor_labels, self.motor_labels = interface.sensors, interface.motors
        n_joints = len(self.joint_slots)
        # Motor value -1 -> ranges[0], +1 -> ranges[1] (a pair may be reversed).
        self._ends = np.array([self._range(slot) for slot in self.joint_slots])
        self.joint_low = self._ends.min(axis=1)
        self.joint_high = self._ends.max(axis=1)
        low_end, high_end = self._ends.T
        self.n_sensors = len(self.sensor_labels)
        self.n_motors = len(self.motor_labels)
        # What a net update reads and writes besides the state: views into one buffer.
        self._control = np.zeros(control_size(self.n_sensors, self.n_motors))
        """``sim.control``'s control buffer: the joint map (rows centre and half span of each
        joint), the sensor vector, the net's motor outputs, the motor commands (noisy,
        clipped) and the servo targets."""
        (
            self._joint_map,
            self._sensors,
            self.net_motors,
            self.motor_command,
            self._targets,
        ) = control_views(self._control, self.n_sensors)
        self._joint_map[:] = (0.5 * (high_end + low_end), 0.5 * (high_end - low_end))
        self._centre, self._half_span = self._joint_map
        bone = morph.backbone
        self._forces = [
            morph.servo.max_force if slot is not None else bone.max_force  # type: ignore[union-attr]
            for slot in self.joint_slots
        ]
        self._position_gains = [morph.servo.position_gain] * n_joints
        self._velocity_gains = [morph.servo.velocity_gain] * n_joints
        self._joint_ids: list[int] = []
        # State read after every step(): views into one buffer, overwritten in place.
        self.state = np.zeros(state_size(n_joints, len(legs)))
        """The float state read after every step, one buffer (``sim.state_read``'s layout);
        the arrays below are views into it."""
        (
            self.joint_state,
            self.body_position,
            self.body_orientation,
            self.foot_frames,
            self.foot_forces,
            self.foot_readings,
        ) = state_views(self.state, len(legs))
        """joint_state: rows joint_angles, joint_velocities, joint_torques (filled in one
        call per step and logged as one row by the executor). foot_forces: the sum of the
        contact normal forces on each foot (N). foot_frames: the tibia link frame of each
        foot, position (x, y, z) then orientation quaternion (x, y, z, w), computed from
        the joint positions just read (``sim.kinematics``)."""
        self.joint_angles, self.joint_velocities, self.joint_torques = self.joint_state
        self.body_orientation[3] = 1.0
        self.foot_contacts = np.zeros(len(legs), dtype=bool)
        self.feet_z = self.foot_frames[:, 2]
        self._slots = self._sensor_slots()
        self._rng = np.random.default_rng(0)
        self._noisy = False
        self._noise = np.zeros((1, self.n_sensors + self.n_motors))
        """The noise of NOISE_ROWS net updates, a row each: sensors then motors, times the
        sd; drawn a block at a time from the trial's Generator (see :meth:`reset`)."""
        self._noise_row = 0
        self.physics_steps_per_net_step = max(1, round(morph.control_period / options.time_step))
        self.vaam: VaamLayer | None = None
        if options.vaam:
            if interface.name != "amos":
                raise InputError(
                    f"the VAAM layer needs an AMOS-interface world (hexapod:amos), not {name}",
                    key="vaam",
                )
            span = np.degrees(np.abs(self._half_span))
            self.vaam = VaamLayer(
                ctr_scale=span[6:12],
                fti_scale=span[12:18],
                control_period=self.physics_steps_per_net_step * options.time_step,
                force_full_scale=morph.total_mass * options.gravity / len(legs),
            )
        self.start_x = max(foot_point(morph, s, mid_posture(morph, s))[0] for s in legs)
        self._setup_engine()

    # ---- construction -------------------------------------------------------------------
    def _range(self, slot: tuple[int, int] | None) -> tuple[float, float]:
        if slot is None:
            return self.morph.backbone.range  # type: ignore[union-attr]
        leg, joint = slot
        return self.morph.legs[self.legs[leg].leg_type].ranges[JOINTS[joint]]

    def _sensor_slots(self) -> np.ndarray:
        """Index in the sensor vector of every joint's angle, then of every foot's reading
        (the interface's ``readings``)."""
        return np.array(self.interface.readings)

    def _setup_engine(self) -> None:
        c = self.client
        p.setGravity(0, 0, -self.options.gravity, physicsClientId=c)
        p.setPhysicsEngineParameter(
            fixedTimeStep=self.options.time_step,
            numSolverIterations=self.options.solver_iterations,
            numSubSteps=0,
            deterministicOverlappingPairs=1,
            physicsClientId=c,
        )

    def _base_position(self) -> tuple[float, float, float]:
        raise NotImplementedError

    def _rail(self) -> RailMount | None:
        return None

    @property
    def standing_height(self) -> float:
        """Body-centre height of a mid-posture stance on flat ground (the reference of the
        ``support`` fitness term)."""
        return self._standing_height()

    def _standing_height(self) -> float:
        """Body-centre height at which the feet, in their mid posture, touch flat ground."""
        radius = self.morph.segments["tibia"].radius
        lowest = min(foot_point(self.morph, s, mid_posture(self.morph, s))[2] for s in self.legs)
        return radius - lowest

    # ---- the executor's surface ---------------------------------------------------------
    def reset(
        self,
        scenario: Scenario | ResolvedScenario | None = None,
        rng: np.random.Generator | None = None,
        *,
        noise: float | None = None,
    ) -> None:
        """Rebuild robot (and the scene if the terrain changed).

        ``rng`` first draws the scenario's random parameters, then all sensor and motor
        noise of the trial, NOISE_ROWS net updates at a time (the same numbers, in the same
        order, as one draw per update: a trial's Generator is its own, so drawing ahead of
        need changes nothing).
        """
        rng = rng if rng is not None else np.random.default_rng(0)
        scenario = FLAT if scenario is None else scenario
        if isinstance(scenario, Scenario):
            scenario = scenario.resolve(rng)
        self._rng = rng
        self.noise = self.options.noise if noise is None else noise
        self._noisy = self.noise > 0
        self._noise = np.zeros((NOISE_ROWS if self._noisy else 1, self.n_sensors + self.n_motors))
        if self._noisy:
            self._draw_noise()
        c = self.client
        loose = self.options.ground == "loose"  # grains move: rebuilt for every trial
        if self.terrain is None or self.scenario != scenario or loose:
            p.resetSimulation(physicsClientId=c)
            self._setup_engine()
            self.shapes = ShapeCache(c)
            self.robot = None
            self.terrain = build_terrain(c, scenario, self.start_x)
            self.scenario = scenario
            if loose:
                add_loose_bed(self.terrain)
            if self.options.ground == "soft":
                for body in self.terrain.bodies:
                    p.changeDynamics(
                        body,
                        -1,
                        contactStiffness=SOFT_GROUND_STIFFNESS,
                        contactDamping=SOFT_GROUND_DAMPING,
                        physicsClientId=c,
                    )
        if self.robot is not None:
            p.removeBody(self.robot.body_id, physicsClientId=c)
        self.robot = build_robot(
            c,
            self.shapes,
            self.morph,
            self.legs,
            base_position=self._base_position(),
            rail=self._rail(),
        )
        self._configure_robot()
        self._bind_calls()
        terrain = self.terrain
        # where the plane (bodies[0]) really is: the computed readings assume rays meet it there
        plane = p.getBasePositionAndOrientation(terrain.bodies[0], physicsClientId=c)
        self.feet_sensors.set_terrain(plane[0][2], terrain.top, terrain.solids)
        self.motor_command[:] = 0.0
        if self.vaam is not None:
            self.vaam.reset()
        self._start_servos()
        self._read_state()

    def discard_scene(self) -> None:
        """Forget the scene, so the next :meth:`reset` rebuilds it from scratch. The
        executor calls this after a failed trial: a blown-up robot can leave the terrain's
        poses NaN, and a scene reused from there would spoil every later trial."""
        self.terrain = None
        self.scenario = None

    def _configure_robot(self) -> None:
        c, robot, morph = self.client, self.robot, self.morph
        assert robot is not None
        self._leg_of_foot = {foot: leg for leg, foot in enumerate(robot.feet)}
        self._body_id = robot.body_id
        self._joint_ids = [
            robot.backbone_joint if slot is None else robot.leg_joints[3 * slot[0] + slot[1]]
            for slot in self.joint_slots
        ]
        for spec, first in zip(self.legs, range(0, len(robot.leg_joints), 3), strict=True):
            limits = morph.legs[spec.leg_type].limits
            if limits is None:
                continue
            for joint, name in zip(robot.leg_joints[first : first + 3], JOINTS, strict=True):
                p.changeDynamics(
                    robot.body_id,
                    joint,
                    jointLowerLimit=limits[name][0],
                    jointUpperLimit=limits[name][1],
                    physicsClientId=c,
                )
        if robot.backbone_joint >= 0:
            low, high = sorted(morph.backbone.range)  # type: ignore[union-attr]
            p.changeDynamics(
                robot.body_id,
                robot.backbone_joint,
                jointLowerLimit=low,
                jointUpperLimit=high,
                physicsClientId=c,
            )
        for spec, first in zip(self.legs, range(0, len(robot.leg_joints), 3), strict=True):
            for joint, angle in zip(
                robot.leg_joints[first : first + 3], mid_posture(morph, spec), strict=True
            ):
                p.resetJointState(robot.body_id, joint, angle, physicsClientId=c)
        for foot in robot.feet:
            p.changeDynamics(
                robot.body_id, foot, lateralFriction=morph.foot.friction, physicsClientId=c
            )
            if self.options.friction_anchor:
                p.changeDynamics(robot.body_id, foot, frictionAnchor=1, physicsClientId=c)

    def _bind_calls(self) -> None:
        """The per-update pybullet calls on this robot, their arguments bound once per
        reset (``functools.partial`` calls them from C: no look-ups per update)."""
        c, robot = self.client, self.robot
        assert robot is not None
        body = robot.body_id
        self._query_contacts = partial(p.getContactPoints, bodyA=body, physicsClientId=c)
        self._query_joints = partial(p.getJointStates, body, self._state_joints, physicsClientId=c)
        self._links = link_table(c, body, self._state_joints, robot.feet)
        """The robot's kinematic rows (:func:`sim.kinematics.link_table`): the foot
        frames are computed, not read."""
        self._query_base = self._base_query()
        self._servo_call = partial(
            p.setJointMotorControlArray,
            body,
            self._joint_ids,
            p.POSITION_CONTROL,
            forces=self._forces,
            positionGains=self._position_gains,
            velocityGains=self._velocity_gains,
            physicsClientId=c,
        )

    def sense(self) -> np.ndarray:
        """Sensor vector: angles mapped to [-1, 1] and foot readings, plus noise (the sensor
        part of this update's noise row; the next act() uses its motor part)."""
        sensor_values(
            self.joint_angles,
            self.foot_readings,
            self._joint_map,
            self._slots,
            self._noise,
            self._noise_row,
            self._noisy,
            self._sensors,
        )
        return self._sensors

    def act(self, motors: np.ndarray) -> None:
        """Servo targets from motor values in [-1, 1] (noise added, then clipped); with the
        VAAM layer the net's outputs pass through it first (foot forces of the last step).
        Moves on to the next row of noise."""
        source = motors if self.vaam is None else self.vaam.apply(motors, self.foot_forces)
        row = servo_targets(
            np.asarray(source, dtype=np.float64),
            self._joint_map,
            self._noise,
            self._noise_row,
            self._noisy,
            self.motor_command,
            self._targets,
        )
        self._use_noise_row(row)
        self._send_targets(self._targets)

    def update(self, net: CompiledNet) -> np.ndarray:
        """One net update: ``act(net.step(sense()))`` with the same numbers, in one compiled
        call unless the VAAM layer (Python) sits between the net and the servos. Returns the
        net's motor outputs, in a buffer the next update may overwrite (copy to keep)."""
        if self.vaam is not None:
            motors = self.net_motors
            motors[:] = net.step(self.sense())
            self.act(motors)
            return motors
        row = control_step(
            self.joint_angles,
            self.foot_readings,
            self._slots,
            self._noise,
            self._noise_row,
            self._noisy,
            self._control,
            *net.buffers,
        )
        if row < 0:
            raise ValueError(
                f"a net for {self.name} needs {self.n_sensors} inputs and {self.n_motors} outputs"
            )
        self._use_noise_row(row)
        self._send_targets(self._targets)
        return self.net_motors

    def _use_noise_row(self, row: int) -> None:
        """Make ``row`` (what the compiled act returned) the next update's row of noise,
        drawing the next block when this one is used up."""
        self._noise_row = row
        if row == len(self._noise):
            self._draw_noise()

    def _draw_noise(self) -> None:
        """The next NOISE_ROWS rows of noise from the trial's Generator (row by row the
        numbers a draw per update would give)."""
        self._rng.standard_normal(out=self._noise)
        np.multiply(self._noise, self.noise, out=self._noise)
        self._noise_row = 0

    def _start_servos(self) -> None:
        """First servo commands of a new body, one call per joint: only setJointMotorControl2
        passes maxVelocity. The server keeps it in the joint motor (its velocity clamp), and
        position commands without it leave it alone, so later targets go in one array call.

        (``changeDynamics(maxJointVelocity=...)`` is no substitute: it clamps every
        coordinate of the body inside the solver and kicked the rail carriage to 0.8 ul/s.)
        """
        robot = self.robot
        assert robot is not None
        servo = self.morph.servo
        for joint, target, force in zip(self._joint_ids, self._centre, self._forces, strict=True):
            p.setJointMotorControl2(
                robot.body_id,
                joint,
                p.POSITION_CONTROL,
                targetPosition=float(target),
                force=force,
                positionGain=servo.position_gain,
                velocityGain=servo.velocity_gain,
                maxVelocity=servo.max_velocity,
                physicsClientId=self.client,
            )

    def _send_targets(self, targets: np.ndarray) -> None:
        """Servo targets (joint positions), all joints in one call (the velocity clamp
        stays from :meth:`_start_servos`; resending an unchanged target changes nothing: the
        motor keeps no other state)."""
        self._servo_call(targetPositions=targets.tolist())

    def step(self, n: int = 10) -> None:
        """Advance ``n`` physics steps, then read the state once.

        With a :meth:`log_readings` buffer the state is read after every physics step and
        the foot readings go into the buffer's next rows (what the stance detector counts
        steps from: queries do not change the simulation). With the VAAM layer
        ``foot_forces`` is the mean over the ``n`` physics steps (a force sensor
        integrates; the last step alone flickers between 0 and twice the load as rigid
        feet share the weight)."""
        c = self.client
        log = self._reading_log
        vaam = self.vaam is not None and n > 1
        if log is None and not vaam:
            for _ in range(n):
                p.stepSimulation(physicsClientId=c)
            self._read_state()
            return
        total = np.zeros(len(self.legs))
        for k in range(n):
            p.stepSimulation(physicsClientId=c)
            if vaam and k < n - 1:
                total += self._per_foot(self._query_contacts())[1]
            if log is not None:
                if k < n - 1:
                    self._read_readings()
                else:
                    self._read_state()
                log[self._reading_row] = self.foot_readings
                self._reading_row += 1
        if log is None:
            self._read_state()
        if vaam:
            self.foot_forces += total
            self.foot_forces /= n

    def log_readings(self, buffer: np.ndarray | None) -> None:
        """Write the foot readings after every physics step into ``buffer``'s rows (physics
        steps x legs), from its first row on; None stops logging."""
        self._reading_log = buffer
        self._reading_row = 0

    def _per_foot(self, found: tuple) -> tuple[tuple[bool, ...], tuple[float, ...]]:
        """Per foot, from ``found`` (``getContactPoints`` of the robot): whether it touches
        anything but the robot, and the sum of those contacts' normal forces (N)."""
        body, leg_of = self._body_id, self._leg_of_foot
        touching = [False] * len(leg_of)
        forces = [0.0] * len(leg_of)
        for contact in found:
            leg = leg_of.get(contact[3])
            if leg is not None and contact[2] != body:
                touching[leg] = True
                forces[leg] += contact[9]
        return tuple(touching), tuple(forces)

    def step_physics_only(self, n: int) -> None:
        """Advance without reading state (benchmarks: the raw physics cost)."""
        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client)

    def _base_query(self) -> Callable[[], tuple]:
        """A function giving the base's (position, orientation quaternion) now."""
        raise NotImplementedError

    def _read_state(self) -> None:
        """Body pose, joint state, foot frames and readings, foot contacts and forces."""
        # every query first (pybullet's code stays warm), then their answers unpacked
        found = self._query_contacts()
        joints = self._query_joints()
        base = self._query_base()
        touching, forces = self._per_foot(found)
        angles, velocities, _, torques = zip(*joints, strict=True)
        if read_robot(
            base,
            angles,
            velocities,
            torques,
            touching,
            forces,
            self._sliders,
            self.state,
            self.foot_contacts,
            self._links,
            *self.feet_sensors.kernel_args,
        ):
            self.feet_sensors.cast_marked(self.foot_readings)

    def _read_readings(self) -> None:
        """The foot readings alone (frames from the joint angles and the base, no contact
        query): the physics steps between net steps, for the stance detector."""
        joints = self._query_joints()
        base = self._query_base()
        angles = next(zip(*joints, strict=True))
        if read_readings(
            base, angles, self.state, len(self.legs), self._links, *self.feet_sensors.kernel_args
        ):
            self.feet_sensors.cast_marked(self.foot_readings)

    @property
    def foot_positions(self) -> np.ndarray:
        """World positions of the tibia link frames (FTi joints), one row per leg."""
        return self.foot_frames[:, :3]

    def close(self) -> None:
        """Disconnect the client (a closed world cannot be reset again)."""
        if self.client >= 0:
            p.disconnect(physicsClientId=self.client)
            self.client = -1

    def __del__(self) -> None:  # pragma: no cover - interpreter shutdown order varies
        try:
            if getattr(self, "client", -1) >= 0 and p.isConnected(self.client):
                p.disconnect(physicsClientId=self.client)
        except Exception:
            pass


class RailWorld(World):
    """One right leg on a body that slides along x and z (thesis Fig. 4).

    The body hangs on a carriage: a prismatic x joint with Coulomb friction
    (``rail_friction``), then a prismatic z joint whose lower limit is a stop at the
    height where the foot, in its mid posture, just touches the ground. With the foot
    lifted the body rests on the stop; in stance the leg pushes it up and along.
    """

    kind = "rail"
    _sliders = True

    def __init__(self, leg_type: str, morph: Morphology, options: WorldOptions) -> None:
        spec = LegSpec(label="leg", leg_type=leg_type, right=True)
        super().__init__(f"rail:{leg_type}", morph, (spec,), options, LEG_INTERFACE)
        self.leg_type = leg_type
        self.load = rail_load(morph) if options.rail_load is None else options.rail_load
        self.stop_height = self._standing_height() + options.rail_clearance
        self.top_height = self.stop_height + 0.15

    def _base_position(self) -> tuple[float, float, float]:
        return (0.0, 0.0, 0.0)

    def _rail(self) -> RailMount:
        return RailMount(
            body_mass=self.load,
            carriage_mass=self.options.carriage_mass,
            stop_height=self.stop_height,
            top_height=self.top_height,
        )

    def _configure_robot(self) -> None:
        super()._configure_robot()
        c, robot = self.client, self.robot
        assert robot is not None
        x_joint, z_joint = robot.slider_joints
        p.resetJointState(robot.body_id, z_joint, self.stop_height, physicsClientId=c)
        p.changeDynamics(
            robot.body_id,
            z_joint,
            jointLowerLimit=self.stop_height,
            jointUpperLimit=self.top_height,
            jointLimitForce=1000.0,
            physicsClientId=c,
        )
        p.setJointMotorControlArray(
            robot.body_id,
            [x_joint, z_joint],
            p.VELOCITY_CONTROL,
            targetVelocities=[0.0, 0.0],
            forces=[self.options.rail_friction, 0.0],
            physicsClientId=c,
        )
        self._state_joints = list(robot.slider_joints) + list(robot.leg_joints)

    def _base_query(self) -> Callable[[], tuple]:
        # the base stays put (the body's x and z are the first two joint states): its pose,
        # which the foot frames start from, is read once
        robot = self.robot
        assert robot is not None
        pose = p.getBasePositionAndOrientation(robot.body_id, physicsClientId=self.client)
        return lambda: pose


class HexapodWorld(World):
    """Six legs on a free body, R1..R3 then L1..L3; the left side mirrors the right. The
    sensor and motor layout is the one the morphology's ``interface`` key names."""

    kind = "hexapod"

    def __init__(self, morph: Morphology, options: WorldOptions, name: str = "hexapod") -> None:
        legs = tuple(
            LegSpec(label=leg, leg_type=HEXAPOD_LEG_TYPE[leg], right=leg.startswith("R"))
            for leg in HEXAPOD_LEGS
        )
        super().__init__(name, morph, legs, options, LAYOUTS[morph.interface])
        self.start_height = self._standing_height() + 0.001

    def _base_position(self) -> tuple[float, float, float]:
        return (0.0, 0.0, self.start_height)

    def _configure_robot(self) -> None:
        super()._configure_robot()
        self._state_joints = list(self._joint_ids)

    def _base_query(self) -> Callable[[], tuple]:
        robot = self.robot
        assert robot is not None
        return partial(p.getBasePositionAndOrientation, robot.body_id, physicsClientId=self.client)


def check_world_options(options: Mapping[str, Any], *, gui: bool = False) -> dict[str, Any]:
    """World options checked against :class:`WorldOptions`: known names, values of the
    field's type, a known ground (InputError naming the option otherwise). ``gui`` is
    allowed only when asked for: runs and evaluations are headless."""
    types = typing.get_type_hints(WorldOptions)
    allowed = [name for name in types if gui or name != "gui"]
    out: dict[str, Any] = {}
    for name, value in options.items():
        name = str(name)
        if name not in allowed:
            raise InputError(
                f"unknown world option {name!r}{suggest(name, allowed)}; "
                f"expected one of {', '.join(allowed)}"
            )
        kind = types[name]
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        if value is None and kind == float | None:
            out[name] = None
        elif kind is int and number and float(value).is_integer():
            out[name] = int(value)
        elif kind in (float, float | None) and number:
            out[name] = float(value)
        elif kind is bool and isinstance(value, bool):
            out[name] = value
        elif kind is str and isinstance(value, str):
            out[name] = value
        else:
            expected = {bool: "true or false", str: "text", int: "an integer"}.get(kind, "a number")
            raise InputError(f"world option {name}: expected {expected}, got {value!r}")
    ground = out.get("ground", WorldOptions.ground)
    if ground not in GROUNDS:
        raise InputError(
            f"world option ground: unknown ground {ground!r}{suggest(ground, GROUNDS)}; "
            f"expected one of {', '.join(GROUNDS)}"
        )
    return out


def make_world(name: str, *, morphology: str | None = None, **options) -> World:
    """Build a registered pybullet world by name (``nets.worlds``: ``rail:hind``,
    ``hexapod:amos``), optionally with ``+vaam`` (the option ``vaam=True``); ``morphology``
    replaces the world's own.

    Keyword options are :class:`WorldOptions` fields; an unknown one is an InputError.
    """
    options = check_world_options(options, gui=True)
    spec = pybullet_world(name)
    for flag in split_world_name(name)[1]:
        options[flag] = True
    world_options = replace(WorldOptions(), **options)
    if world_options.gui and not has_display():
        raise InputError(
            "--gui needs a display, and none was found (DISPLAY is not set); "
            "use --gif to render frames headless instead"
        )
    morph = load_morphology(morphology or spec.settings["morphology"])
    return BUILDERS[spec.kind](spec, morph, world_options)


def pybullet_world(name: str) -> WorldSpec:
    """The registry entry of a pybullet world, else an InputError listing them (a
    physics-free stand-in has no scene to replay)."""
    spec = world_spec(name)
    if not spec.physics:
        raise InputError(
            f"world {spec.name!r} has no physics; expected one of "
            f"{', '.join(world_names(physics=True))}",
            key="world",
        )
    return spec


def _rail_world(spec: WorldSpec, morph: Morphology, options: WorldOptions) -> World:
    """A registered rail world: its leg type on the rail."""
    return RailWorld(spec.settings["leg_type"], morph, options)


def _hexapod_world(spec: WorldSpec, morph: Morphology, options: WorldOptions) -> World:
    """A registered hexapod world, named as asked (with ``+vaam`` when the option is on)."""
    return HexapodWorld(morph, options, name=spec.name + ("+vaam" if options.vaam else ""))


BUILDERS: dict[str, Callable[[WorldSpec, Morphology, WorldOptions], World]] = {
    "rail": _rail_world,
    "hexapod": _hexapod_world,
}
"""The pybullet factory of each world kind of the registry (``nets.worlds``)."""


def has_display() -> bool:
    """Whether a window can be opened (X11 or Wayland display present)."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))


_WORLDS: dict[tuple, World] = {}


def shared_world(name: str, **options) -> World:
    """The process-wide world of this name and options, built on first use and reused."""
    key = (name, tuple(sorted(options.items())))
    world = _WORLDS.get(key)
    if world is None or world.client < 0:
        world = _WORLDS[key] = make_world(name, **options)
    return world
