"""Net drawings (their geometry: everything inside the image, legs and modules in panels),
activity GIFs, trace plots and fitness curves."""

from __future__ import annotations

import struct
from dataclasses import replace
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
from matplotlib.colors import to_rgb
from matplotlib.patches import FancyArrowPatch
from PIL import Image

from analysis.drawing import (
    COUPLING_COLOURS,
    animate_activity,
    draw_net,
    plot_fitness,
    plot_traces,
    read_fitness_log,
)
from analysis.dynamics import run_constant, scan
from analysis.figures import grid_figure, scan_figure, sweep_figure
from analysis.hysteresis import SweepConfig, hysteresis_grid, single_neuron, sweep
from analysis.net_layout import Box, choose_grouping, net_layout
from analysis.parameters import Axis, held, seed_parameter
from nets import SEEDS, InputError, load_net, seed_net

ROOT = Path(__file__).resolve().parents[1]
HEXAPOD = ROOT / "configs" / "nets" / "hexapod_pipeline.yaml"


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
    y = {nid: pos[1] for nid, pos in net_layout(net).positions.items()}
    top_input = max(y[n.id] for n in net.inputs)
    assert all(y[n.id] > top_input for n in net.hidden)
    assert all(y[n.id] > max(y[h.id] for h in net.hidden) for n in net.outputs)


def nets_to_draw() -> dict[str, object]:
    """Every seed, the hexapod pipeline net, the hind-leg net and the MNN with sensors."""
    nets = {name: seed_net(name) for name in sorted(SEEDS)}
    nets["hexapod_pipeline"] = load_net(HEXAPOD)
    nets["hind"] = load_net(ROOT / "configs" / "nets" / "hind.yaml")
    nets["amos-mnn+world"] = seed_net("amos-mnn", world="hexapod:amos")
    return nets


NETS = nets_to_draw()


@pytest.mark.parametrize("name", sorted(NETS))
def test_layout_bounds_hold_every_node_label_curve_and_frame(name):
    layout = net_layout(NETS[name])
    bounds = layout.bounds
    assert all(bounds.contains(layout.node_box(nid)) for nid in layout.positions)
    assert all(bounds.contains(box) for box in layout.label_boxes.values())
    assert all(bounds.contains(Box.around(r.points(layout.positions))) for r in layout.routes)
    assert all(bounds.contains(g.outer) for g in layout.groups)


def rendered_boxes(figure) -> list[tuple[str, object]]:
    """(what, pixel extent) of every text and patch drawn on the net's axes, and the title."""
    figure.canvas.draw()
    renderer = figure.canvas.get_renderer()
    ax = figure.axes[0]
    artists = [*ax.texts, *ax.patches, ax.title]
    return [(repr(a), a.get_window_extent(renderer)) for a in artists if a.get_visible()]


def assert_inside_image(figure) -> None:
    image = figure.bbox
    outside = [
        what
        for what, box in rendered_boxes(figure)
        if box.width
        and not (image.x0 - 0.5 <= box.x0 and box.x1 <= image.x1 + 0.5)
        or box.height
        and not (image.y0 - 0.5 <= box.y0 and box.y1 <= image.y1 + 0.5)
    ]
    assert not outside, outside[:5]


@pytest.mark.parametrize("name", sorted(NETS))
def test_every_drawn_node_label_and_synapse_is_inside_the_image(name):
    assert_inside_image(draw_net(NETS[name], dpi=40))


@pytest.mark.parametrize("name", ["amos-mnn", "hexapod_pipeline", "stick-insect", "hind"])
def test_a_requested_size_is_kept_and_everything_stays_inside_it(tmp_path, name):
    path = tmp_path / f"{name}.png"
    figure = draw_net(NETS[name], path=path, size=(6, 4), dpi=50)
    assert png_size(path) == (300, 200)
    assert_inside_image(figure)


def test_groupings_chosen_from_the_labels():
    assert choose_grouping(NETS["hexapod_pipeline"]) == "leg"
    assert choose_grouping(NETS["amos-mnn"]) == "module"
    assert choose_grouping(NETS["amos-mnn+world"]) == "module"  # R1.foot is a sensor here
    assert choose_grouping(NETS["hind"]) == "none"
    assert choose_grouping(NETS["stick-insect"]) == "none"
    assert net_layout(NETS["hexapod_pipeline"], group="none").groups == ()
    with pytest.raises(InputError, match="grouping must be one of"):
        choose_grouping(NETS["hind"], "body")


def pairwise_disjoint(boxes: list[Box]) -> bool:
    return not any(a.overlaps(b) for i, a in enumerate(boxes) for b in boxes[i + 1 :])


def test_each_leg_of_a_hexapod_net_is_a_panel_apart_from_the_others():
    net, layout = NETS["hexapod_pipeline"], net_layout(NETS["hexapod_pipeline"])
    legs = {g.name: g for g in layout.groups}
    assert set(legs) == {"R1", "R2", "R3", "L1", "L2", "L3"}
    assert pairwise_disjoint([g.outer for g in legs.values()])
    for neuron in net.neurons:
        group = legs[neuron.label.split(".")[0]]
        assert neuron.id in group.neurons
        assert group.frame.contains(layout.node_box(neuron.id))
        assert group.frame.contains(layout.label_boxes[neuron.id])
    assert layout.labels[1] == "TC-angle"  # the panel names the leg


def test_hexapod_panels_sit_like_the_body_right_legs_right_front_legs_on_top():
    legs = {g.name: g.frame for g in net_layout(NETS["hexapod_pipeline"]).groups}
    for number in "123":
        assert legs[f"L{number}"].x1 < legs[f"R{number}"].x0  # contralateral: opposite sides
    for side in "RL":
        assert legs[f"{side}1"].y0 > legs[f"{side}2"].y1 > legs[f"{side}2"].y0 > legs[f"{side}3"].y1


def test_coupling_synapses_join_legs_and_are_drawn_thin_in_their_own_colours():
    net, layout = NETS["hexapod_pipeline"], net_layout(NETS["hexapod_pipeline"])
    coupling = [r for r in layout.routes if r.coupling]
    assert coupling
    leg = {n.id: n.label.split(".")[0] for n in net.neurons}
    assert all(leg[r.synapse.source] != leg[r.synapse.target] for r in layout.routes if r.coupling)
    assert all(
        leg[r.synapse.source] == leg[r.synapse.target] for r in layout.routes if not r.coupling
    )
    arrows = [p for p in draw_net(net).axes[0].patches if isinstance(p, FancyArrowPatch)]
    palette = {to_rgb(c) for c in COUPLING_COLOURS.values()}
    thin = [a for a in arrows if to_rgb(a.get_edgecolor()[:3]) in palette]
    assert len(thin) == len(coupling)
    assert max(a.get_linewidth() for a in thin) < max(a.get_linewidth() for a in arrows)


def test_the_amos_mnn_is_drawn_in_module_panels():
    net, layout = NETS["amos-mnn"], net_layout(NETS["amos-mnn"])
    modules = {g.name: g for g in layout.groups}
    assert {"CPG", "PCPG", "PSN", "VRN", "premotor", "motor neurons"} <= set(modules)
    assert pairwise_disjoint([g.outer for g in modules.values()])
    label = {n.id: n.label for n in net.neurons}
    assert sorted(label[i] for i in modules["CPG"].neurons) == ["C1", "C2"]
    assert len(modules["motor neurons"].neurons) == len(net.outputs) == 19
    assert all(label[i].startswith("psn") for i in modules["PSN"].neurons)
    for group in modules.values():
        assert all(group.frame.contains(layout.node_box(i)) for i in group.neurons)


def test_modules_named_in_meta_group_any_net():
    net = seed_net("stick-insect")
    net = replace(net, meta={**net.meta, "modules": {"copies": ["TC-copy", "CTr-copy", 10]}})
    layout = net_layout(net)
    assert layout.grouping == "module"
    groups = {g.name: set(g.neurons) for g in layout.groups}
    assert groups["copies"] == {8, 9, 10} and "other" in groups


def test_self_loops_sit_on_their_groups_outer_side():
    layout = net_layout(NETS["hexapod_pipeline"])
    loops = [r for r in layout.routes if r.loop_side]
    assert loops
    for route in loops:
        x = layout.positions[route.synapse.source][0]
        group = next(g for g in layout.groups if route.synapse.source in g.neurons)
        xs = [layout.positions[i][0] for i in group.neurons]
        assert route.loop_side == (-1.0 if x < (min(xs) + max(xs)) / 2.0 else 1.0)
        assert group.frame.contains(Box.around(route.points(layout.positions)))


def test_drawing_shows_self_loops_and_both_signs():
    figure = draw_net(seed_net("hysteresis-pair"))
    ax = figure.axes[0]
    colours = {tuple(p.get_edgecolor()[:3]) for p in ax.patches if isinstance(p, FancyArrowPatch)}
    assert len(colours) == 2  # excitatory and inhibitory
    arrows = [p for p in ax.patches if isinstance(p, FancyArrowPatch)]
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
    figure = sweep_figure(
        sweep(single_neuron(2.4), input="I", outputs=["O"], config=config),
        path=tmp_path / "sweep.png",
    )
    assert_png(tmp_path / "sweep.png", (600, 400))
    up, down = figure.axes[0].lines[:2]  # the up and the down branch over the swept range
    assert up.get_xdata()[0] == -3 and up.get_xdata()[-1] == 3 and len(up.get_xdata()) == 61
    assert up.get_linestyle() == "-" and down.get_linestyle() == "--"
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
    for measure, ylabel in (("period", "period (steps)"), ("range", "output range of osc-8")):
        figure = scan_figure(result, measure=measure, path=tmp_path / f"{measure}.png")
        assert_png(tmp_path / f"{measure}.png", (600, 400))
        ax = figure.axes[0]
        assert (ax.get_xlabel(), ax.get_ylabel()) == ("cross", ylabel)
        assert list(ax.lines[0].get_xdata()) == [0.4, 0.8]


def test_net_draw_command_takes_a_grouping(tmp_path):
    from evo.cli import main

    out = tmp_path / "hexapod.png"
    assert main(["net", "draw", str(HEXAPOD), "--out", str(out), "--group", "none"]) == 0
    assert png_size(out)[0] > png_size(out)[1]  # one wide row of 24 inputs, not six panels
    with pytest.raises(SystemExit) as exit_info:
        main(["net", "draw", str(HEXAPOD), "--out", str(out), "--group", "body"])
    assert exit_info.value.code == 2
