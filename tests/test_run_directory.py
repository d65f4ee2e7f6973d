"""Run directories are safe: one process runs a run, set-up is all or nothing, --overwrite
deletes only what ens3 wrote, and resume cleans the leftovers of interrupted writes."""

from __future__ import annotations

import os
import signal

import pytest
from conftest import start_evolve, wait_for_generations

from evo.cli import main
from evo.store import RunStore
from nets import InputError

CONFIG = "world: none\nscenarios: [flat]\nsteps: 40\ngenerations: {g}\npopulation: {{size: 8}}\n"


def write_config(tmp_path, generations: int = 2):
    path = tmp_path / "run.yaml"
    path.write_text(CONFIG.format(g=generations))
    return path


def test_a_running_run_refuses_a_second_process_and_a_killed_one_frees_it(tmp_path, capsys):
    config = write_config(tmp_path, generations=100000)
    out = tmp_path / "run"
    process = start_evolve(config, out)
    try:
        wait_for_generations(out, 1)
        for argv in (
            ["evolve", "--resume", str(out)],
            ["evolve", str(config), "--out", str(out), "--overwrite"],
            ["evolve", str(config), "--out", str(out)],
        ):
            assert main(argv) == 2
            error = capsys.readouterr().err
            assert error.count("\n") == 1
            assert f"pid {process.pid}" in error or "not empty" in error, error
    finally:
        process.send_signal(signal.SIGKILL)
        process.wait()
    assert "pid" in (out / "run.lock").read_text()  # the dead holder's note stays ...
    assert main(["evolve", "--resume", str(out), "--generations", "3", "--no-progress"]) == 0
    assert f"pid {os.getpid()}" in (out / "run.lock").read_text()  # ... but binds no one


def test_overwrite_deletes_only_what_ens3_wrote(tmp_path, capsys):
    config = write_config(tmp_path)
    out = tmp_path / "run"
    assert main(["evolve", str(config), "--out", str(out), "--no-progress"]) == 0
    (out / "my-notes.txt").write_text("keep me")
    assert main(["evolve", str(config), "--out", str(out), "--overwrite"]) == 2
    assert "my-notes.txt, which ens3 did not write" in capsys.readouterr().err
    assert (out / "my-notes.txt").read_text() == "keep me" and (out / "setup.pkl").exists()
    (out / "my-notes.txt").unlink()
    before = (out / "setup.pkl").stat().st_mtime_ns
    assert main(["evolve", str(config), "--out", str(out), "--overwrite", "--no-progress"]) == 0
    assert (out / "setup.pkl").stat().st_mtime_ns != before


def test_a_kill_during_set_up_leaves_no_half_run(tmp_path, monkeypatch):
    import evo.trust as store

    config = write_config(tmp_path)
    out = tmp_path / "run"
    real = store.write_atomic

    def dies_before_setup(path, data):
        if path.name == "setup.pkl":
            raise KeyboardInterrupt  # as a kill between two writes
        return real(path, data)

    monkeypatch.setattr(store, "write_atomic", dies_before_setup)
    with pytest.raises(KeyboardInterrupt):
        main(["evolve", str(config), "--out", str(out), "--no-progress"])
    monkeypatch.setattr(store, "write_atomic", real)
    assert not out.exists()  # neither a run nor a dead directory in the way
    assert not list(tmp_path.glob(".run.*"))
    assert main(["evolve", str(config), "--out", str(out), "--no-progress"]) == 0


def test_resume_removes_the_temporary_files_of_interrupted_writes(tmp_path):
    config = write_config(tmp_path)
    out = tmp_path / "run"
    assert main(["evolve", str(config), "--out", str(out), "--no-progress"]) == 0
    (out / ".checkpoint.pkl.abc123.tmp").write_bytes(b"half")
    (out / ".log.csv.xyz.tmp").write_text("half")
    assert main(["evolve", "--resume", str(out), "--generations", "3", "--no-progress"]) == 0
    assert not list(out.glob(".*.tmp"))


def test_the_lock_names_its_holder(tmp_path):
    store = RunStore(tmp_path)
    store.lock()
    other = RunStore(tmp_path)
    with pytest.raises(InputError, match=f"in use by pid {os.getpid()} on host"):
        other.lock()


def test_run_state_that_this_user_did_not_write_is_never_unpickled(tmp_path, capsys):
    import pickle

    config = write_config(tmp_path)
    out = tmp_path / "run"
    assert main(["evolve", str(config), "--out", str(out), "--no-progress"]) == 0
    marker = tmp_path / "pwned"

    class Payload:
        def __reduce__(self):
            return (open, (str(marker), "w"))

    (out / "checkpoint.pkl").write_bytes(pickle.dumps(Payload()))  # a crafted run state
    capsys.readouterr()
    for argv in (["evolve", "--resume", str(out)], ["status", str(out)]):
        assert main(argv) == 2
        error = capsys.readouterr().err
        assert "not signed with this user's ens3 key" in error and error.count("\n") == 1
    assert not marker.exists()
