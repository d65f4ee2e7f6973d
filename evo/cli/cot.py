"""``ens3 cot``: the AMOS MNN's gaits on hexapod:amos (see analysis.amos_study)."""

from __future__ import annotations

import argparse
import csv
from pathlib import Path

from analysis.amos_study import GAITS, plot, summary, sweep, write_table
from evo.cli.args import add_length_arguments, check_trial_options
from nets.errors import InputError


def register(subparsers: argparse._SubParsersAction) -> None:
    cot = subparsers.add_parser(
        "cot", help="AMOS MNN gaits on hexapod:amos: speed, gait indices, cost of transport"
    )
    cot.add_argument("--world", default="hexapod:amos", help="only hexapod:amos (default)")
    cot.add_argument("--grounds", default="hard,soft", help="comma list of hard, soft, loose")
    cot.add_argument("--gaits", default=",".join(f"{g:g}" for g in GAITS), help="mi values")
    cot.add_argument("--repeats", type=int, default=1, help="trials per gait and ground")
    add_length_arguments(cot, steps=500, warmup=200)
    cot.add_argument(
        "--vaam", action="store_true", help="with the VAAM compliance layer (hexapod:amos+vaam)"
    )
    cot.add_argument(
        "--out", required=True, metavar="DIR", help="writes runs.csv, cot.csv, cot.png"
    )
    cot.set_defaults(func=cmd_cot)


def cmd_cot(args: argparse.Namespace) -> int:
    from sim.world import GROUNDS

    if args.world != "hexapod:amos":
        raise InputError(f"--world: only hexapod:amos runs the MNN, got {args.world!r}")
    grounds = tuple(g.strip() for g in args.grounds.split(",") if g.strip())
    for ground in grounds:
        if ground not in GROUNDS:
            raise InputError(f"--grounds: unknown {ground!r}; expected {', '.join(GROUNDS)}")
    try:
        gaits = tuple(float(g) for g in args.gaits.split(","))
    except ValueError as err:
        raise InputError(f"--gaits: expected numbers, got {args.gaits!r}") from err
    check_trial_options(args)
    if args.repeats < 1:
        raise InputError(f"expected an integer >= 1, got {args.repeats}", key="--repeats")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    runs = sweep(
        grounds,
        gaits,
        args.repeats,
        steps=args.steps + args.warmup,
        warmup=args.warmup,
        vaam=args.vaam,
    )
    write_table(runs, out / "runs.csv")
    rows = summary(runs)
    with open(out / "cot.csv", "w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        for row in rows:
            writer.writerow(
                {k: (f"{v:.4g}" if isinstance(v, float) else v) for k, v in row.items()}
            )
    plot(rows, out / "cot.png")
    print(
        f"{'ground':<6} {'vaam':>4} {'mi':>5} {'v m/s':>7} {'P W':>7} {'COT':>7} {'f 1/s':>6} "
        f"{'duty':>5} {'tripod':>7} {'wave':>7} {'drift m':>8} {'K_CTr':>6} {'K_FTi':>6}"
    )
    for r in rows:
        print(
            f"{r['ground']:<6} {'yes' if r['vaam'] else 'no':>4} {r['mi']:5.2f} "
            f"{r['speed']:7.3f} {r['power']:7.2f} "
            f"{r['cot']:7.2f} {r['step_frequency']:6.2f} {r['duty_factor']:5.2f} "
            f"{r['tripod_index']:7.2f} {r['wave_index']:7.2f} {r['lateral']:8.2f} "
            f"{r['stiffness_ctr']:6.2f} {r['stiffness_fti']:6.2f}"
        )
    print(f"wrote {out / 'runs.csv'}, {out / 'cot.csv'}, {out / 'cot.png'}")
    return 0
