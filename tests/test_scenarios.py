"""Scenario files: the shipped library, random parameters, and clear errors."""

from __future__ import annotations

import numpy as np
import pytest

from nets import InputError
from nets.yamlio import parse_yaml
from scenarios import FEATURE_PARAMS, list_scenarios, load_scenario, parse_scenario

FIG14 = ("flat", "small-obstacles", "high-obstacle", "step-up", "step-down", "gap", "rough")


def test_library_has_the_seven_thesis_scenarios():
    assert set(FIG14) <= set(list_scenarios())


@pytest.mark.parametrize("name", list_scenarios())
def test_every_shipped_scenario_loads_and_resolves(name):
    scenario = load_scenario(name)
    resolved = scenario.resolve(np.random.default_rng(0))
    assert resolved.name == name
    for feature in resolved.features:
        assert set(FEATURE_PARAMS[feature.kind]) <= set(feature.params)


def test_resolving_draws_distributions_from_the_rng():
    scenario = load_scenario("random-gap")
    a = scenario.resolve(np.random.default_rng(1))
    b = scenario.resolve(np.random.default_rng(1))
    draws = {scenario.resolve(np.random.default_rng(s)).features[0]["x"] for s in range(5)}
    assert a == b
    assert len(draws) == 5
    assert scenario.is_random and not load_scenario("gap").is_random


def test_choices_follow_their_probabilities():
    scenario = parse_scenario(
        parse_yaml("features:\n  - type: gap\n    width: {choices: [0.02, 0.04], p: [0.9, 0.1]}\n")
    )
    rng = np.random.default_rng(0)
    widths = [scenario.resolve(rng).features[0]["width"] for _ in range(400)]
    assert 0.8 < widths.count(0.02) / 400 < 0.97


def test_unknown_feature_parameter_names_line_and_suggests():
    text = "name: x\nfeatures:\n  - type: gap\n    widht: 0.03\n"
    with pytest.raises(InputError) as err:
        parse_scenario(parse_yaml(text, "x.yaml"), "x.yaml")
    assert err.value.line == 4 and "did you mean 'width'" in str(err.value)


def test_unknown_feature_type_is_an_input_error():
    with pytest.raises(InputError, match="unknown feature type 'hole'"):
        parse_scenario(parse_yaml("features:\n  - type: hole\n"))


def test_bad_probabilities_are_an_input_error():
    text = "features:\n  - type: gap\n    x: {choices: [0.1, 0.2], p: [0.5, 0.6]}\n"
    with pytest.raises(InputError, match="sum to 1"):
        parse_scenario(parse_yaml(text))


def test_unknown_scenario_name_suggests_a_close_one():
    with pytest.raises(InputError, match="did you mean 'gap'"):
        load_scenario("gapp")


def test_scenarios_cli_lists_and_shows(capsys):
    from evo.cli import main

    assert main(["scenarios"]) == 0
    listing = capsys.readouterr().out.splitlines()
    assert len(listing) == len(list_scenarios())
    assert main(["scenarios", "show", "random-gap", "--seed", "2"]) == 0
    shown = capsys.readouterr().out
    assert "width" in shown and "normal(mean 0.04, sd 0.01)" in shown
    assert main(["scenarios", "show", "nowhere"]) == 2
