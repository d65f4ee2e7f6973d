"""ENS3 Poisson selection: fitness values in, offspring counts out.

Every individual i (parents and offspring alike) draws ``k_i ~ Poisson(lambda_i)`` with

    lambda_i = N * exp(-gamma * (f_max - f_i) / sigma_f)
               / sum_j exp(-gamma * (f_max - f_j) / sigma_f)

so the expected next population size is N and the pressure gamma sets how strongly the
fitness gap to the best is punished (thesis section 2.1.4; EvoSun's ``BirthGamma``).
``k_i = 0`` means the individual dies; ``k_i >= 1`` means it survives and adds ``k_i - 1``
varied copies (see :func:`evo.population.reproduce`).

Choices made here, all documented options:

* ``method="gap"`` (EvoSun's code) uses fitness gaps; ``method="rank"`` applies the same
  formula to ranks (best = rank 0), so only the order of fitness values matters.
* ``sigma_f`` is the sample standard deviation of the finite fitness values; when it is 0
  (all equal, or only one individual) every lambda is N / n - the original divided by 0.
* Failed individuals (fitness NaN or -inf) draw nothing.
* ``keep_best`` forces the best individuals to at least 1 (elitism, EvoSun's ``SaveBest``).
* ``min_size`` / ``max_size`` bound the drawn total: missing places go to the best
  individuals, surplus places are taken from the worst, one at a time.
"""

from __future__ import annotations

import numpy as np

SELECTION_METHODS = ("gap", "rank")


def selection_rates(
    fitness: np.ndarray, size: float, pressure: float, method: str = "gap"
) -> np.ndarray:
    """The Poisson means lambda_i (summing to ``size``); 0 for failed individuals."""
    if method not in SELECTION_METHODS:
        raise ValueError(f"unknown selection method {method!r}")
    fitness = np.asarray(fitness, dtype=float)
    alive = np.isfinite(fitness)
    rates = np.zeros(fitness.shape)
    if not alive.any():
        rates[:] = size / max(len(fitness), 1)
        return rates
    values = fitness[alive]
    if method == "rank":
        order = np.argsort(-values, kind="stable")
        ranks = np.empty(len(values))
        ranks[order] = np.arange(len(values), dtype=float)
        values = -ranks
    spread = float(np.std(values, ddof=1)) if len(values) > 1 else 0.0
    if spread > 0.0 and np.isfinite(spread):
        gaps = (values.max() - values) / spread
        weights = np.exp(-pressure * gaps)
    else:
        weights = np.ones(len(values))
    rates[alive] = size * weights / weights.sum()
    return rates


def select(
    fitness: np.ndarray,
    size: float,
    pressure: float,
    rng: np.random.Generator,
    *,
    method: str = "gap",
    keep_best: int = 1,
    min_size: int = 1,
    max_size: int | None = None,
) -> np.ndarray:
    """Offspring counts (one integer per individual, same order as ``fitness``).

    A pure function of its arguments: the same fitness values and generator state give
    the same counts.
    """
    fitness = np.asarray(fitness, dtype=float)
    counts = rng.poisson(selection_rates(fitness, size, pressure, method)).astype(np.int64)
    # Best first; failed individuals (NaN / -inf) last, ties broken by position.
    ranking = np.lexsort((np.arange(len(fitness)), -np.nan_to_num(fitness, nan=-np.inf)))
    alive = [int(i) for i in ranking if np.isfinite(fitness[i])]
    for i in alive[:keep_best]:
        counts[i] = max(counts[i], 1)
    if alive:
        position = 0
        while counts.sum() < min_size:
            counts[alive[position % len(alive)]] += 1
            position += 1
        if max_size is not None:
            protected = set(alive[:keep_best])
            while counts.sum() > max_size:
                for i in reversed(ranking):
                    floor = 1 if int(i) in protected else 0
                    if counts[i] > floor:
                        counts[i] -= 1
                        break
                else:
                    break
    return counts
