"""Co-evolution of three leg controllers and a coupling net (thesis 2.1.4, issue 5).

Four populations - fore, middle and hind leg nets and coupling nets - evolve in
parallel in one run. One generation g::

    control.yaml changes applied                                  (live keys, logged)
    each population = reproduce(select(its previous members))      (g > 0)
    teams = one member of each population (evo.teams: best / random / mean partners)
    each team -> nets.connector.assemble -> one hexapod net, evaluated like a single
        run's individual (all scenarios and trials; trial seeds from (seed, g, team))
    each member's fitness = mean fitness of the teams that credit it - its own costs
    representatives = each population's best; log row, best nets, lineage; checkpoint

Selection, reproduction, variation, evaluation, the run directory, control.yaml,
checkpoints and resume are those of single runs (:class:`evo.run.Evolution`, which this
engine extends). Populations differ only in their index, which joins the keys of their
selection and variation generators, and in the coupling population's synapse rule
(:func:`evo.coevolution_setup.coupling_rule`; it ignores ``restrictions``, which are
about leg nets). Leg nets carry protected interface neurons: evolution may wire them
into the leg, never delete them or give them incoming synapses - those come from the
coupling net.

The run state's ``population`` holds the evaluated teams of the last generation as
individuals (id = team number, net = the assembled hexapod net), so ``best.yaml``, the
replay and ``ens3 status`` show the best hexapod; the populations' members are in
``populations``.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field, replace

import numpy as np

from evo.coevolution_setup import POPULATIONS, coupling_rule
from evo.config import Restrictions, RunConfig
from evo.control import control_text
from evo.population import Individual, initial_population, next_generation
from evo.run import Evolution, lineage_row
from evo.setup import Prepared
from evo.store import LINEAGE_COLUMNS, LOG_COLUMNS, RunState, RunStore
from evo.teams import Team, credited_teams, make_teams
from evo.variation import SynapseRule
from nets import Net
from nets.connector import assemble

POPULATION_COLUMNS = (
    "population",
    "best_fitness",
    "mean_fitness",
    "best_hidden",
    "best_synapses",
    "best_id",
    "best_age",
    "failed",
)
"""Per-population log columns, written as ``<population>_<column>`` after LOG_COLUMNS."""
COEVOLUTION_LOG_COLUMNS = (
    *(c for c in LOG_COLUMNS if c != "island_best"),
    "teams",
    *(f"{p}_{c}" for p in POPULATIONS for c in POPULATION_COLUMNS),
)
"""log.csv of a co-evolution: LOG_COLUMNS describe the teams (the assembled hexapods;
``population`` counts all members), then per population its own statistics."""
COEVOLUTION_LINEAGE_COLUMNS = ("population", *(c for c in LINEAGE_COLUMNS if c != "island"))


@dataclass
class CoevolutionState(RunState):
    """A run state with four populations; ``population`` holds the last generation's teams."""

    member_seeds: dict[str, list[Net]] = field(default_factory=dict)
    """Seed nets per population (leg nets with interface neurons)."""
    populations: dict[str, list[Individual]] = field(default_factory=dict)
    """Members of each population after the last evaluated generation."""
    next_ids: dict[str, int] = field(default_factory=dict)
    """Next free individual id per population."""
    representatives: dict[str, Individual] = field(default_factory=dict)
    """Each population's best of the last generation: the partners of 'best' teams."""


def start_coevolution(prepared: Prepared, out: str) -> tuple[RunStore, CoevolutionState]:
    """Create the run directory of a validated co-evolution config."""
    RunStore.check_new(out)
    store = RunStore(out)
    state = CoevolutionState(
        config=prepared.config,
        base_config=prepared.config,
        seeds=[],
        member_seeds={name: list(nets) for name, nets in prepared.populations.items()},
    )
    text = control_text(prepared.config)
    state.control_text = text
    store.create(state, prepared.config_text, text)
    return store, state


def synapse_rule(population: str, config: RunConfig) -> SynapseRule | None:
    if population == "coupling":
        return coupling_rule(config.coevolution.coupling_mode)
    return None


def breeding_config(population: str, config: RunConfig) -> RunConfig:
    """The config a population's variation uses (coupling nets ignore ``restrictions``)."""
    return replace(config, restrictions=Restrictions()) if population == "coupling" else config


class Coevolution(Evolution):
    """Runs generations of a co-evolution run directory (see the module doc)."""

    state: CoevolutionState
    unit = "team"

    def step(self, generation: int) -> None:
        """Make, evaluate and record one generation of all four populations (then checkpoint)."""
        started = time.perf_counter()
        state = self.state
        config = state.config.at(generation)
        for index, name in enumerate(POPULATIONS):
            state.populations[name] = self.breed(index, name, generation, config)
        if generation == 0:
            state.representatives = {name: state.populations[name][0] for name in POPULATIONS}
        teams = make_teams(
            [[ind.id for ind in state.populations[name]] for name in POPULATIONS],
            [state.representatives[name].id for name in POPULATIONS],
            config.coevolution.partners,
            config.coevolution.teams,
            config.seed,
            generation,
        )
        evaluated_at = time.perf_counter()
        hexapods, evaluations = self.evaluate(
            self.assemble_teams(teams, generation, config), config, generation
        )
        self.seconds_evaluating += time.perf_counter() - evaluated_at
        self.credit(teams, hexapods, config)
        for name in POPULATIONS:
            best = best_of(state.populations[name])
            if best is not None:
                state.representatives[name] = best
        state.population = hexapods
        state.generation = generation
        self.record(generation, config, evaluations, time.perf_counter() - started)
        self.store.save_checkpoint(state)
        self.seconds_total += time.perf_counter() - started

    # ---- the four populations ----------------------------------------------------------
    def breed(self, index: int, name: str, generation: int, config: RunConfig) -> list[Individual]:
        """Generation 0 from the seeds, later ones by selection and reproduction."""
        state = self.state
        breeding = breeding_config(name, config)
        rule = synapse_rule(name, config)
        if generation == 0:
            members = initial_population(
                state.member_seeds[name], breeding, population_index=index, allowed=rule
            )
            state.next_ids[name] = max(ind.id for ind in members) + 1
            return members
        members, state.next_ids[name] = next_generation(
            state.populations[name],
            generation,
            state.next_ids[name],
            breeding,
            population_index=index,
            allowed=rule,
        )
        return members

    def assemble_teams(
        self, teams: list[Team], generation: int, config: RunConfig
    ) -> list[Individual]:
        """Each team as an individual whose net is the assembled hexapod net."""
        state = self.state
        nets = {
            (name, ind.id): ind.net
            for name in POPULATIONS
            for ind in (*state.populations[name], state.representatives[name])
        }
        hexapods = []
        for number, team in enumerate(teams, start=1):
            members = dict(zip(POPULATIONS, team.members, strict=True))
            parts = [nets[(name, member)] for name, member in members.items()]
            net = assemble(*parts, mode=config.coevolution.coupling_mode)
            net = replace(net, meta={**net.meta, "team": members})
            hexapods.append(Individual(id=number, net=net, parent=None, born=generation))
        return hexapods

    @staticmethod
    def charge(raw: float, ind: Individual, config: RunConfig) -> float:
        """A team's fitness: the weighted terms; costs are charged to members, not teams."""
        return raw

    def credit(self, teams: list[Team], hexapods: list[Individual], config: RunConfig) -> None:
        """Each member's fitness: mean over the teams crediting it, minus its own costs."""
        state = self.state
        for index, name in enumerate(POPULATIONS):
            credited = []
            for ind in state.populations[name]:
                own = [hexapods[t] for t in credited_teams(teams, index, ind.id)]
                done = [team for team in own if not team.failed]
                if not done:
                    reason = "; ".join(t.error or "" for t in own) or "in no team"
                    credited.append(
                        replace(ind, fitness=math.nan, raw_fitness=math.nan, terms={}, error=reason)
                    )
                    continue
                terms = {k: float(np.mean([team.terms[k] for team in done])) for k in done[0].terms}
                raw = float(np.mean([team.fitness for team in done]))
                credited.append(
                    replace(
                        ind,
                        fitness=config.cost.charged(raw, ind.net.size),
                        raw_fitness=raw,
                        terms=terms,
                        error=None,
                        evaluations=ind.evaluations + 1,
                    )
                )
            state.populations[name] = credited

    # ---- recording ---------------------------------------------------------------------
    def record(self, generation: int, config: RunConfig, evaluations: int, seconds: float) -> None:
        """The single run's record of the teams, then one line on the populations."""
        super().record(generation, config, evaluations, seconds)
        row = self.state.log_rows[-1]
        self.echo(
            "          "
            + "  ".join(
                f"{name} {row[f'{name}_best_fitness']:.4g} ({row[f'{name}_population']})"
                for name in POPULATIONS
            )
        )

    def extend_row(self, row: dict, generation: int) -> None:
        """Per-population columns; each population's best net to best/POP/ and best-POP.yaml."""
        state = self.state
        row["population"] = sum(len(members) for members in state.populations.values())
        row["best_age"] = None
        row["teams"] = len(state.population)
        for name in POPULATIONS:
            members = state.populations[name]
            alive = [ind for ind in members if not ind.failed]
            best = best_of(members)
            row.update(
                {
                    f"{name}_population": len(members),
                    f"{name}_best_fitness": best.fitness if best else math.nan,
                    f"{name}_mean_fitness": (
                        float(np.mean([ind.fitness for ind in alive])) if alive else math.nan
                    ),
                    f"{name}_best_hidden": best.net.size[0] if best else None,
                    f"{name}_best_synapses": best.net.size[1] if best else None,
                    f"{name}_best_id": best.id if best else None,
                    f"{name}_best_age": best.age(generation) if best else None,
                    f"{name}_failed": len(members) - len(alive),
                }
            )
            if best is not None:
                net = replace(
                    best.net,
                    meta={
                        **best.net.meta,
                        "population": name,
                        "generation": generation,
                        "individual": best.id,
                        "parent": best.parent,
                        "fitness": best.fitness,
                    },
                )
                self.store.save_best(net, generation, name)

    def lineage(self, generation: int) -> list[dict]:
        """Lineage rows of every population's members born in ``generation``."""
        return [
            {"population": name, **lineage_row(ind)}
            for name in POPULATIONS
            for ind in self.state.populations[name]
            if ind.born == generation
        ]

    def write_logs(self) -> None:
        self.store.write_logs(
            self.state,
            list(self.terms),
            COEVOLUTION_LOG_COLUMNS,
            COEVOLUTION_LINEAGE_COLUMNS,
        )


def best_of(members: list[Individual]) -> Individual | None:
    """The member with the highest fitness (the first of equals); None if all failed."""
    alive = [ind for ind in members if not ind.failed]
    return max(alive, key=lambda ind: ind.fitness) if alive else None
