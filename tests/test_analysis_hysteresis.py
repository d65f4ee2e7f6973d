"""Hysteresis sweeps: switching points, loop width, grids, against closed forms."""

from __future__ import annotations

import numpy as np
import pytest

from analysis.hysteresis import (
    SweepConfig,
    hysteresis_grid,
    single_neuron,
    single_neuron_switches,
    sweep,
)
from analysis.parameters import Axis, held, seed_parameter
from nets import InputError, Net, Neuron, Synapse, seed_net

CONFIG = SweepConfig(lo=-3.0, hi=3.0, points=301, hold=100)
PAIR_CONFIG = SweepConfig(lo=-6.0, hi=6.0, points=241, hold=60)
B = 2.4
SINGLE_SWITCH = single_neuron_switches(B)[0]  # 0.8278...


@pytest.mark.parametrize("w", [1.5, 2.4, 4.0])
def test_single_neuron_switches_match_closed_form_within_half_a_step(w):
    loop = sweep(single_neuron(w), input="I", outputs=["O"], config=CONFIG).loop()
    up, down = single_neuron_switches(w)
    half_step = CONFIG.resolution / 2 + 1e-9
    assert loop.switch_up == pytest.approx(up, abs=half_step)
    assert loop.switch_down == pytest.approx(down, abs=half_step)
    assert loop.width == pytest.approx(up - down, abs=2 * half_step)


def test_closed_form_value_for_self_weight_2_4():
    o = np.sqrt(1 - 1 / 2.4)
    assert SINGLE_SWITCH == pytest.approx(2.4 * o - np.arctanh(o))
    assert SINGLE_SWITCH == pytest.approx(0.82785, abs=1e-5)


def test_closed_form_follows_input_weight_and_bias():
    net = single_neuron(2.4, input_weight=2.0, bias=0.3)
    loop = sweep(net, input="I", outputs=["O"], config=CONFIG).loop()
    up, down = single_neuron_switches(2.4, input_weight=2.0, bias=0.3)
    assert (up, down) == pytest.approx(((SINGLE_SWITCH - 0.3) / 2, (-SINGLE_SWITCH - 0.3) / 2))
    assert loop.switch_up == pytest.approx(up, abs=CONFIG.resolution / 2 + 1e-9)
    assert loop.switch_down == pytest.approx(down, abs=CONFIG.resolution / 2 + 1e-9)


def test_closed_form_needs_self_weight_above_one():
    with pytest.raises(InputError, match="self weight > 1"):
        single_neuron_switches(1.0)


@pytest.mark.parametrize("w", [0.0, 0.5, 0.95])
def test_neuron_without_self_excitation_shows_no_loop(w):
    loop = sweep(single_neuron(w), input="I", outputs=["O"], config=CONFIG).loop()
    assert loop.switch_up is None and loop.switch_down is None and loop.width is None
    assert loop.area < 1e-3


def test_pair_with_weak_self_excitation_and_inhibition_shows_no_loop():
    # the double inhibition O1 -| O2 -| O1 excites too: the pair is bistable once b + |c| > 1
    net = seed_net("hysteresis-pair", b=0.4, c=-0.4)
    result = sweep(net, input="I1", outputs=["O1", "O2"], config=PAIR_CONFIG)
    for output in ("O1", "O2"):
        assert result.loop(output).width is None
        assert result.loop(output).area < 1e-3


def test_self_excited_neuron_shows_a_loop_with_positive_area():
    loop = sweep(single_neuron(2.4), input="I", outputs=["O"], config=CONFIG).loop()
    assert loop.area > 2.0  # about 2 (height) x 1.66 (width)
    assert loop.jump_up > 1.5 and loop.jump_down < -1.5


def test_branches_are_reported_in_ascending_input_order():
    result = sweep(single_neuron(2.4), input="I", outputs=["O"], config=CONFIG)
    assert np.all(np.diff(result.inputs) > 0)
    inside = np.abs(result.inputs) < SINGLE_SWITCH - 0.05
    assert np.all(result.up[inside, 0] < -0.5)  # low on the way up
    assert np.all(result.down[inside, 0] > 0.5)  # high on the way down


def pair_grid(c_values, i2_values):
    return hysteresis_grid(
        seed_net("hysteresis-pair", b=B),
        rows=Axis(name="c", values=c_values, vary=seed_parameter("c")),
        columns=Axis(name="I2", values=i2_values, vary=held("I2")),
        input="I1",
        outputs=["O1", "O2"],
        config=PAIR_CONFIG,
    )


def test_pair_loop_widens_as_inhibition_grows_when_o2_is_free():
    c_values = [-0.5, -1.5, -2.5, -3.5]
    widths = pair_grid(c_values, [0.0]).widths("O1")[:, 0]
    assert np.all(np.diff(widths) > 0.5)
    # once O2 flips with O1 (|c| >= 1.5), the flip-flop's loop is 2 (I* + |c|) wide
    for c, width in zip(c_values[1:], widths[1:], strict=True):
        assert width == pytest.approx(2 * (SINGLE_SWITCH - c), abs=2 * PAIR_CONFIG.resolution)


def test_pair_loop_only_shifts_with_inhibition_when_o2_is_saturated():
    grid = pair_grid([-0.5, -2.5, -3.5], [4.0])
    widths = grid.widths("O1")[:, 0]
    ups, _ = grid.switches("O1")
    assert widths == pytest.approx([2 * SINGLE_SWITCH] * 3, abs=2 * PAIR_CONFIG.resolution)
    # O2 sits near +1, so O1 sees the constant extra input c: its loop moves by -c
    assert ups[:, 0] == pytest.approx(
        [SINGLE_SWITCH + 0.5, SINGLE_SWITCH + 2.5, SINGLE_SWITCH + 3.5],
        abs=PAIR_CONFIG.resolution,
    )
    assert np.isnan(grid.widths("O2")).all()  # O2 does not switch at all


def controller_with_hidden_bistable_neuron() -> Net:
    """input 1 -> relay 2 -> bistable 3 (self 2.4) -> motor 4: a module inside a controller."""
    return Net(
        neurons=(
            Neuron(1, "input", "sensor"),
            Neuron(2, "hidden", "relay"),
            Neuron(3, "hidden", "bistable"),
            Neuron(4, "output", "motor"),
        ),
        synapses=(
            Synapse(1, 2, 1.0),
            Synapse(2, 3, 1.5),
            Synapse(3, 3, B),
            Synapse(3, 4, 1.0),
        ),
    )


def test_a_clamped_hidden_neuron_can_be_swept_inside_a_controller():
    net = controller_with_hidden_bistable_neuron()
    result = sweep(net, input="relay", outputs=["bistable", "motor"], config=CONFIG)
    up, down = single_neuron_switches(B, input_weight=1.5)
    loop = result.loop("bistable")
    assert loop.switch_up == pytest.approx(up, abs=CONFIG.resolution / 2 + 1e-9)
    assert loop.switch_down == pytest.approx(down, abs=CONFIG.resolution / 2 + 1e-9)
    assert result.loop("motor").width == pytest.approx(loop.width)  # the motor follows


def test_settings_hold_a_hidden_neuron_by_clamping():
    net = controller_with_hidden_bistable_neuron()
    result = sweep(
        net, input="sensor", outputs=["bistable"], config=CONFIG, settings={"relay": 0.0}
    )
    assert result.loop("bistable").width is None  # the relay is clamped: no signal passes


def test_swept_neuron_cannot_also_be_set():
    with pytest.raises(InputError, match="swept"):
        sweep(single_neuron(2.0), input="I", outputs=["O"], settings={"I": 0.5})


def test_unknown_neuron_is_an_input_error():
    with pytest.raises(InputError, match="no neuron labelled"):
        sweep(single_neuron(2.0), input="I", outputs=["nope"])


@pytest.mark.parametrize(
    "kwargs, message",
    [({"lo": 1.0, "hi": 1.0}, "lo < hi"), ({"points": 1}, "2 points"), ({"hold": 0}, "hold")],
)
def test_bad_sweep_config_is_an_input_error(kwargs, message):
    with pytest.raises(InputError, match=message):
        SweepConfig(**kwargs)


def test_as_dict_has_the_cli_json_shape():
    config = SweepConfig(lo=-2, hi=2, points=41, hold=50)
    data = sweep(single_neuron(2.4), input="I", outputs=["O"], config=config).as_dict()
    assert list(data) == ["inputs", "up", "down", "switch_up", "switch_down", "width"]
    assert len(data["inputs"]) == len(data["up"]) == len(data["down"]) == 41
    assert data["width"] == pytest.approx(data["switch_up"] - data["switch_down"])
