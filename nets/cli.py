"""CLI commands about nets: ``ens3 seeds`` and ``ens3 net show|check|run|save``."""

from __future__ import annotations

import argparse
import json
import sys

import numpy as np

from nets.errors import InputError
from nets.model import Net
from nets.netfile import check_net_text, dumps_net, save_net
from nets.resolve import SEED_PREFIX, resolve_net
from nets.runtime import compile_net
from nets.seeds import SEEDS


def add_net_argument(parser: argparse.ArgumentParser, name: str = "net", nargs=None) -> None:
    """The NET argument every command shares: a file or seed:NAME, plus --param."""
    parser.add_argument(
        name,
        nargs=nargs,
        metavar=name.upper(),
        help="net file (YAML) or seed:NAME (see 'ens3 seeds')",
    )
    parser.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="seed parameter (repeatable), e.g. --param b=2.4",
    )


def register(subparsers: argparse._SubParsersAction) -> None:
    seeds = subparsers.add_parser("seeds", help="list the seed nets")
    seeds.set_defaults(func=cmd_seeds)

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
    run.add_argument(
        "--input",
        action="append",
        default=[],
        metavar="ID_OR_LABEL=VALUE",
        help="constant value of an input neuron (repeatable; others are 0)",
    )
    run.add_argument("--json", action="store_true", help="print one JSON object")
    run.set_defaults(func=cmd_run)

    save = net_commands.add_parser("save", help="write a net (e.g. a seed with parameters) to YAML")
    add_net_argument(save)
    save.add_argument("--out", required=True, help="output YAML file")
    save.set_defaults(func=cmd_save)
    from analysis.cli import register_net_draw  # analysis draws nets; nets owns 'net'

    register_net_draw(net_commands)

    register_assemble(subparsers)


def register_assemble(subparsers: argparse._SubParsersAction) -> None:
    assemble = subparsers.add_parser(
        "assemble", help="build a hexapod net from fore, middle, hind leg nets and a coupling net"
    )
    for leg in ("fore", "middle", "hind", "coupling"):
        assemble.add_argument(leg, metavar=leg.upper(), help="net file or seed:NAME")
    assemble.add_argument("--mode", default="ipsilateral", help="ipsilateral (default) or any")
    assemble.add_argument("--out", required=True, help="output YAML file for the hexapod net")
    assemble.set_defaults(func=cmd_assemble)


def cmd_assemble(args: argparse.Namespace) -> int:
    from nets.connector import assemble

    legs = [resolve_net(ref) for ref in (args.fore, args.middle, args.hind, args.coupling)]
    net = assemble(*legs, mode=args.mode)
    path = save_net(net, args.out)
    hidden, synapses = net.size
    print(
        f"wrote {path}: {len(net.inputs)} inputs, {len(net.outputs)} outputs, "
        f"{hidden} hidden neurons, {synapses} synapses"
    )
    return 0


def cmd_seeds(args: argparse.Namespace) -> int:
    width = max(len(name) for name in SEEDS)
    for spec in SEEDS.values():
        params = ", ".join(f"{k}={v}" for k, v in spec.defaults.items())
        print(f"{spec.name:<{width}}  {spec.description}")
        if params:
            print(f"{'':<{width}}  parameters: {params}")
    return 0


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
    for text in assignments:
        ref, sep, raw = text.partition("=")
        if not sep:
            raise InputError(f"--input expects ID_OR_LABEL=VALUE, got {text!r}")
        neuron = net.neuron(ref.strip())
        if neuron.id not in position:
            raise InputError(f"--input {ref.strip()!r}: neuron {neuron.id} is not an input neuron")
        try:
            values[position[neuron.id]] = float(raw)
        except ValueError:
            raise InputError(f"--input {ref.strip()!r}: expected a number, got {raw!r}") from None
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
