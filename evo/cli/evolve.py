"""``ens3 evolve``: run, resume or describe an ENS3 evolution from a YAML config."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from evo.evaluate import BACKENDS


def register(subparsers: argparse._SubParsersAction) -> None:
    evolve = subparsers.add_parser(
        "evolve",
        help="run ENS3 evolution from a YAML config (or resume a run)",
        description="Run ENS3 evolution. With no generation limit it runs until Ctrl-C, "
        "which stops cleanly after the last checkpoint (exit 0).",
    )
    evolve.add_argument("config", nargs="?", help="run config (YAML)")
    evolve.add_argument("--out", help="run directory to create (default runs/<config name>)")
    evolve.add_argument("--resume", metavar="DIR", help="continue the run in DIR")
    evolve.add_argument(
        "--overwrite",
        action="store_true",
        help="replace --out if it holds an earlier run (never other files)",
    )
    evolve.add_argument("--seed", type=int, help="override the config's seed")
    evolve.add_argument(
        "--seeds",
        metavar="LIST",
        help="a batch: one run per seed (0-9, 1,3,5) into --out/seed-N, with summary.csv and "
        "bands.png; --resume DIR continues a batch",
    )
    evolve.add_argument("--generations", type=int, help="override the generation limit")
    evolve.add_argument(
        "--trial-timeout",
        type=int,
        metavar="SECONDS",
        help="override the config's trial_timeout: a trial on a worker without a report for "
        "this long is cancelled, retried once, then failed (default: automatic)",
    )
    evolve.add_argument(
        "--jobs",
        type=int,
        default=os.cpu_count() or 1,
        help="parallel workers (default: one per CPU; results do not depend on it)",
    )
    evolve.add_argument(
        "--backend",
        choices=BACKENDS,
        default="loky",
        help="joblib backend for --jobs (default loky)",
    )
    evolve.add_argument(
        "--scheduler",
        metavar="ADDRESS",
        help="dask scheduler address, e.g. tcp://host:8786 (--backend dask)",
    )
    evolve.add_argument("--no-progress", action="store_true", help="no progress bar")
    evolve.add_argument(
        "--describe-config",
        action="store_true",
        help="print the table of config keys and defaults, then exit",
    )
    evolve.set_defaults(func=evolve_command)


def evolve_command(args: argparse.Namespace) -> int:
    from evo.api import evolve, resume
    from evo.options import reference_table
    from nets.errors import InputError

    if args.describe_config:
        print(reference_table(), end="")
        return 0
    if args.jobs < 1:
        raise InputError(f"expected an integer >= 1, got {args.jobs}", key="--jobs")
    if args.scheduler and args.backend != "dask":
        raise InputError("--scheduler needs --backend dask", key="--scheduler")
    parallel = {
        "jobs": args.jobs,
        "backend": args.backend,
        "scheduler": args.scheduler,
        "progress": not args.no_progress and sys.stderr.isatty(),
    }
    if args.seeds or (args.resume and (Path(args.resume) / "batch.yaml").is_file()):
        return batch_command(args, parallel)
    if args.resume:
        if args.config or args.out or args.seed is not None or args.trial_timeout is not None:
            raise InputError(
                "--resume takes the run's own config (its trial_timeout is in control.yaml); "
                "drop CONFIG, --out, --seed and --trial-timeout",
                key="--resume",
            )
        state = resume(args.resume, generations=args.generations, **parallel)
        out = args.resume
    else:
        if not args.config:
            raise InputError("give a CONFIG.yaml to start a run, or --resume DIR", key="config")
        overrides = {
            k: v
            for k, v in (
                ("seed", args.seed),
                ("generations", args.generations),
                ("trial_timeout", args.trial_timeout),
            )
            if v is not None
        }
        out = args.out or str(Path("runs") / Path(args.config).stem)
        state = evolve(args.config, out, overrides=overrides, overwrite=args.overwrite, **parallel)
    best = state.log_rows[-1] if state.log_rows else None
    if best:
        print(
            f"{out}: generation {best['generation']}, best fitness {best['best_fitness']:.4g}, "
            f"best net {out}/best.yaml"
        )
    return 0


def batch_command(args: argparse.Namespace, parallel: dict) -> int:
    """``--seeds``: a batch of runs (see evo.batch)."""
    from evo.batch import parse_seeds, run_batch
    from nets.errors import InputError

    if (
        args.seed is not None
        or args.generations is not None
        or args.trial_timeout is not None
        or args.overwrite
    ):
        raise InputError(
            "a batch takes neither --seed, --generations, --trial-timeout (set trial_timeout "
            "in the config) nor --overwrite",
            key="--seeds",
        )
    if args.resume:
        out, seeds, config = args.resume, None, None
    else:
        if not args.config or not args.out:
            raise InputError("a batch needs CONFIG and --out DIR", key="--seeds")
        out, seeds, config = args.out, parse_seeds(args.seeds), args.config

    def echo(line: str) -> None:
        print(f"ens3: {line}", file=sys.stderr, flush=True)

    rows = run_batch(
        config,
        out,
        seeds,
        resume=bool(args.resume),
        jobs=parallel["jobs"],
        backend=parallel["backend"],
        scheduler=parallel["scheduler"],
        echo=echo,
    )
    if rows is None:  # Ctrl-C: exit 0 like an interrupted run, resumable with --resume
        return 0
    print(f"{out}: {len(rows)} seeds, summary {Path(out) / 'summary.csv'}")
    return 0
