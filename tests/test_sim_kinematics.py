"""The computed foot frames equal Bullet's own forward kinematics of the same state."""

from pathlib import Path

import numpy as np
import pytest

from nets import load_net, seed_net
from sim import make_world, run_trial
from sim._pybullet import pybullet as p

NETS = Path(__file__).resolve().parent.parent / "configs" / "nets"


def bullet_foot_frames(world) -> np.ndarray:
    """Each foot's link frame from Bullet's recomputed centre-of-mass frames (double; the
    link frames pybullet returns are float32): frame = com * inverse(inertial offset)."""
    c, body = world.client, world.robot.body_id
    rows = []
    for state, foot in zip(
        p.getLinkStates(body, world.robot.feet, computeForwardKinematics=1, physicsClientId=c),
        world.robot.feet,
        strict=True,
    ):
        com, turn = np.array(state[0]), np.array(state[1])
        offset, offset_turn = p.getDynamicsInfo(body, foot, physicsClientId=c)[3:5]
        assert np.array_equal(offset_turn, (0.0, 0.0, 0.0, 1.0))
        x, y, z, w = turn
        matrix = np.array(
            [
                [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
            ]
        )
        rows.append(np.concatenate([com - matrix @ np.array(offset), turn]))
    return np.array(rows)


CASES = [
    ("rail:fore", f"{NETS}/fore.yaml"),
    ("rail:middle", f"{NETS}/middle.yaml"),
    ("rail:hind", f"{NETS}/hind.yaml"),
    ("hexapod", f"{NETS}/shuffling/hexapod_coevolved.yaml"),
    ("hexapod", "empty"),
    ("hexapod:amos", f"{NETS}/amos_evolved.yaml"),
]


@pytest.mark.parametrize("world_name, net_name", CASES)
def test_foot_frames_equal_bullets_forward_kinematics(world_name, net_name):
    world = make_world(world_name)
    net = seed_net("empty", world="hexapod") if net_name == "empty" else load_net(net_name)
    checked = []

    def compare(w, t):
        if t % 7:
            return
        expected = bullet_foot_frames(w)
        frames = w.foot_frames
        assert np.abs(frames[:, :3] - expected[:, :3]).max() < 1e-12
        same = np.abs(frames[:, 3:] - expected[:, 3:]).max(axis=1)
        flipped = np.abs(frames[:, 3:] + expected[:, 3:]).max(axis=1)  # q and -q: one turn
        assert np.minimum(same, flipped).max() < 1e-12
        # and pybullet's float32 link frames agree to their precision
        floats = p.getLinkStates(w.robot.body_id, w.robot.feet, physicsClientId=w.client)
        assert np.abs(frames[:, :3] - [f[4] for f in floats]).max() < 1e-6
        checked.append(t)

    for scenario, seed in (("flat", 0), ("rough", 1), ("step-up", 2)):
        result = run_trial(net, world, scenario, 120, seed, on_step=compare)
        assert not result.failed
    world.close()
    assert len(checked) == 3 * 18
