"""Search policies of a single run: a trial budget, size costs switched on late or ramped,
restarts, a parameter phase (ENS3 or CMA-ES) and pruning with a share of the budget.

They are config sections (``budget``, ``cost.start`` / ``plateau`` / ``ramp``,
``restart``, ``parameter_phase``, ``prune.share`` ...). A run that uses none of them has no
:class:`PolicyState` and its loop is the plain one. Otherwise the generation loop
(:class:`evo.run.Evolution`) asks :class:`Policies` through a few calls:

* before a generation: :meth:`Policies.spent` (does a net still fit before the pruning
  reserve?), then :meth:`Policies.plan` - what this generation is (bred as usual, a fresh
  start population, or a CMA-ES generation) after switching costs or the parameter phase
  on when their time has come;
* :meth:`Policies.configure`: the generation's config with the policies applied (cost
  scale, parameters-only mode and its sigmas, merged islands);
* :meth:`Policies.fits`: how many of the nets due for trials still fit in the budget;
* :meth:`Policies.charge`: after every evaluation (a generation's, or a pruning
  candidate's): trials used, the best net recorded, the ``on_evaluation`` callback.

Everything a policy remembers is in :class:`PolicyState`, which the run's checkpoint
carries (CMA-ES's search included: pycma objects pickle), and every decision reads only
that state and the run config, so a run killed and resumed continues exactly as the
uninterrupted one, whatever the number of workers.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from evo.config import RunConfig
from evo.population import Individual
from evo.prune import max_evaluations
from evo.schedule import value_at
from evo.streams import Stream
from nets import Net
from nets.errors import InputError

CMA_SIGMA = 0.3
"""CMA-ES's initial step size in the parameter phase when ``parameter_phase.sigma`` is 0."""
BREED, RESTART, TUNE = "breed", "restart", "tune"
"""What a generation is (:meth:`Policies.plan`)."""

OnEvaluation = Callable[[int, Net, float], None]
"""Called with (trials used so far, net, raw fitness) after every charged evaluation."""


@dataclass(frozen=True)
class RecordedBest:
    """The best net of the generations' evaluations: its individual, the generation whose
    trials scored it (the trials pruning re-runs) and that raw fitness."""

    individual: Individual
    generation: int
    fitness: float


@dataclass(frozen=True)
class Tuning:
    """The CMA-ES parameter phase: the tuned net's layout, the search, the net's id."""

    layout: Any
    """An :class:`evo.cmaes.FixedNet`."""
    search: Any
    """An :class:`evo.cmaes.CmaSearch`."""
    parent: int


@dataclass
class PolicyState:
    """What the policies of a run remember between generations (in the checkpoint)."""

    used: int = 0
    """Trials run so far: every evaluation's, re-evaluations and pruning candidates too."""
    result_fitness: float = -math.inf
    result_net: Net | None = None
    """The run's result so far: the net with the best raw fitness of any evaluation (or,
    after a pruning, the pruned net with its own fitness on the pruning trials)."""
    best: RecordedBest | None = None
    """The best net of the generations' evaluations: what pruning and tuning start from."""
    costs_on: bool = False
    """Whether size costs held back by ``cost.start`` / ``cost.plateau`` apply."""
    cost_scale: float = 1.0
    """``cost.ramp``: the share of the costs charged (updated each structural generation)."""
    plateau_best: float = -math.inf
    plateau_since: int = 0
    restart_best: float = -math.inf
    restart_since: int = 0
    restarts: int = 0
    since_restart: float = -math.inf
    """Best raw fitness evaluated since the last restart (or the start)."""
    parameters_only: bool = False
    """Whether the parameter phase has begun."""
    sigma_progress: float = 0.0
    """``parameter_phase.sigma_end``: how far through the phase (0 to 1) this generation is."""
    merged: bool = False
    """Whether the islands have become one population (``parameter_phase.merge_islands``)."""
    tuning: Tuning | None = None
    """The CMA-ES phase, once begun."""
    before_end: PolicyState | None = None
    """This state as it was before the pruning that ended the run: a resume with a higher
    generation limit continues from it, as the uninterrupted run would have."""

    def record(self, net: Net, fitness: float) -> None:
        """Note an evaluation of ``net``: the result if it scored best so far."""
        if math.isfinite(fitness) and fitness > self.result_fitness:
            self.result_fitness, self.result_net = fitness, net

    def settle(self, net: Net, fitness: float) -> None:
        """Report ``net`` (already evaluated, with this fitness) as the run's result even if
        an earlier net scored higher: a pruned net is reported with its own fitness."""
        self.result_fitness, self.result_net = fitness, net


def uses_policies(config: RunConfig) -> bool:
    """Whether ``config`` asks for any search policy (else the run loop is the plain one)."""
    cost, prune = config.cost, config.prune
    return bool(
        config.budget.trials is not None
        or cost.start > 0
        or cost.plateau > 0
        or cost.ramp
        or config.restart.after > 0
        or config.parameter_phase.share > 0
        or prune.share > 0
        or prune.before_tuning
        or prune.final_share > 0
    )


def check_policies(config: RunConfig, *, file: str | Path) -> None:
    """Combinations of policy keys that cannot work (InputError naming file and key)."""
    if not uses_policies(config):
        return
    phase, prune, cost = config.parameter_phase, config.prune, config.cost

    def refuse(key: str, message: str) -> None:
        raise InputError(message, file=file, key=key)

    if config.coevolution.enabled:
        refuse("coevolution", "search policies (budget, restart, ...) are for single runs only")
    if config.budget.trials is None:
        shares = {
            "cost.start": cost.start > 0,
            "cost.ramp": cost.ramp,
            "parameter_phase.share": phase.share > 0,
            "prune.share": prune.share > 0,
            "prune.final_share": prune.final_share > 0,
        }
        for key, used in shares.items():
            if used:
                refuse(key, "a share of the budget needs budget.trials")
    if phase.optimizer == "cma" and phase.share <= 0:
        refuse("parameter_phase.optimizer", "'cma' needs parameter_phase.share > 0")
    if phase.sigma_end > 0 and phase.optimizer != "ens3":
        refuse("parameter_phase.sigma_end", "applies to parameter_phase.optimizer 'ens3' only")
    if prune.before_tuning and not (phase.optimizer == "cma" and prune.share > 0):
        refuse(
            "prune.before_tuning",
            "needs parameter_phase.optimizer 'cma' and prune.share > 0",
        )
    if prune.final_share > 0 and not prune.before_tuning:
        refuse("prune.final_share", "needs prune.before_tuning (else use prune.share)")
    if prune.share > 0 and prune.evaluations > 0:
        refuse(
            "prune.evaluations",
            "prune.share and prune.evaluations both size the final pruning; set one",
        )
    if prune.share + phase.share >= 1:
        refuse(
            "parameter_phase.share",
            f"parameter_phase.share + prune.share is {phase.share + prune.share:g}; the "
            "structural search needs the rest of the budget (below 1)",
        )
    if phase.optimizer == "cma" and phase.share > 0:
        from evo.cmaes import require_cma

        require_cma(key="parameter_phase.optimizer", file=str(file))


class Policies:
    """The search policies of one run: decisions read the run config and ``state`` only."""

    def __init__(self, run: Any, on_evaluation: OnEvaluation | None = None) -> None:
        self.run = run
        """The run's :class:`~evo.store.RunState` (its config, population and policy state)."""
        self.on_evaluation = on_evaluation
        self.per_net = len(run.config.scenarios) * value_at(run.config.trials, 0)
        """Trials one net costs (scenarios x trials; set for each generation by :meth:`spent`)."""
        self.limit = self.full
        """Trials the current step may use: the budget less the pruning reserve."""

    @property
    def config(self) -> RunConfig:
        return self.run.config

    @property
    def state(self) -> PolicyState:
        return self.run.policy

    # ---- the budget ------------------------------------------------------------------
    @property
    def full(self) -> int:
        """The whole budget (a huge number without ``budget.trials``)."""
        trials = self.config.budget.trials
        return trials if trials is not None else 2**62

    @property
    def structure_end(self) -> float:
        """Trials after which the structural search ends (parameter phase, then pruning)."""
        phase, prune = self.config.parameter_phase, self.config.prune
        return (1.0 - prune.share - phase.share) * self.full

    def end_pruning(self) -> tuple[float, float]:
        """(share of the budget kept back, tolerance) of the pruning that ends the run."""
        prune = self.config.prune
        if prune.before_tuning:
            return prune.final_share, prune.final_tolerance
        return prune.share, prune.tolerance

    def reserve(self) -> int:
        """Trials kept back for the final pruning: what pruning the best net so far can need
        at most, and never more than its share."""
        share, _ = self.end_pruning()
        cap = int(round(share * self.full))
        best = self.state.best
        if cap > 0 and best is not None:
            need = max_evaluations(best.individual.net, self.config.prune.bulk)
            return min(cap, need * self.per_net)
        return cap

    def nets_that_fit(self, wanted: int, limit: int | None = None) -> int:
        """How many of ``wanted`` nets can still be evaluated within ``limit`` trials used
        (default: the current step's)."""
        remaining = (self.limit if limit is None else limit) - self.state.used
        return max(0, min(wanted, remaining // self.per_net))

    def spent(self, generation: int) -> bool:
        """Whether no net of ``generation`` fits before the pruning reserve (sets the step's
        limit and the trials a net costs)."""
        config = self.config.at(generation)
        self.per_net = len(config.scenarios) * config.trials
        self.limit = self.full - self.reserve()
        return self.nets_that_fit(1) == 0

    def fits(self, due: int) -> int:
        """How many of ``due`` nets due for trials (the first, in order) fit in the budget."""
        return self.nets_that_fit(due)

    # ---- a generation ----------------------------------------------------------------
    def plan(self, engine: Any, generation: int) -> str:
        """Switch the costs and the parameter phase on when their time has come; then what
        this generation is: BREED, RESTART (a fresh start population) or TUNE (CMA-ES)."""
        state, config = self.state, self.config
        cost, phase = config.cost, config.parameter_phase
        used = state.used
        if cost.ramp and not state.parameters_only:
            end = self.structure_end
            state.cost_scale = min(1.0, used / end) if end > 0 else 1.0
        elif self.delayed_costs and not state.costs_on:
            share = used / self.limit
            if state.result_fitness > state.plateau_best:
                state.plateau_best, state.plateau_since = state.result_fitness, generation
            stalled = cost.plateau > 0 and generation - state.plateau_since >= cost.plateau
            if (cost.start > 0 and share >= cost.start) or stalled:
                state.costs_on = True
                engine.event(f"generation {generation}: size costs on")
        if phase.share > 0 and not state.parameters_only and used >= self.structure_end:
            self.begin_parameter_phase(engine, generation)
        if state.tuning is not None:
            return TUNE
        if state.parameters_only and phase.sigma_end > 0:
            phase_end = (1.0 - config.prune.share) * self.full
            progress = (used - self.structure_end) / max(1.0, phase_end - self.structure_end)
            state.sigma_progress = min(1.0, progress)
        after = config.restart.after
        if after > 0 and generation > 0:
            best = state.since_restart
            if best > state.restart_best:
                state.restart_best, state.restart_since = best, generation
            elif generation - state.restart_since >= after:
                state.restart_since, state.restart_best = generation, -math.inf
                state.since_restart = -math.inf
                state.restarts += 1
                engine.event(f"generation {generation}: restart {state.restarts}")
                return RESTART
        return BREED

    @property
    def delayed_costs(self) -> bool:
        """Whether the size costs wait for ``cost.start`` or ``cost.plateau``."""
        cost = self.config.cost
        return (cost.start > 0 or cost.plateau > 0) and not cost.ramp

    def begin_parameter_phase(self, engine: Any, generation: int) -> None:
        state, phase = self.state, self.config.parameter_phase
        state.parameters_only = True
        engine.event(f"generation {generation}: parameters only")
        cma = phase.optimizer == "cma"
        if (phase.merge_islands or cma) and self.config.population.islands > 1:
            state.merged = True
            self.run.population = [replace(ind, island=0) for ind in self.run.population]
            engine.event(f"generation {generation}: islands merged")
        if cma:
            net, parent = self.net_to_tune(engine)
            state.tuning = self.start_tuning(net, parent)
            engine.event(
                f"generation {generation}: CMA-ES on individual {parent}'s "
                f"{state.tuning.layout.dimension} weights and biases"
            )

    def configure(self, config: RunConfig) -> RunConfig:
        """A generation's config (``config``, resolved) with the policies applied."""
        state = self.state
        scale = 1.0
        if self.config.cost.ramp:
            scale = state.cost_scale
        elif self.delayed_costs and not state.costs_on:
            scale = 0.0
        changes: dict[str, Any] = {}
        if scale != 1.0:
            changes["cost"] = config.cost.scaled(scale)
        if state.parameters_only:
            changes["mode"] = "parameters"
            changes["variation"] = self.phase_variation(config)
        if state.merged:
            changes["population"] = replace(config.population, islands=1)
        return replace(config, **changes) if changes else config

    def phase_variation(self, config: RunConfig) -> Any:
        """The variation operators of the parameter phase: weight sigma
        ``parameter_phase.sigma`` (or the config's), falling with the bias sigma towards
        ``sigma_end`` over the phase if that is set."""
        phase, variation = self.config.parameter_phase, config.variation
        start = phase.sigma or variation.weight.sigma
        end = phase.sigma_end or start
        factor = (end / start) ** self.state.sigma_progress if start > 0 else 1.0
        return replace(
            variation,
            weight=replace(variation.weight, sigma=start * factor),
            bias=replace(variation.bias, sigma=variation.bias.sigma * factor),
        )

    # ---- charging evaluations ----------------------------------------------------------
    def charge(self, net: Net, fitness: float) -> None:
        """One evaluation of ``net`` (raw fitness ``fitness``) was run: count its trials."""
        self.state.used += self.per_net
        self.state.record(net, fitness)
        if self.on_evaluation is not None:
            self.on_evaluation(self.state.used, net, fitness)

    def evaluated(
        self, population: Sequence[Individual], raw: dict[int, float], generation: int
    ) -> None:
        """A generation's evaluation: ``raw``, this evaluation's raw fitness per evaluated
        id (before any averaging), charged in population order."""
        state = self.state
        for ind in population:
            if ind.id not in raw:
                continue
            fitness = raw[ind.id]
            if math.isfinite(fitness):
                state.since_restart = max(state.since_restart, fitness)
                if fitness > state.result_fitness:
                    state.best = RecordedBest(ind, generation, fitness)
            self.charge(ind.net, fitness)

    # ---- pruning and tuning ------------------------------------------------------------
    def prune_recorded_best(self, engine: Any, tolerance: float, limit: int) -> Any:
        """Prune the best net recorded within ``limit`` trials used, at ``tolerance``; the
        pruned net becomes the run's result. None without a recorded net."""
        best = self.state.best
        if best is None:
            return None
        result = engine.prune_on(
            best.individual,
            best.generation,
            best.fitness,
            self.nets_that_fit(2**62, limit),
            tolerance=tolerance,
            bulk=self.config.prune.bulk,
            on_score=self.charge,
        )
        self.state.settle(result.net, result.fitness)
        return result

    def prune_at_end(self, engine: Any) -> Any:
        """The pruning that ends the run (``prune.share`` / ``final_share``), or None."""
        share, tolerance = self.end_pruning()
        if share <= 0:
            return None
        if self.spent(self.run.generation + 1):  # stopped by the budget: all that is left
            limit = self.full
        else:  # stopped by the generation limit: at most the share
            limit = min(self.full, self.state.used + int(round(share * self.full)))
        return self.prune_recorded_best(engine, tolerance, limit)

    def net_to_tune(self, engine: Any) -> tuple[Net, int]:
        """The net CMA-ES tunes and its individual's id: the recorded best (the population's
        best if nothing is recorded yet), pruned first with ``prune.before_tuning``."""
        state = self.state
        if state.best is None:
            parent = max(self.run.population, key=lambda ind: ind.raw_fitness)
            return parent.net, parent.id
        parent = state.best.individual
        if not self.config.prune.before_tuning:
            return parent.net, parent.id
        share = self.config.prune.share
        limit = min(self.limit, state.used + round(share * self.full))
        result = self.prune_recorded_best(engine, self.config.prune.tolerance, limit)
        engine.event(f"pruned individual {parent.id} for the tuning: {result.summary()}")
        # the pruned net stands in for its parent, on the parent's trials, until a tuned
        # sample beats it
        stand_in = replace(parent, net=result.net)
        state.best = replace(state.best, individual=stand_in, fitness=result.fitness)
        return result.net, parent.id

    def start_tuning(self, net: Net, parent: int) -> Tuning:
        """CMA-ES on ``net``'s weights and biases, from that net's values."""
        from evo.cmaes import CmaSearch, FixedNet

        layout = FixedNet(net)
        seed = np.random.SeedSequence([self.config.seed, Stream.CMA_PHASE])
        sigma0 = self.config.parameter_phase.sigma or CMA_SIGMA
        search = CmaSearch(layout.vector(), sigma0, np.random.default_rng(seed))
        return Tuning(layout=layout, search=search, parent=parent)

    def tuning_members(self, generation: int, next_id: int) -> tuple[list[Individual], list]:
        """One CMA-ES generation's samples as new individuals (children of the tuned net),
        and the vectors to tell."""
        tuning = self.state.tuning
        assert tuning is not None
        vectors = tuning.search.ask()
        members = [
            Individual(
                id=next_id + k, net=tuning.layout.net(x), parent=tuning.parent, born=generation
            )
            for k, x in enumerate(vectors)
        ]
        return members, vectors

    def tell(self, vectors: list, members: list[Individual], raw: dict[int, float]) -> None:
        """The CMA-ES generation's fitness values (not told when the budget cut it short)."""
        tuning = self.state.tuning
        assert tuning is not None
        tuning.search.tell(vectors, [raw.get(ind.id, math.nan) for ind in members])
