"""The world registry (nets.worlds): every world is one entry, and every layer reads it."""

from __future__ import annotations

import pytest

from evo.cli import build_parser
from evo.tasks import TASK_KINDS, task_for, task_terms
from nets import InputError
from nets.interface import LAYOUTS, LEG_INTERFACE
from nets.seeds.basic import empty
from nets.worlds import (
    MORPHOLOGY_DIR,
    WorldSpec,
    interface_for,
    register_world,
    seed_world,
    unregister_world,
    world_names,
    world_spec,
)
from sim.world import BUILDERS, make_world

PYBULLET_WORLDS = world_names(physics=True)
PHYSICS_FREE_WORLDS = tuple(n for n in world_names() if n not in PYBULLET_WORLDS)


def test_registry_holds_the_shipped_worlds_and_a_hexapod_for_every_morphology_file():
    names = world_names()
    assert names[:4] == ("rail:fore", "rail:middle", "rail:hind", "hexapod")
    assert {"none", "none:hexapod"} <= set(PHYSICS_FREE_WORLDS)
    for path in MORPHOLOGY_DIR.glob("*.yaml"):
        assert f"hexapod:{path.stem}" in PYBULLET_WORLDS


@pytest.mark.parametrize("name", PYBULLET_WORLDS)
def test_every_pybullet_world_builds_with_the_registered_interface(name):
    world = make_world(name)
    try:
        sensors, motors = interface_for(name)
        assert (world.sensor_labels, world.motor_labels) == (sensors, motors)
        assert len(world.joint_slots) == world.n_motors == len(motors)
        assert world.name == name
    finally:
        world.close()


@pytest.mark.parametrize("name", PHYSICS_FREE_WORLDS)
def test_every_physics_free_world_runs_a_net_of_its_interface(name):
    net = empty(seed_world(name))
    sensors, motors = interface_for(name)
    assert [n.label for n in net.inputs] == list(sensors)
    assert [n.label for n in net.outputs] == list(motors)
    outcome = task_for(name).run_trial(net, "flat", steps=5, warmup=2, noise=0.0, seed=1)
    assert tuple(outcome.terms) == task_terms(name)[0]


def test_every_world_kind_has_a_trial_and_every_pybullet_kind_a_builder():
    for name in world_names():
        spec = world_spec(name)
        assert spec.kind in TASK_KINDS
        assert (spec.kind in BUILDERS) == spec.physics


def test_the_amos_layout_comes_from_the_morphology_file(tmp_path):
    text = (MORPHOLOGY_DIR / "amos.yaml").read_text()
    assert "\ninterface: amos" in text
    copy = tmp_path / "amos_copy.yaml"
    copy.write_text(text)
    assert world_spec(f"hexapod:{copy}").interface == LAYOUTS["amos"]
    thesis_layout = tmp_path / "amos_as_thesis.yaml"
    thesis_layout.write_text(text.replace("\ninterface: amos", "\ninterface: thesis"))
    assert world_spec(f"hexapod:{thesis_layout}").interface == LAYOUTS["thesis"]
    world = make_world(f"hexapod:{copy}")
    try:
        assert world.motor_labels == LAYOUTS["amos"].motors and world.motor_labels[-1] == "BJ"
    finally:
        world.close()


def test_an_unknown_layout_in_a_morphology_file_names_the_file_and_key(tmp_path):
    bad = tmp_path / "odd.yaml"
    bad.write_text("name: odd\ninterface: amoss\n")
    with pytest.raises(InputError) as info:
        world_spec(f"hexapod:{bad}")
    assert (info.value.file, info.value.line, info.value.key) == (str(bad), 2, "interface")
    assert "did you mean 'amos'" in info.value.message


@pytest.mark.parametrize("name", ["moon", "rail:knee", "rail", "hexapod:nobody", "none:quad"])
def test_an_unknown_world_is_one_error_listing_every_registered_name(name):
    with pytest.raises(InputError) as info:
        world_spec(name)
    message = info.value.message
    assert message.startswith(f"unknown world {name!r}") and "\n" not in message
    assert message.endswith("expected one of " + ", ".join(world_names()))


def test_an_unknown_suffix_is_refused_before_any_world_is_built():
    with pytest.raises(InputError, match=r"unknown world suffix \+vam \(did you mean 'vaam'\?\)"):
        world_spec("hexapod:amos+vam")
    assert world_spec("hexapod:amos+vaam") is world_spec("hexapod:amos")


def test_a_physics_free_world_cannot_be_built_as_a_scene():
    with pytest.raises(InputError, match="world 'none' has no physics; expected one of rail:fore"):
        make_world("none")


def test_seeds_for_physics_free_worlds_take_their_pybullet_twins_interface():
    assert seed_world("none") == "rail" and seed_world("none:hexapod") == "hexapod"
    assert seed_world("hexapod:amos+vaam") == "hexapod:amos+vaam"  # as named: net meta unchanged
    assert interface_for("rail") == (LEG_INTERFACE.sensors, LEG_INTERFACE.motors)
    assert seed_world("rail") == "rail"  # what co-evolution's leg populations are built for


@pytest.fixture
def moon_world():
    spec = register_world(
        WorldSpec(name="none:moon", kind="none", interface=LEG_INTERFACE, physics=False,
                  settings={"legs": 1, "support": 1}, net_world="rail")
    )  # fmt: skip
    yield spec
    unregister_world(spec.name)


def test_a_registered_world_is_known_everywhere(moon_world, capsys):
    assert "none:moon" in world_names() and "none:moon" not in world_names(physics=True)
    with pytest.raises(SystemExit):
        build_parser().parse_args(["evaluate", "--help"])
    assert "none:moon" in " ".join(capsys.readouterr().out.split())
    net = empty(seed_world("none:moon"))
    outcome = task_for("none:moon").run_trial(net, "flat", steps=5, warmup=0, noise=0.0, seed=0)
    assert set(outcome.terms) == set(TASK_KINDS["none"].terms())
    with pytest.raises(InputError, match="already registered"):
        register_world(moon_world)


def test_a_pybullet_only_help_leaves_out_the_physics_free_worlds(capsys):
    with pytest.raises(SystemExit):
        build_parser().parse_args(["replay", "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert "hexapod:amos" in text and "none:hexapod" not in text


def test_ens3_worlds_lists_every_world_and_shows_one_in_full(capsys):
    from evo.cli import main
    from nets.worlds import world_names, world_spec

    assert main(["worlds"]) == 0
    listed = [line.split()[0] for line in capsys.readouterr().out.splitlines()]
    assert listed == list(world_names())
    assert main(["worlds", "hexapod:amos"]) == 0
    shown = capsys.readouterr().out
    spec = world_spec("hexapod:amos")
    assert f"motors ({len(spec.interface.motors)})" in shown
    assert all(label in shown for label in spec.interface.sensors)
    assert "alternation" in shown and "scenarios: " in shown


def test_ens3_worlds_of_an_unknown_name_is_one_line_and_exit_2(capsys):
    from evo.cli import main

    assert main(["worlds", "rail:knee"]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "rail:hind" in err[0]
