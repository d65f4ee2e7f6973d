"""ENS3 through the project's own engine: a run config built in code, :class:`evo.run.Evolution`.

The run lives in a temporary run directory (the engine checkpoints every generation).
:class:`BudgetedEvolution` changes the engine's loop at the budget only: it evaluates no
more of a generation than still fits (the last generation may be cut short), hands
every evaluation to the benchmark's recorder (the engine's raw fitness, without size
costs, like every other method's), switches the size costs on when
``cost_start`` / ``cost_plateau`` say so, restarts a stalled population
(``restart_after``), switches to the engine's parameters-only mode for the last
``parameter_phase`` of the budget before pruning (or, with ``parameter_optimizer: cma``,
hands the best net's weights to CMA-ES: a hybrid) and, with ``prune_share``, ends by
pruning the best net seen (:mod:`evo.prune`) and reporting the pruned net
(``prune_before_tuning``: prunes before the tuning instead, and with ``final_prune_share``
once more after it). Whether survivors are evaluated again is the engine's
``population.reevaluate``, and whether the population is split into islands its
``population.islands``; every trial run is charged to the budget.

Operator settings are configs/quickstart.yaml's except where a field says otherwise
(tuned on seeds 101-110, not the table's; compare.md's notes list what was tried); for
a larger interface (the hexapod's 24 sensors and 18 motors) the per-pair insertion
probabilities are scaled so that a variation adds as many synapses and neurons on
average as on the rail leg.
"""

from __future__ import annotations

import math
import tempfile
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.peers.cma_adapter import CmaSearch, FixedNet
from benchmarks.peers.common import BenchTask, Scorer
from evo.config import (
    BiasChange,
    Cost,
    DeleteNeuron,
    DeleteSynapse,
    InsertNeuron,
    InsertSynapse,
    Population,
    RunConfig,
    SeedRef,
    Variation,
    WeightChange,
)
from evo.evaluate import TrialReport
from evo.population import Individual, initial_population
from evo.prune import PruneResult, max_evaluations
from evo.run import Evolution, due_for_trials, start_run
from evo.schedule import Schedule
from evo.setup import Prepared, check_semantics
from evo.streams import Stream
from nets import Net, Synapse
from nets.seeds.basic import empty
from nets.worlds import interface_for, seed_world

DIRECT_SEED_STREAM = Stream.DIRECT_SEED
"""SeedSequence word of the 'direct' seed net's weights (apart from the engine's streams)."""

CMA_PHASE_STREAM = Stream.CMA_PHASE
"""SeedSequence word of the CMA parameter phase's samples (apart from the engine's streams)."""

CMA_PHASE_SIGMA = 0.3
"""CMA-ES's initial step size in the parameter phase when ``parameter_sigma`` is 0."""

PARAMETER_OPTIMIZERS = ("ens3", "cma")
"""Values of ``Ens3Settings.parameter_optimizer``."""

CONFIG_SOURCE = "<benchmarks/compare.py>"
"""Stands in for a config file name in the engine's error messages."""


@dataclass(frozen=True, kw_only=True)
class Ens3Settings:
    """ENS3 settings for the benchmark (quickstart's unless noted)."""

    population_size: int = 20
    """Target population size N (quickstart: 30; at these small budgets more generations
    of a smaller population did better in a 2-seed trial on rail:hind)."""
    initial_population_size: int = 0
    """If larger than ``population_size``: generation 0 has this many nets (varied copies of
    the seed net, a wider first sample of structures), later generations
    ``population_size`` (a ``population.size`` schedule)."""
    pressure: float = 1.0
    """Selection pressure gamma (quickstart: 0.55; tuned with ``population_size``)."""
    keep_best: int = 2
    """Elitism."""
    weight_probability: float = 0.3
    weight_sigma: float = 0.7
    """Quickstart's sigma schedule runs 1.0 -> 0.5; these short runs use its middle."""
    bias_probability: float = 0.2
    bias_sigma: float = 0.5
    new_synapses_per_variation: float = 1.7
    """Mean synapses an insertion adds: 0.08 per allowed pair on the rail leg (21 pairs)."""
    insert_synapse_sigma: float = 1.5
    new_neurons_per_variation: float = 0.28
    """Mean neurons an insertion adds: 0.04 per neuron on the rail leg (7 neurons)."""
    connectivity: float = 0.5
    """Chance of each synapse to and from a new neuron (ens3-cost: 0.25)."""
    max_hidden: int = 4
    """Quickstart: 5 (ens3-cost: 2)."""
    delete_synapse_probability: float = 0.04
    delete_neuron_probability: float = 0.04
    cost_neuron: float = 0.0
    """ENS3's size cost per hidden neuron, used by its selection only: the benchmark
    records the fitness without it, like every other method's."""
    cost_synapse: float = 0.0
    """ENS3's size cost per synapse (selection only, as ``cost_neuron``)."""
    cost_relative: bool = False
    """``cost.relative``: the costs as shares of the raw fitness (a synapse at 0.01 must buy
    1 % more fitness), so a poor early net pays little for growing."""
    cost_ramp: bool = False
    """If true, the size costs rise linearly from zero at the start to their full value
    where the structural search ends (before the parameter phase and pruning): a net pays
    little for growing early and much for its size late. ``cost_start`` and
    ``cost_plateau`` then do not apply."""
    cost_start: float = 0.0
    """Share of the budget after which the size costs apply (0: from the start). The
    thesis let nets grow freely first and switched costs on later."""
    cost_plateau: int = 0
    """If > 0, the costs also switch on once the best raw fitness has not improved for
    this many generations (whichever of this and ``cost_start`` comes first)."""
    reevaluate: str = "never"
    """``population.reevaluate``: survivors re-evaluated every generation ('always',
    EvoSun), re-evaluated and averaged ('average'), never ('never': each net costs
    its trials once, so the budget buys about twice as many new nets; best on the tuning
    seeds), or only the ``keep_best`` elites, averaged ('elite'). Every trial counts
    against the budget either way."""
    prune_share: float = 0.0
    """Most of the budget kept back for pruning the best net at the end (0: no pruning):
    evolution stops when what is left is what pruning the best net so far can need at
    most (:func:`evo.prune.max_evaluations`), or this share, whichever is less; then
    :func:`evo.prune.prune_net`
    removes hidden neurons and synapses of the best net seen, scoring each candidate on
    the trials of that net's own evaluation (every candidate's trials are charged to the
    budget and recorded). The run reports the pruned net with its own fitness on those
    trials, even where the unpruned net scored higher."""
    prune_tolerance: float = 0.02
    """A removal is kept if the fitness drops by at most this share of the best net's."""
    prune_bulk: bool = True
    """Try the weakest half, quarter, ... of the synapses at once before single ones."""
    restart_after: int = 0
    """If > 0: once the best raw fitness of the population (since its start or last
    restart) has not improved for this many generations, the population is replaced by
    a fresh start population (the seed net and varied copies of it, as generation 0),
    as CMA-ES restarts itself. The best net seen stays the run's result (the recorder
    keeps it); the fresh nets cost their trials as any."""
    parameter_phase: float = 0.0
    """Share of the budget spent last on weights and biases only (0: off): once
    1 - ``prune_share`` - ``parameter_phase`` of the budget is used, the run switches to the
    engine's parameters-only mode (``mode: parameters``: no structural operators), EvoSun's
    structure first, then parameter tuning. Pruning, if any, follows as usual."""
    parameter_sigma: float = 0.0
    """If > 0: the weight sigma of the parameter phase (0: ``weight_sigma`` unchanged); with
    ``parameter_optimizer: cma`` CMA-ES's initial step size (0: 0.3)."""
    parameter_sigma_end: float = 0.0
    """If > 0 (with ``parameter_optimizer: ens3``): the weight sigma falls geometrically
    over the parameter phase, from ``parameter_sigma`` (or ``weight_sigma``) to this, and
    the bias sigma by the same factor: coarse steps first, fine ones last, as CMA-ES's
    step size shrinks near an optimum. 0: constant."""
    prune_before_tuning: bool = False
    """With ``parameter_optimizer: cma`` and ``prune_share``: grow, prune, tune. When the
    structural search ends, the best net recorded is pruned at once (at most
    ``prune_share`` of the budget, tolerance ``prune_tolerance``) and CMA-ES tunes the
    pruned net for the rest of the budget; the run reports the best tuned net (or the
    pruned net, if no sample beat it) with its own fitness. There is no pruning at the end."""
    final_prune_share: float = 0.0
    """With ``prune_before_tuning``: most of the budget kept back to prune the best tuned net
    once more at the end (as ``prune_share`` does without it), with tolerance
    ``final_prune_tolerance``; the run reports that net with its own fitness. 0: off."""
    final_prune_tolerance: float = 0.0
    """A removal from the tuned net is kept if its fitness drops by at most this share
    (0: only removals that cost it nothing on its own trials)."""

    parameter_optimizer: str = "ens3"
    """Who tunes the weights in the parameter phase: 'ens3' (the engine's parameters-only
    mode) or 'cma': a hybrid, ENS3's structure search followed by CMA-ES (pycma) on the
    weights and biases of the best net recorded so far, its structure fixed, starting
    from that net's own values. CMA-ES's nets are evaluated, charged and recorded as the
    engine's (the same trials), so pruning follows as usual."""
    islands: int = 1
    """``population.islands``: the population split into this many islands, each selected
    on its own (1: one population)."""
    migration_interval: int = 10
    """``population.migration_interval``: generations between the islands' exchanges of
    their best nets."""
    merge_islands: bool = False
    """With islands and a parameter phase: the islands become one population when the phase
    begins, so the tuning is spent on the best structures found by any island."""
    seed_net: str = "empty"
    """'empty' (the thesis' start: no synapses) or 'direct': as NEAT's full_direct
    start, generation 0 is ``population_size`` seed nets, each with every input wired to
    every output and its own weights N(0, ``insert_synapse_sigma``) from the run seed."""

    def __post_init__(self) -> None:
        if self.parameter_optimizer not in PARAMETER_OPTIMIZERS:
            raise ValueError(
                f"unknown parameter_optimizer {self.parameter_optimizer!r}; expected one of "
                + ", ".join(repr(name) for name in PARAMETER_OPTIMIZERS)
            )
        if self.parameter_optimizer == "cma" and self.parameter_phase <= 0:
            raise ValueError("parameter_optimizer 'cma' needs parameter_phase > 0")
        if self.parameter_sigma_end > 0 and self.parameter_optimizer != "ens3":
            raise ValueError("parameter_sigma_end applies to parameter_optimizer 'ens3' only")
        if self.prune_before_tuning and not (
            self.parameter_optimizer == "cma" and self.prune_share > 0 and self.parameter_phase > 0
        ):
            raise ValueError(
                "prune_before_tuning needs parameter_optimizer 'cma', prune_share > 0 and "
                "parameter_phase > 0"
            )
        if self.final_prune_share > 0 and not self.prune_before_tuning:
            raise ValueError("final_prune_share needs prune_before_tuning")

    def end_pruning(self) -> tuple[float, float]:
        """(share of the budget kept back, tolerance) of the pruning that ends the run:
        ``prune_share`` / ``prune_tolerance``, or with ``prune_before_tuning`` (whose
        ``prune_share`` goes before the tuning) ``final_prune_share`` /
        ``final_prune_tolerance``; a share of 0: none."""
        if self.prune_before_tuning:
            return self.final_prune_share, self.final_prune_tolerance
        return self.prune_share, self.prune_tolerance


def seed_nets(task: BenchTask, settings: Ens3Settings, seed: int) -> list[Net]:
    """The start net of a run: the empty net, or the empty net wired input -> output."""
    if settings.seed_net == "empty":
        return [empty(seed_world(task.world))]
    if settings.seed_net == "direct":
        return [
            direct_seed(task.world, settings.insert_synapse_sigma, seed, k)
            for k in range(settings.population_size)
        ]
    raise ValueError(f"unknown seed_net {settings.seed_net!r}; expected 'empty' or 'direct'")


def direct_seed(world: str, sigma: float, seed: int, index: int = 0) -> Net:
    """The empty net of ``world`` with every input wired to every output (weights N(0, sigma)).

    The weights come from (run seed, ``index``): each seed net of a run has its own."""
    net = empty(seed_world(world))
    rng = np.random.default_rng(np.random.SeedSequence([seed, DIRECT_SEED_STREAM, index]))
    synapses = tuple(
        Synapse(source.id, target.id, float(rng.normal(0.0, sigma)))
        for target in net.outputs
        for source in net.inputs
    )
    return replace(net, synapses=synapses, name="direct", meta={"seed": "direct"})


def run_config(task: BenchTask, settings: Ens3Settings, seed: int) -> RunConfig:
    """The ENS3 run config of a benchmark task (what a YAML file would hold)."""
    sensors, motors = interface_for(task.world)
    neurons = len(sensors) + len(motors)
    pairs = neurons * len(motors)  # allowed (source, target) pairs of the empty seed
    return RunConfig(
        world=task.world,
        seeds=(SeedRef(net="seed:empty"),),  # replaced by the net of ``seed_net`` in run()
        scenarios=task.scenarios,
        steps=task.steps,
        warmup=task.warmup,
        trials=task.trials,
        noise=task.noise,
        seed=seed,
        generations=None,
        fitness=dict(task.weights),
        cost=Cost(neuron=0.0, synapse=0.0) if delayed_costs(settings) else full_costs(settings),
        population=Population(
            size=population_sizes(settings),
            pressure=settings.pressure,
            keep_best=settings.keep_best,
            reevaluate=settings.reevaluate,
            islands=settings.islands,
            migration_interval=settings.migration_interval,
        ),
        variation=Variation(
            weight=WeightChange(
                probability=settings.weight_probability, sigma=settings.weight_sigma, limit=20.0
            ),
            bias=BiasChange(
                probability=settings.bias_probability, sigma=settings.bias_sigma, limit=10.0
            ),
            insert_synapse=InsertSynapse(
                probability=min(1.0, settings.new_synapses_per_variation / pairs),
                sigma=settings.insert_synapse_sigma,
            ),
            insert_neuron=InsertNeuron(
                probability=min(1.0, settings.new_neurons_per_variation / neurons),
                connectivity=settings.connectivity,
                max_hidden=settings.max_hidden,
                sigma=settings.insert_synapse_sigma,
            ),
            delete_synapse=DeleteSynapse(probability=settings.delete_synapse_probability),
            delete_neuron=DeleteNeuron(probability=settings.delete_neuron_probability),
        ),
    )


def population_sizes(settings: Ens3Settings) -> int | Schedule:
    """``population.size``: a schedule from ``initial_population_size`` at generation 0 to
    ``population_size`` from generation 1, or just ``population_size``."""
    if settings.initial_population_size > settings.population_size:
        return Schedule(((0, settings.initial_population_size), (1, settings.population_size)))
    return settings.population_size


def full_costs(settings: Ens3Settings, scale: float = 1.0) -> Cost:
    """The size costs of ``settings``, times ``scale`` (``cost_ramp``)."""
    return Cost(
        neuron=settings.cost_neuron * scale,
        synapse=settings.cost_synapse * scale,
        relative=settings.cost_relative,
    )


def parameter_config(config: RunConfig, settings: Ens3Settings) -> RunConfig:
    """``config`` in the engine's parameters-only mode (see ``parameter_phase``), with the
    phase's sigmas at its start."""
    return replace(phase_sigmas(config, settings, 0.0), mode="parameters")


def phase_sigmas(config: RunConfig, settings: Ens3Settings, progress: float) -> RunConfig:
    """``config`` with the parameter phase's sigmas at ``progress`` (0 to 1) of the phase:
    weight sigma ``parameter_sigma`` (or ``weight_sigma``) and bias sigma ``bias_sigma``,
    both falling towards ``parameter_sigma_end`` if it is set (constant otherwise)."""
    start = settings.parameter_sigma or settings.weight_sigma
    end = settings.parameter_sigma_end or start
    factor = (end / start) ** progress
    variation = replace(
        config.variation,
        weight=replace(config.variation.weight, sigma=start * factor),
        bias=replace(config.variation.bias, sigma=settings.bias_sigma * factor),
    )
    return replace(config, variation=variation)


def delayed_costs(settings: Ens3Settings) -> bool:
    """Whether the run starts without its size costs (switched on later)."""
    costs = settings.cost_neuron > 0 or settings.cost_synapse > 0
    return costs and (settings.cost_start > 0 or settings.cost_plateau > 0 or settings.cost_ramp)


class BudgetedEvolution(Evolution):
    """The engine's loop, evaluating no more than the budget allows and recording each net."""

    def __init__(
        self,
        *args: Any,
        scorer: Scorer,
        task: BenchTask,
        settings: Ens3Settings,
        **kwargs: Any,
    ) -> None:
        super().__init__(*args, **kwargs)
        self.scorer = scorer
        self.task = task
        self.settings = settings
        self.latest: dict[int, float] = {}
        self.costs_on = not delayed_costs(settings)
        self.full_budget = self.scorer.budget.limit
        """The whole budget (run() lowers ``budget.limit`` by pruning's reserve)."""
        self.parameters_only = False
        """Whether the parameter phase (``parameter_phase``) has begun."""
        self.plateau_best = -math.inf
        self.plateau_since = 0
        self.restart_best = -math.inf
        self.restart_since = 0
        self.restarts = 0
        self.since_restart = -math.inf
        """Best raw fitness evaluated since the last restart (or the start)."""
        self.best: RecordedBest | None = None
        """The recorder's best net, with the evaluation that scored it."""
        self.cma: CmaPhase | None = None
        """The CMA-ES parameter phase, once begun (``parameter_optimizer: cma``)."""

    def evaluate(
        self, population: list[Individual], config: RunConfig, generation: int
    ) -> tuple[list[Individual], int]:
        due = [ind.id for ind in due_for_trials(population, config)]
        fits = self.scorer.budget.nets_that_fit(len(due), self.task)
        if fits < len(due):  # the last generation: only those that still fit are evaluated
            dropped = set(due[fits:])
            population = [ind for ind in population if ind.id not in dropped]
            due = due[:fits]
        self.latest: dict[int, float] = {}
        evaluated, trials = super().evaluate(population, config, generation)
        for individual in evaluated:
            if individual.id in self.latest:
                # the benchmark's fitness: this evaluation's, without size costs
                self.scorer.budget.used += self.task.trials_per_net
                raw = self.latest[individual.id]
                if math.isfinite(raw):
                    self.since_restart = max(self.since_restart, raw)
                if math.isfinite(raw) and raw > self.scorer.recorder.best_fitness:
                    self.best = RecordedBest(individual, generation, raw)
                self.scorer.recorder.add(self.scorer.budget.used, individual.net, raw)
        return evaluated, trials

    def prune_recorded_best(self, tolerance: float) -> PruneResult | None:
        """Prune the best net recorded with what is left of the budget (see prune_share) at
        ``tolerance``, and settle the recorder on the pruned net."""
        if self.best is None:
            return None
        best = self.best
        budget, task, recorder = self.scorer.budget, self.task, self.scorer.recorder

        def charge(net: Net, fitness: float) -> None:
            budget.used += task.trials_per_net
            recorder.add(budget.used, net, fitness)

        result = self.prune_on(
            best.individual,
            best.generation,
            best.fitness,
            budget.nets_that_fit(budget.remaining, task),
            tolerance=tolerance,
            bulk=self.settings.prune_bulk,
            on_score=charge,
        )
        recorder.settle(result.net, result.fitness)
        return result

    def _fitness(
        self,
        ind: Individual,
        reports: list[TrialReport],
        weights: dict[str, float],
        config: RunConfig,
    ) -> tuple[float, dict[str, float], str | None]:
        """The engine's raw fitness of one evaluation, noted for the recorder."""
        raw, terms, error = super()._fitness(ind, reports, weights, config)
        self.latest[ind.id] = raw
        return raw, terms, error

    def step(self, generation: int) -> None:
        """One engine generation, switching the size costs on when their time has come."""
        settings = self.settings
        # trials after which the structural search ends (parameter phase, then pruning)
        structure_end = (1.0 - settings.prune_share - settings.parameter_phase) * self.full_budget
        used = self.scorer.budget.used
        if settings.cost_ramp and not self.parameters_only:
            scale = min(1.0, used / structure_end) if structure_end > 0 else 1.0
            self.state.config = replace(self.state.config, cost=full_costs(settings, scale))
        elif delayed_costs(settings) and not self.costs_on:
            share = self.scorer.budget.used / self.scorer.budget.limit
            best = self.scorer.recorder.best_fitness
            if best > self.plateau_best:
                self.plateau_best, self.plateau_since = best, generation
            stalled = settings.cost_plateau > 0 and (
                generation - self.plateau_since >= settings.cost_plateau
            )
            if (settings.cost_start > 0 and share >= settings.cost_start) or stalled:
                self.costs_on = True
                self.state.config = replace(self.state.config, cost=full_costs(settings))
                self.event(f"generation {generation}: size costs on")
        if settings.parameter_phase > 0 and not self.parameters_only:
            if used >= structure_end:
                self.parameters_only = True
                self.state.config = parameter_config(self.state.config, settings)
                self.event(f"generation {generation}: parameters only")
                cma = settings.parameter_optimizer == "cma"
                if (settings.merge_islands or cma) and settings.islands > 1:
                    self.merge_islands()
                    self.event(f"generation {generation}: islands merged")
                if cma:
                    self.cma = self.start_cma(*self.net_to_tune())
                    self.event(
                        f"generation {generation}: CMA-ES on individual {self.cma.parent}'s "
                        f"{self.cma.layout.dimension} weights and biases"
                    )
        if self.cma is not None:
            self.cma_step(generation)
            return
        if self.parameters_only and settings.parameter_sigma_end > 0:
            phase_end = (1.0 - settings.prune_share) * self.full_budget
            progress = (used - structure_end) / max(1.0, phase_end - structure_end)
            self.state.config = phase_sigmas(self.state.config, settings, min(1.0, progress))
        if settings.restart_after > 0 and generation > 0:
            best = self.since_restart
            if best > self.restart_best:
                self.restart_best, self.restart_since = best, generation
            elif generation - self.restart_since >= settings.restart_after:
                self.restart_since, self.restart_best = generation, -math.inf
                self.since_restart = -math.inf
                self.restarts += 1
                self.event(f"generation {generation}: restart {self.restarts}")
                self.fresh_start(generation)
                return
        super().step(generation)

    def merge_islands(self) -> None:
        """One population from here on: every member moves to island 0 and selection
        compares them all (see ``merge_islands``)."""
        state = self.state
        state.population = [replace(ind, island=0) for ind in state.population]
        population = replace(state.config.population, islands=1)
        state.config = replace(state.config, population=population)

    def fresh_start(self, generation: int) -> None:
        """Generation ``generation`` as a new start population (see ``restart_after``):
        generation 0's make-up (:func:`evo.population.initial_population`) with new ids and
        this generation's variation streams."""
        state = self.state
        members = initial_population(
            state.seeds, state.config, generation=generation, first_id=state.next_id
        )
        state.next_id = max(ind.id for ind in members) + 1
        self.adopt(members, generation)

    def adopt(self, members: list[Individual], generation: int) -> list[Individual]:
        """Evaluate ``members`` as generation ``generation``'s population, record and
        checkpoint it (a generation made outside the engine's breeding); the evaluated."""
        state = self.state
        config = state.config.at(generation)
        population, evaluations = self.evaluate(members, config, generation)
        state.population = population
        state.generation = generation
        self.record(generation, config, evaluations, 0.0)
        self.store.save_checkpoint(state)
        return population

    def net_to_tune(self) -> tuple[Net, int]:
        """The net the CMA-ES phase tunes and its individual's id: the recorded best (the
        population's best if nothing is recorded yet), pruned first with
        ``prune_before_tuning`` (pruning charged to at most ``prune_share`` of the budget)."""
        if self.best is None:
            parent = max(self.state.population, key=lambda ind: ind.raw_fitness)
            return parent.net, parent.id
        parent = self.best.individual
        if not self.settings.prune_before_tuning:
            return parent.net, parent.id
        budget = self.scorer.budget
        limit = budget.limit
        budget.limit = min(limit, budget.used + round(self.settings.prune_share * self.full_budget))
        # the recorder is settled on the pruned net, and only the tuning's samples follow, so
        # the run's result is the best of those and the pruned net (see prune_before_tuning)
        result = self.prune_recorded_best(self.settings.prune_tolerance)
        budget.limit = limit
        assert result is not None
        self.event(f"pruned individual {parent.id} for the tuning: {result.summary()}")
        # the pruned net stands in for its parent, on the parent's trials, until a tuned
        # sample beats it (what final_prune_share prunes)
        stand_in = replace(parent, net=result.net)
        self.best = replace(self.best, individual=stand_in, fitness=result.fitness)
        return result.net, parent.id

    def start_cma(self, net: Net, parent: int) -> CmaPhase:
        """CMA-ES on ``net``'s weights and biases, from that net's values."""
        layout = FixedNet(net)
        seed = np.random.SeedSequence([self.state.config.seed, CMA_PHASE_STREAM])
        sigma0 = self.settings.parameter_sigma or CMA_PHASE_SIGMA
        search = CmaSearch(layout.vector(), sigma0, np.random.default_rng(seed))
        return CmaPhase(layout=layout, search=search, parent=parent)

    def cma_step(self, generation: int) -> None:
        """One CMA-ES generation as an engine generation: its samples are new individuals
        (children of the tuned net), evaluated, recorded and checkpointed as any."""
        phase, state = self.cma, self.state
        assert phase is not None
        vectors = phase.search.ask()
        members = [
            Individual(
                id=state.next_id + k, net=phase.layout.net(x), parent=phase.parent, born=generation
            )
            for k, x in enumerate(vectors)
        ]
        state.next_id += len(members)
        population = self.adopt(members, generation)
        if len(population) == len(members):  # not cut short by the budget
            phase.search.tell(vectors, [self.latest.get(ind.id, math.nan) for ind in members])

    def plot(self) -> None:
        """No fitness.png: the benchmark times the method, not the run directory's figure."""


@dataclass(frozen=True)
class RecordedBest:
    """The best net recorded: its individual, the generation whose trials scored it (the
    trials pruning re-runs) and that fitness."""

    individual: Individual
    generation: int
    fitness: float


@dataclass(frozen=True)
class CmaPhase:
    """The CMA-ES parameter phase: the tuned net's layout, the search, the net's id."""

    layout: FixedNet
    search: CmaSearch
    parent: int


@dataclass(frozen=True)
class Ens3Method:
    """ENS3 (structural evolution from the empty net) as a benchmark method."""

    options: Ens3Settings = Ens3Settings()
    name: str = "ens3"

    def settings(self, task: BenchTask) -> dict[str, Any]:
        config = run_config(task, self.options, 0)
        return {
            **asdict(self.options),
            "insert_synapse_probability": round(config.variation.insert_synapse.probability, 5),
            "insert_neuron_probability": round(config.variation.insert_neuron.probability, 5),
        }

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        # the engine derives every random draw from one integer run seed
        run_seed = int(seed.generate_state(1, np.uint32)[0])
        config = run_config(task, self.options, run_seed)
        check_semantics(config, file=CONFIG_SOURCE)
        prepared = Prepared(
            config=config,
            seeds=seed_nets(task, self.options, run_seed),
            config_text=f"# built in code by {CONFIG_SOURCE}\n",
        )
        with tempfile.TemporaryDirectory(prefix="ens3-compare-") as tmp:
            store, state = start_run(prepared, Path(tmp) / "run")
            evolution = BudgetedEvolution(
                store,
                state,
                scorer.evaluator,  # its log hook now points at this run's (silent) events
                progress=False,
                echo=lambda line: None,
                scorer=scorer,
                task=task,
                settings=self.options,
            )
            full = scorer.budget.limit
            share, tolerance = self.options.end_pruning()
            cap = int(round(share * full))
            generation = 0
            while True:
                # evolution stops where pruning's reserve begins: what pruning the best net
                # so far can need at most, and never more than its share (end_pruning)
                reserve = cap
                if cap > 0 and evolution.best is not None:
                    need = max_evaluations(evolution.best.individual.net, self.options.prune_bulk)
                    reserve = min(cap, need * task.trials_per_net)
                scorer.budget.limit = full - reserve
                if scorer.budget.nets_that_fit(1, task) == 0:
                    break
                evolution.step(generation)
                generation += 1
            scorer.budget.limit = full
            if share > 0:
                evolution.prune_recorded_best(tolerance)
