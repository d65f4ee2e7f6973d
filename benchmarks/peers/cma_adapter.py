"""CMA-ES (pycma) on a fixed, fully recurrent ens3 net with k hidden neurons.

The net has the world's inputs and outputs and ``hidden`` hidden neurons; every neuron
(inputs included) projects to every non-input neuron, self-loops included. The search
vector is all those weights (in the net's canonical synapse order) followed by the
biases of the non-input neurons. CMA-ES minimises, so it is told minus the fitness; a
failed evaluation is told the worst value of its generation. When pycma's own stopping
rules fire before the budget is spent, it restarts from the best vector with the
initial step size.

Randomness: pycma samples through the ``randn`` option, here a ``numpy.random.Generator``
from the run's SeedSequence; ``seed=nan`` keeps pycma from seeding ``numpy.random``.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from benchmarks.peers.common import BenchTask, Scorer
from evo.tasks import interface_of
from nets import Net, Neuron, Synapse


@dataclass(frozen=True, kw_only=True)
class CmaSettings:
    """CMA-ES settings of the benchmark."""

    hidden: int = 2
    """Hidden neurons k of the fixed net."""
    sigma0: float = 0.5
    """Initial step size (weights and biases start at 0)."""
    popsize: int | None = None
    """Samples per generation; None = pycma's default 4 + 3 ln(n)."""
    diagonal_above: int = 200
    """Use a diagonal covariance (sep-CMA) when there are more parameters than this."""


@dataclass(frozen=True)
class FixedNet:
    """A fully recurrent net layout: which synapses and biases the vector fills."""

    template: Net

    @classmethod
    def for_world(cls, world: str, hidden: int) -> FixedNet:
        sensors, motors = interface_of(world)
        neurons = [Neuron(id=k + 1, role="input", label=label) for k, label in enumerate(sensors)]
        first = len(sensors) + 1
        neurons += [
            Neuron(id=first + k, role="output", label=label) for k, label in enumerate(motors)
        ]
        first += len(motors)
        neurons += [Neuron(id=first + k, role="hidden") for k in range(hidden)]
        targets = [n.id for n in neurons if n.role != "input"]
        synapses = [
            Synapse(source=n.id, target=target, weight=0.0) for target in targets for n in neurons
        ]
        return cls(Net(neurons=tuple(neurons), synapses=tuple(synapses), name="cma"))

    @property
    def dimension(self) -> int:
        return len(self.template.synapses) + len(self._biased)

    @property
    def _biased(self) -> tuple[Neuron, ...]:
        return tuple(n for n in self.template.neurons if n.role != "input")

    def net(self, vector: np.ndarray) -> Net:
        """The template with the weights and biases of ``vector``."""
        count = len(self.template.synapses)
        synapses = tuple(
            Synapse(source=s.source, target=s.target, weight=float(w))
            for s, w in zip(self.template.synapses, vector[:count], strict=True)
        )
        bias = dict(zip((n.id for n in self._biased), vector[count:], strict=True))
        neurons = tuple(
            Neuron(id=n.id, role=n.role, label=n.label, bias=float(bias.get(n.id, 0.0)))
            for n in self.template.neurons
        )
        return Net(neurons=neurons, synapses=synapses, name="cma")


@dataclass(frozen=True)
class CmaMethod:
    """pycma on a fixed net as a benchmark method."""

    options: CmaSettings = CmaSettings()
    name: str = "cma"

    def settings(self, task: BenchTask) -> dict[str, Any]:
        layout = FixedNet.for_world(task.world, self.options.hidden)
        return {**asdict(self.options), "parameters": layout.dimension}

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        import cma

        layout = FixedNet.for_world(task.world, self.options.hidden)
        rng = np.random.default_rng(seed)
        mean = np.zeros(layout.dimension)
        generation = 0
        next_id = 1
        best_value, best_vector = math.inf, mean
        while scorer.budget.nets_that_fit(1, task) > 0:
            options: dict[str, Any] = {
                "seed": math.nan,
                "randn": lambda lam, n: rng.standard_normal((lam, n)),
                "verbose": -9,
                "verb_log": 0,
                "verb_disp": 0,
                "CMA_diagonal": layout.dimension > self.options.diagonal_above,
            }
            if self.options.popsize:
                options["popsize"] = self.options.popsize
            strategy = cma.CMAEvolutionStrategy(mean, self.options.sigma0, options)
            while not strategy.stop():
                vectors = strategy.ask()
                ids = list(range(next_id, next_id + len(vectors)))
                next_id += len(vectors)
                values = scorer.score([layout.net(x) for x in vectors], generation, ids)
                generation += 1
                if len(values) < len(vectors):
                    return
                finite = [-v for v in values if math.isfinite(v)]
                worst = max(finite) if finite else 0.0
                losses = [-v if math.isfinite(v) else worst for v in values]
                strategy.tell(vectors, losses)
                k = int(np.argmin(losses))
                if losses[k] < best_value:
                    best_value, best_vector = losses[k], np.array(vectors[k])
            mean = best_vector  # restart around the best vector found so far
