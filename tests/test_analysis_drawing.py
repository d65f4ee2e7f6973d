"""Net drawings, activity GIFs, trace plots and fitness curves: files of the right size."""

from __future__ import annotations

import struct
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from PIL import Image

from analysis.drawing import (
    animate_activity,
    draw_net,
    layout,
    plot_fitness,
    plot_traces,
    read_fitness_log,
)
from analysis.dynamics import run_constant, scan
from analysis.figures import grid_figure, scan_figure, sweep_figure
from analysis.hysteresis import SweepConfig, hysteresis_grid, single_neuron, sweep
from analysis.parameters import Axis, held, seed_parameter
from nets import SEEDS, InputError, seed_net


def png_size(path: Path) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    return struct.unpack(">II", data[16:24])


def assert_png(path: Path, size: tuple[int, int]) -> None:
    assert path.stat().st_size > 2000  # more than an empty canvas
    assert png_size(path) == size


def test_layout_puts_inputs_below_hidden_below_outputs():
    net = seed_net("stick-insect")
    y = {nid: pos[1] for nid, pos in layout(net).items()}
    top_input = max(y[n.id] for n in net.inputs)
    assert all(y[n.id] > top_input for n in net.hidden)
    assert all(y[n.id] > max(y[h.id] for h in net.hidden) for n in net.outputs)


@pytest.mark.parametrize("name", sorted(SEEDS))
def test_every_seed_draws_as_a_png_of_the_requested_size(tmp_path, name):
    path = tmp_path / f"{name}.png"
    draw_net(seed_net(name), path=path, size=(6, 4), dpi=100)
    assert_png(path, (600, 400))


def test_drawing_shows_self_loops_and_both_signs():
    figure = draw_net(seed_net("hysteresis-pair"))
    ax = figure.axes[0]
    colours = {
        tuple(p.get_edgecolor()[:3])
        for p in ax.patches
        if p.__class__.__name__ == "FancyArrowPatch"
    }
    assert len(colours) == 2  # excitatory and inhibitory
    arrows = [p for p in ax.patches if p.__class__.__name__ == "FancyArrowPatch"]
    assert len(arrows) == len(seed_net("hysteresis-pair").synapses)  # self-loops included


def test_activity_must_give_one_value_per_neuron():
    with pytest.raises(InputError, match="one value per neuron"):
        draw_net(seed_net("hysteresis-pair"), activity=[0.0, 1.0])


def test_activity_gif_has_one_frame_per_stride(tmp_path):
    net = seed_net("oscillator")
    trace = run_constant(net, steps=20)
    path = animate_activity(net, trace, tmp_path / "osc.gif", stride=2, size=(4, 3), dpi=50)
    with Image.open(path) as gif:
        assert gif.format == "GIF"
        assert gif.size == (200, 150)
        assert gif.n_frames == 10


def test_activity_gif_rejects_a_trace_of_the_wrong_width(tmp_path):
    with pytest.raises(InputError, match="steps x 9 neurons"):
        animate_activity(seed_net("oscillator"), np.zeros((5, 3)), tmp_path / "x.gif")


def test_trace_plot_from_array_mapping_and_trial_trace(tmp_path):
    net = seed_net("oscillator")
    trace = run_constant(net, steps=50)
    names = [n.label for n in net.neurons]
    plot_traces(trace, names=names, path=tmp_path / "a.png", width=8, dpi=100)
    assert png_size(tmp_path / "a.png")[0] == 800
    plot_traces({"osc-8": trace[:, 7]}, path=tmp_path / "b.png")
    assert_png(tmp_path / "b.png", (800, 250))
    trial = SimpleNamespace(
        time=np.arange(1, 51) * 0.01,
        sensors=trace[:, :4],
        motors=trace[:, 4:7],
        neurons=trace,
        sensor_labels=names[:4],
        motor_labels=names[4:7],
        neuron_labels=names,
    )
    figure = plot_traces(trial, path=tmp_path / "c.png")
    assert len(figure.axes) == 4 + 3 + 9
    assert figure.axes[-1].get_xlabel() == "time (s)"


def write_log(run: Path, text: str) -> Path:
    run.mkdir()
    (run / "log.csv").write_text(text)
    return run


def test_fitness_log_reader_accepts_the_run_store_spelling_and_bad_cells(tmp_path):
    run = write_log(tmp_path / "run", "generation,best_fitness,mean_fitness\n0,1.0,0.5\n1,,x\n\n")
    log = read_fitness_log(run)
    assert set(log) == {"generation", "best", "mean"}  # no median column: left out
    assert log["best"][0] == 1.0 and np.isnan(log["best"][1]) and np.isnan(log["mean"][1])


def test_fitness_log_without_generation_column_is_numbered(tmp_path):
    run = write_log(tmp_path / "run", "best\n3\n4\n")
    assert read_fitness_log(run)["generation"].tolist() == [0.0, 1.0]


def test_fitness_log_problems_are_input_errors(tmp_path):
    with pytest.raises(InputError, match="no fitness log"):
        read_fitness_log(tmp_path)
    run = write_log(tmp_path / "run", "generation,other\n0,1\n")
    with pytest.raises(InputError, match="none of the columns"):
        read_fitness_log(run)


def test_fitness_plot_of_two_runs(tmp_path):
    rows = "".join(f"{g},{g * 0.1},{g * 0.05},{g * 0.06}\n" for g in range(10))
    runs = [
        write_log(tmp_path / name, "generation,best,mean,median\n" + rows) for name in ("a", "b")
    ]
    figure = plot_fitness(runs, path=tmp_path / "fitness.png")
    assert_png(tmp_path / "fitness.png", (700, 400))
    assert len(figure.axes[0].lines) == 6


def test_sweep_grid_and_scan_figures(tmp_path):
    config = SweepConfig(lo=-3, hi=3, points=61, hold=30)
    sweep_figure(
        sweep(single_neuron(2.4), input="I", outputs=["O"], config=config),
        path=tmp_path / "sweep.png",
    )
    assert_png(tmp_path / "sweep.png", (600, 400))
    grid = hysteresis_grid(
        seed_net("hysteresis-pair"),
        rows=Axis(name="c", values=[-1, -3], vary=seed_parameter("c")),
        columns=Axis(name="I2", values=[0, 4], vary=held("I2")),
        input="I1",
        outputs=["O1", "O2"],
        config=config,
    )
    figure = grid_figure(grid, path=tmp_path / "grid.png", panel=(2.0, 1.5), dpi=100)
    assert_png(tmp_path / "grid.png", (400, 340))
    assert len(figure.axes) == 4
    result = scan(
        seed_net("oscillator"),
        Axis(name="cross", values=[0.4, 0.8], vary=seed_parameter("cross")),
        neuron="osc-8",
        steps=400,
    )
    for measure in ("period", "range"):
        scan_figure(result, measure=measure, path=tmp_path / f"{measure}.png")
        assert_png(tmp_path / f"{measure}.png", (600, 400))
