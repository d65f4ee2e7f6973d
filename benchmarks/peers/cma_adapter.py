"""CMA-ES (pycma) on a fixed, fully recurrent ens3 net with k hidden neurons.

The net has the world's inputs and outputs and ``hidden`` hidden neurons; every neuron
(inputs included) projects to every non-input neuron, self-loops included
(:meth:`evo.cmaes.FixedNet.for_world`). The search is the engine's
:class:`evo.cmaes.CmaSearch` (told fitness values, restarting itself when pycma's stopping
rules fire before the budget is spent), its samples drawn from the run's SeedSequence.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from benchmarks.peers.common import BenchTask, Scorer
from evo.cmaes import CmaSearch, FixedNet

__all__ = ["CmaMethod", "CmaSearch", "CmaSettings", "FixedNet"]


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
