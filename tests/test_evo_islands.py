"""Island populations: separate selection per island, ring migration, determinism."""

import csv
import math
from dataclasses import replace

import numpy as np
import pytest
from conftest import assert_same_run, log_without_seconds

from analysis.drawing import plot_fitness, read_island_bests
from evo.api import evolve, resume
from evo.config import Coevolution, Population, RunConfig
from evo.islands import breed, island_best, on_islands
from evo.population import initial_population, reproduce, selection_rng
from evo.run import due_for_trials
from evo.selection import select
from nets import seed_net
from nets.errors import InputError

CONFIG = """\
world: none
scenarios: [flat]
steps: 40
warmup: 5
seed: {seed}
generations: {generations}
population: {{size: 18, islands: 3, migration_interval: 3, keep_best: 1, reevaluate: never}}
variation:
  insert_neuron: {{probability: 0.05, max_hidden: 3}}
"""


def config(tmp_path, generations=7, seed=5):
    path = tmp_path / f"islands-{generations}-{seed}.yaml"
    path.write_text(CONFIG.format(seed=seed, generations=generations))
    return path


def lineage(run):
    with open(run / "lineage.csv", newline="") as handle:
        return {int(row["id"]): row for row in csv.DictReader(handle)}


def scored(members, values):
    """``members`` with the given fitness values (as if evaluated)."""
    return [
        replace(m, fitness=v, raw_fitness=v, evaluations=1)
        for m, v in zip(members, values, strict=True)
    ]


def test_generation_zero_is_dealt_out_to_the_islands_in_turn():
    config = RunConfig(world="none", population=Population(size=10, islands=3))
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    assert [m.island for m in members] == [0, 1, 2, 0, 1, 2, 0, 1, 2, 0]


def test_each_island_keeps_its_own_elite_and_its_children():
    """One island is far fitter than the others; with one population its lead would take
    every place, on islands the others go on with their own best."""
    config = RunConfig(
        world="none",
        population=Population(size=12, islands=3, keep_best=1, pressure=5.0, min_size=3),
    )
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    values = [10.0 if m.island == 0 else float(m.id) * 0.01 for m in members]
    previous = scored(members, values)
    children, _, migrations = breed(previous, 1, 100, config)
    assert migrations == []  # generation 1 is no migration generation
    by_id = {m.id: m for m in previous}
    for island, group in enumerate(on_islands(children, 3)):
        assert group, f"island {island} died out"
        best = island_best([m for m in previous if m.island == island])
        assert best.id in {m.id for m in group}, "the island's elite survives"
        for child in group:
            source = child.id if child.id in by_id else child.parent
            assert by_id[source].island == island, "children stay on their parent's island"
    # the same fitness values in one population: the leading island takes the places
    single = RunConfig(world="none", population=Population(size=12, keep_best=1, pressure=5.0))
    together, _, _ = breed(previous, 1, 100, single)
    origins = [by_id[m.id if m.id in by_id else m.parent].island for m in together]
    assert origins.count(0) > len(origins) - 2


def test_migration_copies_each_islands_best_to_the_next_island():
    config = RunConfig(world="none", population=Population(size=9, islands=3, migration_interval=2))
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    previous = scored(members, [float(m.id) for m in members])
    children, next_id, migrations = breed(previous, 2, 50, config)
    assert [(m.source, m.target) for m in migrations] == [(2, 0), (0, 1), (1, 2)]
    for migration in migrations:
        source_best = island_best([m for m in previous if m.island == migration.source])
        newcomer = next(m for m in children if m.id == migration.newcomer)
        assert newcomer.net == source_best.net and newcomer.parent == source_best.id
        assert newcomer.island == migration.target and newcomer.born == 2
        assert math.isnan(newcomer.fitness), "a newcomer is evaluated like any new net"
    assert next_id == max(m.id for m in children) + 1
    _, _, none = breed(previous, 3, 50, config)
    assert none == []


def test_island_run_logs_islands_migrates_and_keeps_every_island_alive(tmp_path):
    out = tmp_path / "run"
    state = evolve(config(tmp_path), out)
    rows = log_without_seconds(out)
    for row in rows:
        bests = [float(x) for x in row["island_best"].split()]
        assert len(bests) == 3 and max(bests) == pytest.approx(float(row["best_fitness"]), 1e-3)
    islands = read_island_bests(out)
    assert islands.shape == (len(rows), 3)
    assert np.allclose(islands.max(axis=1), [float(r["best_fitness"]) for r in rows], rtol=1e-3)
    figure = plot_fitness([out])
    assert len(figure.axes[0].lines) == 3 + 3  # best, mean, median, and one per island
    events = (out / "events.log").read_text()
    assert events.count("migration: island") == 3 * 2  # generations 3 and 6
    people = lineage(out)
    migrants = {int(line.split(" as ")[1]) for line in events.splitlines() if " as " in line}
    for ident, row in people.items():
        # generation 0's copies of the seed are dealt out; later children stay at home
        if row["parent"] and row["born"] != "0" and ident not in migrants:
            assert row["island"] == people[int(row["parent"])]["island"]
    assert {ind.island for ind in state.population} == {0, 1, 2}
    for island in range(3):
        count = sum(ind.island == island for ind in state.population)
        assert 2 <= count <= 12, (island, count)


def test_island_run_is_the_same_for_one_and_two_workers_and_when_resumed(tmp_path):
    evolve(config(tmp_path), tmp_path / "one", jobs=1)
    evolve(config(tmp_path), tmp_path / "two", jobs=2)
    assert_same_run(tmp_path / "one", tmp_path / "two", files=("best.yaml", "lineage.csv"))
    evolve(config(tmp_path), tmp_path / "part", overrides={"generations": 4})
    resume(tmp_path / "part", generations=7)
    assert_same_run(tmp_path / "one", tmp_path / "part", files=("best.yaml", "lineage.csv"))


def test_one_island_is_plain_ens3_selection_and_reproduction(tmp_path):
    """With one island, breeding is the single population's: the selection generator of
    (seed, generation) without an island index, one draw over everyone; and the run logs
    no island column."""
    config = RunConfig(world="none", seed=4, population=Population(size=12, pressure=1.0))
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    previous = scored(members, [float(m.id % 5) for m in members])
    pop = config.population
    counts = select(
        np.array([m.fitness for m in previous]),
        pop.size,
        pop.pressure,
        selection_rng(config.seed, 3),
        keep_best=pop.keep_best,
        min_size=pop.min_size,
        max_size=pop.max_size,
    )
    expected, expected_next = reproduce(previous, counts, 3, 100, config)
    bred, next_id, migrations = breed(previous, 3, 100, config)
    assert (bred, next_id, migrations) == (expected, expected_next, [])
    plain = tmp_path / "plain.yaml"
    plain.write_text(
        CONFIG.format(seed=5, generations=3).replace(", islands: 3, migration_interval: 3", "")
    )
    evolve(plain, tmp_path / "run")
    assert all(not row["island_best"] for row in log_without_seconds(tmp_path / "run"))


def test_islands_in_a_coevolution_are_refused_naming_the_key(tmp_path):
    from evo.setup import check_semantics

    seeds = RunConfig().seeds
    coevolving = Coevolution(fore=seeds, middle=seeds, hind=seeds, coupling=seeds)
    config = RunConfig(
        world="none:hexapod", population=Population(islands=2), coevolution=coevolving
    )
    with pytest.raises(InputError, match="population.islands"):
        check_semantics(config, file="run.yaml")


def test_zero_islands_is_a_config_error_naming_the_key(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(CONFIG.format(seed=1, generations=2).replace("islands: 3", "islands: 0"))
    with pytest.raises(InputError) as err:
        evolve(path, tmp_path / "run")
    assert "population.islands" in str(err.value) and "bad.yaml" in str(err.value)
    assert not (tmp_path / "run").exists()


def test_island_selection_streams_differ_between_islands():
    """Two islands with identical fitness values still draw their own offspring counts."""
    config = RunConfig(world="none", population=Population(size=40, islands=2, pressure=0.5))
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    values = [float(k // 2) for k in range(len(members))]  # the same values on both islands
    previous = scored(members, values)
    children, _, _ = breed(previous, 1, 1000, config)
    ids = {m.id for m in children}
    draws = [
        [(m.id in ids) + sum(c.parent == m.id for c in children) for m in group]
        for group in on_islands(previous, 2)
    ]
    assert [m.fitness for m in on_islands(previous, 2)[0]] == [
        m.fitness for m in on_islands(previous, 2)[1]
    ]
    assert draws[0] != draws[1]


def test_reevaluate_elite_retests_the_elite_of_every_island():
    config = RunConfig(
        world="none",
        population=Population(size=8, islands=2, keep_best=1, reevaluate="elite"),
    )
    members = initial_population([seed_net("empty", world="rail:hind")], config)
    veterans = scored(members, [float(m.id) for m in members])  # best: ids 7 and 8
    assert {m.id for m in due_for_trials(veterans, config)} == {7, 8}
    single = RunConfig(world="none", population=Population(size=8, keep_best=1, reevaluate="elite"))
    assert {m.id for m in due_for_trials(veterans, single)} == {8}
