"""ENS3 through the project's own engine: a run config built in code, :class:`evo.run.Evolution`.

The run lives in a temporary run directory (the engine checkpoints every generation).
The only change to the engine's loop is at the budget: :class:`BudgetedEvolution`
evaluates no more of a generation than still fits (the last generation may be cut
short) and hands every evaluated individual to the benchmark's recorder. ENS3 evaluates
every individual of every generation, parents included (fitness is noisy), and each of
those trials is charged to the budget like any other.

Operator settings are configs/quickstart.yaml's; for a larger interface (the hexapod's
24 sensors and 18 motors) the per-pair insertion probabilities are scaled so that a
variation adds as many synapses and neurons on average as on the rail leg.
"""

from __future__ import annotations

import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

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
from evo.population import Individual
from evo.run import Evolution, start_run
from evo.setup import Prepared, check_semantics, resolve_seeds
from evo.tasks import interface_of

CONFIG_SOURCE = "<benchmarks/compare.py>"
"""Stands in for a config file name in the engine's error messages."""


@dataclass(frozen=True, kw_only=True)
class Ens3Settings:
    """ENS3 settings for the benchmark (quickstart's unless noted)."""

    population_size: int = 20
    """Target population size N (quickstart: 30; at these small budgets more generations
    of a smaller population did better in a 2-seed trial on rail:hind)."""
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
    max_hidden: int = 4
    delete_synapse_probability: float = 0.04
    delete_neuron_probability: float = 0.04
    cost_neuron: float = 0.0
    """ENS3's size cost per hidden neuron, used by its selection only: the benchmark
    records the fitness without it, like every other method's."""
    cost_synapse: float = 0.0
    """ENS3's size cost per synapse (selection only, as ``cost_neuron``)."""


def run_config(task: BenchTask, settings: Ens3Settings, seed: int) -> RunConfig:
    """The ENS3 run config of a benchmark task (what a YAML file would hold)."""
    sensors, motors = interface_of(task.world)
    neurons = len(sensors) + len(motors)
    pairs = neurons * len(motors)  # allowed (source, target) pairs of the empty seed
    return RunConfig(
        world=task.world,
        seeds=(SeedRef(net="seed:empty"),),
        scenarios=task.scenarios,
        steps=task.steps,
        warmup=task.warmup,
        trials=task.trials,
        noise=task.noise,
        seed=seed,
        generations=None,
        fitness=dict(task.weights),
        cost=Cost(neuron=settings.cost_neuron, synapse=settings.cost_synapse),
        population=Population(
            size=settings.population_size,
            pressure=settings.pressure,
            keep_best=settings.keep_best,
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


class BudgetedEvolution(Evolution):
    """The engine's loop, evaluating no more than the budget allows and recording each net."""

    def __init__(self, *args: Any, scorer: Scorer, task: BenchTask, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        self.scorer = scorer
        self.task = task

    def evaluate(
        self, population: list[Individual], config: RunConfig, generation: int
    ) -> tuple[list[Individual], int]:
        fits = self.scorer.budget.nets_that_fit(len(population), self.task)
        evaluated, trials = super().evaluate(population[:fits], config, generation)
        for individual in evaluated:
            hidden, synapses = individual.net.size
            # the benchmark's fitness has no size cost: add back what the engine subtracted
            fitness = (
                individual.fitness + config.cost.neuron * hidden + config.cost.synapse * synapses
            )
            self.scorer.budget.used += self.task.trials_per_net
            self.scorer.recorder.add(self.scorer.budget.used, individual.net, fitness)
        return evaluated, trials

    def plot(self) -> None:
        """No fitness.png: the benchmark times the method, not the run directory's figure."""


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
            "seed_net": "seed:empty",
        }

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        # the engine derives every random draw from one integer run seed
        run_seed = int(seed.generate_state(1, np.uint32)[0])
        config = run_config(task, self.options, run_seed)
        check_semantics(config, file=CONFIG_SOURCE)
        prepared = Prepared(
            config=config,
            seeds=resolve_seeds(config, file=CONFIG_SOURCE),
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
            )
            generation = 0
            while scorer.budget.nets_that_fit(1, task) > 0:
                evolution.step(generation)
                generation += 1
