"""Island populations: the population split into ``population.islands`` separate searches.

Each island is selected on its own (its share of the population size, its own elites,
its own selection generator keyed by the island's index) and its children stay on it.
Every ``population.migration_interval`` generations each island i receives a copy of the
best net of island i - 1 (a ring: the last island's best moves to island 0), born this
generation and evaluated like any newcomer. A search stuck early on one island is thus
neither alone (the others go on) nor lost for good (a better net arrives by migration).
With one island this is plain ENS3 selection and reproduction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from evo.config import RunConfig
from evo.population import Individual, next_generation


@dataclass(frozen=True)
class Migration:
    """One net copied from the best of ``source`` island onto island ``target``."""

    source: int
    target: int
    emigrant: Individual
    """The source island's best (in the previous generation)."""
    newcomer: int
    """Id of the copy on the target island."""

    def __str__(self) -> str:
        return (
            f"migration: island {self.source} best (individual {self.emigrant.id}, "
            f"fitness {self.emigrant.fitness:.4g}) -> island {self.target} as {self.newcomer}"
        )


def on_islands(population: Sequence[Individual], islands: int) -> list[list[Individual]]:
    """The members of each island, in population order (all of them for one island)."""
    if islands == 1:
        return [list(population)]
    groups: list[list[Individual]] = [[] for _ in range(islands)]
    for ind in population:
        groups[ind.island].append(ind)
    return groups


def island_best(members: Sequence[Individual]) -> Individual | None:
    """The fittest evaluated member (the first of equals), None if all failed."""
    alive = [ind for ind in members if math.isfinite(ind.fitness)]
    return max(alive, key=lambda ind: ind.fitness) if alive else None


def migration_due(generation: int, config: RunConfig) -> bool:
    """Whether islands exchange their best nets in ``generation``."""
    pop = config.population
    return pop.islands > 1 and generation > 0 and generation % pop.migration_interval == 0


def breed(
    previous: Sequence[Individual], generation: int, next_id: int, config: RunConfig
) -> tuple[list[Individual], int, list[Migration]]:
    """The population of ``generation`` (island by island, each followed by its newcomer
    if migration is due), the next free id and the migrations made.

    ``config`` must be resolved for ``generation``."""
    islands = config.population.islands
    if islands == 1:
        members, next_id = next_generation(previous, generation, next_id, config)
        return members, next_id, []
    groups = on_islands(previous, islands)
    migrate = migration_due(generation, config)
    bests = [island_best(group) for group in groups] if migrate else []
    population: list[Individual] = []
    migrations: list[Migration] = []
    for island, group in enumerate(groups):
        if group:
            members, next_id = next_generation(
                group, generation, next_id, config, share=1 / islands, population_index=island
            )
            population.extend(members)
        source = (island - 1) % islands
        emigrant = bests[source] if migrate else None
        if emigrant is not None:
            population.append(
                Individual(
                    id=next_id,
                    net=emigrant.net,
                    parent=emigrant.id,
                    born=generation,
                    island=island,
                )
            )
            migrations.append(Migration(source, island, emigrant, next_id))
            next_id += 1
    return population, next_id, migrations
