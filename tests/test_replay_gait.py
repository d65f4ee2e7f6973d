"""``ens3 replay`` reports the gait: JSON object, footfall diagram, trace plot."""

from __future__ import annotations

import json

from matplotlib.image import imread


def test_replay_json_has_a_gait_object_per_leg(cli, tmp_path):
    footfall, plot = tmp_path / "gait.png", tmp_path / "traces.png"
    result = cli(
        "replay",
        "seed:stick-insect",
        "--world",
        "rail:hind",
        "--scenario",
        "flat",
        "--steps",
        "200",
        "--json",
        "--gait",
        str(footfall),
        "--plot",
        str(plot),
    )
    assert result.returncode == 0, result.stderr
    gait = json.loads(result.stdout)["gait"]
    assert set(gait) >= {"step_frequency", "duty_factor", "tripod_index", "wave_index"}
    assert gait["step_frequency"]["leg"] > 0.2  # the stick insect steps
    assert 0.2 < gait["duty_factor"]["leg"] < 0.9
    assert gait["tripod_index"] is None  # one leg has no coordination
    assert imread(footfall).shape[1] == 800
    assert imread(plot).shape[0] > 300


def test_standing_hexapod_takes_no_steps(cli):
    result = cli(
        "replay",
        "seed:empty",
        "--param",
        "world=hexapod",
        "--world",
        "hexapod",
        "--scenario",
        "flat",
        "--steps",
        "120",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    gait = json.loads(result.stdout)["gait"]
    assert len(gait["step_frequency"]) == 6
    assert max(gait["step_frequency"].values()) == 0.0
    assert min(gait["duty_factor"].values()) > 0.95
