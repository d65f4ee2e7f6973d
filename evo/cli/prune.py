"""``ens3 prune``: greedy pruning of a net file (parsing and printing only; see evo.prune)."""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from pathlib import Path

from evo.cli.args import (
    add_net_argument,
    add_trial_options,
    check_trial_options,
    net_and_world,
    read_trial_options,
)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "prune",
        help="remove the hidden neurons and synapses a net does not need, keeping its fitness",
        description="Greedily remove hidden neurons, then synapses (weakest first) of NET; "
        "a removal is kept when the fitness on the same trials stays within the tolerance "
        "of the highest so far (the unpruned net's at first). Writes the pruned net.",
    )
    add_net_argument(parser)
    add_trial_options(parser, scenarios=["flat"], trials=("--trials", 1), steps=200)
    parser.add_argument(
        "--evaluations", type=int, default=100, help="nets to evaluate at most (100)"
    )
    parser.add_argument(
        "--tolerance",
        type=float,
        default=0.02,
        help="keep a removal if the fitness drops by at most this share (0.02)",
    )
    parser.add_argument(
        "--no-bulk", action="store_true", help="only single removals (no weakest-half tries)"
    )
    parser.add_argument("--out", metavar="FILE", help="pruned net (default NET-pruned.yaml)")
    parser.add_argument("--verbose", action="store_true", help="print every tried removal")
    parser.set_defaults(func=prune_command)


def prune_command(args: argparse.Namespace) -> int:
    from evo.evaluate import Evaluator, TrialSettings
    from evo.prune import prune_net, trial_scorer
    from evo.tasks import option_items, task_terms
    from nets import save_net
    from nets.errors import InputError

    check_trial_options(args)  # jobs, trials, lengths, noise, seed
    if args.evaluations < 1:
        raise InputError(f"expected an integer >= 1, got {args.evaluations}", key="--evaluations")
    if not 0 <= args.tolerance <= 1:
        raise InputError(
            f"expected a number between 0 and 1, got {args.tolerance}", key="--tolerance"
        )
    net, args.world = net_and_world(args)
    trials = read_trial_options(args, {args.net: net})
    weights = trials.weights or dict(task_terms(args.world)[1])
    with Evaluator(args.jobs, args.backend) as evaluator:
        settings = TrialSettings(
            world=args.world,
            scenarios=trials.scenarios,
            trials=args.trials,
            steps=args.steps,
            warmup=args.warmup,
            noise=args.noise,
            world_options=option_items(trials.world_options),
        )
        score = trial_scorer(
            evaluator, settings, weights=weights, seed=args.seed, generation=0, individual=0
        )
        result = prune_net(
            net,
            score,
            evaluations=args.evaluations,
            tolerance=args.tolerance,
            bulk=not args.no_bulk,
        )
    if not math.isfinite(result.reference):
        raise InputError(
            f"the net fails its trials on world {args.world}; nothing pruned", file=args.net
        )
    if args.verbose:
        for step in result.steps:
            print(f"  {'kept   ' if step.kept else 'undone '} {step.removed}: {step.fitness:.4g}")
    out = (
        Path(args.out) if args.out else Path(f"{Path(args.net).stem.replace(':', '-')}-pruned.yaml")
    )
    pruned = replace(
        result.net,
        meta={
            **result.net.meta,
            "fitness": result.fitness,
            "unpruned_fitness": result.reference,
            "unpruned_size": list(result.original_size),
        },
    )
    save_net(pruned, out)
    print(f"{args.net}: {result.summary()}")
    print(f"wrote {out}")
    return 0
