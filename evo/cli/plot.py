"""``ens3 plot``: fitness curves of run directories."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    plot = subparsers.add_parser("plot", help="fitness curves of one or several run directories")
    plot.add_argument("runs", nargs="+", metavar="RUN_DIR", help="run directories (or log.csv)")
    plot.add_argument("--out", required=True, help="output PNG")
    plot.set_defaults(func=cmd_plot)


def cmd_plot(args: argparse.Namespace) -> int:
    from analysis.drawing import plot_fitness

    plot_fitness(args.runs, path=args.out)
    print(f"wrote {args.out}")
    return 0
