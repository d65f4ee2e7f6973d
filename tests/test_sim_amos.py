"""The AMOS II-like body (hexapod:amos): layout, morphology, and the MNN walking it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nets import seed_net
from nets.interface import AMOS_MOTORS
from nets.worlds import interface_for
from sim import make_world, run_trial
from sim.morphology import load_morphology


@pytest.fixture(scope="module")
def amos():
    world = make_world("hexapod:amos")
    yield world
    world.close()


def test_amos_world_has_the_amos_motor_order_and_documented_sensors(amos):
    sensors, motors = interface_for("hexapod:amos")
    assert amos.motor_labels == motors == AMOS_MOTORS
    assert amos.sensor_labels == sensors
    assert len(sensors) == 25 and sensors[0] == "TR1-angle" and sensors[-1] == "L3.foot"
    assert interface_for("hexapod")[1][0] == "R1.TC-motor"  # the thesis robot unchanged


def test_amos_morphology_has_the_reference_numbers():
    morph = load_morphology("amos")
    assert morph.servo.max_force == 26.75 and morph.servo.max_velocity == 10.47
    assert morph.backbone is not None and morph.backbone.max_force == 80.26
    assert morph.legs["middle"].limits["TC"] == pytest.approx((-math.pi / 3, math.pi / 3))
    assert morph.total_mass == pytest.approx(6.696, abs=1e-3)
    assert morph.control_period == 0.02


def test_mnn_seed_with_world_gets_unconnected_inputs():
    net = seed_net("amos-mnn", world="hexapod:amos")
    plain = seed_net("amos-mnn")
    inputs = [n for n in net.neurons if n.role == "input"]
    assert len(inputs) == 25 and len(net.synapses) == len(plain.synapses)
    assert {s.source for s in net.synapses}.isdisjoint({n.id for n in inputs})


def test_amos_stands_on_its_feet_with_the_backbone_held(amos):
    amos.reset(noise=0.0)
    hold = np.zeros(19)
    hold[6:12], hold[18] = -1.0, -0.05
    forces, contacts = [], []
    for t in range(150):
        amos.act(hold)
        amos.step(2)
        if t >= 50:
            forces.append(amos.foot_forces.sum())
            contacts.append(amos.foot_contacts.copy())
    # six rigid feet are statically indeterminate: the solver shifts the load between
    # them from step to step, so the test averages
    assert (np.mean(contacts, axis=0) > 0.3).sum() >= 4
    weight = load_morphology("amos").total_mass * 9.81
    assert np.mean(forces) == pytest.approx(weight, rel=0.05)
    assert 0.05 < amos.body_position[2] < 0.1
    assert abs(amos.joint_angles[18] - math.radians(-0.05 * 45)) < 0.01


@pytest.mark.parametrize("mi", [0.04, 0.18])
def test_mnn_walks_the_amos_body_forward(amos, mi):
    result = run_trial(
        seed_net("amos-mnn", mi=mi, world="hexapod:amos"), amos, "flat", 500, seed=1, warmup=200
    )
    assert not result.failed and not result.fallen
    assert result.mean_speed > 0.02


@pytest.fixture(scope="module")
def gaits(amos):
    """One 700-step MNN trial per gait on hard ground (the sweep's own analysis)."""
    from analysis.amos_study import run_gait

    return {
        mi: run_gait(amos, mi, 0, steps=700, warmup=200, ground="hard") for mi in (0.02, 0.04, 0.18)
    }


def test_stepping_frequency_rises_with_mi_and_follows_the_mnn(gaits):
    # the MNN's own CTr lifts: 0.42 steps/s at mi 0.02, 0.65 at 0.04, 1.64 at 0.18
    assert gaits[0.02].step_frequency == pytest.approx(0.42, abs=0.1)
    assert gaits[0.04].step_frequency < gaits[0.18].step_frequency - 0.7
    assert gaits[0.18].step_frequency == pytest.approx(1.64, abs=0.25)


def test_wave_gait_at_low_mi_and_tripod_at_high_mi(gaits):
    slow, fast = gaits[0.02], gaits[0.18]
    assert slow.wave_index > 0.5 and slow.wave_index > fast.wave_index + 0.4
    assert fast.tripod_index > 0.5 and fast.tripod_index > slow.tripod_index + 0.4
    assert all(run.speed > 0.003 and not run.fallen for run in gaits.values())


def test_an_amos_stance_foot_rocking_up_4_mm_stays_in_stance():
    from sim.stance import detect_stance

    # AMOS readings: 1 at touch, 0 beyond 5 mm; 0.2 is 4 mm up, held for 0.1 s
    readings = np.repeat([1.0, 0.2, 0.8, 0.0, 0.0, 0.3, 0.9, 1.0], 10)
    assert detect_stance(readings, 0.01)[::10].tolist() == [1, 1, 1, 0, 0, 0, 1, 1]
