"""``ens3 analyse``: hysteresis, dynamics, scan, lesion, stimulation and mechanism analyses.

Parsing and printing only; every command is one or two library calls.
"""

from __future__ import annotations

import argparse
import json

import numpy as np

from analysis.bench import parse_settings
from analysis.parameters import Axis, Variation, bias, held, seed_parameter, weight
from evo.cli.args import (
    add_input_argument,
    add_length_arguments,
    add_net_argument,
    add_world_argument,
    check_trial_options,
    input_settings,
    net_and_world,
)
from nets.errors import InputError
from nets.resolve import resolve_net


def register(subparsers: argparse._SubParsersAction) -> None:
    """Add ``analyse`` with its sub-commands."""
    analyse = subparsers.add_parser(
        "analyse", help="hysteresis, dynamics, lesion and stimulation experiments on a net"
    )
    commands = analyse.add_subparsers(dest="analyse_command", required=True, metavar="COMMAND")

    hysteresis = commands.add_parser(
        "hysteresis", help="sweep an input up and down, report switching points and loop width"
    )
    add_net_argument(hysteresis)
    hysteresis.add_argument(
        "--input",
        required=True,
        metavar="ID_OR_LABEL",
        help="neuron to sweep (an input; any other neuron is clamped)",
    )
    hysteresis.add_argument(
        "--output",
        required=True,
        metavar="ID_OR_LABEL",
        help="neuron whose output is recorded (any neuron)",
    )
    hysteresis.add_argument("--lo", type=float, default=-2.0, help="sweep start (default -2)")
    hysteresis.add_argument("--hi", type=float, default=2.0, help="turning point (default 2)")
    hysteresis.add_argument(
        "--points", type=int, default=201, help="sweep values per branch (default 201)"
    )
    hysteresis.add_argument(
        "--hold", type=int, default=50, help="net updates per sweep value (default 50)"
    )
    hysteresis.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="ID_OR_LABEL=VALUE",
        help="hold another neuron fixed (input value or clamp; repeatable)",
    )
    hysteresis.add_argument(
        "--min-jump",
        type=float,
        default=0.3,
        help="smallest output jump that counts as a switch (default 0.3)",
    )
    hysteresis.add_argument("--plot", metavar="PNG", help="draw the loop into this file")
    hysteresis.add_argument("--json", action="store_true", help="print one JSON object")
    hysteresis.set_defaults(func=cmd_hysteresis)

    dynamics = commands.add_parser(
        "dynamics", help="fixed point, period and transient under constant inputs"
    )
    add_net_argument(dynamics)
    _add_attractor_arguments(dynamics)
    dynamics.add_argument("--json", action="store_true", help="print one JSON object")
    dynamics.set_defaults(func=cmd_dynamics)

    scan = commands.add_parser("scan", help="period or output range against one parameter")
    add_net_argument(scan)
    scan.add_argument(
        "--vary",
        required=True,
        metavar="SPEC",
        help="weight:SOURCE:TARGET, bias:NEURON, input:NEURON or param:SEED_PARAMETER",
    )
    scan.add_argument("--from", dest="start", type=float, required=True, help="first value")
    scan.add_argument("--to", dest="stop", type=float, required=True, help="last value")
    scan.add_argument("--points", type=int, default=21, help="values (default 21)")
    scan.add_argument(
        "--neuron",
        required=True,
        metavar="ID_OR_LABEL",
        help="neuron whose output range is reported",
    )
    _add_attractor_arguments(scan)
    scan.add_argument("--plot", metavar="PNG", help="draw the scan into this file")
    scan.add_argument(
        "--measure",
        choices=("period", "range"),
        default="period",
        help="what --plot shows (default period)",
    )
    scan.add_argument("--json", action="store_true", help="print one JSON object")
    scan.set_defaults(func=cmd_scan)

    lesion = commands.add_parser(
        "lesion", help="one simulated trial per single lesion, ranked by effect on fitness"
    )
    _add_net_and_trial_arguments(lesion)
    _add_remove_argument(lesion, "a lesion to try: SOURCE->TARGET[@DELAY] or NEURON (repeatable)")
    lesion.add_argument("--all-synapses", action="store_true", help="try every synapse")
    lesion.add_argument("--all-neurons", action="store_true", help="try every neuron")
    lesion.add_argument(
        "--term",
        default="forward_distance",
        help="fitness term to rank by (default forward_distance)",
    )
    lesion.add_argument("--out", metavar="CSV", help="write the ranked table here")
    lesion.set_defaults(func=cmd_lesion)

    stimulate = commands.add_parser(
        "stimulate", help="a simulated trial with clamped neurons (and lesions) vs intact"
    )
    _add_net_and_trial_arguments(stimulate)
    stimulate.add_argument(
        "--clamp",
        action="append",
        default=[],
        metavar="NEURON=VALUE[@START:END]",
        help="hold a neuron's output from step START to END (repeatable)",
    )
    _add_remove_argument(stimulate, "also lesion SOURCE->TARGET[@DELAY] or NEURON (repeatable)")
    stimulate.add_argument("--plot", metavar="PNG", help="traces of the manipulated trial")
    stimulate.add_argument("--json", action="store_true", help="print one JSON object")
    stimulate.set_defaults(func=cmd_stimulate)

    mechanism = commands.add_parser(
        "mechanism",
        help="open-loop rhythm, closed-loop phases, hysteresis elements, sensor dependence",
        description=MECHANISM_HELP,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    add_net_argument(mechanism, nargs="+")
    add_world_argument(
        mechanism,
        "the one each net records; without one, only the open loop at zero and the "
        "hysteresis loops are measured",
        physics=True,
    )
    mechanism.add_argument("--scenario", default="flat", help="scenario (default flat)")
    add_length_arguments(mechanism, steps=500)
    mechanism.add_argument(
        "--repeats", type=int, default=3, help="trials per sensor lesion, seeds SEED+r (3)"
    )
    mechanism.add_argument("--seed", type=int, default=0, help="seed of the first trial (0)")
    mechanism.add_argument(
        "--snapshots", type=int, default=5, help="recorded moments to hold the sensors at (5)"
    )
    mechanism.add_argument("--json", action="store_true", help="print one JSON object")
    mechanism.set_defaults(func=cmd_mechanism)


def _add_attractor_arguments(parser: argparse.ArgumentParser) -> None:
    """The constant inputs and the length of a run to its attractor (dynamics, scan)."""
    add_input_argument(parser)
    parser.add_argument(
        "--steps",
        type=int,
        default=2000,
        help="updates from reset; the second half is the attractor (default 2000)",
    )
    parser.add_argument(
        "--tolerance",
        type=float,
        default=1e-6,
        help="largest change still counted as a repeat (default 1e-6)",
    )


def _add_net_and_trial_arguments(parser: argparse.ArgumentParser) -> None:
    """The NET and the trial it is tried in (read by :func:`_net_and_trial`)."""
    add_net_argument(parser)
    add_world_argument(parser, "the one the net records, else rail:hind", physics=True)
    parser.add_argument("--scenario", default="flat", help="scenario (default flat)")
    add_length_arguments(parser, steps=500)
    parser.add_argument("--seed", type=int, default=0, help="first trial seed (default 0)")
    parser.add_argument(
        "--repeats",
        type=int,
        default=1,
        help="trials, seeds SEED, SEED+1, ...; intact and manipulated nets on the same ones, "
        "with a 95 %% interval of the difference (default 1)",
    )


def _add_remove_argument(parser: argparse.ArgumentParser, text: str) -> None:
    """``--remove``, repeatable: lesions, read by ``analysis.experiments.parse_lesion``."""
    parser.add_argument(
        "--remove", action="append", default=[], metavar="SYNAPSE_OR_NEURON", help=text
    )


def _net_and_trial(args: argparse.Namespace):
    """The NET and the trial it is tried in (clamp windows count from the trial's first
    step, warm-up included)."""
    from analysis.experiments import Trial

    check_trial_options(args)
    net, world = net_and_world(args, fallback="rail:hind")
    trial = Trial(
        world=world,
        scenario=args.scenario,
        steps=args.steps + args.warmup,
        warmup=args.warmup,
        seed=args.seed,
    )
    return net, trial


# ---- commands -------------------------------------------------------------------------
def cmd_hysteresis(args: argparse.Namespace) -> int:
    from analysis.hysteresis import SweepConfig, sweep

    net = resolve_net(args.net, args.param)
    config = SweepConfig(lo=args.lo, hi=args.hi, points=args.points, hold=args.hold)
    result = sweep(
        net,
        input=args.input,
        outputs=[args.output],
        config=config,
        settings=parse_settings(args.set),
    )
    if args.plot:
        from analysis.figures import sweep_figure

        sweep_figure(result, path=args.plot)
    if args.json:
        print(json.dumps(result.as_dict(min_jump=args.min_jump)))
        return 0
    loop = result.loop(min_jump=args.min_jump)
    print(
        f"sweep of {result.swept} from {config.lo:g} to {config.hi:g} and back "
        f"({config.points} values, {config.hold} steps each), output {loop.output}"
    )
    print(f"switch up:   {_number(loop.switch_up)}")
    print(f"switch down: {_number(loop.switch_down)}")
    print(f"width:       {_number(loop.width)}")
    print(f"loop area:   {loop.area:.4g}")
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


def cmd_dynamics(args: argparse.Namespace) -> int:
    from analysis.dynamics import attractor

    net = resolve_net(args.net, args.param)
    found = attractor(
        net, settings=input_settings(net, args.input), steps=args.steps, tolerance=args.tolerance
    )
    if args.json:
        print(json.dumps(found.as_dict()))
        return 0
    print(f"attractor:   {found.kind}")
    print(f"period:      {_number(found.period)}")
    print(f"mean period: {_number(found.mean_period)}")
    steps = "" if found.transient is None else " steps"
    print(f"transient:   {_number(found.transient)}{steps}")
    width = max(len(name) for name in found.names)
    print(f"{'neuron':<{width}}  {'low':>8}  {'high':>8}  {'last':>8}")
    for name, low, high, last in zip(found.names, found.low, found.high, found.state, strict=True):
        print(f"{name:<{width}}  {low:8.4f}  {high:8.4f}  {last:8.4f}")
    return 0


def cmd_scan(args: argparse.Namespace) -> int:
    from analysis.dynamics import scan

    net = resolve_net(args.net, args.param)
    if args.points < 2:
        raise InputError(f"--points must be at least 2, got {args.points}")
    name, vary = parse_variation(args.vary)
    axis = Axis(name=name, values=np.linspace(args.start, args.stop, args.points), vary=vary)
    result = scan(
        net,
        axis,
        neuron=args.neuron,
        settings=input_settings(net, args.input),
        steps=args.steps,
        tolerance=args.tolerance,
    )
    if args.plot:
        from analysis.figures import scan_figure

        scan_figure(result, measure=args.measure, path=args.plot)
    if args.json:
        print(
            json.dumps(
                {
                    "parameter": result.parameter,
                    "values": result.values.tolist(),
                    "kind": list(result.kinds),
                    "period": [None if np.isnan(p) else float(p) for p in result.periods],
                    "low": result.low.tolist(),
                    "high": result.high.tolist(),
                }
            )
        )
        return 0
    print(f"{name:>10}  {'attractor':<12}  {'period':>8}  {'low':>8}  {'high':>8}")
    for value, kind, period, low, high in zip(
        result.values, result.kinds, result.periods, result.low, result.high, strict=True
    ):
        shown = "-" if np.isnan(period) else f"{period:.2f}"
        print(f"{value:>10.4g}  {kind:<12}  {shown:>8}  {low:8.4f}  {high:8.4f}")
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


def cmd_lesion(args: argparse.Namespace) -> int:
    from analysis.experiments import (
        every_neuron,
        every_synapse,
        lesion_study,
        parse_lesion,
        write_lesion_table,
    )

    net, trial = _net_and_trial(args)
    lesions = [parse_lesion(text) for text in args.remove]
    lesions += every_synapse(net) if args.all_synapses else []
    lesions += every_neuron(net) if args.all_neurons else []
    if not lesions:
        raise InputError("name lesions with --remove, --all-synapses or --all-neurons")
    rows = lesion_study(net, trial, lesions, term=args.term, repeats=args.repeats)
    width = max(len(row.lesion.label) for row in rows)
    print(f"{'lesion':<{width}}  {'intact':>10}  {'lesioned':>10}  {'effect':>10}  ({args.term})")
    for row in rows:
        failed = "  failed" if row.failed else ""
        interval = (
            f"  [{row.difference.low:+.4f}, {row.difference.high:+.4f}]" if row.difference else ""
        )
        print(
            f"{row.lesion.label:<{width}}  {row.intact:10.4f}  {row.lesioned:10.4f}  "
            f"{row.effect:10.4f}{interval}{failed}"
        )
    if args.out:
        write_lesion_table(rows, args.out)
        print(f"wrote {args.out}")
    return 0


def cmd_stimulate(args: argparse.Namespace) -> int:
    from analysis.experiments import compare_repeated, parse_clamp, parse_lesion

    net, trial = _net_and_trial(args)
    clamps = [parse_clamp(text) for text in args.clamp]
    lesions = [parse_lesion(text) for text in args.remove]
    if not clamps and not lesions:
        raise InputError("name at least one --clamp or --remove")
    result = compare_repeated(
        net, trial, args.repeats, lesions=lesions, clamps=clamps, record=bool(args.plot)
    )
    if args.plot:
        from analysis.drawing import plot_traces

        first = result.first
        dt = first.intact.net_dt
        windows = [
            (c.start * dt, (c.end if c.end is not None else first.intact.steps_run) * dt)
            for c in clamps
        ]
        title = f"{result.manipulation} (grey: intact; shaded: clamped), seed {trial.seed}"
        plot_traces(
            first.manipulated.trace,
            path=args.plot,
            title=title,
            reference=first.intact.trace,
            windows=windows,
        )
    if args.json:
        print(json.dumps(result.as_dict()))
        return 0
    print(f"manipulation: {result.manipulation}, {args.repeats} trial(s) each")
    print(f"{'term':<20}  {'intact':>10}  {'manipulated':>11}  change [95 % interval]")
    for term, row in result.as_dict()["terms"].items():
        interval = (
            f"{row['difference']:+.4f} [{row['low']:+.4f}, {row['high']:+.4f}]"
            if args.repeats > 1
            else f"{row['difference']:+.4f}"
        )
        print(
            f"{term:<20}  {row['intact_mean']:10.4f}  {row['manipulated_mean']:11.4f}  {interval}"
        )
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


MECHANISM_HELP = """\
How a net walks (analysis.mechanism; one net: its report, several: a line each and the
thesis-style summary).
  open loop   sensors held at 0, at their trial means (from reset) and at SNAPSHOTS
              recorded moments (from the trial's state then); it oscillates if the
              attractor is no fixed point, a neuron still swings by >= 0.05 and the
              period is >= 2.5 net steps (no period-2 flicker); class all/some/none:
              under how many of the three conditions
  closed loop period of the TC motor (autocorrelation), step frequency, each motor's
              phase lag behind the TC motor as a share of the period, with its correlation
  hysteresis  each neuron with self-feedback gain > 1, alone: its other-input sum swept
              up and down; switch points and width; 'crosses both' if the trial's input
              sum goes past both switch points
  sensors     each sensor (or kind, on nets with > 8) held at its trial mean, REPEATS
              paired trials: change of distance and step frequency, mean [95 % interval];
              'depends' if an interval excludes 0 and the change is >= 10 % of intact
"""


def cmd_mechanism(args: argparse.Namespace) -> int:
    from analysis.mechanism import (
        analyse_mechanism,
        format_line,
        format_report,
        format_summary,
        summarise,
        world_of,
    )

    nets = [(ref, resolve_net(ref, args.param)) for ref in args.net]
    found = []
    for ref, net in nets:
        path = None if ref.startswith("seed:") else ref
        mechanism = analyse_mechanism(
            net,
            args.world or world_of(net, path),
            scenario=args.scenario,
            steps=args.steps + args.warmup,
            warmup=args.warmup,
            repeats=args.repeats,
            seed=args.seed,
            snapshots=args.snapshots,
        )
        found.append(mechanism)
        if len(nets) > 1 and not args.json:
            print(f"{ref}: {format_line(mechanism)}", flush=True)
    if args.json:
        if len(found) == 1:
            print(json.dumps(found[0].as_dict()))
        else:
            refs = [ref for ref, _ in nets]
            mechanisms = [dict(m.as_dict(), ref=r) for r, m in zip(refs, found, strict=True)]
            print(json.dumps({"nets": mechanisms, "summary": summarise(found).as_dict()}))
        return 0
    print(format_report(found[0]) if len(found) == 1 else format_summary(summarise(found)))
    return 0


def parse_variation(spec: str) -> tuple[str, Variation]:
    """``weight:S:T``, ``bias:N``, ``input:N`` or ``param:NAME`` as (axis name, variation)."""
    kind, _, rest = spec.partition(":")
    parts = rest.split(":") if rest else []
    if kind == "weight" and len(parts) == 2:
        return f"w({parts[0]}->{parts[1]})", weight(parts[0], parts[1])
    if kind == "bias" and len(parts) == 1:
        return f"bias({parts[0]})", bias(parts[0])
    if kind == "input" and len(parts) == 1:
        return parts[0], held(parts[0])
    if kind == "param" and len(parts) == 1:
        return parts[0], seed_parameter(parts[0])
    raise InputError(
        f"--vary expects weight:SOURCE:TARGET, bias:NEURON, input:NEURON or param:NAME, "
        f"got {spec!r}"
    )


def _number(value: float | int | None) -> str:
    if value is None:
        return "none"
    return f"{value:.4g}" if isinstance(value, float) else str(value)
