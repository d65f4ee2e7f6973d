"""``ens3 compare``: two batches of runs, measure by measure, with seed statistics."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "compare",
        help="two batches (ens3 evolve --seeds): differences of medians with intervals, A12",
        description="For each measure of the batches' summary.csv: the medians, the "
        "difference of medians (A - B) with a 95 % bootstrap interval over seeds, and "
        "Vargha-Delaney A12 (the chance a seed of A beats one of B).",
    )
    parser.add_argument("a", metavar="BATCH_A", help="a batch directory (ens3 evolve --seeds)")
    parser.add_argument("b", metavar="BATCH_B", help="the batch it is compared with")
    parser.set_defaults(func=compare_command)


def compare_command(args: argparse.Namespace) -> int:
    from evo.batch import compare_batches

    rows = compare_batches(args.a, args.b)
    print(f"{'measure':<15} {'median A':>10} {'median B':>10}  A - B [95 % interval], A12")
    for row in rows:
        print(f"{row.measure:<15} {row.median_a:10.4g} {row.median_b:10.4g}  {row.text}")
    return 0
