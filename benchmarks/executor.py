"""Executor overhead: raw physics stepping vs a full trial, side by side (prints, never asserts).

    python benchmarks/executor.py [--steps 1000] [--rounds 3] [--clock wall|cpu]

For each world:
(a) raw physics: the scene stepped with constant motor commands (every joint mid range),
    no sensing; a different motion from the trial's, so only a rough reference;
(b) a full trial through ``run_trial`` (sensing, foot rays, contacts, net, noise, servo
    commands, fitness terms) with the same number of physics steps, timing the
    stepSimulation calls inside it: overhead = (trial - its physics) / its physics;
(c) the reproducible reset (robot rebuild) as a share of one trial.
Medians of ``--rounds``. ``--clock cpu`` times with this process's CPU time instead of the
wall clock: on a shared machine the wall clock also counts the time other processes hold
the core (pybullet DIRECT runs in this process, on this thread).
"""

from __future__ import annotations

import argparse
import statistics
import time

from nets import seed_net
from sim import make_world, run_trial
from sim.patterns import hold

PHYSICS_PER_NET = 10
CLOCKS = {"wall": time.perf_counter, "cpu": time.process_time}


def raw_physics(world, net_steps: int, clock=time.perf_counter) -> float:
    """Constant motor commands (every joint mid range), stepping only."""
    world.reset()
    world.act(hold(len(world.legs), 0.0))
    start = clock()
    world.step_physics_only(net_steps * PHYSICS_PER_NET)
    return clock() - start


def full_trial(world, net, net_steps: int, clock=time.perf_counter) -> tuple[float, float]:
    """(trial seconds, seconds spent inside stepSimulation during that trial)."""
    physics = [0.0]
    original = world.step

    def timed_step(n: int = PHYSICS_PER_NET) -> None:
        start = clock()
        world.step_physics_only(n)
        physics[0] += clock() - start
        world._read_state()

    world.step = timed_step
    try:
        start = clock()
        run_trial(net, world, "flat", net_steps, seed=1)
        total = clock() - start
    finally:
        world.step = original
    return total, physics[0]


def reset_cost(world, repeats: int = 20, clock=time.perf_counter) -> float:
    world.reset()
    start = clock()
    for _ in range(repeats):
        world.reset()
    return (clock() - start) / repeats


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=1000, help="net steps per trial")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--clock", choices=sorted(CLOCKS), default="wall")
    args = parser.parse_args()
    clock = CLOCKS[args.clock]
    cases = [
        ("rail:hind", seed_net("stick-insect")),
        ("hexapod", seed_net("empty", world="hexapod")),
    ]
    header = (
        f"{'world':<10} {'raw s':>7} {'trial s':>8} {'physics in trial s':>19} "
        f"{'overhead':>9} {'us/update':>10} {'steps/s raw':>12} {'in trial':>9} {'reset ms':>9} "
        f"{'reset/trial':>12}"
    )
    print(
        f"{args.steps} net steps x {PHYSICS_PER_NET} physics steps, median of {args.rounds}, "
        f"{args.clock} clock"
    )
    print(header)
    for name, net in cases:
        world = make_world(name)
        run_trial(net, world, "flat", 30, seed=0)  # warm caches
        raw = statistics.median(raw_physics(world, args.steps, clock) for _ in range(args.rounds))
        timings = sorted(full_trial(world, net, args.steps, clock) for _ in range(args.rounds))
        trial, physics = timings[len(timings) // 2]
        reset = statistics.median(reset_cost(world, clock=clock) for _ in range(args.rounds))
        physics_steps = args.steps * PHYSICS_PER_NET
        per_update = 1e6 * (trial - physics) / args.steps
        print(
            f"{name:<10} {raw:7.3f} {trial:8.3f} {physics:19.3f} "
            f"{100 * (trial - physics) / physics:8.1f}% {per_update:10.1f} "
            f"{physics_steps / raw:12.0f} "
            f"{physics_steps / trial:9.0f} {1000 * reset:9.2f} {100 * reset / trial:11.2f}%"
        )
        world.close()


if __name__ == "__main__":
    main()
