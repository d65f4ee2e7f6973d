"""The ``ens3`` command: argument parsing and printing only; the work is library calls.

Each package contributes its commands through a ``register(subparsers)`` function.
User mistakes (:class:`~nets.errors.InputError`, and files the system refuses to write)
print one line and exit with status 2.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from nets.errors import InputError

COMMAND_MODULES = (
    "nets.cli",
    "scenarios.cli",
    "sim.cli",
    "evo.commands",
    "evo.evaluate_command",
    "evo.prune_command",
    "analysis.cli",
)
"""Modules that register subcommands; a module not yet written is skipped."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="ens3",
        description="Evolve and analyse recurrent neural controllers for walking robots.",
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as err:
            if err.name == name:
                continue
            raise
        module.register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except InputError as err:
        print(f"ens3: error: {err}", file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
    except OSError as err:
        # Output paths the user named (run directories, plots, traces) that cannot be written.
        where = f"{err.filename}: " if err.filename else ""
        print(f"ens3: error: {where}{err.strerror or err}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
