"""``ens3 pipeline``: the thesis pipeline (rail legs, co-evolved hexapod, tests) in one run."""

from __future__ import annotations

import argparse
import os
import sys


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "pipeline",
        help="rail legs, then the hexapod co-evolved from them, then flat and rough tests",
        description="Run a pipeline config (configs/thesis_pipeline.yaml): the three leg "
        "evolutions on the rail, the co-evolution of their hexapod with the coupling, the "
        "evaluation with footfall diagrams and the legs' mechanism summary, into one "
        "directory. --resume continues an interrupted pipeline.",
    )
    parser.add_argument("config", nargs="?", help="pipeline config (YAML)")
    parser.add_argument("--out", help="pipeline directory to create")
    parser.add_argument("--resume", metavar="DIR", help="continue the pipeline in DIR")
    parser.add_argument(
        "--jobs", type=int, default=os.cpu_count() or 1, help="parallel workers (default: CPUs)"
    )
    parser.set_defaults(func=pipeline_command)


def pipeline_command(args: argparse.Namespace) -> int:
    from evo.pipeline import run_pipeline
    from nets.errors import InputError

    if args.jobs < 1:
        raise InputError(f"expected an integer >= 1, got {args.jobs}", key="--jobs")
    if args.resume:
        from pathlib import Path

        config = args.config or str(Path(args.resume) / "pipeline.yaml")
        out, resume = args.resume, True
    else:
        if not args.config or not args.out:
            raise InputError("give CONFIG and --out DIR, or --resume DIR", key="config")
        config, out, resume = args.config, args.out, False

    def echo(line: str) -> None:
        print(f"ens3: {line}", file=sys.stderr, flush=True)

    path = run_pipeline(config, out, resume=resume, jobs=args.jobs, echo=echo)
    print(f"{path}: summary {path / 'summary.md'}")
    return 0
