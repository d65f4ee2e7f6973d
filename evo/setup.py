"""Everything checked before a run writes its first byte: world, scenarios, terms, seeds.

:func:`prepare` reads a config file and returns the config, the seed nets and the text
to copy into the run directory, or raises one :class:`~nets.errors.InputError` naming
the file, the key and what was expected.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from evo.coevolution_setup import resolve_populations
from evo.config import RunConfig
from evo.configfile import load_config
from evo.policies import check_policies
from evo.seed_refs import resolve_refs
from evo.tasks import (
    check_fitness_terms,
    check_world,
    scenario_names,
)
from nets import Net
from nets.errors import InputError
from nets.worlds import world_spec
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
        populations = resolve_populations(config, file=path)
        return Prepared(config=config, seeds=[], config_text=text, populations=populations)
    return Prepared(config=config, seeds=resolve_seeds(config, file=path), config_text=text)


def check_semantics(config: RunConfig, *, file: str | Path) -> None:
    """World, scenario and fitness-term names (also re-checked for control.yaml changes)."""
    try:
        check_world(config.world)
    except InputError as err:
        raise InputError(err.message, file=file, key="world") from None
    if config.world_options and not world_spec(config.world).physics:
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
    check_policies(config, file=file)
    check_something_can_change(config, file=file)


def check_something_can_change(config: RunConfig, *, file: str | Path) -> None:
    """Refuse a single run whose seeds are all frozen: new synapses may not end in a
    frozen neuron, so no change could ever reach a motor and every child would act as
    its parent (a run that only measures evaluation noise)."""
    if config.coevolution.enabled or not all(seed.frozen for seed in config.seeds):
        return
    raise InputError(
        "every seed is frozen, and new synapses may not end in a frozen neuron, so "
        "evolution could change nothing a motor sees; unfreeze a seed (a frozen seed "
        "is for a co-evolution's legs, or beside a seed that evolves)",
        file=file,
        key="seeds",
    )


def resolve_seeds(config: RunConfig, *, file: str | Path) -> list[Net]:
    """Build or load every seed net and check it fits the world's sensors and motors."""
    return resolve_refs(config.seeds, world=config.world, key="seeds", file=file)
