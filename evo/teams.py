"""Partner choice in co-evolution: which members of the four populations form each team.

A *team* is one member of each population (fore, middle, hind, coupling), assembled into
one hexapod net and evaluated once (all scenarios and trials). Its fitness is credited
to the members it was made for, and a member's fitness is the mean over the teams that
credit it. Three ways to choose partners (``coevolution.partners``):

* ``best`` - for every member of every population one team: the member with the
  *representatives* of the other three populations (each one's best of the last
  generation; in generation 0 its first seed net). The team credits only the member it
  was made for, so a representative is judged by its own team (the team of all
  representatives), not by the mutants of the other populations that borrowed it.
* ``random`` - one round of random teams: as many teams as the largest population has
  members; every population's members are dealt out in a fresh random order (smaller
  populations deal again), so every member takes part at least once. Each team credits
  all four of its members, as the thesis passed the fitness back to all four runs.
* ``mean`` - ``teams`` (k) such rounds: each member's fitness is its mean over >= k teams.

Identical teams (the same four members) are evaluated once and credit the union of their
members. Everything is a pure function of the member ids and a generator derived from
(run seed, generation, round), so teams do not depend on workers or order.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from evo.streams import Stream

PARTNER_STREAM = Stream.PARTNERS
"""First word after the run seed of partner-choice generators (see evo.population)."""


@dataclass(frozen=True, kw_only=True)
class Team:
    members: tuple[int, ...]
    """Individual id of the member from each population, in population order."""
    credited: tuple[bool, ...]
    """For each population: whether the team's fitness counts for that member."""


def partner_rng(run_seed: int, generation: int, round_index: int) -> np.random.Generator:
    return np.random.default_rng(
        np.random.SeedSequence([run_seed, PARTNER_STREAM, generation, round_index])
    )


def make_teams(
    ids: Sequence[Sequence[int]],
    representatives: Sequence[int],
    partners: str,
    rounds: int,
    run_seed: int,
    generation: int,
) -> list[Team]:
    """The teams of one generation. ``ids``: member ids per population; ``representatives``:
    the id of each population's representative (used by ``best``); ``rounds``: k of ``mean``."""
    if partners == "best":
        teams = best_partner_teams(ids, representatives)
    elif partners in ("random", "mean"):
        count = 1 if partners == "random" else rounds
        teams = [
            team
            for r in range(count)
            for team in random_teams(ids, partner_rng(run_seed, generation, r))
        ]
    else:
        raise ValueError(f"unknown partner choice {partners!r}")
    return merge_identical(teams)


def best_partner_teams(ids: Sequence[Sequence[int]], representatives: Sequence[int]) -> list[Team]:
    """One team per member: the member with the other populations' representatives."""
    teams = []
    for p, members in enumerate(ids):
        for member in members:
            chosen = list(representatives)
            chosen[p] = member
            credited = [False] * len(ids)
            credited[p] = True
            teams.append(Team(members=tuple(chosen), credited=tuple(credited)))
    return teams


def random_teams(ids: Sequence[Sequence[int]], rng: np.random.Generator) -> list[Team]:
    """One round: max(population sizes) teams; each population dealt out in random order."""
    count = max(len(members) for members in ids)
    columns = []
    for members in ids:
        deals = math.ceil(count / len(members))
        order = np.concatenate([rng.permutation(len(members)) for _ in range(deals)])[:count]
        columns.append([members[i] for i in order])
    everyone = (True,) * len(ids)
    return [
        Team(members=tuple(int(column[t]) for column in columns), credited=everyone)
        for t in range(count)
    ]


def merge_identical(teams: Sequence[Team]) -> list[Team]:
    """Teams with the same members become one (first position kept, credits united)."""
    merged: dict[tuple[int, ...], tuple[bool, ...]] = {}
    for team in teams:
        before = merged.get(team.members)
        merged[team.members] = (
            team.credited
            if before is None
            else tuple(a or b for a, b in zip(before, team.credited, strict=True))
        )
    return [Team(members=members, credited=credited) for members, credited in merged.items()]


def credited_teams(teams: Sequence[Team], population: int, member: int) -> list[int]:
    """Indices of the teams whose fitness counts for ``member`` of ``population``."""
    return [
        t
        for t, team in enumerate(teams)
        if team.members[population] == member and team.credited[population]
    ]
