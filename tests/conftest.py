"""Shared test helpers."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest


def run_cli(*args: str, cwd=None) -> subprocess.CompletedProcess:
    """Run ``ens3`` in a subprocess, as a user would, capturing text output."""
    return subprocess.run(
        [sys.executable, "-m", "evo.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=600,
    )


@pytest.fixture
def cli():
    return run_cli


def log_without_seconds(run_dir) -> list[dict[str, str]]:
    """A run's log.csv rows without the wall-clock column (the part that must reproduce)."""
    import csv
    from pathlib import Path

    with open(Path(run_dir) / "log.csv", newline="") as handle:
        rows = list(csv.DictReader(handle))
    for row in rows:
        row.pop("seconds")
    return rows


def without_provenance(text: str) -> str:
    """A net file's text without what names its run directory (name, description, meta
    run and config), the part two runs of one config in two directories may differ in."""
    from dataclasses import replace

    from nets import dumps_net, loads_net

    net = loads_net(text)
    meta = {k: v for k, v in net.meta.items() if k not in ("run", "config")}
    return dumps_net(replace(net, name="", description="", meta=meta))


def assert_same_run(a, b, files=("best.yaml",)) -> None:
    """Two run directories hold the same run: the same log (wall time aside) and files
    (nets apart from the run directory's name they carry)."""
    assert log_without_seconds(a) == log_without_seconds(b)
    for name in files:
        text_a, text_b = (Path(a) / name).read_text(), (Path(b) / name).read_text()
        if name.endswith(".yaml"):
            text_a, text_b = without_provenance(text_a), without_provenance(text_b)
        assert text_a == text_b, name


def start_evolve(
    config_path, out, *, capture: bool = False, jobs: int = 1, extra: tuple[str, ...] = ()
) -> subprocess.Popen:
    """``ens3 evolve CONFIG --out OUT`` in a subprocess on ``jobs`` workers, no progress bar
    (``extra``: more options)."""
    stream = subprocess.PIPE if capture else subprocess.DEVNULL
    command = [
        sys.executable,
        "-m",
        "evo.cli",
        "evolve",
        str(config_path),
        "--out",
        str(out),
        "--no-progress",
        "--jobs",
        str(jobs),
        *extra,
    ]
    return subprocess.Popen(command, stdout=stream, stderr=stream, text=capture)


def wait_for_generations(out, count: int, timeout: float = 60.0) -> None:
    """Return once the run in ``out`` has logged more than ``count`` generations."""
    import time
    from pathlib import Path

    log = Path(out) / "log.csv"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if log.exists() and len(log.read_text().splitlines()) > count + 1:
            return
        time.sleep(0.01)


def kill_and_resume(config_path, out, *, after: int, generations: int):
    """Start a run, SIGKILL it after ``after`` logged generations (but before it finishes),
    then ``ens3 evolve --resume`` it; the completed resume process is returned."""
    import os
    import signal

    process = start_evolve(config_path, out)
    wait_for_generations(out, after)
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    assert len(log_without_seconds(out)) < generations, "the run was killed before it finished"
    return subprocess.run(
        [sys.executable, "-m", "evo.cli", "evolve", "--resume", str(out), "--no-progress"],
        capture_output=True,
        text=True,
    )
