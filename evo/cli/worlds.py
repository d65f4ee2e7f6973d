"""``ens3 worlds``: the registered worlds, and one world's interface and fitness terms."""

from __future__ import annotations

import argparse


def register(subparsers: argparse._SubParsersAction) -> None:
    worlds = subparsers.add_parser(
        "worlds", help="list the worlds (or show one: sensors, motors, fitness terms)"
    )
    worlds.add_argument("name", nargs="?", help="a world to show in full")
    worlds.set_defaults(func=cmd_worlds)


def cmd_worlds(args: argparse.Namespace) -> int:
    from evo.tasks import scenario_names, task_terms
    from nets.worlds import world_names, world_spec

    if args.name is None:
        names = world_names()
        width = max(len(name) for name in names)
        for name in names:
            spec = world_spec(name)
            physics = "pybullet" if spec.physics else "physics-free"
            size = f"{len(spec.interface.sensors)} sensors, {len(spec.interface.motors)} motors"
            print(f"{name:<{width}}  {spec.kind:<7}  {physics:<12}  {size}")
        return 0
    spec = world_spec(args.name)
    terms, weights = task_terms(spec.name)
    print(f"world: {spec.name} ({spec.kind}, {'pybullet' if spec.physics else 'physics-free'})")
    print(f"sensors ({len(spec.interface.sensors)}): {', '.join(spec.interface.sensors)}")
    print(f"motors ({len(spec.interface.motors)}): {', '.join(spec.interface.motors)}")
    print(f"fitness terms: {', '.join(terms)}")
    print(f"default weights: {', '.join(f'{k} {v:g}' for k, v in weights.items())}")
    print(f"scenarios: {', '.join(scenario_names(spec.name))}")
    return 0
