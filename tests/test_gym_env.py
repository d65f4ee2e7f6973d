"""The Gymnasium environments: the checker passes, a net gets the executor's trial, the
reward adds up to the weighted fitness, episodes end when they should."""

from __future__ import annotations

import warnings
from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from evo.gymenv import ENV_IDS, WorldEnv, env_id
from nets import InputError, compile_net, load_net, seed_net
from sim.executor import run_trial

ROOT = Path(__file__).parents[1]
UNBOUNDED = "observation space m"
"""The checker's hint about the observation Box's infinite bounds (the sensor vector has
none: noise is gaussian and a joint can be pushed past its range)."""


@pytest.mark.parametrize(
    ("world", "sensors", "motors"),
    [("rail:hind", 4, 3), ("hexapod", 24, 18), ("hexapod:amos", 25, 19)],
)
def test_check_env_passes_with_no_warning_but_the_unbounded_observations(world, sensors, motors):
    env = gymnasium.make(env_id(world), steps=30, warmup=5)
    assert env.observation_space.shape == (sensors,) and env.action_space.shape == (motors,)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped)
    assert [str(w.message) for w in caught if UNBOUNDED not in str(w.message)] == []
    env.close()


def test_every_world_has_an_id():
    assert {"ens3/Rail-fore-v0", "ens3/Rail-middle-v0", "ens3/Rail-hind-v0"} <= set(ENV_IDS)
    assert ENV_IDS["ens3/Hexapod-v0"] == "hexapod"
    assert ENV_IDS["ens3/HexapodAmos-v0"] == "hexapod:amos"
    assert all(name in gymnasium.registry for name in ENV_IDS)


def run_net(env: WorldEnv, net, seed: int) -> dict:
    """A net's episode through the env: its observations, actions, positions, rewards."""
    compiled = compile_net(net)
    compiled.reset()
    observation, _ = env.reset(seed=seed)
    episode = {"observations": [], "actions": [], "positions": [], "rewards": []}
    done = False
    while not done:
        action = compiled.step(observation).copy()
        episode["observations"].append(observation)
        episode["actions"].append(action)
        observation, reward, terminated, truncated, info = env.step(action)
        episode["positions"].append(info["body_position"])
        episode["rewards"].append(reward)
        done = terminated or truncated
    episode["info"], episode["truncated"] = info, truncated
    return episode


@pytest.mark.parametrize(
    ("world", "net", "steps"),
    [
        ("rail:hind", load_net(ROOT / "configs/nets/hind.yaml"), 150),
        ("hexapod:amos", seed_net("amos-mnn", mi=0.18, world="hexapod:amos"), 80),
    ],
)
def test_a_net_through_the_env_runs_the_executors_trial(world, net, steps):
    env = WorldEnv(world, steps=steps, warmup=20, noise=0.02)
    episode = run_net(env, net, seed=5)
    trial = run_trial(net, world, "flat", steps + 20, 5, warmup=20, noise=0.02, record=True)
    assert episode["truncated"] and len(episode["actions"]) == steps + 20
    assert np.array_equal(np.array(episode["observations"]), trial.trace.sensors)
    assert np.array_equal(np.array(episode["actions"]), trial.trace.motors)
    assert np.array_equal(np.array(episode["positions"]), trial.trace.body_position)
    assert episode["info"]["fitness_terms"] == trial.fitness_terms
    assert trial.forward_distance != 0.0
    # the default reward is evolution's default fitness, forward distance after the warm-up
    assert sum(episode["rewards"][:20]) == 0.0
    assert sum(episode["rewards"]) == pytest.approx(trial.forward_distance, rel=1e-9)
    env.close()


def test_reward_follows_the_weights_given():
    env = WorldEnv("rail:hind", steps=40, warmup=5, weights={"energy": -2.0, "jerk": 1.0})
    episode = run_net(env, seed_net("stick-insect"), seed=1)
    terms = episode["info"]["fitness_terms"]
    assert terms["energy"] > 0
    expected = -2.0 * terms["energy"] + terms["jerk"]
    assert sum(episode["rewards"]) == pytest.approx(expected, rel=1e-9)
    with pytest.raises(InputError, match="unknown fitness term 'distance'"):
        WorldEnv("rail:hind", weights={"distance": 1.0})


def test_reset_with_a_seed_repeats_the_episode_and_another_seed_differs():
    env = WorldEnv("rail:hind", steps=30, warmup=5)
    net = seed_net("stick-insect")
    first, again, other = (run_net(env, net, seed) for seed in (3, 3, 4))
    assert np.array_equal(first["observations"], again["observations"])
    assert first["rewards"] == again["rewards"]
    assert not np.array_equal(first["observations"], other["observations"])
    env.reset(seed=3)
    unseeded = [env.reset()[0] for _ in range(2)]
    env.reset(seed=3)
    assert np.array_equal(unseeded, [env.reset()[0] for _ in range(2)])
    assert not np.array_equal(*unseeded)  # later resets draw new noise


def test_episode_is_truncated_at_warmup_plus_steps_then_refuses_a_step():
    env = WorldEnv("rail:hind", steps=4, warmup=3)
    env.reset(seed=0)
    ends = [env.step(np.zeros(3))[2:4] for _ in range(7)]
    assert ends == [(False, False)] * 6 + [(False, True)]
    with pytest.raises(RuntimeError, match="reset"):
        env.step(np.zeros(3))


def test_hexapod_with_every_leg_lifted_falls_and_is_terminated():
    env = WorldEnv("hexapod", steps=100, warmup=5)
    lifted = np.array([1.0 if "CTr" in m else 0.0 for m in env.world.motor_labels])
    env.reset(seed=0)
    for t in range(105):  # noqa: B007 - t is the step it ended on
        _, _, terminated, truncated, info = env.step(lifted)
        if terminated or truncated:
            break
    assert terminated and not truncated and t < 30
    assert info["fitness_terms"]["fallen"] == 1.0 and info["failure"] == ""


def test_nan_action_ends_the_episode_as_failed_with_reward_zero():
    env = WorldEnv("rail:hind", steps=10, warmup=0)
    observation, _ = env.reset(seed=0)
    after, reward, terminated, _, info = env.step(np.full(3, np.nan))
    assert terminated and reward == 0.0 and "NaN" in info["failure"]
    assert info["fitness_terms"]["failed"] == 1.0
    assert np.array_equal(after, observation)


def test_rgb_array_render_shows_the_robot_at_the_size_asked():
    env = WorldEnv("hexapod", steps=5, render_mode="rgb_array", size=(96, 64), camera="top")
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    assert len(np.unique(frame.reshape(-1, 3), axis=0)) > 10
    assert WorldEnv("rail:hind", steps=5).render() is None
    with pytest.raises(InputError, match="unknown camera"):
        WorldEnv("rail:hind", camera="front")
