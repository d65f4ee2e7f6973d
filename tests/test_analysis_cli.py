"""The analysis commands as a user runs them: output shapes, files, one-line errors."""

from __future__ import annotations

import argparse
import json

import numpy as np
import pytest

from analysis.hysteresis import single_neuron_switches
from evo.cli import build_parser
from nets.errors import InputError

PAIR = "seed:hysteresis-pair"


def error_lines(result) -> list[str]:
    """stderr without pybullet's import banner (printed by the simulator package)."""
    return [line for line in result.stderr.splitlines() if not line.startswith("pybullet build")]


def assert_one_line_error(result, fragment: str) -> None:
    assert result.returncode == 2
    lines = error_lines(result)
    assert len(lines) == 1 and lines[0].startswith("ens3: error:"), result.stderr
    assert fragment in lines[0]
    assert "Traceback" not in result.stderr


def test_hysteresis_json_has_exactly_the_documented_keys(cli):
    result = cli(
        "analyse",
        "hysteresis",
        PAIR,
        "--input",
        "I1",
        "--output",
        "O1",
        "--set",
        "I2=4",
        "--lo",
        "-6",
        "--hi",
        "6",
        "--points",
        "121",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)
    assert list(data) == ["inputs", "up", "down", "switch_up", "switch_down", "width"]
    assert len(data["inputs"]) == len(data["up"]) == len(data["down"]) == 121
    star = single_neuron_switches(2.4)[0]
    assert data["switch_up"] == pytest.approx(star + 3.5, abs=0.1)
    assert data["width"] == pytest.approx(2 * star, abs=0.2)


def test_hysteresis_json_has_nulls_where_nothing_switches(cli):
    result = cli(
        "analyse",
        "hysteresis",
        PAIR,
        "--param",
        "b=0.3",
        "--param",
        "c=-0.3",
        "--input",
        "I1",
        "--output",
        "O1",
        "--points",
        "41",
        "--json",
    )
    data = json.loads(result.stdout)
    assert data["switch_up"] is None and data["switch_down"] is None and data["width"] is None


def test_hysteresis_text_and_plot(cli, tmp_path):
    plot = tmp_path / "loop.png"
    result = cli(
        "analyse",
        "hysteresis",
        PAIR,
        "--input",
        "I1",
        "--output",
        "O2",
        "--lo",
        "-6",
        "--hi",
        "6",
        "--points",
        "61",
        "--plot",
        str(plot),
    )
    assert result.returncode == 0, result.stderr
    assert "switch up:" in result.stdout and "width:" in result.stdout
    assert plot.stat().st_size > 2000


@pytest.mark.parametrize(
    "extra, fragment",
    [
        (["--input", "I9", "--output", "O1"], "no neuron labelled 'I9'"),
        (["--input", "I1", "--output", "O1", "--lo", "1", "--hi", "0"], "lo < hi"),
        (["--input", "I1", "--output", "O1", "--set", "I2"], "ID_OR_LABEL=VALUE"),
    ],
)
def test_hysteresis_user_errors_are_one_line_and_exit_2(cli, extra, fragment):
    assert_one_line_error(cli("analyse", "hysteresis", PAIR, *extra), fragment)


def test_dynamics_reports_the_oscillator_period(cli):
    result = cli("analyse", "dynamics", "seed:oscillator", "--json")
    data = json.loads(result.stdout)
    assert data["mean_period"] == pytest.approx(48, abs=1.5)
    assert set(data) >= {"kind", "period", "transient", "low", "high", "state"}
    text = cli("analyse", "dynamics", PAIR, "--input", "I1=0.5")
    assert "attractor:   fixed point" in text.stdout


def test_dynamics_rejects_a_hidden_neuron_as_input(cli):
    assert_one_line_error(
        cli("analyse", "dynamics", "seed:oscillator", "--input", "osc-8=1"), "not an input neuron"
    )


def test_scan_json_and_bad_spec(cli):
    result = cli(
        "analyse",
        "scan",
        "seed:oscillator",
        "--vary",
        "param:cross",
        "--from",
        "0.4",
        "--to",
        "0.8",
        "--points",
        "3",
        "--neuron",
        "osc-8",
        "--steps",
        "600",
        "--json",
    )
    data = json.loads(result.stdout)
    assert data["values"] == pytest.approx([0.4, 0.6, 0.8])
    assert data["period"][0] > data["period"][2]
    bad = cli(
        "analyse",
        "scan",
        "seed:oscillator",
        "--vary",
        "colour:8",
        "--from",
        "0",
        "--to",
        "1",
        "--neuron",
        "osc-8",
    )
    assert_one_line_error(bad, "--vary expects")


def test_plot_writes_fitness_curves_of_run_directories(cli, tmp_path):
    for name in ("a", "b"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "log.csv").write_text(
            "generation,best_fitness,mean_fitness,median_fitness\n0,1,0.5,0.4\n1,2,1,0.9\n"
        )
    out = tmp_path / "fitness.png"
    result = cli("plot", str(tmp_path / "a"), str(tmp_path / "b"), "--out", str(out))
    assert result.returncode == 0, result.stderr
    assert out.stat().st_size > 2000
    assert_one_line_error(
        cli("plot", str(tmp_path / "missing"), "--out", str(out)), "no fitness log"
    )


def net_parser() -> argparse.ArgumentParser:
    """The ``ens3`` parser (``net draw`` among its commands)."""
    return build_parser()


def test_net_draw_writes_png_and_gif(tmp_path):
    out, gif = tmp_path / "net.png", tmp_path / "net.gif"
    args = net_parser().parse_args(
        ["net", "draw", "seed:oscillator", "--out", str(out), "--gif", str(gif), "--steps", "6"]
    )
    assert args.func(args) == 0
    assert out.stat().st_size > 2000 and gif.read_bytes()[:3] == b"GIF"


def test_net_draw_gif_from_a_recorded_trace(tmp_path):
    trace = tmp_path / "trace.npy"
    np.save(trace, np.zeros((4, 4)))
    gif = tmp_path / "pair.gif"
    args = net_parser().parse_args(
        [
            "net",
            "draw",
            PAIR,
            "--out",
            str(tmp_path / "p.png"),
            "--gif",
            str(gif),
            "--trace",
            str(trace),
        ]
    )
    assert args.func(args) == 0 and gif.exists()
    np.save(trace, np.zeros((4, 3)))
    with pytest.raises(InputError, match="steps x 4 neurons"):
        args.func(args)


def test_net_draw_to_an_unknown_image_format_is_one_line_naming_it(cli, tmp_path):
    out = tmp_path / "net.txt"
    result = cli("net", "draw", "seed:oscillator", "--out", str(out))
    assert result.returncode == 2
    assert f"{out}: cannot write a figure as .txt" in result.stderr
    assert "png" in result.stderr and "Traceback" not in result.stderr
    assert not out.exists()


def test_an_animation_must_be_named_gif_and_is_refused_before_any_work(cli, tmp_path):
    out = tmp_path / "net.png"
    result = cli("net", "draw", "seed:oscillator", "--out", str(out), "--gif", "net.mp4")
    assert result.returncode == 2 and "net.mp4: an animation is written as GIF" in result.stderr
    assert not out.exists()
    replay = cli(
        "replay", "seed:stick-insect", "--world", "rail:hind", "--gif", str(tmp_path / "a.png")
    )
    assert replay.returncode == 2 and "expected a .gif file name" in replay.stderr
    typo = cli("replay", "seed:stick-insect", "--world", "rail:hind", "--gait", "gait.pgn")
    assert typo.returncode == 2 and "gait.pgn: cannot write a figure as .pgn" in typo.stderr


def test_net_draw_animates_the_trace_csv_that_replay_writes(tmp_path):
    from PIL import Image

    from evo.cli import main

    trace, gif = tmp_path / "trace.csv", tmp_path / "activity.gif"
    argv = ["replay", "seed:stick-insect", "--world", "rail:hind", "--steps", "10"]
    assert main([*argv, "--trace", str(trace)]) == 0
    draw = ["net", "draw", "seed:stick-insect", "--out", str(tmp_path / "n.png")]
    assert main([*draw, "--gif", str(gif), "--trace", str(trace)]) == 0
    assert Image.open(gif).n_frames == 30  # every step of the trace, warm-up included
    assert (
        main(
            [
                "net",
                "draw",
                "seed:oscillator",
                "--out",
                str(tmp_path / "o.png"),
                "--gif",
                str(gif),
                "--trace",
                str(trace),
            ]
        )
        == 2
    )  # another net's trace
