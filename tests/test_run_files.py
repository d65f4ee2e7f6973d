"""Files a run writes: atomic, and readable by whoever the umask lets read them."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

from nets.files import file_mode, write_atomic

CONFIG = """\
world: none
scenarios: [flat]
steps: 20
generations: 2
population: {size: 5}
"""


def mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_write_atomic_follows_the_umask(tmp_path):
    old = os.umask(0o022)
    try:
        assert file_mode() == 0o644
        assert mode(write_atomic(tmp_path / "a.txt", "x")) == 0o644
        os.umask(0o077)
        assert mode(write_atomic(tmp_path / "b.txt", "x")) == 0o600
    finally:
        os.umask(old)
    assert not list(tmp_path.glob(".*.tmp"))


def test_every_file_of_a_run_is_readable_under_umask_022(tmp_path):
    config = tmp_path / "run.yaml"
    config.write_text(CONFIG)
    out = tmp_path / "run"
    command = [
        sys.executable,
        "-m",
        "evo.cli",
        "evolve",
        str(config),
        "--out",
        str(out),
        "--jobs",
        "1",
        "--no-progress",
    ]
    result = subprocess.run(
        command, capture_output=True, text=True, timeout=300, preexec_fn=lambda: os.umask(0o022)
    )
    assert result.returncode == 0, result.stderr
    files = [p for p in out.rglob("*") if p.is_file()]
    assert {p.name for p in files} >= {"best.yaml", "log.csv", "config.yaml", "fitness.png"}
    assert {p.name: oct(mode(p)) for p in files} == {p.name: oct(0o644) for p in files}
    # stderr is no terminal here: a line per generation says where the run is
    assert "gen    0/1" in result.stderr and "eta" in result.stderr
    assert "gen    1/1" in result.stderr


def test_the_log_holds_the_population_size_statistics(tmp_path):
    import csv

    import numpy as np

    from evo.api import evolve

    config = tmp_path / "run.yaml"
    config.write_text(
        CONFIG.replace("generations: 2", "generations: 1") + "variation:\n"
        "  insert_synapse: {probability: 0.5}\n"
    )
    evolve(config, tmp_path / "run")
    row = next(csv.DictReader((tmp_path / "run" / "log.csv").open()))
    born = [
        r for r in csv.DictReader((tmp_path / "run" / "lineage.csv").open()) if r["born"] == "0"
    ]
    synapses = np.array([float(r["synapses"]) for r in born])
    assert float(row["mean_synapses"]) == round(synapses.mean(), 3)
    assert float(row["sd_synapses"]) == round(synapses.std(), 3) > 0
