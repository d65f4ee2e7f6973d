"""CMA-ES (pycma) on the weights and biases of a net whose structure stays fixed.

:class:`FixedNet` maps a net to a vector (its synapses' weights in the net's order, then
the biases of its non-input neurons) and back; :class:`CmaSearch` is pycma's ask and tell
on such vectors, told fitness values (higher is better) and restarting itself from the
best vector when pycma's own stopping rules fire. The run's parameter phase
(``parameter_phase.optimizer: cma``) and the benchmark's CMA-ES peer both use them.

pycma is an optional extra (``pip install -e '.[compare]'``), imported only when a search
starts. Randomness: pycma samples through its ``randn`` option, here a
:class:`NormalSampler` on a ``numpy.random.Generator`` from the run's SeedSequence;
``seed=nan`` keeps pycma from seeding ``numpy.random``. A search pickles with its
generator, so a run's checkpoint carries it and a resumed run draws the same samples.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from nets import Net, Neuron, Synapse
from nets.errors import InputError
from nets.worlds import interface_for


@dataclass(frozen=True)
class FixedNet:
    """A net layout: which synapses and biases a vector fills."""

    template: Net

    @classmethod
    def for_world(cls, world: str, hidden: int) -> FixedNet:
        """A fully recurrent net of ``world``'s interface with ``hidden`` hidden neurons:
        every neuron (inputs included) projects to every non-input neuron, self-loops
        included; all weights and biases 0."""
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


class NormalSampler:
    """pycma's ``randn``: standard normal (samples, dimension) arrays from one generator
    (a class, not a lambda, so that a search pickles)."""

    def __init__(self, rng: np.random.Generator) -> None:
        self.rng = rng

    def __call__(self, samples: int, dimension: int) -> np.ndarray:
        return self.rng.standard_normal((samples, dimension))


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
            "randn": NormalSampler(rng),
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
        return require_cma().CMAEvolutionStrategy(mean, self.sigma0, dict(self.options))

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


def require_cma(key: str | None = None, file: str | None = None) -> Any:
    """The pycma module, or an InputError saying how to install it."""
    try:
        import cma
    except ImportError:
        raise InputError(
            "CMA-ES needs pycma, an optional extra: pip install -e '.[compare]' (or pip "
            "install cma)",
            file=file,
            key=key,
        ) from None
    return cma
