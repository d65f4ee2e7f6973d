"""Arguments several commands share, so that they mean the same everywhere."""

from __future__ import annotations

import argparse
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from analysis.bench import parse_settings
from evo.evaluate import BACKENDS
from nets.assignments import parse_assignments
from nets.errors import InputError
from nets.model import Net

WORLD_DEFAULT = "the world the net records (an evolved net's meta, a seed's world parameter)"


def add_world_argument(
    parser: argparse.ArgumentParser, default: str = WORLD_DEFAULT, *, physics: bool = False
) -> None:
    """``--world``, by default the world the net records (see :func:`net_and_world`); the
    help lists the registered worlds (``physics``: pybullet ones), read as the parser is built."""
    from nets.worlds import world_help

    parser.add_argument("--world", default=None, help=world_help(default, physics=physics))


def net_and_world(
    args: argparse.Namespace,
    ref: str | None = None,
    *,
    fallback: str | None = None,
    several: bool = False,
):
    """The command's NET (with ``--param``; with ``several`` NETs only the seeds take it)
    and its world (``--world``, else the one the net records, else ``fallback``)."""
    from nets.resolve import resolve_for_world
    from nets.worlds import seed_world

    ref = ref if ref is not None else args.net
    return resolve_for_world(
        ref,
        args.param if ref.startswith("seed:") or not several else [],
        args.world,
        seed_world=seed_world(args.world) if args.world else None,
        fallback=fallback,
    )


STEPS_HELP = "counted net steps per trial, after the warm-up"


def add_length_arguments(parser: argparse.ArgumentParser, *, steps: int, warmup: int = 20) -> None:
    """``--steps`` (counted net steps, after the warm-up: the meaning of a config's
    ``steps``, in every command) and ``--warmup``."""
    parser.add_argument("--steps", type=int, default=steps, help=f"{STEPS_HELP} (default {steps})")
    parser.add_argument(
        "--warmup",
        type=int,
        default=warmup,
        help=f"net steps before fitness counts (default {warmup})",
    )


def check_trial_options(args: argparse.Namespace) -> None:
    """The trial options a command has (lengths, noise, seed, jobs, repeats, trials) in
    their ranges, or one clear error naming the option."""
    import math

    check_lengths(args)
    noise = getattr(args, "noise", None)
    if noise is not None and not (math.isfinite(noise) and 0 <= noise <= 1):
        raise InputError(f"expected a number between 0 and 1, got {noise}", key="--noise")
    backend = getattr(args, "backend", None)
    if backend in ("dask", "ray"):
        from evo.evaluate import check_backend_installed

        check_backend_installed(backend)
    for flag, low in (("seed", 0), ("jobs", 1), ("repeats", 1), ("trials", 1)):
        value = getattr(args, flag, None)
        if value is not None and value < low:
            raise InputError(f"expected an integer >= {low}, got {value}", key=f"--{flag}")


def check_lengths(args: argparse.Namespace) -> None:
    """``--steps`` >= 1 and ``--warmup`` >= 0, or one clear error naming the option."""
    if args.steps < 1:
        raise InputError(f"expected an integer >= 1, got {args.steps}", key="--steps")
    if args.warmup < 0:
        raise InputError(f"expected an integer >= 0, got {args.warmup}", key="--warmup")


def nets_and_world(args: argparse.Namespace, refs: list[str]) -> tuple[dict, str]:
    """Several NETs (``--param`` applies to each seed) and the one world they run in:
    ``--world``, else the world they all record (an InputError if they record none, or
    different ones)."""
    nets, worlds = {}, set()
    for ref in refs:
        name = ref if ref not in nets else f"{ref}#{len(nets)}"
        nets[name], world = net_and_world(args, ref, several=True)
        worlds.add(world)
    if len(worlds) > 1:
        raise InputError(
            f"the nets record different worlds ({', '.join(sorted(worlds))}); name one with "
            "--world",
            key="--world",
        )
    return nets, worlds.pop()


def add_net_argument(parser: argparse.ArgumentParser, name: str = "net", nargs=None) -> None:
    """The NET argument every command shares: a file or seed:NAME, plus --param."""
    parser.add_argument(
        name,
        nargs=nargs,
        metavar=name.upper(),
        help="net file (YAML) or seed:NAME (see 'ens3 seeds')",
    )
    parser.add_argument(
        "--param",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="seed parameter (repeatable), e.g. --param b=2.4",
    )


INPUT_HELP = "constant value of an input neuron (repeatable; others are 0)"


def add_input_argument(parser: argparse.ArgumentParser, text: str = INPUT_HELP) -> None:
    """``--input ID_OR_LABEL=VALUE``, repeatable: constant input values (read them with
    :func:`input_settings`)."""
    parser.add_argument(
        "--input", action="append", default=[], metavar="ID_OR_LABEL=VALUE", help=text
    )


def input_settings(net: Net, pairs: list[str]) -> dict[str, float]:
    """``--input ID_OR_LABEL=VALUE`` strings as constant input values, inputs only."""
    settings = parse_settings(pairs, "--input")
    for ref in settings:
        if net.neuron(ref).role != "input":
            raise InputError(f"--input {ref!r}: neuron {net.neuron(ref).id} is not an input neuron")
    return settings


def add_trial_options(
    parser: argparse.ArgumentParser,
    *,
    scenarios: list[str],
    trials: tuple[str, int],
    steps: int,
) -> None:
    """The options of commands that run nets in trials (``ens3 evaluate``, ``ens3 prune``):
    world, scenarios, fitness, trials per scenario, lengths, noise, seed, workers."""
    add_world_argument(parser)
    parser.add_argument(
        "--world-option",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="world setting, e.g. rail_clearance=-0.04 or ground=soft (repeatable)",
    )
    parser.add_argument(
        "--scenarios",
        nargs="+",
        default=scenarios,
        metavar="NAME",
        help=f"scenario names or 'all' (default {' '.join(scenarios)})",
    )
    parser.add_argument(
        "--fitness",
        action="append",
        default=[],
        metavar="TERM=WEIGHT",
        help="fitness term and weight (repeatable; default: the world's, forward_distance=1)",
    )
    flag, count = trials
    parser.add_argument(flag, type=int, default=count, help=f"trials per scenario ({count})")
    add_length_arguments(parser, steps=steps)
    parser.add_argument("--noise", type=float, default=0.02, help="sensor/motor noise (0.02)")
    parser.add_argument("--seed", type=int, default=0, help="seed of noise and terrain draws")
    parser.add_argument("--jobs", type=int, default=1, help="parallel workers")
    parser.add_argument("--backend", choices=BACKENDS, default="loky")


def parse_weights(items: list[str]) -> dict[str, float] | None:
    """``--fitness TERM=WEIGHT`` strings as a weight mapping (None: the world's defaults)."""
    return parse_assignments(items, "--fitness", numbers=True) or None


@dataclass(frozen=True)
class TrialChoice:
    """What the options of :func:`add_trial_options` choose in the command's world."""

    scenarios: tuple[str, ...]
    weights: dict[str, float] | None
    """``--fitness`` (None: the world's defaults)."""
    world_options: dict[str, Any]


def read_trial_options(args: argparse.Namespace, nets: Mapping[str, Net]) -> TrialChoice:
    """The scenarios, fitness weights and world options ``args`` name for ``nets`` in
    ``args.world``, each checked against that world (one reader for every trial command)."""
    from evo.netevaluator import check_nets_for_world, resolve_scenarios
    from evo.tasks import check_fitness_terms, check_world
    from sim.world_options import parse_world_options

    check_world(args.world)
    scenarios = resolve_scenarios(args.world, args.scenarios)
    check_nets_for_world(nets, args.world)
    weights = parse_weights(args.fitness)
    check_fitness_terms(args.world, weights or ())
    return TrialChoice(scenarios, weights, parse_world_options(args.world_option))
