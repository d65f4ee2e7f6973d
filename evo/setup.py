"""Everything checked before a run writes its first byte: world, scenarios, terms, seeds.

:func:`prepare` reads a config file and returns the config, the seed nets and the text
to copy into the run directory, or raises one :class:`~nets.errors.InputError` naming
the file, the key and what was expected.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from evo.config import RunConfig, SeedRef
from evo.configfile import load_config
from evo.tasks import (
    KINEMATIC_WORLDS,
    check_fitness_terms,
    check_world,
    interface_of,
    interface_world,
    scenario_names,
)
from nets import Net, resolve_net
from nets.edit import set_protected
from nets.errors import InputError
from nets.resolve import SEED_PREFIX
from nets.seeds import seed_spec
from nets.yamlio import suggest


@dataclass(frozen=True)
class Prepared:
    config: RunConfig
    seeds: list[Net]
    """Seed nets of a single run (empty for a co-evolution)."""
    config_text: str
    populations: dict[str, list[Net]] = field(default_factory=dict)
    """Seed nets per population of a co-evolution (fore, middle, hind, coupling)."""


def prepare(path: str | Path, overrides: dict[str, Any] | None = None) -> Prepared:
    """Read and fully validate a run config; nothing is written."""
    path = Path(path)
    config = load_config(path, overrides)
    check_semantics(config, file=path)
    text = path.read_text(encoding="utf-8")
    if overrides:
        given = ", ".join(f"{k}={v}" for k, v in overrides.items())
        text = f"# command-line overrides: {given}\n" + text
    if config.coevolution.enabled:
        from evo.coevolution_setup import resolve_populations

        populations = resolve_populations(config, file=path)
        return Prepared(config=config, seeds=[], config_text=text, populations=populations)
    return Prepared(config=config, seeds=resolve_seeds(config, file=path), config_text=text)


def check_semantics(config: RunConfig, *, file: str | Path) -> None:
    """World, scenario and fitness-term names (also re-checked for control.yaml changes)."""
    try:
        check_world(config.world)
    except InputError as err:
        raise InputError(err.message, file=file, key="world") from None
    if config.world_options and config.world in KINEMATIC_WORLDS:
        raise InputError(
            f"world {config.world!r} has no physics, so no world options; remove "
            "'world_options' or choose a pybullet world",
            file=file,
            key="world_options",
        )
    if config.coevolution.enabled and config.population.reevaluate != "always":
        raise InputError(
            "a co-evolution evaluates every team afresh each generation; "
            "population.reevaluate must be 'always'",
            file=file,
            key="population.reevaluate",
        )
    if config.coevolution.enabled and config.population.islands > 1:
        raise InputError(
            "a co-evolution's populations are not split into islands; set population.islands to 1",
            file=file,
            key="population.islands",
        )
    if config.coevolution.enabled and config.prune.evaluations > 0:
        raise InputError(
            "pruning works on one net; a co-evolution's best is a team - "
            "set prune.evaluations to 0",
            file=file,
            key="prune.evaluations",
        )
    known = scenario_names(config.world)
    for index, name in enumerate(config.scenarios):
        if name not in known:
            raise InputError(
                f"unknown scenario {name!r}{suggest(name, known)}; known: {', '.join(known)}",
                file=file,
                key=f"scenarios[{index}]",
            )
    check_fitness_terms(config.world, config.fitness, file=file, key="fitness")


def resolve_seeds(config: RunConfig, *, file: str | Path) -> list[Net]:
    """Build or load every seed net and check it fits the world's sensors and motors."""
    return resolve_refs(config.seeds, world=config.world, key="seeds", file=file)


def resolve_refs(refs: Sequence[SeedRef], *, world: str, key: str, file: str | Path) -> list[Net]:
    """Build or load the nets ``refs`` name (a seed's ``world`` parameter defaults to
    ``world``) and check each has ``world``'s sensors and motors; errors name ``key[i]``."""
    sensors, motors = interface_of(world)
    nets = []
    for index, ref in enumerate(refs):
        where = f"{key}[{index}]"
        params = dict(ref.params)
        try:
            if ref.net.startswith(SEED_PREFIX):
                spec = seed_spec(ref.net[len(SEED_PREFIX) :])
                if "world" in spec.defaults and "world" not in params:
                    params["world"] = (
                        world if world not in KINEMATIC_WORLDS else interface_world(world)
                    )
            elif not Path(ref.net).exists():
                raise InputError(f"net file {ref.net} not found; expected a net file or seed:NAME")
            net = resolve_net(ref.net, params)
        except InputError as err:
            raise InputError(
                err.message,
                file=err.file or file,
                line=err.line,
                key=where if err.file is None else err.key,
            ) from None
        if len(net.inputs) != len(sensors) or len(net.outputs) != len(motors):
            raise InputError(
                f"{ref} has {len(net.inputs)} inputs and {len(net.outputs)} outputs; the "
                f"{world!r} world needs {len(sensors)} and {len(motors)}",
                file=file,
                key=where,
            )
        nets.append(set_protected(net) if ref.frozen else net)
    return nets
