"""ENS3 through the project's own engine: a run config built in code, :class:`evo.run.Evolution`.

The benchmark's settings (:class:`Ens3Settings`) map onto run config keys (:func:`run_config`):
the budget is ``budget.trials``, and the search policies are the engine's own config
sections (``cost.start`` / ``plateau`` / ``ramp``, ``restart.after``, ``parameter_phase``,
``prune.share`` ..., see :mod:`evo.policies`), so ``ens3 evolve`` runs any of these methods
from a YAML file (configs/rail_cost_restart_tune.yaml is ens3-cost-restart-tune). The run
lives in a temporary run directory; the benchmark's recorder (the engine's raw fitness,
without size costs, like every other method's, and every trial charged) listens through the
engine's ``on_evaluation`` callback, and at the end takes the run's result (the best net
recorded, or the pruned net with its own fitness).

Operator settings are configs/quickstart.yaml's except where a field says otherwise
(tuned on seeds 101-110, not the table's; compare.md's notes list what was tried); for
a larger interface (the hexapod's 24 sensors and 18 motors) the per-pair insertion
probabilities are scaled so that a variation adds as many synapses and neurons on
average as on the rail leg.
"""

from __future__ import annotations

import tempfile
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.peers.common import BenchTask, Scorer
from evo.config import PARAMETER_OPTIMIZERS, RunConfig
from evo.configfile import parse_config
from evo.run import Evolution, start_run
from evo.setup import Prepared, check_semantics
from evo.streams import Stream
from nets import Net, Synapse
from nets.seeds.basic import empty
from nets.worlds import interface_for, seed_world

DIRECT_SEED_STREAM = Stream.DIRECT_SEED
"""SeedSequence word of the 'direct' seed net's weights (apart from the engine's streams)."""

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


CONFIG_KEYS: dict[str, tuple[str, ...]] = {
    "pressure": ("population.pressure",),
    "keep_best": ("population.keep_best",),
    "reevaluate": ("population.reevaluate",),
    "islands": ("population.islands",),
    "migration_interval": ("population.migration_interval",),
    "weight_probability": ("variation.weight.probability",),
    "weight_sigma": ("variation.weight.sigma",),
    "bias_probability": ("variation.bias.probability",),
    "bias_sigma": ("variation.bias.sigma",),
    "insert_synapse_sigma": ("variation.insert_synapse.sigma", "variation.insert_neuron.sigma"),
    "connectivity": ("variation.insert_neuron.connectivity",),
    "max_hidden": ("variation.insert_neuron.max_hidden",),
    "delete_synapse_probability": ("variation.delete_synapse.probability",),
    "delete_neuron_probability": ("variation.delete_neuron.probability",),
    "cost_neuron": ("cost.neuron",),
    "cost_synapse": ("cost.synapse",),
    "cost_relative": ("cost.relative",),
    "cost_ramp": ("cost.ramp",),
    "cost_start": ("cost.start",),
    "cost_plateau": ("cost.plateau",),
    "restart_after": ("restart.after",),
    "parameter_phase": ("parameter_phase.share",),
    "parameter_optimizer": ("parameter_phase.optimizer",),
    "parameter_sigma": ("parameter_phase.sigma",),
    "parameter_sigma_end": ("parameter_phase.sigma_end",),
    "merge_islands": ("parameter_phase.merge_islands",),
    "prune_share": ("prune.share",),
    "prune_tolerance": ("prune.tolerance",),
    "prune_bulk": ("prune.bulk",),
    "prune_before_tuning": ("prune.before_tuning",),
    "final_prune_share": ("prune.final_share",),
    "final_prune_tolerance": ("prune.final_tolerance",),
}
"""The run config key(s) each :class:`Ens3Settings` field sets, as it is; the others are
derived (:func:`run_config`) or choose the seed nets (``seed_net``)."""


def run_config(
    task: BenchTask, settings: Ens3Settings, seed: int, budget: int | None = None
) -> RunConfig:
    """The ENS3 run config of a benchmark task with a budget of ``budget`` trials: what a
    YAML file would hold (configs/rail_cost_restart_tune.yaml is one), checked as one."""
    sensors, motors = interface_for(task.world)
    neurons = len(sensors) + len(motors)
    pairs = neurons * len(motors)  # allowed (source, target) pairs of the empty seed
    keys: dict[str, Any] = {
        "world": task.world,
        "scenarios": list(task.scenarios),
        "steps": task.steps,
        "warmup": task.warmup,
        "trials": task.trials,
        "noise": task.noise,
        "seed": seed,
        "fitness": dict(task.weights),
        "budget.trials": budget,
        "population.size": population_sizes(settings),
        "variation.weight.limit": 20.0,
        "variation.bias.limit": 10.0,
        "variation.insert_synapse.probability": min(
            1.0, settings.new_synapses_per_variation / pairs
        ),
        "variation.insert_neuron.probability": min(
            1.0, settings.new_neurons_per_variation / neurons
        ),
    }
    for name, targets in CONFIG_KEYS.items():
        for key in targets:
            keys[key] = getattr(settings, name)
    data: dict[str, Any] = {}
    for key, value in keys.items():
        *sections, leaf = key.split(".")
        section = data
        for part in sections:
            section = section.setdefault(part, {})
        section[leaf] = value
    return parse_config(data, file=CONFIG_SOURCE, base=RunConfig())


def population_sizes(settings: Ens3Settings) -> int | dict[int, int]:
    """``population.size``: a schedule from ``initial_population_size`` at generation 0 to
    ``population_size`` from generation 1, or just ``population_size``."""
    if settings.initial_population_size > settings.population_size:
        return {0: settings.initial_population_size, 1: settings.population_size}
    return settings.population_size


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
        config = run_config(task, self.options, run_seed, budget=scorer.budget.limit)
        check_semantics(config, file=CONFIG_SOURCE)
        prepared = Prepared(
            config=config,
            seeds=seed_nets(task, self.options, run_seed),
            config_text=f"# built in code by {CONFIG_SOURCE}\n",
        )
        budget, recorder = scorer.budget, scorer.recorder

        def record(used: int, net: Net, fitness: float) -> None:
            budget.used = used
            recorder.add(used, net, fitness)

        with tempfile.TemporaryDirectory(prefix="ens3-compare-") as tmp:
            store, state = start_run(prepared, Path(tmp) / "run")
            try:
                Evolution(
                    store,
                    state,
                    scorer.evaluator,  # its log hook now points at this run's (silent) events
                    progress=False,
                    echo=lambda line: None,
                    report=False,
                    on_evaluation=record,
                ).run()
            finally:
                store.release()
        if state.policy.result_net is not None:  # the pruned net, if pruned: its own fitness
            recorder.settle(state.policy.result_net, state.policy.result_fitness)
