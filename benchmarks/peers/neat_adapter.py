"""NEAT (neat-python) with recurrent networks and its own speciation, scored by ens3.

Every genome is converted to an ens3 :class:`~nets.Net` that computes exactly what
``neat.nn.RecurrentNetwork`` computes, and that net is what the benchmark evaluates.
neat-python's recurrent net is synchronous like ENS3's (each node reads the previous
step's values, inputs the current ones) and a node computes
``tanh_activation(bias + response * sum w o) = tanh(2.5 * (bias + response * sum w o))``,
so the ens3 neuron gets bias ``2.5 * bias`` and weights ``2.5 * response * w``. Like
``RecurrentNetwork.create``, only enabled connections count, connections neither of
whose ends is required for the outputs are dropped, and a node without incoming
connections is never updated: it stays 0 (an output keeps bias 0, a hidden node is left
out with its outgoing synapses).

The config (written from Python to a temporary file, which neat-python insists on) is
neat-python's usual recurrent setup with weights in NEAT's units: ``weight_max_value 8``
is ENS3's weight limit 20 after the 2.5 factor, ``bias_max_value 4`` its bias limit 10.
Activation (tanh) and aggregation (sum) are fixed; response is fixed at 1.
"""

from __future__ import annotations

import math
import os
import random
import tempfile
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from benchmarks.peers.common import BenchTask, BudgetExhausted, Scorer
from nets import Net, Neuron, Synapse
from nets.worlds import interface_for

NEAT_TANH_GAIN = 2.5
"""neat-python's tanh_activation(z) = tanh(2.5 z)."""


@dataclass(frozen=True, kw_only=True)
class NeatSettings:
    """The NEAT settings of the benchmark (values in NEAT's weight units)."""

    pop_size: int = 30
    """Same population size as ENS3's target N."""
    initial_connection: str = "full_direct"
    """NEAT's minimal start: every input to every output (plus recurrent self-loops)."""
    initial_connection_large: str = "partial_direct 0.1"
    """Used instead when inputs x outputs > 100 (the hexapod: 24 x 18)."""
    conn_add_prob: float = 0.3
    conn_delete_prob: float = 0.1
    node_add_prob: float = 0.1
    node_delete_prob: float = 0.05
    weight_init_stdev: float = 0.6
    weight_mutate_rate: float = 0.8
    weight_mutate_power: float = 0.3
    weight_replace_rate: float = 0.1
    weight_max_value: float = 8.0
    bias_init_stdev: float = 0.4
    bias_mutate_rate: float = 0.7
    bias_mutate_power: float = 0.2
    bias_replace_rate: float = 0.05
    bias_max_value: float = 4.0
    compatibility_threshold: float = 3.0
    max_stagnation: int = 15
    species_elitism: int = 2
    elitism: int = 2
    survival_threshold: float = 0.2
    min_species_size: int = 2

    def initial_for(self, inputs: int, outputs: int) -> str:
        return self.initial_connection if inputs * outputs <= 100 else self.initial_connection_large


RESPONSE_GENE = {
    "init_mean": 1.0,
    "init_stdev": 0.0,
    "init_type": "gaussian",
    "max_value": 1.0,
    "min_value": 1.0,
    "mutate_power": 0.0,
    "mutate_rate": 0.0,
    "replace_rate": 0.0,
}
"""neat-python's response gene, held at 1 (an ENS3 neuron has no response factor)."""


def float_gene(settings: NeatSettings, name: str) -> dict[str, Any]:
    """The keys of a float gene set in ``settings`` (``bias``, ``weight``): a gaussian
    start around 0, the range [-max, max], the mutation rates."""

    def value(key: str) -> Any:
        return getattr(settings, f"{name}_{key}")

    high = value("max_value")
    return {
        "init_mean": 0.0,
        "init_stdev": value("init_stdev"),
        "init_type": "gaussian",
        "max_value": high,
        "min_value": -high,
        **{key: value(key) for key in ("mutate_power", "mutate_rate", "replace_rate")},
    }


def gene_lines(settings: NeatSettings) -> str:
    """The float genes' config lines, ``NAME_KEY = VALUE`` aligned (bias, response, weight)."""
    genes = {
        "bias": float_gene(settings, "bias"),
        "response": RESPONSE_GENE,
        "weight": float_gene(settings, "weight"),
    }
    return "\n".join(
        f"{f'{name}_{key}':<21} = {value}"
        for name, keys in genes.items()
        for key, value in keys.items()
    )


def config_text(settings: NeatSettings, inputs: int, outputs: int, seed: int) -> str:
    """neat-python's config file for a net with this interface."""
    s = settings
    return f"""\
[NEAT]
fitness_criterion     = max
fitness_threshold     = 1e9
no_fitness_termination = True
pop_size              = {s.pop_size}
reset_on_extinction   = True
seed                  = {seed}

[DefaultGenome]
num_inputs            = {inputs}
num_outputs           = {outputs}
num_hidden            = 0
feed_forward          = False
initial_connection    = {s.initial_for(inputs, outputs)}
compatibility_disjoint_coefficient = 1.0
compatibility_weight_coefficient   = 0.5
conn_add_prob         = {s.conn_add_prob}
conn_delete_prob      = {s.conn_delete_prob}
node_add_prob         = {s.node_add_prob}
node_delete_prob      = {s.node_delete_prob}
single_structural_mutation = False
structural_mutation_surer  = default
activation_default    = tanh
activation_options    = tanh
activation_mutate_rate = 0.0
aggregation_default   = sum
aggregation_options   = sum
aggregation_mutate_rate = 0.0
{gene_lines(s)}
enabled_default       = True
enabled_mutate_rate   = 0.01

[DefaultSpeciesSet]
compatibility_threshold = {s.compatibility_threshold}

[DefaultStagnation]
species_fitness_func = max
max_stagnation       = {s.max_stagnation}
species_elitism      = {s.species_elitism}

[DefaultReproduction]
elitism            = {s.elitism}
survival_threshold = {s.survival_threshold}
min_species_size   = {s.min_species_size}
"""


def load_neat_config(text: str) -> Any:
    """A ``neat.Config`` from config text (through a temporary file, removed at once)."""
    import neat

    handle, path = tempfile.mkstemp(prefix="neat-", suffix=".cfg")
    try:
        with os.fdopen(handle, "w", encoding="utf-8") as file:
            file.write(text)
        return neat.Config(
            neat.DefaultGenome,
            neat.DefaultReproduction,
            neat.DefaultSpeciesSet,
            neat.DefaultStagnation,
            path,
        )
    finally:
        os.unlink(path)


def genome_to_net(genome: Any, config: Any, world: str) -> Net:
    """The ens3 net that computes what ``neat.nn.RecurrentNetwork.create(genome)`` does."""
    import neat

    phenotype = neat.nn.RecurrentNetwork.create(genome, config)
    sensors, motors = interface_for(world)
    genome_config = config.genome_config
    ids: dict[int, int] = {}
    neurons = []
    for k, key in enumerate(genome_config.input_keys):
        ids[key] = k + 1
        neurons.append(Neuron(id=k + 1, role="input", label=sensors[k]))
    evaluated = {
        node: (bias, response, links)
        for node, _, _, bias, response, links in (phenotype.node_evals)
    }
    for node, _, _, _, _, _ in phenotype.node_evals:
        gene = genome.nodes[node]
        if gene.activation != "tanh" or gene.aggregation != "sum":
            raise ValueError(f"node {node}: only tanh / sum nodes convert exactly")
    hidden = sorted(node for node in evaluated if node not in genome_config.output_keys)
    for k, key in enumerate([*genome_config.output_keys, *hidden]):
        ids[key] = len(sensors) + k + 1
    for k, key in enumerate(genome_config.output_keys):
        bias = evaluated[key][0] if key in evaluated else 0.0
        neurons.append(
            Neuron(id=ids[key], role="output", label=motors[k], bias=NEAT_TANH_GAIN * bias)
        )
    for key in hidden:
        neurons.append(Neuron(id=ids[key], role="hidden", bias=NEAT_TANH_GAIN * evaluated[key][0]))
    synapses = [
        Synapse(source=ids[source], target=ids[node], weight=NEAT_TANH_GAIN * response * weight)
        for node, (_, response, links) in evaluated.items()
        for source, weight in links
        if source in ids  # a never-updated node outputs 0: its synapses carry nothing
    ]
    return Net(
        neurons=tuple(neurons), synapses=tuple(synapses), name="neat", meta={"key": genome.key}
    )


@dataclass(frozen=True)
class NeatMethod:
    """neat-python as a benchmark method."""

    options: NeatSettings = NeatSettings()
    name: str = "neat"

    def settings(self, task: BenchTask) -> dict[str, Any]:
        sensors, motors = interface_for(task.world)
        return {
            **asdict(self.options),
            "initial": self.options.initial_for(len(sensors), len(motors)),
        }

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        """Run NEAT generations until the budget is spent.

        neat-python draws from the global ``random`` module; it is seeded from ``seed``
        and its previous state is restored afterwards, so nothing else is disturbed.
        """
        import neat

        sensors, motors = interface_for(task.world)
        neat_seed = int(seed.generate_state(1, np.uint32)[0])
        config = load_neat_config(config_text(self.options, len(sensors), len(motors), neat_seed))
        generation = 0

        def evaluate_genomes(genomes: list[tuple[int, Any]], config: Any) -> None:
            nonlocal generation
            nets = [genome_to_net(genome, config, task.world) for _, genome in genomes]
            values = scorer.score(nets, generation, [key for key, _ in genomes])
            if len(values) < len(genomes):
                raise BudgetExhausted
            finite = [v for v in values if math.isfinite(v)]
            worst = min(finite) if finite else 0.0
            for (_, genome), value in zip(genomes, values, strict=True):
                genome.fitness = value if math.isfinite(value) else worst
            generation += 1

        saved = random.getstate()
        try:
            population = neat.Population(config, seed=neat_seed)
            population.run(evaluate_genomes, 10**9)
        except BudgetExhausted:
            pass
        finally:
            random.setstate(saved)
