"""Individuals and reproduction: who is in the population, where they came from.

An individual keeps its id, parent id and generation of birth (age = generation - born)
for the lineage, and its latest evaluation. Reproduction after selection: an individual
drawn k >= 1 survives unchanged and adds k - 1 copies, each varied with its own
generator derived from (run seed, generation, child id), so a child is the same whatever
order children are made in. Co-evolution runs several populations in one run: it passes
each population's index, which joins the generators' keys, and the synapse rule its
nets must obey (see :mod:`evo.variation`). A population split into islands
(:mod:`evo.islands`) is selected island by island, each island's index in that place.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from evo.config import RunConfig
from evo.selection import select
from evo.streams import Stream
from evo.variation import SynapseRule, vary
from nets import Net

VARIATION_STREAM = Stream.VARIATION
SELECTION_STREAM = Stream.SELECTION


@dataclass(frozen=True, kw_only=True)
class Individual:
    id: int
    net: Net
    parent: int | None
    """Id of the individual this one was copied from (None for seed nets)."""
    born: int
    """Generation in which it was created."""
    fitness: float = math.nan
    """Fitness used by selection: ``raw_fitness`` minus the size costs (NaN before
    evaluation or if it failed)."""
    raw_fitness: float = math.nan
    """The weighted fitness terms without size costs; with ``population.reevaluate``
    'average' (and 'elite', for a re-tested elite) the mean over all ``evaluations`` of
    this individual."""
    evaluations: int = 0
    """How many times the individual has been evaluated (``raw_fitness`` covers them)."""
    terms: dict[str, float] = field(default_factory=dict)
    """Mean fitness terms of the latest evaluation (of all of them with 'average' and
    'elite')."""
    error: str | None = None
    """Why the latest evaluation failed, if it did."""
    island: int = 0
    """The island it lives on (``population.islands``; 0 without islands): children are
    born on their parent's island, a migrant on the island it moves to."""

    @property
    def failed(self) -> bool:
        return self.error is not None

    def age(self, generation: int) -> int:
        return generation - self.born


def _key(*words: int, population: int | None) -> list[int]:
    """A seed key, with the population index last (left out for single-population runs).

    numpy's SeedSequence ignores trailing zeros, so population p enters as p + 1: no
    population shares the generators of another or of a single run."""
    return list(words) if population is None else [*words, population + 1]


def variation_rng(
    run_seed: int, generation: int, child_id: int, population: int | None = None
) -> np.random.Generator:
    return np.random.default_rng(
        np.random.SeedSequence(
            _key(run_seed, VARIATION_STREAM, generation, child_id, population=population)
        )
    )


def selection_rng(
    run_seed: int, generation: int, population: int | None = None
) -> np.random.Generator:
    return np.random.default_rng(
        np.random.SeedSequence(_key(run_seed, SELECTION_STREAM, generation, population=population))
    )


def varied_child(
    parent: Individual,
    child_id: int,
    generation: int,
    config: RunConfig,
    *,
    island: int,
    population_index: int | None = None,
    allowed: SynapseRule | None = None,
) -> Individual:
    """A varied copy of ``parent`` born in ``generation`` on ``island``, drawn from the
    child's own generator (``config`` resolved for ``generation``)."""
    net = vary(
        parent.net,
        config.variation,
        config.restrictions,
        config.mode,
        variation_rng(config.seed, generation, child_id, population_index),
        allowed,
    )
    return Individual(id=child_id, net=net, parent=parent.id, born=generation, island=island)


def initial_population(
    seeds: Sequence[Net],
    config: RunConfig,
    *,
    generation: int = 0,
    first_id: int = 1,
    population_index: int | None = None,
    allowed: SynapseRule | None = None,
) -> list[Individual]:
    """Generation 0: every seed net once, then varied copies of the seeds, in turn, up to N;
    with islands, member k lives on island k mod ``population.islands``.

    ``generation`` and ``first_id`` make the same start later in a run (a restart);
    ``population_index`` and ``allowed`` are for co-evolution, see the module doc."""
    resolved = config.at(generation)
    islands = resolved.population.islands
    members = [
        Individual(id=first_id + i, net=net, parent=None, born=generation, island=i % islands)
        for i, net in enumerate(seeds)
    ]
    next_id = first_id + len(members)
    while len(members) < resolved.population.size:
        source = members[(next_id - first_id) % len(seeds)]
        members.append(
            varied_child(
                source,
                next_id,
                generation,
                resolved,
                island=len(members) % islands,
                population_index=population_index,
                allowed=allowed,
            )
        )
        next_id += 1
    return members


def reproduce(
    population: Sequence[Individual],
    counts: Sequence[int],
    generation: int,
    next_id: int,
    config: RunConfig,
    *,
    population_index: int | None = None,
    allowed: SynapseRule | None = None,
) -> tuple[list[Individual], int]:
    """The next population (survivors, then their varied copies) and the next free id.

    ``config`` must be resolved for ``generation`` (the generation being born);
    ``population_index`` and ``allowed`` are for co-evolution, see the module doc.
    """
    survivors = [ind for ind, k in zip(population, counts, strict=True) if k >= 1]
    children = []
    for parent, k in zip(population, counts, strict=True):
        for _ in range(int(k) - 1):
            children.append(
                varied_child(
                    parent,
                    next_id,
                    generation,
                    config,
                    island=parent.island,
                    population_index=population_index,
                    allowed=allowed,
                )
            )
            next_id += 1
    return survivors + children, next_id


def next_generation(
    previous: Sequence[Individual],
    generation: int,
    next_id: int,
    config: RunConfig,
    *,
    share: float = 1.0,
    population_index: int | None = None,
    allowed: SynapseRule | None = None,
) -> tuple[list[Individual], int]:
    """Poisson selection on ``previous`` then reproduction: the members of ``generation``
    and the next free id. ``config`` must be resolved for ``generation``.

    ``share`` of ``population.size`` (and of its bounds) is the target: an island's part
    of the population (:mod:`evo.islands`); ``population_index`` keys the selection
    generator (a co-evolution's population or an island) and, with ``allowed``, the
    variation as in :func:`reproduce`."""
    pop = config.population
    counts = select(
        np.array([ind.fitness for ind in previous]),
        pop.size * share,
        pop.pressure,
        selection_rng(config.seed, generation, population_index),
        method=pop.selection,
        keep_best=pop.keep_best,
        min_size=max(1, math.ceil(pop.min_size * share)),
        max_size=max(1, math.floor(pop.max_size * share)),
    )
    return reproduce(
        previous,
        counts,
        generation,
        next_id,
        config,
        population_index=population_index,
        allowed=allowed,
    )
