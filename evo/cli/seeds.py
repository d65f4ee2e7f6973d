"""``ens3 seeds``: the seed nets and their parameters."""

from __future__ import annotations

import argparse

from nets.seeds import SEEDS


def register(subparsers: argparse._SubParsersAction) -> None:
    seeds = subparsers.add_parser("seeds", help="list the seed nets")
    seeds.set_defaults(func=cmd_seeds)


def cmd_seeds(args: argparse.Namespace) -> int:
    width = max(len(name) for name in SEEDS)
    for spec in SEEDS.values():
        params = ", ".join(f"{k}={v}" for k, v in spec.defaults.items())
        print(f"{spec.name:<{width}}  {spec.description}")
        if params:
            print(f"{'':<{width}}  parameters: {params}")
    return 0
