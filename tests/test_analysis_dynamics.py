"""Attractors under constant inputs (fixed points, cycles, transients) and scans."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.dynamics import FIXED_POINT, IRREGULAR, PERIODIC, attractor, describe_trace, scan
from analysis.hysteresis import single_neuron
from analysis.parameters import Axis, bias, held, seed_parameter, weight
from nets import InputError, seed_net


def test_contracting_neuron_settles_on_its_fixed_point():
    found = attractor(single_neuron(0.5), settings={"I": 0.3})
    assert found.kind == FIXED_POINT and found.period == 1 and found.mean_period is None
    o = found.state[1]
    assert o == pytest.approx(np.tanh(0.5 * o + 0.3), abs=1e-6)
    assert found.transient > 0


def test_transient_counts_the_steps_before_the_run_repeats():
    junk = np.array([[5.0], [4.0], [3.0], [2.0], [9.0]])
    cycle = np.tile([[0.1], [0.2], [0.3]], (10, 1))
    found = describe_trace(np.vstack([junk, cycle]), names=["x"])
    assert found.kind == PERIODIC and found.period == 3
    assert found.transient == 5
    assert found.range_of("x") == pytest.approx((0.1, 0.3))


def test_strongly_self_inhibited_neuron_alternates_with_period_two():
    found = attractor(single_neuron(-3.0, bias=0.1))
    assert found.kind == PERIODIC and found.period == 2
    low, high = found.range_of("O")
    assert low < -0.9 and high > 0.9
    assert found.mean_period == pytest.approx(2.0)


def test_oscillator_seed_has_a_period_of_about_48_steps():
    found = attractor(seed_net("oscillator"), steps=3000)
    assert found.kind in (PERIODIC, IRREGULAR)  # a tanh pair usually rotates quasi-periodically
    assert found.mean_period == pytest.approx(48, abs=1.5)
    low, high = found.range_of("osc-8")
    assert low < -0.8 and high > 0.8


def test_oscillator_period_falls_as_the_cross_weight_grows():
    values = [0.2, 0.4, 0.6, 0.8, 1.0]
    result = scan(
        seed_net("oscillator"),
        Axis(name="cross", values=values, vary=seed_parameter("cross")),
        neuron="osc-8",
    )
    assert result.kinds[0] == FIXED_POINT and np.isnan(result.periods[0])
    periods = result.periods[1:]
    assert np.all(np.diff(periods) < 0)
    assert result.high[0] == pytest.approx(result.low[0])  # a point has no range


def test_scan_of_a_held_input_traces_the_fixed_point_curve():
    values = np.linspace(-1, 1, 5)
    result = scan(single_neuron(0.5), Axis(name="I", values=values, vary=held("I")), neuron="O")
    assert all(kind == FIXED_POINT for kind in result.kinds)
    assert np.all(np.diff(result.low) > 0)


def test_variations_leave_the_base_net_unchanged():
    net = seed_net("oscillator")
    varied, _ = weight(8, 9)(net, {}, 0.9)
    assert varied.synapse(8, 9).weight == 0.9 and net.synapse(8, 9).weight == -0.35
    biased, _ = bias("osc-9")(net, {}, 0.2)
    assert biased.neuron("osc-9").bias == 0.2 and net.neuron("osc-9").bias == 0.0


def test_seed_parameter_needs_a_net_built_from_a_seed():
    with pytest.raises(InputError, match="not built from a seed"):
        seed_parameter("cross")(single_neuron(2.0), {}, 0.5)


def test_too_short_a_run_is_an_input_error():
    with pytest.raises(InputError, match="at least 8"):
        attractor(single_neuron(0.5), steps=3)
