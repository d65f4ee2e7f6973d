"""``ens3 net show|check|run|save|draw``: one net at a time, without a simulator."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

from analysis.net_layout import GROUPINGS
from evo.cli.args import add_input_argument, add_net_argument, input_settings
from nets.errors import InputError
from nets.model import Net
from nets.netfile import check_net_text, dumps_net, save_net
from nets.resolve import SEED_PREFIX, resolve_net
from nets.runtime import compile_net


def register(subparsers: argparse._SubParsersAction) -> None:
    net = subparsers.add_parser("net", help="show, check, run or save a net")
    net_commands = net.add_subparsers(dest="net_command", required=True, metavar="COMMAND")

    show = net_commands.add_parser("show", help="print neurons and synapses as tables")
    add_net_argument(show)
    show.set_defaults(func=cmd_show)

    check = net_commands.add_parser("check", help="validate a net file, report every problem")
    add_net_argument(check)
    check.set_defaults(func=cmd_check)

    run = net_commands.add_parser("run", help="run a net without a simulator, constant inputs")
    add_net_argument(run)
    run.add_argument("--steps", type=int, default=20, help="net updates (default 20)")
    add_input_argument(run)
    run.add_argument("--json", action="store_true", help="print one JSON object")
    run.set_defaults(func=cmd_run)

    save = net_commands.add_parser("save", help="write a net (e.g. a seed with parameters) to YAML")
    add_net_argument(save)
    save.add_argument("--out", required=True, help="output YAML file")
    save.set_defaults(func=cmd_save)
    register_draw(net_commands)


def cmd_show(args: argparse.Namespace) -> int:
    print(format_net(resolve_net(args.net, args.param)), end="")
    return 0


def cmd_check(args: argparse.Namespace) -> int:
    if args.net.startswith(SEED_PREFIX):
        net = resolve_net(args.net, args.param)
        problems = check_net_text(dumps_net(net), args.net)[1]
    else:
        from nets.netfile import check_net_file

        problems = check_net_file(args.net)
    if problems:
        for problem in problems:
            print(problem, file=sys.stderr)
        print(f"{args.net}: {len(problems)} problem(s)", file=sys.stderr)
        return 2
    net = resolve_net(args.net, args.param)
    hidden, synapses = net.size
    print(
        f"{args.net}: ok ({len(net.inputs)} inputs, {len(net.outputs)} outputs, "
        f"{hidden} hidden neurons, {synapses} synapses)"
    )
    return 0


def cmd_run(args: argparse.Namespace) -> int:
    net = resolve_net(args.net, args.param)
    if args.steps < 0:
        raise InputError(f"--steps must be >= 0, got {args.steps}")
    inputs = constant_inputs(net, args.input)
    controller = compile_net(net)
    names = [n.label or str(n.id) for n in net.neurons]
    trace = np.zeros((args.steps, len(names)))
    for t in range(args.steps):
        controller.step(inputs)
        trace[t] = controller.outputs
    if args.json:
        print(
            json.dumps(
                {
                    "steps": args.steps,
                    "trace": {name: trace[:, i].tolist() for i, name in enumerate(names)},
                }
            )
        )
        return 0
    width = max(8, *(len(name) for name in names))
    print("step  " + "  ".join(f"{name:>{width}}" for name in names))
    for t in range(args.steps):
        print(f"{t + 1:>4}  " + "  ".join(f"{v:>{width}.4f}" for v in trace[t]))
    return 0


def cmd_save(args: argparse.Namespace) -> int:
    path = save_net(resolve_net(args.net, args.param), args.out)
    print(f"wrote {path}")
    return 0


def constant_inputs(net: Net, assignments: list[str]) -> np.ndarray:
    """Sensor vector from ``ID_OR_LABEL=VALUE`` strings; unnamed inputs are 0."""
    values = np.zeros(len(net.inputs))
    position = {n.id: i for i, n in enumerate(net.inputs)}
    for ref, value in input_settings(net, assignments).items():
        values[position[net.neuron(ref).id]] = value
    return values


def format_net(net: Net) -> str:
    """Neurons and synapses as aligned text tables."""
    lines = []
    title = net.name or "net"
    hidden, synapses = net.size
    lines.append(
        f"{title}: {len(net.inputs)} inputs, {len(net.outputs)} outputs, "
        f"{hidden} hidden, {synapses} synapses"
    )
    if net.description:
        lines.append(net.description)
    origin = [
        f"{key} {net.meta[key]:.4g}"
        if isinstance(net.meta[key], float)
        else f"{key} {net.meta[key]}"
        for key in ("world", "run", "generation", "fitness", "config")
        if key in net.meta
    ]
    if origin:
        lines.append("from: " + ", ".join(origin))
    lines.append("")
    lines.append(f"{'id':>4}  {'role':<6}  {'label':<20}  {'bias':>9}  {'transfer':<8}  prot")
    for n in net.neurons:
        bias = "" if n.role == "input" else f"{n.bias:9.4f}"
        transfer = "" if n.role == "input" else n.transfer
        lines.append(
            f"{n.id:>4}  {n.role:<6}  {n.label:<20}  {bias:>9}  {transfer:<8}  "
            f"{'yes' if n.protected else ''}"
        )
    lines.append("")
    if not net.synapses:
        lines.append("no synapses")
    else:
        lines.append(f"{'from':<24}  {'to':<24}  {'weight':>9}  {'delay':>5}  prot")
        for s in net.synapses:
            lines.append(
                f"{_end(net, s.source):<24}  {_end(net, s.target):<24}  {s.weight:9.4f}  "
                f"{s.delay:>5}  {'yes' if s.protected else ''}"
            )
    return "\n".join(lines) + "\n"


def _end(net: Net, neuron_id: int) -> str:
    label = net.neuron(neuron_id).label
    return f"{neuron_id} ({label})" if label else str(neuron_id)


def register_draw(net_subparsers: argparse._SubParsersAction) -> None:
    """``ens3 net draw``."""
    draw = net_subparsers.add_parser("draw", help="draw a net as a graph (PNG), activity as GIF")
    add_net_argument(draw)
    draw.add_argument("--out", required=True, help="output PNG")
    draw.add_argument(
        "--weights",
        action=argparse.BooleanOptionalAction,
        default=None,
        help="write weights next to synapses (default: nets of <= 16 synapses)",
    )
    draw.add_argument(
        "--group",
        choices=GROUPINGS,
        default="auto",
        help="panels by leg (assembled hexapod nets), by module (the AMOS MNN, meta.modules) "
        "or none (default auto: whichever the labels name)",
    )
    draw.add_argument("--gif", metavar="GIF", help="also animate activity over a run")
    draw.add_argument(
        "--trace",
        metavar="CSV_OR_NPY",
        help="recorded outputs for --gif: the CSV of 'ens3 replay --trace' or a steps x "
        "neurons .npy; without it the net runs --steps updates from reset under --input",
    )
    draw.add_argument("--steps", type=int, default=60, help="updates for --gif (default 60)")
    add_input_argument(draw, "constant input value for --gif (repeatable; others are 0)")
    draw.add_argument("--fps", type=int, default=10, help="GIF frames per second (default 10)")
    draw.set_defaults(func=cmd_draw)


def cmd_draw(args: argparse.Namespace) -> int:
    from analysis._figure import check_gif_path
    from analysis.drawing import animate_activity, draw_net

    net = resolve_net(args.net, args.param)
    if args.gif:
        check_gif_path(args.gif)
    draw_net(net, path=args.out, weights=args.weights, group=args.group)
    print(f"wrote {args.out}")
    if args.gif:
        if args.trace:
            trace = _load_trace(args.trace, net)
        else:
            from analysis.dynamics import run_constant

            trace = run_constant(net, settings=input_settings(net, args.input), steps=args.steps)
        animate_activity(net, trace, args.gif, fps=args.fps, group=args.group)
        print(f"wrote {args.gif}")
    return 0


def _load_trace(path: str, net: Net) -> np.ndarray:
    """Neuron outputs per step: the ``neuron:`` columns of a ``replay --trace`` CSV, or a
    steps x neurons .npy array; one clear error for anything else."""
    if Path(path).suffix.lower() == ".csv":
        from analysis.drawing import read_trace_csv

        return read_trace_csv(path, net)
    try:
        return np.load(Path(path), allow_pickle=False)
    except (OSError, ValueError, EOFError):
        raise InputError(
            "cannot read the trace: expected the CSV of 'ens3 replay --trace' or a .npy array "
            "of steps x neurons",
            file=path,
        ) from None
