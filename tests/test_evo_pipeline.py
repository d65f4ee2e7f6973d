"""``ens3 pipeline``: rail legs, the hexapod co-evolved from them, its evaluation; resumable."""

from __future__ import annotations

import csv
import shutil
from pathlib import Path

import pytest
import yaml

from evo.pipeline import load_pipeline, run_pipeline
from nets import InputError, load_net

CONFIGS = Path(__file__).resolve().parents[1] / "configs"
SEEDED = ("best-pruned.yaml", "hexapod-leg.yaml")


def tiny_pipeline(folder: Path) -> Path:
    """The shipped thesis pipeline shrunk to seconds: two generations of a few legs."""
    for leg in ("fore", "middle", "hind"):
        data = yaml.safe_load((CONFIGS / f"rail_{leg}.yaml").read_text())
        data.update(generations=2, steps=20, scenarios=["flat"])
        data["population"]["size"] = 5
        data["prune"] = {"evaluations": 3, "tolerance": 0.03}
        (folder / f"rail_{leg}.yaml").write_text(yaml.safe_dump(data))
    hexapod = yaml.safe_load((CONFIGS / "hexapod_thesis.yaml").read_text())
    hexapod.update(generations=1, steps=20, scenarios=["flat"])
    hexapod["population"].update(size=4, min_size=2)
    (folder / "hexapod_thesis.yaml").write_text(yaml.safe_dump(hexapod))
    pipeline = yaml.safe_load((CONFIGS / "thesis_pipeline.yaml").read_text())
    pipeline["evaluation"] = {"scenarios": ["flat", "rough"], "steps": 30, "seeds": [0]}
    path = folder / "pipeline.yaml"
    path.write_text(yaml.safe_dump(pipeline))
    return path


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    folder = tmp_path_factory.mktemp("pipeline")
    config = tiny_pipeline(folder)
    out = run_pipeline(config, folder / "run", jobs=1, echo=lambda line: None)
    return config, out


def test_the_hexapod_is_co_evolved_from_the_legs_evolved_on_the_rail(finished):
    _, out = finished
    hexapod = yaml.safe_load((out / "hexapod.yaml").read_text())
    for leg in ("fore", "middle", "hind"):
        seeded = hexapod["coevolution"][leg]
        assert seeded == [str((out / "legs" / leg / "hexapod-leg.yaml").resolve())]
        assert load_net(out / "legs" / leg / "best.yaml").meta["world"] == f"rail:{leg}"
        # the shipped leg_motor_range: the rail leg's CTr motor follows its old self, now a
        # hidden drive with every synapse the motor had, through one synapse onto [-0.6, 0]
        rail, edited = (load_net(out / "legs" / leg / name) for name in SEEDED)
        motor, drive = edited.neuron("CTr-motor"), edited.neuron("CTr-motor-drive")
        assert [s.source for s in edited.synapses if s.target == motor.id] == [drive.id]
        assert drive.bias == rail.neuron("CTr-motor").bias
        assert len(edited.synapses) == len(rail.synapses) + 1
    assert load_net(out / "hexapod" / "best.yaml").meta["generation"] == 0


def test_the_evaluation_tests_coupled_and_uncoupled_hexapods_on_every_scenario(finished):
    _, out = finished
    rows = list(csv.DictReader((out / "evaluation.csv").open()))
    assert {(r["net"], r["scenario"]) for r in rows} == {
        (net, scenario) for net in ("coupled", "uncoupled") for scenario in ("flat", "rough")
    }
    for net in ("coupled", "uncoupled"):
        for scenario in ("flat", "rough"):
            assert (out / f"footfall-{net}-{scenario}.png").stat().st_size > 0
    summary = (out / "summary.md").read_text()
    assert "| coupled | flat |" in summary and "## Mechanism of the leg nets" in summary
    assert "nets: 3" in (out / "mechanism.txt").read_text()


def test_an_interrupted_pipeline_resumes_to_the_same_evaluation(finished, tmp_path):
    config, out = finished
    copy = tmp_path / "run"
    shutil.copytree(out, copy)
    shutil.rmtree(copy / "hexapod")  # killed before the hexapod stage began
    (copy / "evaluation.csv").unlink()
    run_pipeline(config, copy, resume=True, jobs=1, echo=lambda line: None)
    assert (copy / "evaluation.csv").read_text() == (out / "evaluation.csv").read_text()


def test_a_pipeline_config_naming_a_missing_run_config_is_refused(tmp_path):
    config = tiny_pipeline(tmp_path)
    (tmp_path / "rail_middle.yaml").unlink()
    with pytest.raises(InputError, match="rail_middle.yaml not found") as err:
        load_pipeline(config)
    assert err.value.key == "legs.middle"
    with pytest.raises(InputError, match="not empty"):
        (tmp_path / "busy").mkdir()
        (tmp_path / "busy" / "x").write_text("")
        run_pipeline(tiny_pipeline(tmp_path), tmp_path / "busy")


@pytest.mark.parametrize(
    ("value", "key"),
    [
        ({"CTr": [-0.6, 0.0]}, "leg_motor_range"),
        ({"CTr-motor": [0.0, -0.6]}, "leg_motor_range.CTr-motor"),
        ({"CTr-motor": [-1.0, 0.0]}, "leg_motor_range.CTr-motor"),
        ({"CTr-motor": "low"}, "leg_motor_range.CTr-motor"),
    ],
)
def test_a_leg_motor_range_that_is_no_motor_or_no_range_inside_tanh_is_refused(
    tmp_path, value, key
):
    config = tiny_pipeline(tmp_path)
    data = yaml.safe_load(config.read_text())
    data["leg_motor_range"] = value
    config.write_text(yaml.safe_dump(data))
    with pytest.raises(InputError) as err:
        load_pipeline(config)
    assert err.value.key == key
    data["leg_motor_range"] = {"CTr-motor": [-0.6, 0.0]}
    config.write_text(yaml.safe_dump(data))
    assert load_pipeline(config).leg_motor_range == {"CTr-motor": (-0.6, 0.0)}
