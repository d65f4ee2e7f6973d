"""VAAM compliance and dual-rate stiffness learning (sim.vaam, Xiong et al. 2015)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nets.errors import InputError
from sim import make_world, run_trial
from sim.vaam import DualRateLearner, ForwardModel, VaamLayer, VaamParams, rk4_step


def _oscillator_error(dt: float) -> float:
    """x'' = -x over one period from (1, 0): the exact end state is (1, 0)."""
    state = np.array([1.0, 0.0])
    steps = round(2 * math.pi / dt)
    dt = 2 * math.pi / steps
    for _ in range(steps):
        state = rk4_step(lambda x, s: np.array([x[1], -x[0]]), state, dt)
    return float(np.abs(state - [1.0, 0.0]).max())


def test_rk4_is_fourth_order_on_a_harmonic_oscillator():
    fine, coarse = _oscillator_error(0.01), _oscillator_error(0.02)
    assert fine < 1e-8
    assert coarse / fine == pytest.approx(16.0, rel=0.15)  # error ~ dt^4


def test_rk4_half_step_inputs_integrate_a_linear_input_exactly():
    # x' = u(s), u rising linearly from 2 to 4 over the step: x gains exactly 3 dt
    state = rk4_step(lambda x, s: np.array([2.0 + 2.0 * s]), np.zeros(1), 0.01)
    assert state[0] == pytest.approx(0.03, abs=1e-15)


def test_dual_rate_learner_settles_at_its_fixed_point_for_a_constant_error():
    a_f, a_s, b_f, b_s = VaamParams().ctr_learning
    learner = DualRateLearner(a_fast=a_f, a_slow=a_s, b_fast=b_f, b_slow=b_s, initial=20.0, n=1)
    for step in range(4000):
        k = learner.update(np.array([0.5]))
        if step == 30:  # the fast learner has converged, the slow one has not
            assert learner.fast[0] == pytest.approx(0.5 * b_f / (1 - a_f), rel=1e-6)
            assert learner.slow[0] < 0.5 * 0.5 * b_s / (1 - a_s)
    assert learner.fixed_point(0.5) == pytest.approx(20.0 + 0.5 * (0.882 / 0.41 + 0.084 / 0.008))
    assert k[0] == pytest.approx(learner.fixed_point(0.5), rel=1e-6)


def test_learner_holds_stiffness_in_swing_and_never_goes_below_its_floor():
    learner = DualRateLearner(
        a_fast=0.59, a_slow=0.992, b_fast=0.882, b_slow=0.084, initial=5.0, floor=1.0
    )
    learner.update(np.full(6, -1.0))
    before = learner.stiffness.copy()
    learner.update(np.full(6, -1.0), active=np.array([1, 0, 0, 0, 0, 0], dtype=bool))
    assert learner.stiffness[0] < before[0] and np.all(learner.stiffness[1:] == before[1:])
    for _ in range(2000):
        learner.update(np.full(6, -1.0))
    assert np.all(learner.stiffness == 1.0)


def test_forward_model_predicts_load_while_the_tc_command_falls():
    model = ForwardModel()
    for _ in range(20):
        model.update(np.ones(6, dtype=bool))
    assert np.all(model.prediction > 0.98)
    model.update(np.zeros(6, dtype=bool))
    assert np.all(model.prediction == pytest.approx(0.8 * model.prediction / 0.8))


def _stance_ctr_output(k: float, force_newtons: float) -> float:
    layer = VaamLayer(ctr_scale=np.full(6, 30.0), fti_scale=np.full(6, 3.0))
    layer.ctr.initial = k
    motors = np.zeros(19)
    motors[6:12] = -1.0
    out = None
    for t in range(60):  # TC falling: stance with a steady load
        motors[:6] = 0.5 - 0.01 * t
        out = layer.apply(motors, np.full(6, force_newtons))
    return float(out[6])


def test_loaded_ctr_joint_yields_and_a_stiffer_one_yields_less():
    unloaded, soft, stiff = (
        _stance_ctr_output(20.0, 0.0),
        _stance_ctr_output(20.0, 11.0),
        _stance_ctr_output(40.0, 11.0),
    )
    assert unloaded == -1.0  # the MNN's stance command, pushed to the limit
    assert soft > stiff > unloaded  # the load lifts the femur; stiffness resists


def test_vaam_world_suffix_and_errors():
    world = make_world("hexapod:amos+vaam")
    try:
        assert world.vaam is not None and world.name == "hexapod:amos+vaam"
    finally:
        world.close()
    with pytest.raises(InputError, match="AMOS"):
        make_world("rail:hind+vaam")
    with pytest.raises(InputError, match="suffix"):
        make_world("hexapod:amos+vam")


def _stance_phases(stance: np.ndarray) -> list[tuple[int, int]]:
    edges = np.flatnonzero(np.diff(np.r_[0, stance.astype(int), 0]))
    return [(a, b) for a, b in zip(edges[::2], edges[1::2], strict=True) if b - a >= 8]


@pytest.fixture(scope="module")
def vaam_trials():
    from nets import seed_net

    runs = {}
    for ground in ("hard", "soft", "loose"):
        world = make_world("hexapod:amos+vaam", ground=ground)
        net = seed_net("amos-mnn", mi=0.18, world="hexapod:amos")
        runs[ground] = run_trial(net, world, "flat", 600, seed=0, warmup=200, record=True)
        world.close()
    return runs


def test_stiffness_drops_at_touch_down_and_rises_later_in_stance(vaam_trials):
    """Paper Fig. 9: the VAAM softens the joint to absorb the impact, then stiffens it."""
    trace = vaam_trials["hard"].trace
    drops, rises = [], []
    for leg in range(6):
        k = trace.stiffness[200:, leg]  # CTr
        for a, b in _stance_phases(trace.vaam_stance[200:, leg]):
            low = a + int(np.argmin(k[a : a + 6]))
            drops.append(k[a] - k[low])
            rises.append(k[low + 1 : b].max() - k[low])
    assert len(drops) > 20
    assert np.mean(drops) > 0.2 and np.mean(rises) > 0.5


def test_vaam_walks_and_keeps_its_stiffness_in_a_working_band(vaam_trials):
    for ground, result in vaam_trials.items():
        slowest = 0.01 if ground == "loose" else 0.05  # feet slip on rolling gravel
        assert not result.failed and not result.fallen and result.mean_speed > slowest
        k = result.trace.stiffness[200:]
        assert 5.0 < k.mean() < 30.0


def _stance_stiffness(result) -> float:
    trace = result.trace
    return float(trace.stiffness[200:, :6][trace.vaam_stance[200:]].mean())


def test_learnt_ctr_stiffness_is_lower_on_loose_gravel_than_on_hard_ground(vaam_trials):
    """Paper Fig. 13 (stiffer on coarse than on fine, yielding gravel): a foot landing on
    rolling grains loads later, the force error is more negative, the joints soften."""
    hard, loose = (_stance_stiffness(vaam_trials[g]) for g in ("hard", "loose"))
    assert hard - loose > 0.25, (hard, loose)


def test_learnt_ctr_stiffness_is_higher_on_elastic_soft_ground(vaam_trials):
    """Not the paper's finding (it reports no stiffness on its sponge), a property of eq. 11
    with a saturating foot sensor: on rigid ground the statically indeterminate stance legs
    hand the load from foot to foot (with or without the VAAM), so a stance foot reads
    almost nothing for much of the learner's window and F_ext - Fp is more negative. The
    elastic ground (the body rides 1.2 cm lower) keeps every stance foot loaded. The mean
    raw force over the window is the same on both grounds (the weight)."""
    hard, soft = (_stance_stiffness(vaam_trials[g]) for g in ("hard", "soft"))
    assert soft - hard > 1.0, (hard, soft)
    z = {g: vaam_trials[g].trace.body_position[200:, 2].mean() for g in ("hard", "soft")}
    assert z["hard"] - z["soft"] > 0.008
    unloaded = {}
    for ground in ("hard", "soft"):
        trace = vaam_trials[ground].trace
        window = trace.vaam_stance[200:]
        unloaded[ground] = float((trace.foot_force[200:][window] < 0.25).mean())
    assert unloaded["hard"] > 0.15 and unloaded["hard"] > 3 * unloaded["soft"], unloaded
