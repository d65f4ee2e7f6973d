"""The mechanism analysis: open loop, closed loop, hysteresis elements, sensor dependence."""

from __future__ import annotations

import json
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest

from analysis.hysteresis import single_neuron, single_neuron_switches
from analysis.mechanism import (
    BODY_LOOP_STEPS,
    analyse_mechanism,
    body_loop,
    closed_loop,
    format_report,
    format_summary,
    held_open_loop,
    hysteresis_elements,
    other_inputs,
    phase_lag,
    rhythm_period,
    sensor_groups,
    summarise,
    world_of,
)
from evo.cli import main
from nets.model import Net, Synapse
from nets.resolve import resolve_net
from sim.executor import run_trial

SHORT = {"steps": 150, "warmup": 20, "repeats": 2, "snapshots": 3, "open_steps": 600}


@pytest.fixture(scope="module")
def stick_insect():
    return analyse_mechanism(resolve_net("seed:stick-insect"), "rail:hind", **SHORT)


@pytest.fixture(scope="module")
def oscillator():
    return analyse_mechanism(resolve_net("seed:oscillator"), "rail:hind", **SHORT)


@pytest.fixture(scope="module")
def pair():
    return analyse_mechanism(resolve_net("seed:hysteresis-pair"), None, open_steps=600)


# ---- open loop ---------------------------------------------------------------------------
def test_oscillator_oscillates_under_every_held_condition_with_its_period(oscillator):
    assert oscillator.open_loop_class == "all"
    assert [o.condition.partition("@")[0] for o in oscillator.open_loop] == [
        "zero",
        "mean",
        "recorded",
        "recorded",
        "recorded",
    ]
    for held in oscillator.open_loop:
        assert held.oscillates and held.period == pytest.approx(47.8, abs=1.0)


def test_stick_insect_settles_with_sensors_held_but_steps_in_closed_loop(stick_insect):
    assert stick_insect.open_loop_class == "none"
    assert all(o.kind == "fixed point" and o.period is None for o in stick_insect.open_loop)
    walk = stick_insect.closed_loop
    assert walk.reference == "TC-motor" and not walk.failed
    assert walk.period is not None and 8 < walk.period < 20
    assert walk.step_frequency > 0.5


def test_period_two_flicker_of_a_self_inhibited_neuron_is_no_rhythm():
    flicker = single_neuron(-2.0, bias=0.5)
    held = held_open_loop(flicker, np.zeros(1), "zero", 200)
    assert held.kind == "periodic" and held.period == 2 and held.amplitude > 1
    assert not held.oscillates


def test_a_net_without_a_world_is_held_at_zero_only(pair):
    assert [o.condition for o in pair.open_loop] == ["zero"]
    assert pair.closed_loop is None and pair.sensors == ()
    assert pair.oscillates("mean") is None and pair.open_loop_class == "none"


# ---- closed-loop measures ----------------------------------------------------------------
def test_rhythm_period_and_phase_lag_of_shifted_sines():
    t = np.arange(400)
    reference = np.sin(2 * np.pi * t / 20)
    later = np.sin(2 * np.pi * (t - 5) / 20)
    period = rhythm_period(reference)
    assert period == pytest.approx(20, abs=0.2)
    phase, coherence = phase_lag(reference, later, period)
    assert phase == pytest.approx(0.25, abs=0.02) and coherence > 0.99
    assert rhythm_period(np.full(400, 0.3)) is None


def test_closed_loop_refers_to_the_tc_motor_with_the_clearest_rhythm():
    t = np.arange(300)
    noise = np.random.default_rng(0).normal(size=300)
    sine = np.sin(2 * np.pi * t / 12)
    motors = np.column_stack([noise, sine, np.roll(sine, 3)])
    labels = ("R1.TC", "R2.TC", "R2.CTr")
    trace = SimpleNamespace(time=t * 0.1, motors=motors, motor_labels=labels)
    result = SimpleNamespace(
        trace=trace, net_dt=0.1, step_frequency=0.8, forward_distance=1.0, failed=False
    )
    walk = closed_loop(result, warmup=0)
    assert walk.reference == "R2.TC" and walk.period == pytest.approx(12, abs=0.2)
    assert walk.phases["R2.CTr"] == pytest.approx(0.25, abs=0.02)
    assert walk.touchdowns_per_cycle == pytest.approx(0.8 * 1.2, abs=0.02)


def test_oscillator_motors_keep_a_marked_phase_relation(oscillator):
    walk = oscillator.closed_loop
    assert walk.period == pytest.approx(47.8, abs=2.0)
    assert walk.coherence["CTr-motor"] > 0.9
    assert walk.phases["FTi-motor"] is None  # the FTi motor is not driven: flat


# ---- hysteresis elements -----------------------------------------------------------------
def test_hysteresis_pair_neurons_are_elements_with_the_closed_form_width(pair):
    up, down = single_neuron_switches(2.4)
    assert [h.neuron for h in pair.elements] == ["O1", "O2"]
    for element in pair.elements:
        assert element.switch_up == pytest.approx(up, abs=0.02)
        assert element.switch_down == pytest.approx(down, abs=0.02)
        assert element.width > 0 and element.used is None


def test_stick_insect_swing_state_is_an_element_the_walk_crosses(stick_insect):
    (element,) = stick_insect.elements
    up, down = single_neuron_switches(1.2)
    assert element.neuron == "swing-state"
    assert element.width == pytest.approx(up - down, abs=0.02)
    assert element.trial_low < element.switch_down and element.trial_high > element.switch_up
    assert element.used and stick_insect.uses_hysteresis


def test_self_loop_of_gain_at_most_one_is_listed_without_a_loop():
    (weak,) = hysteresis_elements(single_neuron(0.9))
    assert weak.gain == pytest.approx(0.9) and weak.width is None and not weak.is_element
    sigmoid = single_neuron(3.0)
    sigmoid = replace(
        sigmoid, neurons=(sigmoid.neurons[0], replace(sigmoid.neurons[1], transfer="sigmoid"))
    )
    (flat,) = hysteresis_elements(sigmoid)
    assert flat.gain == pytest.approx(0.75) and flat.width is None


def test_nets_without_positive_self_feedback_have_no_hysteresis_entries():
    small = resolve_net("configs/nets/shuffling/hind_small.yaml")
    (self_loop,) = [s for s in small.synapses if s.source == s.target]
    assert self_loop.weight < 0  # self-inhibition makes no bistability
    assert hysteresis_elements(small) == []
    oscillator = resolve_net("seed:oscillator")
    crossed = Net(
        neurons=oscillator.neurons,
        synapses=tuple(s for s in oscillator.synapses if s.source != s.target),
    )
    assert hysteresis_elements(crossed) == []


def test_other_inputs_rebuild_the_recorded_outputs_with_delays():
    net = resolve_net("seed:stick-insect")
    delayed = [
        replace(s, delay=2) if (s.source, s.target) == (8, 12) else s for s in net.synapses
    ] + [Synapse(4, 12, 0.3, delay=1)]
    net = Net(neurons=net.neurons, synapses=tuple(delayed), name="delayed")
    trace = run_trial(net, "rail:hind", "flat", 60, seed=1, warmup=5, record=True).trace
    k = net.index_of(12)
    drive = other_inputs(net, 12, trace.neurons)
    previous = np.concatenate([[0.0], trace.neurons[:-1, k]])
    rebuilt = np.tanh(net.neuron(12).bias + 1.2 * previous + drive)
    np.testing.assert_allclose(rebuilt, trace.neurons[:, k], atol=1e-12)


# ---- sensor dependence -------------------------------------------------------------------
def test_stick_insect_depends_on_its_foot_sensor_and_not_on_unconnected_ones(stick_insect):
    effects = {s.sensor: s for s in stick_insect.sensors}
    assert set(effects) == {"TC-angle", "CTr-angle", "FTi-angle", "foot"}
    assert effects["foot"].depends and effects["foot"].frequency_change < 0
    for unconnected in ("CTr-angle", "FTi-angle"):  # read by copy neurons that drive nothing
        assert effects[unconnected].distance_change == 0 and not effects[unconnected].depends
    assert stick_insect.dependencies == ("foot",)


def test_many_sensors_are_lesioned_by_kind_over_the_legs():
    net = resolve_net("configs/nets/shuffling/hexapod_coevolved.yaml")
    labels = [f"{leg}.{kind}" for leg in ("R1", "R2", "R3", "L1", "L2", "L3")
              for kind in ("TC-angle", "CTr-angle", "FTi-angle", "foot")]  # fmt: skip
    groups = sensor_groups(net, labels)
    assert list(groups) == ["TC-angle", "CTr-angle", "FTi-angle", "foot"]
    assert all(len(members) == 6 for members in groups.values())
    assert sorted(i for members in groups.values() for i in members) == sorted(
        n.id for n in net.inputs
    )
    amos = resolve_net("seed:amos-mnn", ["world=hexapod:amos"])
    amos_labels = [*(f"{j}{s}{k}-angle" for j in "TCF" for s in "RL" for k in "123"), "BJ-angle"]
    amos_labels += [f"{s}{k}.foot" for s in "RL" for k in "123"]
    assert list(sensor_groups(amos, amos_labels)) == [
        "T-angle",
        "C-angle",
        "F-angle",
        "BJ-angle",
        "foot",
    ]


def test_open_loop_oscillator_depends_on_no_sensor(oscillator):
    assert oscillator.dependencies == ()
    assert all(s.distance_interval == (0.0, 0.0) for s in oscillator.sensors)


# ---- many nets ---------------------------------------------------------------------------
def test_summary_counts_a_mixed_set(stick_insect, oscillator, pair):
    summary = summarise([stick_insect, oscillator, pair])
    assert summary.nets == 3
    assert dict(summary.open_loop) == {"all": 1, "some": 0, "none": 2}
    assert summary.with_element == 3  # the oscillator's self-exciting pair counts too
    assert summary.using_element == 2 and summary.with_element_in_trial == 2
    assert summary.closed_loop == 2 and summary.stepping == 2
    assert summary.sensor_dependent == 1
    assert summary.hidden == (2.0, 0, 8) and summary.synapses == (6.0, 6, 13)
    text = format_summary(summary)
    assert "1 oscillate under every held condition" in text
    assert "1 without a world" in text


def test_report_names_every_part(stick_insect):
    text = format_report(stick_insect)
    for part in ("open loop", "closed loop", "swing-state", "crosses both", "foot"):
        assert part in text


def test_world_comes_from_meta_or_a_run_config(tmp_path):
    assert world_of(resolve_net("configs/nets/fore.yaml")) == "rail:fore"
    assert world_of(resolve_net("seed:amos-mnn", ["world=hexapod:amos"])) == "hexapod:amos"
    assert world_of(resolve_net("seed:stick-insect")) is None
    (tmp_path / "config.yaml").write_text("world: rail:middle\n")
    assert world_of(resolve_net("seed:stick-insect"), tmp_path / "best.yaml") == "rail:middle"


# ---- the command -------------------------------------------------------------------------
def test_cli_json_of_one_net_without_a_world(capsys):
    assert main(["analyse", "mechanism", "seed:hysteresis-pair", "--json"]) == 0
    found = json.loads(capsys.readouterr().out)
    assert found["world"] is None and found["open_loop_class"] == "none"
    assert [h["neuron"] for h in found["hysteresis"]] == ["O1", "O2"]


def test_cli_several_nets_print_a_line_each_and_the_summary(capsys):
    assert main(["analyse", "mechanism", "seed:hysteresis-pair", "seed:oscillator"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].startswith("seed:hysteresis-pair: hysteresis-pair")
    assert lines[1].startswith("seed:oscillator: oscillator") and "(all)" in lines[1]
    assert "nets: 2" in lines[2:]


@pytest.mark.parametrize(
    ("argv", "fragment"),
    [
        (["missing.yaml"], "missing.yaml: net file not found"),
        (["seed:stick-insect", "--world", "rail:knee"], "unknown world 'rail:knee'"),
        (["seed:hysteresis-pair", "--world", "rail:hind"], "has 2 inputs and 2 outputs"),
    ],
)
def test_cli_bad_input_is_one_line_and_exit_2(cli, argv, fragment):
    result = cli("analyse", "mechanism", *argv)
    assert result.returncode == 2
    lines = [line for line in result.stderr.splitlines() if not line.startswith("pybullet build")]
    assert len(lines) == 1 and lines[0].startswith("ens3: error:") and fragment in lines[0]


def triangle_trace(switch_forward: float, switch_back: float, travel: float = 0.05):
    """A TC angle sweeping between two turning angles at ``travel`` per step, its command
    +1 on the way forward and -1 on the way back (a relay with those switch points)."""
    angles, commands, angle, command = [], [], switch_forward, 1.0
    for _ in range(400):
        angles.append(angle)
        commands.append(command)
        angle += travel * command
        if command > 0 and angle >= switch_back:
            command = -1.0
        elif command < 0 and angle <= switch_forward:
            command = 1.0
    return SimpleNamespace(
        time=np.arange(400) * 0.1,
        motors=np.array(commands)[:, None],
        sensors=np.array(angles)[:, None],
        motor_labels=("TC-motor",),
        sensor_labels=("TC-angle",),
    )


def test_body_loop_measures_the_gap_between_the_turning_angles_in_steps_of_travel():
    wide = body_loop(triangle_trace(-0.5, 0.5), "TC-motor", warmup=20)
    assert wide.switch_up == pytest.approx(-0.5, abs=0.06)
    assert wide.switch_down == pytest.approx(0.5, abs=0.06)
    assert wide.travel == pytest.approx(0.05)
    assert wide.width_steps == pytest.approx(22, abs=1) and wide.is_loop  # 1.0 + 2 overshoots
    narrow = body_loop(triangle_trace(-0.05, 0.0), "TC-motor", warmup=20)
    assert narrow.width_steps <= BODY_LOOP_STEPS and not narrow.is_loop


def test_body_loop_needs_turns_and_a_tc_motor_with_its_angle():
    flat = triangle_trace(-0.5, 0.5)
    flat.motors[:] = 1.0
    assert body_loop(flat, "TC-motor", warmup=20).width_steps is None
    assert body_loop(flat, "CTr-motor", warmup=20) is None


def test_a_reflex_on_its_own_angle_alone_turns_by_delay_and_a_stepping_leg_through_its_body():
    """The rail leg whose TC command is a steep function of its TC angle only oscillates
    by the loop's delay; the shipped fore leg turns where its other sensors say."""
    empty = resolve_net("seed:empty")
    tc_angle, tc_motor = empty.index_of("TC-angle") + 1, empty.index_of("TC-motor") + 1
    relay = replace(empty, synapses=(Synapse(tc_angle, tc_motor, -20.0, 0),))
    delay = analyse_mechanism(relay, "rail:hind", steps=200, repeats=1, snapshots=0)
    assert delay.body_loop is not None and delay.body_loop.width_steps is not None
    assert not delay.body_loop.is_loop
    fore = analyse_mechanism(
        resolve_net("configs/nets/fore.yaml"), "rail:fore", steps=200, repeats=1, snapshots=0
    )
    assert fore.body_loop.is_loop and fore.holds_hysteresis and not fore.elements
