"""A batch on a real dask cluster: a scheduler and two worker processes on the loopback
address, started as a user would start them, give the results of ``--jobs 1``."""

from __future__ import annotations

import csv
import shutil
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

pytest.importorskip("distributed", reason="the cluster extra is not installed")

from evo.batch import run_batch  # noqa: E402

CONFIG = "world: none\nscenarios: [flat]\nsteps: 30\ngenerations: 3\npopulation: {size: 6}\n"
DASK = Path(sys.executable).with_name("dask")


def free_port() -> int:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return sock.getsockname()[1]


def logs(batch: Path, seeds) -> list[list[dict]]:
    """Every seed's log.csv without the wall-time column."""
    out = []
    for seed in seeds:
        with (batch / f"seed-{seed}" / "log.csv").open() as handle:
            out.append(
                [{k: v for k, v in r.items() if k != "seconds"} for r in csv.DictReader(handle)]
            )
    return out


@pytest.fixture
def cluster(tmp_path):
    """``dask scheduler`` and two ``dask worker`` processes, stopped after the test."""
    if not DASK.exists() and shutil.which("dask") is None:
        pytest.skip("no dask command")
    command = str(DASK) if DASK.exists() else "dask"
    address = f"tcp://127.0.0.1:{free_port()}"
    port = address.rsplit(":", 1)[1]
    logs_dir = tmp_path / "cluster"
    logs_dir.mkdir()
    processes = [
        subprocess.Popen(
            [command, "scheduler", "--host", "127.0.0.1", "--port", port, "--no-dashboard"],
            stdout=subprocess.DEVNULL,
            stderr=(logs_dir / "scheduler.log").open("w"),
        )
    ]
    for k in range(2):
        processes.append(
            subprocess.Popen(
                [
                    command,
                    "worker",
                    address,
                    "--nthreads",
                    "1",
                    "--nworkers",
                    "1",
                    "--no-dashboard",
                    "--name",
                    f"w{k}",
                    "--local-directory",
                    str(logs_dir / f"w{k}"),
                ],
                stdout=subprocess.DEVNULL,
                stderr=(logs_dir / f"worker{k}.log").open("w"),
            )
        )
    from distributed import Client

    try:
        deadline = time.monotonic() + 60
        while True:
            try:
                with Client(address, timeout=5) as client:
                    if len(client.scheduler_info()["workers"]) == 2:
                        break
            except OSError:
                pass
            if time.monotonic() > deadline:
                pytest.fail(
                    "the dask cluster did not come up: "
                    + (logs_dir / "scheduler.log").read_text()[-500:]
                )
            time.sleep(0.5)
        yield address
    finally:
        for process in reversed(processes):
            process.terminate()
        for process in processes:
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()


def test_a_batch_on_a_scheduler_and_two_workers_matches_jobs_1(cluster, tmp_path):
    config = tmp_path / "tiny.yaml"
    config.write_text(CONFIG)
    quiet = dict(echo=lambda line: None)
    seeds = (0, 1)
    run_batch(config, tmp_path / "local", seeds, jobs=1, **quiet)
    run_batch(
        config, tmp_path / "cluster-run", seeds, jobs=2, backend="dask", scheduler=cluster, **quiet
    )
    local, remote = logs(tmp_path / "local", seeds), logs(tmp_path / "cluster-run", seeds)
    assert all(len(log) == 3 for log in remote)
    assert remote == local
    assert local[0] != local[1]  # two seeds, two different runs
