"""The run configuration: kw-only dataclasses, one attribute docstring per key.

These classes are the single table of options: :mod:`evo.options` reads their fields,
defaults, metadata and docstrings to validate YAML files (:mod:`evo.configfile`), to
print ``ens3 evolve --describe-config`` and to check the README's config reference.

Numeric and choice keys marked schedulable may hold a :class:`~evo.schedule.Schedule` until
:meth:`RunConfig.at` resolves them for one generation. Keys marked ``live`` may be
changed during a run through ``control.yaml``.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, is_dataclass, replace
from typing import Any

from evo.schedule import Schedule, value_at
from nets.connector import COUPLING_MODES

REEVALUATE_CHOICES = ("always", "average", "never", "elite")
PARAMETER_OPTIMIZERS = ("ens3", "cma")
"""Values of ``parameter_phase.optimizer``."""


LIMIT = 1.0e6
"""Upper bound of weights, biases, sigmas and costs: far beyond any useful value (weights
above ~20 saturate tanh) but finite, so no arithmetic on them overflows."""
MAX_HIDDEN = 1000
"""Hidden neurons per net: a dense 1000-neuron net takes 8 MB and about a millisecond a
step, already 1000 times the thesis' nets."""
MAX_POPULATION = 10_000
"""Individuals per generation (and keep_best, islands, pruning evaluations): at ~0.1 s a
rail trial, 10,000 individuals are about 20 minutes a generation on two cores."""
MAX_PRESSURE = 100.0
"""Selection pressure: at 100 only the best individual has offspring; beyond it exp()
underflows to zero for every other."""
MAX_STEPS = 100_000
"""Net steps per trial (and warm-up): 100,000 steps at 10 Hz are 2.8 hours of simulated
walking; a trial's log then takes about 50 MB."""
MAX_TRIALS = 1000
"""Trials per scenario and individual."""
MAX_GENERATIONS = 10_000_000
"""Generation limit (and migration interval): a bound that keeps counters exact."""
MAX_BUDGET = 10**12
"""Trials of a budget: far beyond any run (a trial takes at least about a millisecond)."""
MAX_TRIAL_TIMEOUT = 86_400
"""Trial timeout, seconds: a day, far beyond the longest trial MAX_STEPS allows."""


def option(
    default: Any = None,
    *,
    factory: Any = None,
    min: float | None = None,  # noqa: A002 - reads like the table it fills
    max: float | None = None,  # noqa: A002
    choices: tuple[str, ...] | None = None,
    live: bool = True,
    schedulable: bool = True,
) -> Any:
    """A dataclass field with validation metadata (range, choices, live, schedulable)."""
    metadata = {
        "min": min,
        "max": max,
        "choices": choices,
        "live": live,
        "schedulable": schedulable,
    }
    if factory is not None:
        return field(default_factory=factory, metadata=metadata)
    return field(default=default, metadata=metadata)


@dataclass(frozen=True, kw_only=True)
class WeightChange:
    probability: float = option(0.3, min=0, max=1)
    """Chance that each unprotected synapse's weight is perturbed."""
    sigma: float = option(1.0, min=0, max=LIMIT)
    """Standard deviation of the gaussian weight perturbation."""
    limit: float = option(20.0, min=0, max=LIMIT)
    """Weights stay in [-limit, limit]: a change that would leave it shrinks |w| instead."""


@dataclass(frozen=True, kw_only=True)
class BiasChange:
    probability: float = option(0.2, min=0, max=1)
    """Chance that each unprotected non-input neuron's bias is perturbed."""
    sigma: float = option(0.5, min=0, max=LIMIT)
    """Standard deviation of the gaussian bias perturbation."""
    limit: float = option(10.0, min=0, max=LIMIT)
    """Biases stay in [-limit, limit] by the same shrink rule as weights (sign kept)."""


@dataclass(frozen=True, kw_only=True)
class InsertSynapse:
    probability: float = option(0.1, min=0, max=1)
    """Chance that each missing allowed synapse (source, target) is added."""
    sigma: float = option(1.0, min=0, max=LIMIT)
    """Standard deviation of a new synapse's weight (mean 0)."""


@dataclass(frozen=True, kw_only=True)
class InsertNeuron:
    probability: float = option(0.1, min=0, max=1)
    """One draw per existing neuron: chance that it spawns a new hidden neuron."""
    connectivity: float = option(0.5, min=0, max=1)
    """Chance that the new neuron gets a synapse to, and one from, each other neuron."""
    max_hidden: int = option(5, min=0, max=MAX_HIDDEN)
    """No neuron is inserted into a net that already has this many hidden neurons."""
    sigma: float = option(1.0, min=0, max=LIMIT)
    """Standard deviation of the new neuron's synapse weights."""


@dataclass(frozen=True, kw_only=True)
class DeleteSynapse:
    probability: float = option(0.1, min=0, max=1)
    """Chance that each unprotected synapse is removed (hidden neurons left isolated go too)."""


@dataclass(frozen=True, kw_only=True)
class DeleteNeuron:
    probability: float = option(0.1, min=0, max=1)
    """Chance that each unprotected hidden neuron is removed with its synapses."""


@dataclass(frozen=True, kw_only=True)
class Variation:
    weight: WeightChange = option(factory=WeightChange)
    """Weight change operator."""
    bias: BiasChange = option(factory=BiasChange)
    """Bias change operator."""
    insert_synapse: InsertSynapse = option(factory=InsertSynapse)
    """Synapse insertion operator."""
    insert_neuron: InsertNeuron = option(factory=InsertNeuron)
    """Neuron insertion operator."""
    delete_synapse: DeleteSynapse = option(factory=DeleteSynapse)
    """Synapse deletion operator."""
    delete_neuron: DeleteNeuron = option(factory=DeleteNeuron)
    """Neuron deletion operator."""


@dataclass(frozen=True, kw_only=True)
class Restrictions:
    no_sensor_feedback: bool = option(False)
    """Forbid synapses out of input neurons: a controller without sensory feedback."""
    no_self_connections: bool = option(False)
    """Forbid synapses from a neuron to itself."""
    no_sensor_to_motor: bool = option(False)
    """Forbid direct synapses from input neurons to output neurons."""


@dataclass(frozen=True, kw_only=True)
class Population:
    size: int = option(35, min=1, max=MAX_POPULATION)
    """Target population size N: the expected number of individuals after selection."""
    pressure: float = option(0.55, min=0, max=MAX_PRESSURE)
    """Selection pressure gamma (EvoSun's BirthGamma)."""
    selection: str = option("gap", choices=("gap", "rank"))
    """Poisson means from fitness gaps (EvoSun) or from ranks."""
    keep_best: int = option(1, min=0, max=MAX_POPULATION)
    """Elitism: the best this many individuals always survive."""
    reevaluate: str = option("always", choices=REEVALUATE_CHOICES)
    """Survivors are evaluated again every generation on new trials ('always', EvoSun),
    the same with their fitness the mean over all their evaluations ('average'), keep
    the fitness of their first evaluation ('never': only new individuals cost trials), or
    keep it except for the ``keep_best`` elites, which are evaluated again each generation
    they survive, their fitness the mean of all their evaluations ('elite': a lucky first
    score does not keep a net the elite). Single-population runs only: a co-evolution
    evaluates every team afresh."""
    min_size: int = option(5, min=1, max=MAX_POPULATION)
    """Lower bound on the population size; missing places go to the best."""
    max_size: int = option(100, min=1, max=MAX_POPULATION)
    """Upper bound on the population size; surplus places are taken from the worst."""
    islands: int = option(1, min=1, max=MAX_POPULATION, live=False, schedulable=False)
    """Split the population into this many islands, each selected on its own with an equal
    share of ``size``, ``min_size`` and ``max_size`` (and its own ``keep_best``): separate
    searches, so one that is stuck early does not take the run with it. Single-population
    runs only."""
    migration_interval: int = option(10, min=1, max=MAX_GENERATIONS, schedulable=False)
    """With islands: every this many generations each island receives a copy of the best
    net of the island before it (a ring), evaluated as a newcomer."""


@dataclass(frozen=True, kw_only=True)
class Cost:
    neuron: float = option(0.0, min=0, max=LIMIT)
    """Fitness cost per hidden neuron (EvoSun's constructor default was 2.5)."""
    synapse: float = option(0.0, min=0, max=LIMIT)
    """Fitness cost per synapse (EvoSun's constructor default was 4.5)."""
    relative: bool = option(False)
    """Charge the costs as shares of the raw fitness's magnitude (0.01: a synapse must buy
    1 % more fitness) instead of as fitness units: early, poor nets then grow almost freely
    and the same costs mean the same on tasks whose fitness scales differ."""
    start: float = option(0.0, min=0, max=1, live=False, schedulable=False)
    """With ``budget.trials``: the costs apply only once this share of the budget is used
    (0: from the start): nets grow freely first, as in the thesis."""
    plateau: int = option(0, min=0, max=MAX_GENERATIONS, live=False, schedulable=False)
    """If > 0: the costs (held back by ``start``, or by this alone) switch on once the best
    raw fitness of the run has not improved for this many generations, whichever comes
    first."""
    ramp: bool = option(False, live=False)
    """With ``budget.trials``: the costs rise linearly from zero at the start to their full
    value where the structural search ends (before ``parameter_phase`` and the pruning
    reserve), full from there on; ``start`` and ``plateau`` then do not apply."""

    def charged(self, raw: float, size: tuple[int, int]) -> float:
        """The fitness selection sees: ``raw`` less the costs of a net of ``size``
        (hidden neurons, synapses)."""
        hidden, synapses = size
        cost = self.neuron * hidden + self.synapse * synapses
        return float(raw - (abs(raw) * cost if self.relative else cost))

    def scaled(self, factor: float) -> Cost:
        """These costs times ``factor`` (``ramp``, ``start`` and ``plateau``: 0 while they
        are off)."""
        if factor == 1.0:
            return self
        return replace(self, neuron=self.neuron * factor, synapse=self.synapse * factor)


@dataclass(frozen=True, kw_only=True)
class Prune:
    """Greedy pruning of the best net once the generation limit is reached (evo.prune).

    Each candidate is the current net without one part (a hidden neuron with its
    synapses, or a synapse), scored on the trials of the best net's last evaluation; a
    removal is kept when the fitness stays within ``tolerance`` of the best net's own (or
    of a kept candidate's, if one scored higher).
    The pruned net is written to best-pruned.yaml (best.yaml is left as it was)."""

    evaluations: int = option(0, min=0, max=MAX_POPULATION, schedulable=False)
    """Nets to evaluate when pruning, each on scenarios x trials trials (0: no pruning)."""
    tolerance: float = option(0.02, min=0, max=1, schedulable=False)
    """A removal is kept if the fitness drops by at most this share of the highest on the
    pruning trials so far (the unpruned net's, or a kept candidate's): drops do not add up."""
    bulk: bool = option(True)
    """First try removing the weakest half (then quarter, ...) of the synapses at once,
    stopping at the first that is kept: saves evaluations on a large net."""
    share: float = option(0.0, min=0, max=1, live=False, schedulable=False)
    """With ``budget.trials`` (instead of ``evaluations``): most of the budget kept back to
    prune the best net the run recorded (best raw fitness of any evaluation) on the trials
    that scored it; evolution stops where what is left is what pruning that net can need
    at most, or this share, whichever is less. The pruned net is the run's result
    (best-run.yaml, with its own fitness on those trials) and best-pruned.yaml."""
    before_tuning: bool = option(False, live=False)
    """With ``parameter_phase.optimizer: cma`` and ``share``: grow, prune, tune. The best
    net recorded is pruned when the structural search ends (at most ``share`` of the
    budget, at ``tolerance``) and CMA-ES tunes the pruned net; no pruning at the end unless
    ``final_share``."""
    final_share: float = option(0.0, min=0, max=1, live=False, schedulable=False)
    """With ``before_tuning``: most of the budget kept back to prune the best tuned net once
    more at the end (as ``share`` does without ``before_tuning``); 0: off."""
    final_tolerance: float = option(0.0, min=0, max=1, schedulable=False)
    """The tolerance of the pruning at the end after ``before_tuning`` (0: only removals
    that cost the tuned net nothing on its own trials)."""


@dataclass(frozen=True, kw_only=True)
class Budget:
    """A run's budget of trials: every trial counts (re-evaluations, migrants, restarts,
    pruning and tuning included)."""

    trials: int | None = option(None, min=1, max=MAX_BUDGET, live=False, schedulable=False)
    """Trials the run may use; it stops when no further net fits (the last generation is cut
    to what fits), and ``generations`` may be left out. null: no budget. Needed by the
    shares of ``cost``, ``parameter_phase`` and ``prune``."""


@dataclass(frozen=True, kw_only=True)
class Restart:
    after: int = option(0, min=0, max=MAX_GENERATIONS, schedulable=False)
    """If > 0: when the best raw fitness since the start (or the last restart) has not
    improved for this many generations, the population is replaced by a fresh start
    population (the seeds and varied copies, as generation 0, new ids); the best net seen
    stays the run's result (best-run.yaml). Single-population runs only; 0: never."""


@dataclass(frozen=True, kw_only=True)
class ParameterPhase:
    share: float = option(0.0, min=0, max=1, live=False, schedulable=False)
    """With ``budget.trials``: share of the budget spent last (before the pruning reserve)
    on weights and biases only: from there on ``mode: parameters`` (optimizer 'ens3') or
    CMA-ES on the best recorded net (optimizer 'cma'). 0: off."""
    optimizer: str = option("ens3", choices=PARAMETER_OPTIMIZERS, live=False, schedulable=False)
    """Who tunes: 'ens3' (the engine in parameters-only mode) or 'cma': CMA-ES (pycma, the
    optional extra ``compare``) on the weights and biases of the best net recorded, its
    structure fixed, from its own values; each CMA-ES generation is a run generation."""
    sigma: float = option(0.0, min=0, max=LIMIT, schedulable=False)
    """If > 0: the phase's weight sigma ('ens3'), or CMA-ES's initial step size ('cma', 0:
    0.3); 0: ``variation.weight.sigma`` unchanged."""
    sigma_end: float = option(0.0, min=0, max=LIMIT, schedulable=False)
    """If > 0 (optimizer 'ens3'): the weight sigma falls geometrically over the phase to
    this, the bias sigma by the same factor; 0: constant."""
    merge_islands: bool = option(False, live=False)
    """With ``population.islands``: one population from the phase's start on, so the tuning
    goes to the best structures of any island (always so with 'cma')."""


@dataclass(frozen=True, kw_only=True)
class SeedRef:
    """One seed net: ``seed:NAME`` (with optional params) or a net file path."""

    net: str
    params: dict[str, Any] = field(default_factory=dict)
    frozen: bool = False
    """Protect every neuron and synapse of the seed: evolution changes only what it adds
    (for a co-evolution: a leg's interface paths, with the leg itself as evolved before)."""

    def __str__(self) -> str:
        text = self.net + "".join(f" {k}={v}" for k, v in self.params.items())
        return text + (" (frozen)" if self.frozen else "")


PARTNER_CHOICES = ("best", "random", "mean")


@dataclass(frozen=True, kw_only=True)
class Coevolution:
    """Four populations evolved in parallel and judged together as one hexapod (thesis 2.1.4).

    A run is a co-evolution when these seed lists are given (all four); ``world`` must then
    be ``hexapod`` (or ``none:hexapod``, the physics-free stand-in) and ``seeds`` is unused.
    Population size, selection, variation and costs apply to each population alike."""

    fore: tuple[SeedRef, ...] = option((), live=False)
    """Seed nets of the fore-leg population (rail-leg nets; interface neurons are added)."""
    middle: tuple[SeedRef, ...] = option((), live=False)
    """Seed nets of the middle-leg population (rail-leg nets; interface neurons are added)."""
    hind: tuple[SeedRef, ...] = option((), live=False)
    """Seed nets of the hind-leg population (rail-leg nets; interface neurons are added)."""
    coupling: tuple[SeedRef, ...] = option((), live=False)
    """Seed nets of the coupling population: seed:coupling-none, seed:coupling-ipsilateral or a
    coupling net file."""
    coupling_mode: str = option(
        "ipsilateral", choices=COUPLING_MODES, live=False, schedulable=False
    )
    """Which legs the coupling may join: 'ipsilateral' neighbours only, or 'any' two legs."""
    partners: str = option("best", choices=PARTNER_CHOICES)
    """Team-mates of each member: the 'best' of each other population (last generation's),
    'random' ones, or the 'mean' over k random teams."""
    teams: int = option(3, min=1, max=MAX_POPULATION)
    """k for partners 'mean': rounds of random teams per generation (each member takes part in
    at least k teams)."""

    @property
    def enabled(self) -> bool:
        """Whether the config asks for a co-evolution (any population's seeds given)."""
        return bool(self.fore or self.middle or self.hind or self.coupling)


@dataclass(frozen=True, kw_only=True)
class RunConfig:
    world: str = option("rail:hind", live=False)
    """A registered world (nets.worlds): 'rail:fore', 'rail:middle', 'rail:hind', 'hexapod',
    'hexapod:MORPHOLOGY' (a file in sim/morphologies: 'hexapod:amos'), or 'none' /
    'none:hexapod' (no physics: kinematic stand-ins for one rail leg / the hexapod, see README)."""
    world_options: dict[str, Any] = option(factory=dict, live=False)
    """World settings (fields of sim.world.WorldOptions), e.g. {rail_clearance: -0.04}
    lowers the rail's stop so a leg must carry the body, {ground: soft}."""
    seeds: tuple[SeedRef, ...] = option((SeedRef(net="seed:empty"),), live=False)
    """Start nets: 'seed:NAME', a net file, or {net: ..., params: {...}, frozen: true}; several
    allowed; a frozen seed's own neurons and synapses never change."""
    scenarios: tuple[str, ...] = option(("flat",), live=False)
    """Scenario names every individual is evaluated on."""
    steps: int = option(200, min=1, max=MAX_STEPS)
    """Counted net updates per trial, after the warm-up (the executor's 'cycles')."""
    warmup: int = option(20, min=0, max=MAX_STEPS)
    """Net updates before fitness is accumulated."""
    trials: int = option(1, min=1, max=MAX_TRIALS)
    """Trials per scenario and individual (each with its own noise)."""
    noise: float = option(0.02, min=0, max=1)
    """Standard deviation of the gaussian sensor and motor noise."""
    seed: int = option(0, min=0, max=2**63 - 1, live=False, schedulable=False)
    """Run seed: all randomness derives from it."""
    generations: int | None = option(None, min=1, max=MAX_GENERATIONS, schedulable=False)
    """Number of generations to run; null = until stopped (Ctrl-C)."""
    keep_nets: int = option(1, min=1, max=MAX_POPULATION, schedulable=False)
    """Nets written per generation: the best (``best/gen-NNNNN.yaml``) and, above 1, the best
    this many ranked (``best/top/gen-NNNNN/rank-KK.yaml``, rank 01 the best) to study a
    population, not only its winner. Single-population runs only."""
    trial_timeout: int | None = option(None, min=1, max=MAX_TRIAL_TIMEOUT, schedulable=False)
    """Seconds a trial on a worker may go without a report before it is cancelled (retried
    once, then failed: a stopped or stuck worker cannot hang the run); null = automatic,
    ten times the slowest trial so far but at least 60 s (a fresh worker's first trial
    builds its world). Results do not depend on it unless a trial is cancelled twice."""
    mode: str = option("structure", choices=("structure", "parameters"))
    """'structure': all operators; 'parameters': weight and bias changes only."""
    fitness: dict[str, float] = option(factory=dict)
    """Weight per fitness term (term: weight); empty = the world's default weights."""
    cost: Cost = option(factory=Cost)
    """Costs subtracted from fitness."""
    population: Population = option(factory=Population)
    """Population size and selection."""
    variation: Variation = option(factory=Variation)
    """Variation operators."""
    restrictions: Restrictions = option(factory=Restrictions)
    """Classes of synapses evolution may not create."""
    coevolution: Coevolution = option(factory=Coevolution)
    """Co-evolution of fore, middle, hind and coupling populations (hexapod)."""
    prune: Prune = option(factory=Prune)
    """Pruning of the best net after the last generation (single-population runs only)."""
    budget: Budget = option(factory=Budget)
    """The run's budget of trials (see docs/evolution.md, search policies)."""
    restart: Restart = option(factory=Restart)
    """Fresh start populations for a stalled search."""
    parameter_phase: ParameterPhase = option(factory=ParameterPhase)
    """Structure first, then weights and biases only (ENS3 or CMA-ES)."""

    def at(self, generation: int) -> RunConfig:
        """This config with every schedule replaced by its value at ``generation``."""
        return _resolve(self, generation)


def _resolve(obj: Any, generation: int) -> Any:
    if isinstance(obj, Schedule):
        return obj.at(generation)
    if is_dataclass(obj) and not isinstance(obj, type):
        changes = {f.name: _resolve(getattr(obj, f.name), generation) for f in fields(obj)}
        return replace(obj, **changes)
    if isinstance(obj, dict):
        return {k: _resolve(v, generation) for k, v in obj.items()}
    return value_at(obj, generation)
