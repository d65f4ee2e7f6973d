"""The ``ens3`` command: argument parsing and printing only; the work is library calls.

One module of this package per command, each with a ``register(subparsers)`` function;
:data:`COMMANDS` lists them in the order ``ens3 --help`` shows them. User mistakes
(:class:`~nets.errors.InputError`, and files the system refuses to write) print one line
and exit with status 2.
"""

from __future__ import annotations

import argparse
import signal
import sys
import threading

from evo.cli import (
    analyse,
    assemble,
    compare,
    cot,
    evaluate,
    evolve,
    net,
    pipeline,
    plot,
    prune,
    replay,
    scenarios,
    seeds,
    status,
    worlds,
)
from nets.errors import InputError

COMMANDS = (
    seeds,
    worlds,
    net,
    assemble,
    scenarios,
    replay,
    cot,
    evolve,
    pipeline,
    status,
    compare,
    evaluate,
    prune,
    analyse,
    plot,
)
"""The command modules, in help order."""


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="ens3",
        description="Evolve and analyse recurrent neural controllers for walking robots.",
    )
    subparsers = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for command in COMMANDS:
        command.register(subparsers)
    return parser


def _stop(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def stop_on_signals() -> None:
    """SIGINT and SIGTERM stop a command as Ctrl-C does (a run at its last checkpoint),
    also when it was started in the background: a non-interactive shell starts background
    jobs with SIGINT ignored, and batch schedulers stop jobs with SIGTERM."""
    if threading.current_thread() is threading.main_thread():
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGTERM, _stop)


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    stop_on_signals()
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
