"""``ens3 status``: a run directory in a few lines."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    status = subparsers.add_parser("status", help="summarise a run directory")
    status.add_argument("run", metavar="DIR")
    status.set_defaults(func=status_command)


def status_command(args: argparse.Namespace) -> int:
    from evo.api import run_status

    print(run_status(args.run), end="")
    return 0
