"""``ens3 evaluate``: the NetEvaluator on the command line (parsing and printing only)."""

from __future__ import annotations

import argparse
import sys

from evo.cli.args import (
    add_net_argument,
    add_trial_options,
    check_trial_options,
    nets_and_world,
    read_trial_options,
)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "evaluate",
        help="evaluate nets across scenarios, repeats with fresh noise (no evolution)",
    )
    add_net_argument(parser, "nets", nargs="+")
    add_trial_options(parser, scenarios=["all"], trials=("--repeats", 20), steps=600)
    parser.add_argument("--scheduler", metavar="ADDRESS", help="dask scheduler address")
    parser.add_argument("--out", metavar="CSV", help="write the table as CSV")
    parser.add_argument("--no-progress", action="store_true")
    parser.set_defaults(func=evaluate_command)


def evaluate_command(args: argparse.Namespace) -> int:
    from tqdm import tqdm

    from evo.netevaluator import evaluate_nets, format_table

    check_trial_options(args)
    nets, args.world = nets_and_world(args, args.nets)
    trials = read_trial_options(args, nets)
    total = len(nets) * len(trials.scenarios) * max(args.repeats, 0)
    with tqdm(
        total=total, desc="evaluate", unit="trial", file=sys.stderr, disable=args.no_progress
    ) as bar:
        evaluation = evaluate_nets(
            nets,
            args.world,
            scenarios=trials.scenarios,
            repeats=args.repeats,
            steps=args.steps,
            warmup=args.warmup,
            noise=args.noise,
            seed=args.seed,
            world_options=trials.world_options,
            weights=trials.weights,
            jobs=args.jobs,
            backend=args.backend,
            scheduler=args.scheduler,
            progress=bar.update,
        )
    print(format_table(evaluation), end="")
    if args.out:
        print(f"wrote {evaluation.write_csv(args.out)}")
    return 0
