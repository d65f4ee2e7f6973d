"""Greedy pruning: remove what a net does not need, keeping its fitness on fixed trials.

:func:`prune_net` takes a net, a function that scores one net (always on the same
trials, so a change of fitness comes from the change of the net and not from the noise),
a number of evaluations and a tolerance. It tries, in this order:

1. each unprotected hidden neuron (with every synapse touching it), weakest first
   (smallest summed absolute weight of its synapses);
2. with ``bulk``: the weakest half of the unprotected synapses at once, then the weakest
   quarter, ... (stopping at the first removal that is kept, and before single ones);
3. each unprotected synapse, smallest absolute weight first;
4. the remaining hidden neurons once more, those whose synapses changed since 1.

A removal is kept when the candidate's fitness is finite and at least
``top - tolerance * |top|``, where ``top`` is the highest fitness on the same trials so
far: the unpruned net's (the reference), or a kept candidate's if one scored higher. The
drops cannot add up beyond the tolerance, and a removal that scored higher is not given
back by later ones. The result
is the last kept net, with its fitness on those trials (the value a caller reports with
it). Every call of ``score`` counts as one evaluation, the reference's included when it
has to be computed; the budget is never exceeded.

A removal is structural (:mod:`nets.edit`): the pruned net is a net file one can analyse.
Silencing a synapse for one trial (:mod:`analysis.experiments`' lesions) is the same
for the dynamics, but pruning needs the evaluator's trials and a net without the parts.

:func:`trial_scorer` scores a net on the trials of one (run seed, generation, individual)
coordinate through the evaluator, as the run loop does; the run loop prunes its best net
with it on the trials of that net's last evaluation (``prune`` config section) and
``ens3 prune`` prunes a net file on fresh trials.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, replace
from typing import Any

from evo.evaluate import Evaluator, TrialReport, TrialSettings, fitness_of, trial_jobs, trial_seed
from nets import Net
from nets.edit import remove_neurons

Score = Callable[[Net], float]
"""Fitness of one net on the pruning trials (NaN if a trial failed)."""


@dataclass(frozen=True)
class PruneStep:
    """One tried removal: what, the candidate's fitness, whether it was kept."""

    removed: str
    fitness: float
    kept: bool


@dataclass(frozen=True)
class PruneResult:
    """The pruned net, its fitness on the pruning trials, and how it got there."""

    net: Net
    fitness: float
    reference: float
    """The unpruned net's fitness on the same trials."""
    evaluations: int
    """Calls of ``score`` (the reference's included if it was computed)."""
    steps: tuple[PruneStep, ...]
    original_size: tuple[int, int]

    @property
    def kept(self) -> int:
        return sum(step.kept for step in self.steps)

    def summary(self) -> str:
        (h0, s0), (h1, s1) = self.original_size, self.net.size
        return (
            f"pruned {h0}/{s0} -> {h1}/{s1} hidden/synapses in {self.evaluations} evaluations; "
            f"fitness {self.reference:.4g} -> {self.fitness:.4g} on the same trials"
        )


def max_evaluations(net: Net, bulk: bool = True) -> int:
    """The most evaluations :func:`prune_net` can use on ``net`` with a known reference
    (one more without): every hidden neuron twice, every synapse once, the bulk tries."""
    hidden = sum(not n.protected for n in net.hidden)
    synapses = sum(not s.protected for s in net.synapses)
    tries, count = 0, synapses // 2
    while bulk and count >= 2:
        tries, count = tries + 1, count // 2
    return 2 * hidden + synapses + tries


def prune_net(
    net: Net,
    score: Score,
    *,
    evaluations: int,
    tolerance: float,
    bulk: bool = True,
    reference: float | None = None,
) -> PruneResult:
    """Greedily remove hidden neurons and synapses of ``net`` (see the module docstring).

    ``reference``: the net's fitness on the scoring trials if already known (saves one
    evaluation; it must be what ``score(net)`` returns)."""
    if evaluations < 0:
        raise ValueError(f"evaluations must be >= 0, got {evaluations}")
    if not 0 <= tolerance <= 1:
        raise ValueError(f"tolerance must be between 0 and 1, got {tolerance}")
    pruner = _Pruner(net, score, evaluations, tolerance)
    if reference is None:
        if evaluations == 0:
            return pruner.result(math.nan)
        reference = pruner.score(net)
    pruner.fitness = reference
    if not math.isfinite(reference):
        return pruner.result(reference)
    pruner.raise_threshold(reference)
    pruner.neurons()
    if bulk:
        pruner.bulk()
    pruner.synapses()
    pruner.neurons()
    return pruner.result(reference)


class _Pruner:
    def __init__(self, net: Net, score: Score, evaluations: int, tolerance: float) -> None:
        self.net = net
        self.tolerance = tolerance
        self.top = -math.inf
        self.original_size = net.size
        self._score = score
        self.left = evaluations
        self.used = 0
        self.fitness = math.nan
        self.threshold = math.inf
        self.steps: list[PruneStep] = []
        self.tried: dict[int, frozenset[tuple[int, int, int]]] = {}
        """Hidden neuron -> its synapses when its removal was last tried (and undone)."""

    def score(self, net: Net) -> float:
        self.left -= 1
        self.used += 1
        return float(self._score(net))

    def attempt(self, candidate: Net, what: str) -> bool:
        """Score ``candidate``; keep it if it stays above the threshold."""
        value = self.score(candidate)
        kept = math.isfinite(value) and value >= self.threshold
        self.steps.append(PruneStep(what, value, kept))
        if kept:
            self.net, self.fitness = candidate, value
            self.raise_threshold(value)
        return kept

    def raise_threshold(self, value: float) -> None:
        """Tolerance below the highest fitness seen on the pruning trials."""
        self.top = max(self.top, value)
        self.threshold = self.top - self.tolerance * abs(self.top)

    def neurons(self) -> None:
        for neuron_id in self._neuron_order():
            if self.left <= 0:
                return
            touching = frozenset(
                s.key for s in self.net.synapses if neuron_id in (s.source, s.target)
            )
            if self.tried.get(neuron_id) == touching:
                continue  # the same removal as before: the same fitness
            self.tried[neuron_id] = touching
            self.attempt(remove_neurons(self.net, [neuron_id]), f"neuron {neuron_id}")

    def bulk(self) -> None:
        count = len(self._synapse_order()) // 2
        while count >= 2 and self.left > 0:
            doomed = set(self._synapse_order()[:count])
            if self.attempt(self._without(doomed), f"{count} weakest synapses"):
                return
            count //= 2

    def synapses(self) -> None:
        for key in self._synapse_order():
            if self.left <= 0:
                return
            source, target, delay = key
            self.attempt(self._without({key}), f"synapse {source}->{target} delay {delay}")

    def _without(self, keys: set[tuple[int, int, int]]) -> Net:
        return replace(self.net, synapses=tuple(s for s in self.net.synapses if s.key not in keys))

    def _synapse_order(self) -> list[tuple[int, int, int]]:
        free = [s for s in self.net.synapses if not s.protected]
        return [s.key for s in sorted(free, key=lambda s: (abs(s.weight), s.key))]

    def _neuron_order(self) -> list[int]:
        strength = {n.id: 0.0 for n in self.net.hidden if not n.protected}
        for s in self.net.synapses:
            for end in {s.source, s.target}:
                if end in strength:
                    strength[end] += abs(s.weight)
        return sorted(strength, key=lambda i: (strength[i], i))

    def result(self, reference: float) -> PruneResult:
        return PruneResult(
            net=self.net,
            fitness=self.fitness,
            reference=reference,
            evaluations=self.used,
            steps=tuple(self.steps),
            original_size=self.original_size,
        )


def trial_scorer(
    evaluator: Evaluator,
    settings: TrialSettings,
    *,
    weights: Mapping[str, float],
    seed: int,
    generation: int,
    individual: int,
    on_score: Callable[[Net, float], None] | None = None,
) -> Score:
    """Score nets on the trials of (``seed``, ``generation``, ``individual``): the raw
    fitness (no size costs) over the scenarios x trials of ``settings``, as the run loop
    computes it. ``on_score(net, fitness)`` is called after each scoring (e.g. to charge a
    budget)."""

    def score(net: Net) -> float:
        jobs = trial_jobs(
            [(individual, net)],
            settings,
            lambda i, s, trial: trial_seed(seed, generation, i, s, trial),
        )
        reports: list[TrialReport] = list(evaluator.run(jobs))
        value, _, _ = fitness_of(reports, weights)
        if on_score is not None:
            on_score(net, value)
        return value

    return score


def config_scorer(
    evaluator: Evaluator,
    config: Any,
    generation: int,
    individual: int,
    on_score: Callable[[Net, float], None] | None = None,
) -> Score:
    """:func:`trial_scorer` with a run config's world, scenarios, lengths, noise, seed and
    fitness weights (``config``: an :class:`~evo.config.RunConfig`), as they were in
    ``generation``: scheduled weights, lengths and noise take that generation's values."""
    from evo.tasks import weights_of

    config = config.at(generation)
    return trial_scorer(
        evaluator,
        TrialSettings.of(config),
        weights=weights_of(config),
        seed=config.seed,
        generation=generation,
        individual=individual,
        on_score=on_score,
    )
