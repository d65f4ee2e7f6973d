"""``ens3 replay``: one trial from the command line."""

from __future__ import annotations

import json

from evo.cli import main


def test_replay_json_has_the_promised_keys(capsys, tmp_path):
    trace, gif = tmp_path / "t.csv", tmp_path / "t.gif"
    code = main(
        [
            "replay",
            "seed:stick-insect",
            "--world",
            "rail:hind",
            "--steps",
            "40",
            "--json",
            "--trace",
            str(trace),
            "--gif",
            str(gif),
        ]
    )
    assert code == 0
    result = json.loads(capsys.readouterr().out)
    for key in ("forward_distance", "fitness_terms", "foot_contact_fraction", "failed"):
        assert key in result
    assert result["foot_contact_fraction"].keys() == {"leg"}
    # --steps counts after the 20 warm-up steps, as everywhere; the trace holds both
    assert len(trace.read_text().splitlines()) == 1 + 20 + 40
    assert result["steps"] == 60 and result["warmup"] == 20
    assert gif.read_bytes()[:3] == b"GIF"


def test_replay_prints_terms_for_the_hexapod(capsys):
    assert (
        main(
            [
                "replay",
                "seed:empty",
                "--param",
                "world=hexapod",
                "--world",
                "hexapod",
                "--steps",
                "25",
                "--scenario",
                "step-up",
            ]
        )
        == 0
    )
    out = capsys.readouterr().out
    assert "forward_distance" in out and "R1" in out


def test_replay_user_mistakes_exit_2(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["replay", "seed:stick-insect", "--world", "rail:hnd"]) == 2
    assert main(["replay", "seed:stick-insect", "--world", "hexapod", "--steps", "30"]) == 2
    assert main(["replay", "seed:stick-insect", "--world", "rail:hind", "--gui"]) == 2
    err = capsys.readouterr().err
    assert "did you mean 'hind'" in err and "no display" not in err.lower() or "display" in err
