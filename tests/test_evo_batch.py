"""Batches of seeds: one directory, a summary, a band plot, resumable; and comparisons."""

from __future__ import annotations

import csv
import shutil

import pytest

from evo.batch import compare_batches, parse_seeds, run_batch
from evo.cli import main
from nets import InputError

CONFIG = (
    "world: none\nscenarios: [flat]\nsteps: 30\ngenerations: 3\npopulation: {{size: 6}}\n{extra}"
)


def rows(folder):
    with (folder / "summary.csv").open() as handle:
        return [{k: v for k, v in row.items() if k != "seconds"} for row in csv.DictReader(handle)]


@pytest.fixture(scope="module")
def batches(tmp_path_factory):
    folder = tmp_path_factory.mktemp("batches")
    free, costly = folder / "free.yaml", folder / "costly.yaml"
    free.write_text(CONFIG.format(extra=""))
    costly.write_text(CONFIG.format(extra="cost: {synapse: 0.05, neuron: 0.1}\n"))
    quiet = dict(echo=lambda line: None)
    run_batch(free, folder / "free", (0, 1, 2, 3, 4), jobs=2, **quiet)
    run_batch(costly, folder / "costly", (0, 1, 2, 3, 4), jobs=1, **quiet)
    return folder


def test_a_batch_runs_each_seed_as_its_own_run_and_summarises_them(batches):
    summary = rows(batches / "free")
    assert [int(r["seed"]) for r in summary] == [0, 1, 2, 3, 4]
    for row in summary:
        run = batches / "free" / f"seed-{row['seed']}"
        with (run / "log.csv").open() as handle:
            best = [float(r["best_fitness"]) for r in csv.DictReader(handle)]
        assert float(row["final_fitness"]) == pytest.approx(best[-1], rel=1e-5)
        assert float(row["best_fitness"]) == pytest.approx(max(best), rel=1e-5)
        assert "seed=" in (run / "config.yaml").read_text()  # the seed override is recorded
    assert len({r["final_fitness"] for r in summary}) > 1  # five seeds, five runs
    assert (batches / "free" / "bands.png").stat().st_size > 0


def test_a_killed_batch_resumes_to_the_same_summary(batches, tmp_path):
    copy = tmp_path / "free"
    shutil.copytree(batches / "free", copy)
    shutil.rmtree(copy / "seed-3")  # killed before seed 3 began
    shutil.rmtree(copy / "seed-4")
    (copy / "summary.csv").unlink()
    assert main(["evolve", "--resume", str(copy), "--jobs", "1", "--no-progress"]) == 0
    assert rows(copy) == rows(batches / "free")


def test_compare_gives_each_measure_an_interval_and_a12(batches, capsys):
    result = {row.measure: row for row in compare_batches(batches / "free", batches / "costly")}
    synapses = result["synapses"]
    assert synapses.median_a >= synapses.median_b  # costs keep nets small
    assert "A12" in synapses.text and "[" in synapses.text
    assert main(["compare", str(batches / "free"), str(batches / "costly")]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].startswith("measure") and "final_fitness" in out


@pytest.mark.parametrize(
    ("text", "seeds"), [("0-4", (0, 1, 2, 3, 4)), ("1,3,5", (1, 3, 5)), ("0-1,7", (0, 1, 7))]
)
def test_seed_lists(text, seeds):
    assert parse_seeds(text) == seeds


@pytest.mark.parametrize("text", ["", "3-1", "a", "1,1", "-2"])
def test_bad_seed_lists_are_refused(text):
    with pytest.raises(InputError):
        parse_seeds(text)
