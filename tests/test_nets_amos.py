"""The AMOS MNN seed against the reference: CPG period, delay lines, steering."""

from __future__ import annotations

import numpy as np
import pytest

from nets import compile_net, load_net, seed_net
from nets.seeds import SEEDS
from nets.seeds.amos import MOTOR_ORDER


def run(steps: int = 1400, warmup: int = 400, **params) -> dict[str, np.ndarray]:
    """Every neuron's output over time, after a warm-up, keyed by label."""
    net = seed_net("amos-mnn", **params)
    controller = compile_net(net)
    trace = []
    for t in range(steps):
        controller.step([])
        if t >= warmup:
            trace.append(controller.outputs)
    trace = np.array(trace)
    return {n.label: trace[:, i] for i, n in enumerate(net.neurons)}


def period(signal: np.ndarray) -> float:
    rising = np.flatnonzero((signal[:-1] < 0) & (signal[1:] >= 0))
    return float(np.diff(rising).mean())


def shift_between(later: np.ndarray, earlier: np.ndarray, max_shift: int = 150) -> int:
    """The delay d that best matches later(t) = earlier(t - d)."""
    n = len(earlier) - max_shift
    errors = [np.abs(later[d : d + n] - earlier[:n]).mean() for d in range(max_shift)]
    return int(np.argmin(errors))


def test_motor_neurons_carry_the_paper_names_in_amos_order():
    net = seed_net("amos-mnn")
    assert tuple(n.label for n in net.outputs) == MOTOR_ORDER
    assert {"C1", "C2"} <= {n.label for n in net.neurons}
    assert all(n.protected for n in net.neurons) and all(s.protected for s in net.synapses)


def test_cpg_period_falls_monotonically_as_mi_rises():
    periods = [
        period(run(steps=1600, **{"mi": mi})["C1"])
        for mi in (0.01, 0.02, 0.05, 0.08, 0.12, 0.15, 0.18)
    ]
    assert all(a > b for a, b in zip(periods, periods[1:], strict=False))
    assert periods[0] == pytest.approx(230, rel=0.1) and periods[-1] == pytest.approx(30, rel=0.15)


@pytest.mark.parametrize("mi", [0.05, 0.18])
def test_ipsilateral_tc_outputs_are_one_signal_shifted_by_16_steps_and_left_by_48(mi):
    trace = run(mi=mi)
    assert np.ptp(trace["TR3"]) > 0.5  # the legs do move
    assert shift_between(trace["TR2"], trace["TR3"]) == 16
    assert shift_between(trace["TR1"], trace["TR2"]) == 16
    assert shift_between(trace["TL3"], trace["TR3"]) == 48
    assert shift_between(trace["TL1"], trace["TL2"]) == 16


def test_i3_plus_one_reverses_the_left_tc_phase_relation():
    forward, turning = run(mi=0.1), run(mi=0.1, i3=1.0)
    left = np.corrcoef(forward["TL3"], turning["TL3"])[0, 1]
    right = np.corrcoef(forward["TR3"], turning["TR3"])[0, 1]
    assert left < -0.8  # left TC now moves in antiphase: that side walks backwards
    assert right > 0.99  # the right side is untouched


def test_falling_ctr_values_are_replaced_by_minus_one():
    trace = run(mi=0.1)
    ctr, source = trace["CR3"], trace["C"]
    # CR3(t) = C(t - 2) (one synapse step, one delay step for the falling detector),
    # or -1 when C(t - 2) < C(t - 3)
    motor, delayed, previous = ctr[3:], source[1:-2], source[:-3]
    falling = delayed < previous
    assert falling.sum() > 100 and (~falling).sum() > 100
    assert np.all(motor[falling] == -1.0)
    assert np.allclose(motor[~falling], delayed[~falling])


def test_i1_stops_the_cpg():
    trace = run(mi=0.1, i1=1.0)
    assert np.ptp(trace["C1"][-300:]) < 1e-6


def test_shipped_file_round_trips():
    assert load_net(SEEDS["amos-mnn"].shipped_file) == seed_net("amos-mnn")
