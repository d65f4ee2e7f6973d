"""Lesion and stimulation experiments in simulated trials (the rail world, short trials)."""

from __future__ import annotations

import json

import numpy as np
import pytest

from analysis.experiments import (
    Clamp,
    Lesion,
    Trial,
    compare,
    every_synapse,
    lesion_study,
    parse_clamp,
    parse_lesion,
    run_manipulated,
)
from nets import InputError, seed_net

TRIAL = Trial(world="rail:hind", scenario="flat", steps=200, seed=3)


@pytest.fixture(scope="module")
def leg():
    return seed_net("stick-insect")


def test_lesion_of_the_foot_sensor_changes_a_walking_legs_fitness(leg):
    result = compare(leg, TRIAL, lesions=[Lesion(source="foot")], record=False)
    assert result.intact.forward_distance > 0.1  # the intact leg walks
    assert abs(result.manipulated.forward_distance) < 0.05  # without the foot sensor: stuck
    assert result.term_changes["forward_distance"] < -0.1


def test_same_seed_gives_the_same_trial(leg):
    a, b = run_manipulated(leg, TRIAL), run_manipulated(leg, TRIAL)
    assert a.fitness_terms == b.fitness_terms


def test_clamp_holds_the_neuron_only_inside_its_window(leg):
    clamp = Clamp(neuron="swing-state", value=0.25, start=50, end=80)
    result = run_manipulated(leg, TRIAL, clamps=[clamp], record=True)
    k = leg.index_of("swing-state")
    held = result.trace.neurons[:, k]
    assert np.all(held[50:80] == 0.25)
    assert not np.all(held[:50] == 0.25) and not np.all(held[80:] == 0.25)


def test_clamp_follows_a_time_course():
    clamp = Clamp(neuron=4, value=[0.1, 0.2, 0.3], start=10)
    assert [clamp.value_at(t) for t in (9, 10, 12, 13)] == [None, 0.1, 0.3, None]


def test_lesion_study_ranks_lesions_by_effect_size(leg):
    lesions = every_synapse(leg)[:4]
    rows = lesion_study(leg, TRIAL, lesions)
    sizes = [abs(row.effect) for row in rows]
    assert sizes == sorted(sizes, reverse=True)
    assert {row.lesion for row in rows} == set(lesions)


def test_lesion_of_a_missing_synapse_is_an_input_error(leg):
    with pytest.raises(InputError, match="no synapse"):
        run_manipulated(leg, TRIAL, lesions=[Lesion(source=1, target=7)])


@pytest.mark.parametrize(
    "text, expected",
    [
        ("foot", Lesion(source="foot")),
        ("4->11", Lesion(source=4, target=11)),
        ("12->12@1", Lesion(source=12, target=12, delay=1)),
    ],
)
def test_parse_lesion(text, expected):
    assert parse_lesion(text) == expected


def test_parse_clamp_with_and_without_window():
    assert parse_clamp("foot=1") == Clamp(neuron="foot", value=1.0)
    assert parse_clamp("12=-0.5@10:20") == Clamp(neuron=12, value=-0.5, start=10, end=20)
    assert parse_clamp("12=0.5@10:") == Clamp(neuron=12, value=0.5, start=10, end=None)
    with pytest.raises(InputError, match="NEURON=VALUE"):
        parse_clamp("foot")
    with pytest.raises(InputError, match="start < end"):
        parse_clamp("foot=1@20:10")


def test_cli_stimulate_json_and_lesion_table(cli, tmp_path):
    result = cli(
        "analyse",
        "stimulate",
        "seed:stick-insect",
        "--clamp",
        "foot=1@50:",
        "--steps",
        "150",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    distance = data["terms"]["forward_distance"]
    assert data["repeats"] == 1 and distance["intact_mean"] != distance["manipulated_mean"]
    table = tmp_path / "lesions.csv"
    result = cli(
        "analyse",
        "lesion",
        "seed:stick-insect",
        "--remove",
        "foot",
        "--remove",
        "4->11",
        "--steps",
        "150",
        "--out",
        str(table),
    )
    assert result.returncode == 0, result.stderr
    lines = table.read_text().splitlines()
    assert lines[0].startswith("lesion,term,intact,lesioned,effect,failed")
    assert len(lines) == 3


def test_repeated_stimulation_pairs_the_trials_and_gives_an_interval():
    from analysis.experiments import Clamp, Trial, compare_repeated

    net = seed_net("stick-insect")
    trial = Trial(world="rail:hind", steps=160, seed=3)
    dead_foot = compare_repeated(net, trial, 4, clamps=[Clamp(neuron="foot", value=0.0, start=60)])
    distance = dead_foot.difference("forward_distance")
    assert distance.n == 4 and distance.low <= distance.mean <= distance.high
    assert distance.clear and distance.mean < 0  # the leg stops once its foot sensor dies
    intact = [t["forward_distance"] for t in dead_foot.intact]
    assert len(set(intact)) == 4  # four seeds, four noisy trials
    blink = compare_repeated(
        net, trial, 4, clamps=[Clamp(neuron="foot", value=1.0, start=60, end=61)]
    )
    assert blink.intact == dead_foot.intact  # the same intact trials: common random numbers
    assert abs(blink.difference("forward_distance").mean) < abs(distance.mean) / 5


def test_the_stimulation_plot_shows_the_intact_run_and_the_clamp_window():
    from analysis.drawing import plot_traces
    from analysis.experiments import Clamp, Trial, compare

    result = compare(
        seed_net("stick-insect"),
        Trial(world="rail:hind", steps=80),
        clamps=[Clamp(neuron="foot", value=0.0, start=30, end=50)],
    )
    dt = result.intact.net_dt
    figure = plot_traces(
        result.manipulated.trace, reference=result.intact.trace, windows=[(30 * dt, 50 * dt)]
    )
    for ax in figure.axes:
        assert len(ax.lines) == 2  # the manipulated signal over the intact one
        assert len(ax.patches) == 1  # the shaded clamp window
        start, end = ax.patches[0].get_x(), ax.patches[0].get_x() + ax.patches[0].get_width()
        assert (start, end) == pytest.approx((30 * dt, 50 * dt))
