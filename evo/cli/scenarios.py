"""``ens3 scenarios`` lists the terrain scenarios; ``ens3 scenarios show NAME`` prints one."""

from __future__ import annotations

import argparse
import json

import numpy as np

from scenarios.model import FEATURE_PARAMS, describe_param


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser("scenarios", help="list terrain scenarios or show one")
    commands = parser.add_subparsers(dest="scenarios_command", metavar="COMMAND")
    show = commands.add_parser("show", help="print a scenario with its resolved parameters")
    show.add_argument("name", metavar="NAME", help="scenario name or YAML file")
    show.add_argument(
        "--seed", type=int, default=0, help="seed for drawing random parameters (default 0)"
    )
    show.add_argument("--json", action="store_true", help="print the resolved scenario as JSON")
    show.set_defaults(func=cmd_show)
    parser.set_defaults(func=cmd_list)


def cmd_list(args: argparse.Namespace) -> int:
    from scenarios import list_scenarios, load_scenario

    names = list_scenarios()
    width = max(len(name) for name in names)
    for name in names:
        scenario = load_scenario(name)
        random = " (random)" if scenario.is_random else ""
        print(f"{name:<{width}}  {scenario.description}{random}")
    return 0


def cmd_show(args: argparse.Namespace) -> int:
    from scenarios import load_scenario

    scenario = load_scenario(args.name)
    resolved = scenario.resolve(np.random.default_rng(args.seed))
    if args.json:
        print(json.dumps(resolved.as_dict()))
        return 0
    print(f"{scenario.name}: {scenario.description}")
    if scenario.figure:
        print(f"  after thesis {scenario.figure}")
    print(f"  source: {scenario.source}")
    print(f"  friction: {describe_param(scenario.friction)} -> {resolved.friction:g}")
    if not scenario.features:
        print("  features: none (flat ground)")
    for feature, drawn in zip(scenario.features, resolved.features, strict=True):
        print(f"  {feature.kind}:")
        for key in (
            *FEATURE_PARAMS[feature.kind],
            *(k for k in drawn.params if k not in FEATURE_PARAMS[feature.kind]),
        ):
            written = feature.params.get(key)
            origin = describe_param(written) if written is not None else "default"
            print(f"    {key:<8} {drawn.params[key]:<10.6g} ({origin})")
    print(f"  (random parameters drawn with --seed {args.seed})" if scenario.is_random else "")
    return 0
