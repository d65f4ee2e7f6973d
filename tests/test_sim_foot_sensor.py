"""The foot sensor's shortcuts read exactly what casting every ray reads, and servo commands
in one array call drive the physics exactly as one call per joint did."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from nets import load_net, seed_net
from scenarios import load_scenario
from sim import make_world, run_trial
from sim._pybullet import pybullet as p
from sim.plane_ray import plane_hit_fraction
from sim.world import World

NETS = Path(__file__).parents[1] / "configs" / "nets"


def walker(world_name: str):
    """A net that lifts its feet in this world."""
    if world_name.startswith("rail"):
        return seed_net("stick-insect")
    return load_net(NETS / "shuffling" / "hexapod_coevolved.yaml")


@pytest.mark.parametrize("level", [0.0, -0.013, 0.0237])
def test_plane_hit_fraction_equals_bullets_ray_test_bit_for_bit(level):
    client = p.connect(p.DIRECT)
    try:
        shape = p.createCollisionShape(p.GEOM_PLANE, physicsClientId=client)
        p.createMultiBody(0.0, shape, -1, [0.0, 0.0, level], physicsClientId=client)
        rng = np.random.default_rng(7)
        n = 3000
        starts = np.column_stack(
            [
                rng.uniform(-3, 3, n),
                rng.uniform(-0.5, 0.5, n),
                level + rng.uniform(-0.003, 0.013, n),
            ]
        )
        tilt, turn = rng.uniform(0, np.pi, n), rng.uniform(0, 2 * np.pi, n)
        directions = np.column_stack(
            [np.sin(tilt) * np.cos(turn), np.sin(tilt) * np.sin(turn), -np.cos(tilt)]
        )
        ends = (starts + 0.011 * directions).tolist()
        starts = starts.tolist()
        cast = []
        for k in range(0, n, 1000):
            batch = p.rayTestBatch(
                starts[k : k + 1000], ends[k : k + 1000], numThreads=1, physicsClientId=client
            )
            cast += [hit[2] for hit in batch]
        computed = [plane_hit_fraction(*a, *b, level) for a, b in zip(starts, ends, strict=True)]
        assert sum(f < 1.0 for f in cast) > n // 4  # many rays hit
        assert computed == cast
    finally:
        p.disconnect(client)


def test_rotation_matrix_equals_getMatrixFromQuaternion_bit_for_bit():
    from sim.foot_sensor import rotation_matrix

    rng = np.random.default_rng(11)
    quaternions = rng.normal(size=(5000, 4))
    quaternions[::2] /= np.linalg.norm(quaternions[::2], axis=1, keepdims=True)
    for q in quaternions.tolist():
        assert rotation_matrix(*q) == p.getMatrixFromQuaternion(q)


def random_frames(world: World, rng: np.random.Generator, n: int):
    """n random foot frames per foot (rows as ``World.foot_frames``): anywhere along the
    terrain, cap centres from below the lowest ground to above the highest, any
    orientation."""
    terrain = world.terrain
    low, high = terrain.lowest - 0.005, terrain.top + 0.02
    feet = len(world.legs)
    x = rng.uniform(world.start_x - 0.2, world.start_x + 1.2, (n, feet))
    y = rng.uniform(-0.15, 0.15, (n, feet))
    quaternions = rng.normal(size=(n, feet, 4))
    quaternions /= np.linalg.norm(quaternions, axis=2, keepdims=True)
    tilt = rng.random((n, feet)) < 0.7  # mostly near upright, the usual case
    quaternions[tilt, :3] *= 0.3
    quaternions /= np.linalg.norm(quaternions, axis=2, keepdims=True)
    offset = world.feet_sensors.centre[2]
    for k in range(n):
        matrices = [p.getMatrixFromQuaternion(q) for q in quaternions[k].tolist()]
        # place the cap centre (not the link frame) at the drawn height
        z = rng.uniform(low, high, feet) - np.array([m[8] for m in matrices]) * offset
        yield np.column_stack([x[k], y[k], z, quaternions[k]])


@pytest.mark.parametrize("world_name", ["rail:hind", "hexapod"])
@pytest.mark.parametrize(
    "scenario", ["flat", "step-up", "step-down", "small-obstacles", "gap", "rough"]
)
def test_computed_readings_equal_cast_rays_over_random_poses(world_name, scenario):
    world = make_world(world_name)
    try:
        world.reset(load_scenario(scenario))
        sensors = world.feet_sensors
        rng = np.random.default_rng(3)
        feet = len(world.legs)
        partial = 0
        for frames in random_frames(world, rng, 400 if feet == 1 else 150):
            fast, cast = np.zeros(feet), np.zeros(feet)
            sensors.read(frames, fast)
            sensors.read(frames, cast, cast_all=True)
            assert np.array_equal(fast, cast), frames
            partial += int(np.sum((cast > 0) & (cast < sensors.full)))
        assert partial > 10  # the test saw readings between none and full contact
    finally:
        world.close()


@pytest.mark.parametrize("world_name", ["rail:hind", "hexapod"])
def test_readings_during_a_walk_equal_cast_rays(world_name):
    world = make_world(world_name)
    net = walker(world_name)
    seen = []

    def check(w, t):
        cast = np.zeros(len(w.legs))
        w.feet_sensors.read(w.foot_frames, cast, cast_all=True)
        assert np.array_equal(cast, w.foot_readings)
        seen.append(cast.copy())

    try:
        for scenario in ("flat", "small-obstacles"):
            run_trial(net, world, scenario, 150, seed=2, on_step=check)
    finally:
        world.close()
    readings = np.concatenate(seen)
    assert np.any(readings == 0.0) and np.any(readings > 0.0)


def _send_targets_per_joint(world: World, targets: np.ndarray) -> None:
    """The earlier servo command: one setJointMotorControl2 per joint, with maxVelocity."""
    servo = world.morph.servo
    for joint, target, force in zip(world._joint_ids, targets.tolist(), world._forces, strict=True):
        p.setJointMotorControl2(
            world.robot.body_id,
            joint,
            p.POSITION_CONTROL,
            targetPosition=target,
            force=force,
            positionGain=servo.position_gain,
            velocityGain=servo.velocity_gain,
            maxVelocity=servo.max_velocity,
            physicsClientId=world.client,
        )


def jump_speeds(world: World) -> np.ndarray:
    """Fastest joint speed in each physics step after targets jump end to end."""
    world.reset()
    speeds = []
    for sign in (1.0, -1.0, 1.0):
        world.act(np.full(world.n_motors, sign))
        for _ in range(8):
            world.step(1)
            speeds.append(np.abs(world.joint_velocities).max())
    return np.array(speeds)


@pytest.mark.parametrize("world_name", ["rail:hind", "hexapod"])
def test_array_servo_command_keeps_the_velocity_clamp_and_the_physics(world_name):
    net = walker(world_name)
    world = make_world(world_name)
    per_joint = make_world(world_name)
    per_joint._send_targets = lambda targets: _send_targets_per_joint(per_joint, targets)
    try:
        a = run_trial(net, world, "flat", 120, seed=4, record=True)
        b = run_trial(net, per_joint, "flat", 120, seed=4, record=True)
        assert a.fitness_terms == b.fitness_terms
        assert np.array_equal(a.trace.body_position, b.trace.body_position)
        # full-range jumps of every target: the servos move at their maximum velocity
        jumps = [jump_speeds(w) for w in (world, per_joint)]
        assert np.array_equal(jumps[0], jumps[1])
        if world_name.startswith("rail"):  # a fixed body: joint speeds are the servos' own
            limit = world.morph.servo.max_velocity
            assert abs(np.median(jumps[0]) - limit) < 0.05 * limit
    finally:
        world.close()
        per_joint.close()
