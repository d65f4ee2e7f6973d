"""Poisson selection: a pure function of fitness values, N, gamma and a generator."""

import math

import numpy as np
import pytest

from evo.selection import select, selection_rates


def rng(seed=0):
    return np.random.default_rng(seed)


def test_rates_sum_to_target_size_and_favour_fitter():
    rates = selection_rates(np.array([1.0, 2.0, 3.0]), 30, 0.55)
    assert rates.sum() == pytest.approx(30)
    assert rates[0] < rates[1] < rates[2]


def test_rates_follow_the_gap_formula():
    f = np.array([0.0, 1.0, 4.0])
    sigma = np.std(f, ddof=1)
    weights = np.exp(-0.8 * (f.max() - f) / sigma)
    assert selection_rates(f, 10, 0.8) == pytest.approx(10 * weights / weights.sum())


def test_zero_spread_gives_equal_rates_instead_of_dividing_by_zero():
    rates = selection_rates(np.full(4, 2.5), 8, 0.55)
    assert rates == pytest.approx([2.0, 2.0, 2.0, 2.0])


def test_zero_pressure_gives_equal_rates():
    assert selection_rates(np.array([0.0, 5.0, 10.0]), 9, 0.0) == pytest.approx([3, 3, 3])


def test_rank_method_ignores_fitness_scale():
    a = selection_rates(np.array([1.0, 2.0, 3.0]), 10, 1.0, "rank")
    b = selection_rates(np.array([1.0, 2.0, 1000.0]), 10, 1.0, "rank")
    assert a == pytest.approx(b)


def test_failed_individuals_get_no_offspring():
    f = np.array([1.0, math.nan, 2.0, -math.inf])
    counts = select(f, 50, 0.5, rng())
    assert counts[1] == 0 and counts[3] == 0
    assert selection_rates(f, 50, 0.5)[[1, 3]] == pytest.approx([0, 0])


def test_same_generator_state_gives_same_counts():
    f = np.linspace(0, 1, 20)
    assert (select(f, 20, 0.55, rng(7)) == select(f, 20, 0.55, rng(7))).all()


def test_keep_best_forces_the_best_to_survive():
    f = np.array([0.0] * 30 + [0.1])
    for seed in range(50):
        counts = select(f, 1, 100.0, rng(seed), keep_best=1, min_size=1)
        assert counts[-1] >= 1


def test_population_size_stays_within_bounds():
    f = np.linspace(0, 1, 10)
    for seed in range(20):
        small = select(f, 1, 0.5, rng(seed), min_size=6)
        large = select(f, 200, 0.5, rng(seed), max_size=12)
        assert small.sum() >= 6
        assert large.sum() <= 12


def test_size_bound_removes_from_the_worst_first():
    f = np.arange(5, dtype=float)
    counts = select(f, 100, 0.0, rng(1), max_size=5, keep_best=0)
    assert counts.sum() == 5
    assert counts[-1] >= counts[0]


def test_mean_population_size_is_near_target():
    f = np.linspace(0, 3, 35)
    sizes = [select(f, 35, 0.55, rng(s), max_size=1000).sum() for s in range(200)]
    assert np.mean(sizes) == pytest.approx(35, rel=0.05)
