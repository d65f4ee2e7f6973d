"""Workers cannot change results or hang a run: deaths and hung trials cost retries of
exactly the missing trials (logged), workers end with their run, and what loky's helper
processes print never reaches the user."""

from __future__ import annotations

import functools
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from conftest import assert_same_run, log_without_seconds, start_evolve, wait_for_generations

from evo.api import evolve
from evo.evaluate import (
    ATTEMPTS,
    TIMEOUT_FACTOR,
    TIMEOUT_FLOOR,
    Evaluator,
    TrialJob,
    TrialReport,
    run_job,
)
from nets import dumps_net, seed_net

CONFIG = """\
world: none
scenarios: [flat]
steps: {steps}
warmup: 0
seed: 5
generations: {generations}
population: {{size: 6, min_size: 2}}
"""
"""A run on the physics-free world whose trials take long enough to be caught in a worker."""


def jobs(count: int, steps: int = 40) -> list[TrialJob]:
    """``count`` physics-free trials, four per individual."""
    return [
        TrialJob(
            individual=k // 4,
            world="none",
            net=seed_net("oscillator"),
            scenario="flat",
            trial=k % 4,
            steps=steps,
            warmup=0,
            noise=0.02,
            seed=k,
        )
        for k in range(count)
    ]


def parallel(evaluator: Evaluator, round_: object) -> list[str]:
    """Make ``evaluator`` run its rounds through ``round_`` (no processes); its log lines."""
    logged: list[str] = []
    evaluator._n_jobs = 2
    evaluator._round = round_  # type: ignore[method-assign]
    evaluator.log = logged.append
    return logged


def test_a_dying_worker_fails_only_its_own_job():
    def dying_round(batch, timeout):
        for job in batch:
            if job.individual == 4:
                raise OSError("worker died")
            yield run_job(job)

    work = jobs(24)
    logged = parallel(evaluator := Evaluator(), dying_round)
    reports = list(evaluator.run(work))
    assert [(r.individual, r.trial) for r in reports] == [(j.individual, j.trial) for j in work]
    assert [r.individual for r in reports if r.error] == [4, 4, 4, 4]
    assert all(f"({ATTEMPTS} attempts)" in r.error for r in reports if r.error)
    assert any(
        "individual 4" in line and "failed: worker failed: OSError" in line for line in logged
    )


def test_a_worker_death_reruns_exactly_the_missing_trials_and_logs_it():
    calls = []

    def dies_once(batch, timeout):
        calls.append(len(batch))
        for k, job in enumerate(batch):
            if len(calls) == 1 and k == 17:
                raise OSError(
                    "A worker process was unexpectedly terminated.\n"
                    "The exit codes of the workers are {SIGKILL(-9)}"
                )
            yield run_job(job)

    work = jobs(48)
    logged = parallel(evaluator := Evaluator(), dies_once)
    reports = list(evaluator.run(work))
    assert reports == [run_job(job) for job in work]  # each trial once, in order
    assert calls == [48, 15, 16]  # the 31 trials without a report, in two halves
    assert logged == [
        "a worker died (exit code {SIGKILL(-9)}); the 31 trials without a report run again"
    ]


def test_a_trial_without_progress_is_run_again_once_then_failed():
    import multiprocessing

    hung = []

    def hangs(batch, timeout):
        for job in batch:
            if job.trial == 0 and (job.individual == 2 or (job.individual == 1 and not hung)):
                hung.append(job.individual)
                raise multiprocessing.TimeoutError  # what joblib raises after ``timeout``
            yield run_job(job)

    work = jobs(16)
    logged = parallel(evaluator := Evaluator(trial_timeout=7), hangs)
    reports = list(evaluator.run(work))
    undisturbed = [run_job(job) for job in work]
    assert [k for k, r in enumerate(reports) if r.error] == [8]
    assert reports[8].error == f"no progress for 7 s ({ATTEMPTS} attempts)"
    assert reports[:8] + reports[9:] == undisturbed[:8] + undisturbed[9:]
    assert hung == [1, 2, 2]
    assert logged == [
        "individual 1: flat trial 0: no progress for 7 s; cancelled, run again with the 11 "
        "trials after it",
        "individual 2: flat trial 0: no progress for 7 s; cancelled, run again with the 7 "
        "trials after it",
        "individual 2: flat trial 0: failed: no progress for 7 s (2 attempts)",
    ]


def test_the_automatic_trial_timeout_follows_the_slowest_trial():
    evaluator = Evaluator()
    assert evaluator.timeout() == TIMEOUT_FLOOR
    evaluator._slowest = 30.0
    assert evaluator.timeout() == TIMEOUT_FACTOR * 30.0
    evaluator.trial_timeout = 5
    assert evaluator.timeout() == 5.0


def hanging(job: TrialJob, folder: str, hangs: dict[int, int]) -> TrialReport:
    """run_job, except that trial 0 of individual i hangs in its first ``hangs[i]`` runs
    (counted by files in ``folder``, as the runs happen on different workers)."""
    if job.trial == 0 and job.individual in hangs:
        runs = len(list(Path(folder).glob(f"{job.individual}-*")))
        if runs < hangs[job.individual]:
            Path(folder, f"{job.individual}-{runs}").touch()
            time.sleep(600)
    return run_job(job)


@pytest.mark.slow
def test_a_hung_trial_is_cancelled_retried_once_then_failed(tmp_path):
    work = jobs(16, steps=2000)
    with Evaluator(2, trial_timeout=10) as evaluator:
        evaluator.work = functools.partial(hanging, folder=str(tmp_path), hangs={1: 1, 2: 99})
        logged: list[str] = []
        evaluator.log = logged.append
        reports = list(evaluator.run(work))
    undisturbed = [run_job(job) for job in work]
    failed = [k for k, r in enumerate(reports) if r.error]
    assert failed == [8]  # individual 2's trial 0: hung twice
    assert reports[8].error == f"no progress for 10 s ({ATTEMPTS} attempts)"
    assert reports[:8] + reports[9:] == undisturbed[:8] + undisturbed[9:]  # 1's retry included
    runs = {p.name for p in tmp_path.iterdir()}  # a hung run cut short by another's is no try
    assert {"1-0", "2-0", "2-1"} <= runs and "1-1" not in runs
    assert any(line.startswith("individual 1: flat trial 0: no progress") for line in logged)
    assert "individual 2: flat trial 0: failed: no progress for 10 s (2 attempts)" in logged


def children(pid: int, marker: bytes = b"LokyProcess") -> list[int]:
    """Process ids of the children of ``pid`` whose command line holds ``marker`` (by
    default: its loky workers)."""
    found = []
    for entry in Path("/proc").iterdir():
        try:
            stat = (entry / "stat").read_text()
            command = (entry / "cmdline").read_bytes()
        except (OSError, ValueError):
            continue
        if int(stat.rsplit(")", 1)[1].split()[1]) == pid and marker in command:
            found.append(int(entry.name))
    return found


def state_of(pid: int) -> str:
    """A process's state letter (R running, S sleeping, T stopped, Z zombie; '' if gone)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return ""


def busy_worker(pid: int, timeout: float = 60.0) -> int:
    """A loky worker of ``pid`` caught running (inside a trial, as trials dominate its time)."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        for worker in children(pid):
            if state_of(worker) == "R":
                return worker
        time.sleep(0.005)
    raise AssertionError("no worker was seen running")


@pytest.fixture(scope="module")
def undisturbed(tmp_path_factory):
    """The CLI tests' config and its run on one worker, undisturbed."""
    folder = tmp_path_factory.mktemp("workers")
    path = folder / "slow-trials.yaml"
    path.write_text(CONFIG.format(steps=3000, generations=5))
    evolve(path, folder / "undisturbed", jobs=1)
    return path, folder / "undisturbed"


def disturb(config: Path, out: Path, sig: signal.Signals) -> tuple[subprocess.Popen, str]:
    """Run ``config`` on two workers (trial timeout 10 s), send ``sig`` to a worker caught
    in a trial after generation 1, and wait for the run to end; the process and stderr."""
    process = start_evolve(config, out, capture=True, jobs=2, extra=("--trial-timeout", "10"))
    wait_for_generations(out, 1)
    os.kill(busy_worker(process.pid), sig)
    _, err = process.communicate(timeout=300)
    return process, err


@pytest.mark.slow
def test_a_stopped_worker_costs_a_retry_and_changes_nothing(undisturbed, tmp_path):
    config, reference = undisturbed
    process, err = disturb(config, tmp_path / "run", signal.SIGSTOP)
    assert process.returncode == 0, err
    assert_same_run(reference, tmp_path / "run")
    events = (tmp_path / "run" / "events.log").read_text()
    assert "no progress for 10 s; cancelled, run again" in events
    assert "Traceback" not in err


@pytest.mark.slow
def test_a_killed_worker_costs_a_retry_and_changes_nothing(undisturbed, tmp_path):
    config, reference = undisturbed
    process, err = disturb(config, tmp_path / "run", signal.SIGKILL)
    assert process.returncode == 0, err
    assert_same_run(reference, tmp_path / "run")  # no trial counted twice, none lost
    events = (tmp_path / "run" / "events.log").read_text()
    assert "a worker died (exit code" in events
    assert "without a report run again" in events or "cancelled, run again" in events


def test_workers_end_within_seconds_of_a_killed_main_process(tmp_path):
    path = tmp_path / "endless.yaml"
    path.write_text(CONFIG.format(steps=200, generations="null"))
    process = start_evolve(path, tmp_path / "run", jobs=2)
    wait_for_generations(tmp_path / "run", 1)
    workers = children(process.pid)
    assert len(workers) == 2
    os.kill(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 20  # loky alone keeps them 300 s
    while time.monotonic() < deadline and any(state_of(w) not in ("", "Z") for w in workers):
        time.sleep(0.1)
    assert [state_of(w) for w in workers if state_of(w) not in ("", "Z")] == []


def test_a_killed_resource_tracker_prints_no_traceback(tmp_path):
    path = tmp_path / "short.yaml"
    path.write_text(CONFIG.format(steps=200, generations=30))
    process = start_evolve(path, tmp_path / "run", capture=True, jobs=2)
    wait_for_generations(tmp_path / "run", 1)
    trackers = children(process.pid, b"loky.backend.resource_tracker")
    assert trackers
    os.kill(trackers[0], signal.SIGKILL)
    _, err = process.communicate(timeout=300)
    assert process.returncode == 0, err
    assert "Traceback" not in err and "KeyError" not in err and "resource_tracker" not in err
    assert len(log_without_seconds(tmp_path / "run")) == 30


def test_ctrl_c_in_a_batch_stops_the_batch(tmp_path):
    path = tmp_path / "endless.yaml"
    path.write_text(CONFIG.format(steps=40, generations="null"))
    out = tmp_path / "batch"
    command = [sys.executable, "-m", "evo.cli", "evolve", str(path), "--seeds", "1-3"]
    process = subprocess.Popen(
        [*command, "--out", str(out), "--jobs", "1", "--no-progress"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    wait_for_generations(out / "seed-1", 2)
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 0, err
    assert "Traceback" not in err
    assert f"the batch stops here (continue it with --resume {out})" in err
    assert not (out / "seed-2").exists()
    assert "interrupted; last complete generation" in (out / "seed-1" / "events.log").read_text()


def test_one_and_two_workers_agree_on_a_population_with_a_blowing_up_net(tmp_path):
    from test_sim_poisoned_world import exploding

    (tmp_path / "exploding.yaml").write_text(dumps_net(exploding("rail:hind")))
    path = tmp_path / "poisoned.yaml"
    path.write_text(
        "world: rail:hind\nscenarios: [flat]\nsteps: 40\nwarmup: 5\ntrials: 2\ngenerations: 3\n"
        "seeds: [exploding.yaml, seed:stick-insect]\npopulation: {size: 4, min_size: 2}\n"
    )
    evolve(path, tmp_path / "one", jobs=1)
    evolve(path, tmp_path / "two", jobs=2)
    assert_same_run(tmp_path / "one", tmp_path / "two")
    events = (tmp_path / "one" / "events.log").read_text()
    assert "generation 0: individual" in events and "failed" in events  # the net blew up


@pytest.mark.parametrize(
    ("options", "message"),
    [
        (["--trial-timeout", "0"], "--trial-timeout: expected an integer between 1 and 86400"),
        (["--seeds", "1-2", "--trial-timeout", "5"], "set trial_timeout in the config"),
    ],
)
def test_a_trial_timeout_that_cannot_be_meant_is_one_line_and_exit_2(
    tmp_path, capsys, options, message
):
    from evo.cli import main

    path = tmp_path / "run.yaml"
    path.write_text(CONFIG.format(steps=20, generations=1))
    out = tmp_path / "run"
    assert main(["evolve", str(path), "--out", str(out), *options]) == 2
    error = capsys.readouterr().err
    assert error.count("\n") == 1 and message in error, error
    assert not out.exists()
