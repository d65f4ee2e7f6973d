"""Worlds by name, their interface, morphology files and terrain building."""

from __future__ import annotations

import numpy as np
import pytest

from nets import InputError
from nets.interface import LEG_MOTORS, LEG_SENSORS, hexapod_motors, hexapod_sensors
from nets.yamlio import parse_yaml
from scenarios import load_scenario
from sim import load_morphology, make_world
from sim.morphology import parse_morphology
from sim.terrain import ground_profile
from sim.world import rail_load


@pytest.mark.parametrize("name", ["rail", "rail:back", "quadruped", "hexapod:nobody"])
def test_unknown_world_is_an_input_error(name):
    with pytest.raises(InputError):
        make_world(name)


def test_rail_interface_follows_the_net_contract():
    world = make_world("rail:fore")
    assert world.sensor_labels == LEG_SENSORS and world.motor_labels == LEG_MOTORS
    world.reset()
    assert world.sense().shape == (4,)
    world.close()


def test_hexapod_interface_follows_the_net_contract():
    world = make_world("hexapod")
    assert world.sensor_labels == hexapod_sensors() and world.motor_labels == hexapod_motors()
    assert [spec.label for spec in world.legs] == ["R1", "R2", "R3", "L1", "L2", "L3"]
    world.reset()
    feet_y = world.foot_positions[:, 1]
    assert np.all(feet_y[:3] < 0) and np.all(feet_y[3:] > 0)  # right is -y
    np.testing.assert_allclose(feet_y[:3], -feet_y[3:], atol=1e-9)  # mirror image
    world.close()


def test_positive_tc_motor_turns_the_leg_backward_on_both_sides():
    world = make_world("hexapod", noise=0.0)
    world.reset()
    start = world.foot_positions[:, 0].copy()
    motors = np.zeros(18)
    motors[0::3] = 1.0
    for _ in range(5):
        world.act(motors)
        world.step(10)
    moved = world.foot_positions[:, 0] - start - (world.body_position[0])
    assert np.all(moved < 0)
    world.close()


def test_unknown_option_is_an_input_error():
    with pytest.raises(InputError, match="did you mean 'noise'"):
        make_world("rail:hind", noize=0.1)


def test_thesis_morphology_matches_table_1():
    morph = load_morphology("thesis")
    assert morph.body_mass == 0.8
    assert [morph.segments[s].length for s in ("trochanter", "femur", "tibia")] == [
        0.025,
        0.05,
        0.085,
    ]
    assert morph.servo.max_force == 0.3 and morph.servo.max_velocity == 1.2
    fore, middle = morph.legs["fore"].ranges["TC"], morph.legs["middle"].ranges["TC"]
    assert fore[1] - fore[0] > middle[1] - middle[0]  # groping fore legs: largest range
    assert rail_load(morph) == pytest.approx(0.8 / 3)


def test_morphology_with_unknown_key_names_its_line(tmp_path):
    text = load_morphology("thesis").source and open(load_morphology("thesis").source).read()
    text = text.replace("  max_velocity: 1.2", "  max_velocty: 1.2")
    with pytest.raises(InputError) as err:
        parse_morphology(parse_yaml(text, "robot.yaml"), "robot.yaml")
    assert "did you mean 'max_velocity'" in str(err.value) and err.value.line is not None


def test_gap_and_step_down_lower_the_ground():
    from numpy.random import default_rng

    gap = ground_profile(load_scenario("gap").resolve(default_rng(0)), 0.1)
    assert [level for *_, level in gap] == [0.0, -0.3, 0.0]
    down = ground_profile(load_scenario("step-down").resolve(default_rng(0)), 0.1)
    assert down[1][0] == pytest.approx(0.14) and down[1][2] == -0.02


@pytest.mark.parametrize("world_name", ["rail:hind", "hexapod:amos"])
def test_one_compiled_update_equals_sense_net_step_act(world_name):
    """World.update(net) gives the numbers of act(net.step(sense())), noise included."""
    from nets import compile_net, seed_net

    rail = world_name.startswith("rail")
    net = seed_net("stick-insect") if rail else seed_net("amos-mnn", mi=0.18, world=world_name)
    fused, composed = make_world(world_name), make_world(world_name)
    a, b = compile_net(net), compile_net(net)
    try:
        fused.reset(None, np.random.default_rng(4))
        composed.reset(None, np.random.default_rng(4))
        for _ in range(150):  # past the first block of noise rows
            motors = fused.update(a)
            assert np.array_equal(motors, composed_step(composed, b))
            assert np.array_equal(fused.motor_command, composed.motor_command)
            fused.step(fused.physics_steps_per_net_step)
            composed.step(composed.physics_steps_per_net_step)
        assert np.array_equal(fused.joint_state, composed.joint_state)
        assert np.ptp(fused.joint_state[0]) > 0.1  # the net moved the legs
    finally:
        fused.close()
        composed.close()


def composed_step(world, net) -> np.ndarray:
    motors = net.step(world.sense())
    world.act(motors)
    return motors


def test_noise_rows_are_one_draw_per_update_from_the_trials_generator():
    """Noise drawn a block of updates at a time: row by row the numbers one draw of
    sensors + motors per update would give, sensors first."""
    noisy, quiet = make_world("hexapod", noise=0.03), make_world("hexapod", noise=0.0)
    noisy.reset(None, np.random.default_rng(8))
    quiet.reset(None, np.random.default_rng(8))
    reference = np.random.default_rng(8)
    n = noisy.n_sensors
    try:
        clean = quiet.sense().copy()
        for _ in range(300):
            draw = reference.standard_normal(n + noisy.n_motors) * 0.03
            assert np.array_equal(noisy.sense(), clean + draw[:n])
            noisy.act(np.zeros(noisy.n_motors))  # the robot is not stepped: angles stay
            assert np.array_equal(noisy.motor_command, np.clip(draw[n:], -1.0, 1.0))
    finally:
        noisy.close()
        quiet.close()


def test_update_with_a_net_of_another_interface_is_refused():
    """Too many outputs, too few inputs: refused before the net kernel writes anything."""
    from nets import Net, Neuron, compile_net

    def net(inputs: int, outputs: int) -> Net:
        ids = range(1, inputs + outputs + 1)
        return Net(tuple(Neuron(i, "input" if i <= inputs else "output") for i in ids))

    world = make_world("rail:hind")
    try:
        world.reset()
        for wrong in (net(4, 5), net(3, 3), net(24, 18)):
            with pytest.raises(ValueError, match="needs 4 inputs and 3 outputs"):
                world.update(compile_net(wrong))
    finally:
        world.close()
