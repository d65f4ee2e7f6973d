"""Run configs: the option table, YAML validation, schedules, bad input on the CLI."""

import importlib.util
import re
from pathlib import Path

import pytest

from evo.cli import main
from evo.config import RunConfig
from evo.configfile import load_config, parse_config_text
from evo.options import iter_options, reference_table
from evo.schedule import Schedule
from evo.setup import prepare
from nets.errors import InputError

ROOT = Path(__file__).resolve().parents[1]


def write(tmp_path, text, name="run.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_every_option_has_a_docstring_and_default():
    for option in iter_options():
        assert option.doc, option.key
    assert len({o.key for o in iter_options()}) == len(iter_options())


def test_readme_config_reference_matches_the_option_table():
    table = reference_table()
    docs = [ROOT / "README.md", ROOT / "evo" / "README_SECTION.md"]
    checked = 0
    for doc in docs:
        text = doc.read_text() if doc.exists() else ""
        match = re.search(
            r"<!-- config-reference:start -->\n(.*?)<!-- config-reference:end -->", text, re.S
        )
        if match:
            assert match.group(1) == table, (
                f"{doc.name} is out of date: ens3 evolve --describe-config"
            )
            checked += 1
    assert checked >= 1


def test_empty_file_gives_all_defaults(tmp_path):
    assert load_config(write(tmp_path, "")) == RunConfig()


def test_schedule_in_mapping_and_list_form_resolves_per_generation():
    config = parse_config_text(
        "variation: {weight: {sigma: {0: 1.0, 50: 0.2}}}\npopulation: {size: [[0, 10], [5, 30]]}"
    )
    assert isinstance(config.variation.weight.sigma, Schedule)
    assert config.at(49).variation.weight.sigma == 1.0
    assert config.at(50).variation.weight.sigma == 0.2
    assert config.at(4).population.size == 10 and config.at(6).population.size == 30


def test_fitness_weights_may_be_schedules():
    config = parse_config_text("fitness: {forward_distance: {0: 0.5, 10: 2}}")
    assert config.at(12).fitness == {"forward_distance": 2.0}


@pytest.mark.parametrize(
    ("text", "key", "expected"),
    [
        ("populaton: {size: 3}", "populaton", "did you mean 'population'"),
        ("population: {size: 2.5}", "population.size", "expected an integer"),
        ("population: {size: zero}", "population.size", "expected an integer"),
        (
            "variation: {weight: {probability: 1.5}}",
            "variation.weight.probability",
            "between 0 and 1",
        ),
        ("mode: structur", "mode", "did you mean 'structure'"),
        (
            "restrictions: {no_sensor_feedback: 1}",
            "restrictions.no_sensor_feedback",
            "true or false",
        ),
        ("seed: {0: 1}", "seed", "expected an integer"),
        ("population: {min_size: 50, max_size: 10}", "population.min_size", "exceeds"),
        ("seeds: [{net: seed:empty, frozn: true}]", "seeds", "did you mean 'frozen'"),
        ("seeds: [{net: seed:empty, frozen: 1}]", "seeds", "true or false"),
        ("world_options: {rail_clearence: -0.04}", "world_options", "rail_clearance"),
        ("world_options: [ground]", "world_options", "expected a mapping"),
        ("world_options: {ground: mud}", "world_options", "unknown ground 'mud'"),
        ("world_options: {solver_iterations: 2.5}", "world_options", "an integer"),
    ],
)
def test_bad_values_name_file_line_key_and_expectation(tmp_path, text, key, expected):
    path = write(tmp_path, "world: none\n" + text + "\n")
    with pytest.raises(InputError) as info:
        load_config(path)
    message = str(info.value)
    assert message.startswith(str(path))
    assert f"{key}:" in message and expected in message


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("world: rail:hand", "unknown world 'rail:hand' (did you mean 'rail:hind'?)"),
        ("world: none\nscenarios: [flatt]", "scenarios[0]: unknown scenario 'flatt'"),
        ("world: rail:hind\nscenarios: [flatt]", "did you mean 'flat'"),
        ("world: none\nseeds: [seed:emtpy]", "seeds[0]: unknown seed 'emtpy'"),
        ("world: none\nseeds: [missing.yaml]", "seeds[0]: net file"),
        ("world: none\nfitness: {distance: 1}", "fitness.distance: unknown fitness term"),
        ("world: none\nseeds: [{net: 'seed:oscillator', params: {cross: x}}]", "seeds[0]"),
    ],
)
def test_semantic_problems_are_input_errors(tmp_path, text, expected):
    with pytest.raises(InputError, match=re.escape(expected)):
        prepare(write(tmp_path, text + "\n"))


def test_seed_net_must_fit_the_world(tmp_path):
    with pytest.raises(InputError, match="needs 24 and 18"):
        prepare(
            write(tmp_path, "world: hexapod\nseeds: [{net: 'seed:empty', params: {world: rail}}]\n")
        )


def test_seed_with_world_parameter_takes_the_run_world(tmp_path):
    prepared = prepare(write(tmp_path, "world: rail:fore\n"))
    assert prepared.seeds[0].meta["params"]["world"] == "rail:fore"


def test_net_file_paths_are_relative_to_the_config(tmp_path):
    from nets import save_net, seed_net

    save_net(seed_net("oscillator"), tmp_path / "nets" / "osc.yaml")
    prepared = prepare(write(tmp_path, "world: none\nseeds: [nets/osc.yaml, seed:empty]\n"))
    assert [len(n.hidden) for n in prepared.seeds] == [2, 0]


def test_cli_bad_config_exits_2_with_one_line_and_writes_nothing(tmp_path, capsys):
    path = write(tmp_path, "world: none\npopulation: {sise: 3}\n")
    out = tmp_path / "run"
    assert main(["evolve", str(path), "--out", str(out), "--no-progress"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1
    assert "run.yaml:2: population.sise: unknown key (did you mean 'size'?)" in err
    assert not out.exists()


def test_cli_resume_of_a_directory_that_is_not_a_run_exits_2(tmp_path, capsys):
    (tmp_path / "stuff").mkdir()
    assert main(["evolve", "--resume", str(tmp_path / "stuff")]) == 2
    assert "not a run directory" in capsys.readouterr().err


def test_cli_missing_config_file_exits_2(tmp_path, capsys):
    assert main(["evolve", str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "r")]) == 2
    assert "file not found" in capsys.readouterr().err
    assert not (tmp_path / "r").exists()


def test_describe_config_prints_the_reference_table(capsys):
    assert main(["evolve", "--describe-config"]) == 0
    assert capsys.readouterr().out == reference_table()


@pytest.mark.parametrize(
    "name",
    [
        "quickstart",
        "rail_fore",
        "rail_middle",
        "rail_hind",
        pytest.param(
            "rail_cost_restart_tune",
            marks=pytest.mark.skipif(
                importlib.util.find_spec("cma") is None, reason="CMA-ES phase: pycma"
            ),
        ),
    ],
)
def test_shipped_configs_are_valid(name):
    prepared = prepare(ROOT / "configs" / f"{name}.yaml")
    assert prepared.config.world.startswith("rail:")


def test_amos_seed_config_is_valid_and_keeps_the_amos_interface():
    prepared = prepare(ROOT / "configs" / "amos_seed.yaml")
    assert prepared.config.world == "hexapod:amos"
    assert prepared.config.mode == "parameters"
    (seed_net,) = prepared.seeds
    assert (len(seed_net.inputs), len(seed_net.outputs)) == (25, 19)


def test_choice_keys_may_be_schedules_and_each_value_is_checked():
    config = parse_config_text("mode: {0: structure, 30: parameters}\npopulation: {selection: gap}")
    assert config.at(29).mode == "structure" and config.at(30).mode == "parameters"
    with pytest.raises(InputError, match="expected one of structure, parameters, got 'param'"):
        parse_config_text("mode: {0: structure, 30: param}")
    with pytest.raises(InputError, match="schedule"):
        parse_config_text("mode: 3")


def test_a_choice_key_that_takes_no_schedule_says_so():
    text = "world: hexapod\ncoevolution: {coupling_mode: {0: any}}"
    with pytest.raises(InputError) as err:
        parse_config_text(text)
    assert "expected text, got" in err.value.message and "schedule" not in err.value.message
