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
from dataclasses import asdict, dataclass, replace
from typing import Any

import numpy as np

from benchmarks.peers.common import BenchTask, Scorer
from nets import Net, Neuron, Synapse
from nets.worlds import interface_for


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
        sensors, motors = interface_for(world)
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
            replace(s, weight=float(w))
            for s, w in zip(self.template.synapses, vector[:count], strict=True)
        )
        bias = dict(zip((n.id for n in self._biased), vector[count:], strict=True))
        neurons = tuple(
            replace(n, bias=float(bias[n.id])) if n.id in bias else n for n in self.template.neurons
        )
        return replace(self.template, neurons=neurons, synapses=synapses)

    def vector(self) -> np.ndarray:
        """The template's own weights and biases, in the order of :meth:`net`."""
        weights = [s.weight for s in self.template.synapses]
        return np.array(weights + [n.bias for n in self._biased], dtype=float)


class CmaSearch:
    """pycma's ask and tell on a layout's vectors, restarting when pycma's stopping rules
    fire: from the best vector seen, with the initial step size.

    ``tell`` takes fitness values (higher is better; NaN for a failed net, told as the
    worst of its generation), so a caller never sees pycma's minimisation."""

    def __init__(
        self,
        mean: np.ndarray,
        sigma0: float,
        rng: np.random.Generator,
        *,
        popsize: int | None = None,
        diagonal: bool = False,
    ) -> None:
        self.options: dict[str, Any] = {
            "seed": math.nan,
            "randn": lambda lam, n: rng.standard_normal((lam, n)),
            "verbose": -9,
            "verb_log": 0,
            "verb_disp": 0,
            "CMA_diagonal": diagonal,
        }
        if popsize:
            self.options["popsize"] = popsize
        self.sigma0 = sigma0
        self.best_value, self.best_vector = -math.inf, np.asarray(mean, dtype=float)
        self.strategy = self._start(self.best_vector)

    def _start(self, mean: np.ndarray) -> Any:
        import cma

        return cma.CMAEvolutionStrategy(mean, self.sigma0, dict(self.options))

    def ask(self) -> list[np.ndarray]:
        """This generation's vectors (after a restart if pycma has stopped)."""
        if self.strategy.stop():
            self.strategy = self._start(self.best_vector)
        return self.strategy.ask()

    def tell(self, vectors: list[np.ndarray], values: list[float]) -> None:
        """The fitness of every vector of the last ``ask``."""
        finite = [v for v in values if math.isfinite(v)]
        worst = min(finite) if finite else 0.0
        losses = [-v if math.isfinite(v) else -worst for v in values]
        self.strategy.tell(vectors, losses)
        k = int(np.argmin(losses))
        if -losses[k] > self.best_value:
            self.best_value, self.best_vector = -losses[k], np.array(vectors[k])


@dataclass(frozen=True)
class CmaMethod:
    """pycma on a fixed net as a benchmark method."""

    options: CmaSettings = CmaSettings()
    name: str = "cma"

    def settings(self, task: BenchTask) -> dict[str, Any]:
        layout = FixedNet.for_world(task.world, self.options.hidden)
        return {**asdict(self.options), "parameters": layout.dimension}

    def run(self, task: BenchTask, scorer: Scorer, seed: np.random.SeedSequence) -> None:
        layout = FixedNet.for_world(task.world, self.options.hidden)
        search = CmaSearch(
            np.zeros(layout.dimension),
            self.options.sigma0,
            np.random.default_rng(seed),
            popsize=self.options.popsize,
            diagonal=layout.dimension > self.options.diagonal_above,
        )
        generation = 0
        next_id = 1
        while scorer.budget.nets_that_fit(1, task) > 0:
            vectors = search.ask()
            ids = list(range(next_id, next_id + len(vectors)))
            next_id += len(vectors)
            values = scorer.score([layout.net(x) for x in vectors], generation, ids)
            generation += 1
            if len(values) < len(vectors):
                return
            search.tell(vectors, values)
