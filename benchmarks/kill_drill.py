"""Kill -9 drill: runs killed at random moments recover to the uninterrupted run.

Each round starts ``ens3 evolve`` on a small physics-free config, kills it with SIGKILL
after a random delay (a third of the rounds within the first half second: set-up and the
first files; the rest anywhere in the run, so kills land inside checkpoint, log and best
net writes), then does what a user would: ``--resume DIR`` when the run directory holds a
run, else the same command again. It then compares log.csv (without wall time),
lineage.csv and best.yaml with an uninterrupted run. A round where the run finished
before the kill counts as 'not interrupted' and is repeated with a shorter delay.

    python benchmarks/kill_drill.py --rounds 20 --out /tmp/drill
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from nets.netfile import load_net

CONFIG = """world: none
scenarios: [flat]
steps: 100
generations: 12
seed: 3
population: {size: 20}
"""


def ens3(*args: str, wait: bool = True) -> subprocess.Popen | subprocess.CompletedProcess:
    """``ens3 ARGS`` as a user runs it (quiet)."""
    command = [sys.executable, "-m", "evo.cli", *args, "--no-progress"]
    if not wait:
        return subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return subprocess.run(command, capture_output=True, text=True, timeout=600)


def fingerprint(run: Path) -> tuple[str, str, str]:
    """What must reproduce: the log without its seconds column, the lineage, the best net."""
    rows = (run / "log.csv").read_text().splitlines()
    header = rows[0].split(",")
    column = header.index("seconds")
    log = "\n".join(",".join(c for k, c in enumerate(r.split(",")) if k != column) for r in rows)
    net = load_net(run / "best.yaml")  # its name and meta name the run directory
    best = repr((net.neurons, net.synapses, net.meta.get("generation"), net.meta.get("fitness")))
    return log, (run / "lineage.csv").read_text(), best


def recover(config: Path, out: Path) -> subprocess.CompletedProcess:
    """What a user does after the kill."""
    if (out / "setup.pkl").is_file():
        return ens3("evolve", "--resume", str(out))
    return ens3("evolve", str(config), "--out", str(out))


def drill(rounds: int, folder: Path, seed: int) -> int:
    """Run the drill; the number of rounds that did not recover identically."""
    folder.mkdir(parents=True, exist_ok=True)
    config = folder / "drill.yaml"
    config.write_text(CONFIG)
    reference = folder / "reference"
    shutil.rmtree(reference, ignore_errors=True)
    start = time.monotonic()
    done = ens3("evolve", str(config), "--out", str(reference))
    full = time.monotonic() - start
    if done.returncode != 0:
        print(done.stderr)
        return rounds
    expected = fingerprint(reference)
    rng = random.Random(seed)
    failures, k = 0, 0
    while k < rounds:
        out = folder / f"round-{k:02d}"
        shutil.rmtree(out, ignore_errors=True)
        delay = rng.uniform(0.0, 0.5) if k % 3 == 0 else rng.uniform(0.5, full)
        process = ens3("evolve", str(config), "--out", str(out), wait=False)
        time.sleep(delay)
        if process.poll() is not None:  # finished before the kill: not a drill round
            full = max(0.6, full * 0.8)
            continue
        os.kill(process.pid, signal.SIGKILL)
        process.wait()
        stage = "set-up" if not (out / "setup.pkl").is_file() else "run"
        result = recover(config, out)
        same = result.returncode == 0 and fingerprint(out) == expected
        failures += not same
        verdict = "identical" if same else f"DIFFERENT (exit {result.returncode})"
        print(f"round {k + 1:2d}: killed after {delay:5.2f} s ({stage}): {verdict}", flush=True)
        if not same and result.stderr:
            print("   ", result.stderr.strip().splitlines()[-1])
        k += 1
    print(f"{rounds - failures} of {rounds} killed runs recovered to the uninterrupted run")
    return failures


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=20)
    parser.add_argument("--out", type=Path, default=Path("runs/kill-drill"))
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    return 1 if drill(args.rounds, args.out, args.seed) else 0


if __name__ == "__main__":
    raise SystemExit(main())
