"""Executor overhead: raw physics stepping vs a full trial, side by side (prints, never asserts).

    python benchmarks/executor.py [--steps 1000] [--rounds 3] [--clock wall|cpu]

For each world:
(a) raw physics: the scene stepped with constant motor commands (every joint mid range),
    no sensing; a different motion from the trial's, so only a rough reference;
(b) a full trial through ``run_trial`` (sensing, foot rays, contacts, net, noise, servo
    commands, fitness terms, the reset) with the same number of physics steps, timing the
    stepSimulation calls inside it: overhead = (trial - its physics) / its physics, both
    without the cost of the clock calls (:func:`full_trial`);
(c) the reproducible reset (robot rebuild) as a share of one trial;
(d) the floor: the same trial's servo targets replayed by a loop that makes only pybullet
    calls, timed like (b): first the calls a trial strictly needs (read the joints, send
    the targets, step), then every query the executor makes (also the base pose and the
    contacts; the foot frames are computed, ``sim.kinematics``). No executor on pybullet
    can go below the second.
Medians of ``--rounds``; the overhead and us/update are medians of each round's own
figures, with their range over the rounds beside them. ``--clock cpu`` times with this
process's CPU time instead of the wall clock: on a shared machine the wall clock also
counts the time other processes hold the core (pybullet DIRECT runs in this process, on
this thread).
"""

from __future__ import annotations

import argparse
import statistics
import time

from nets import seed_net
from sim import make_world, run_trial
from sim._pybullet import pybullet as p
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
    """(trial seconds, seconds spent inside stepSimulation during that trial), both without
    the cost of the timing itself.

    Each block of stepSimulation calls is timed from ``start`` to ``end``; a clock read
    ``before`` right before ``start`` measures what one clock call costs (``start -
    before``; ``process_time`` is a system call, about 1 us). An interval holds the physics
    plus one such cost, the trial three per net update (``before``, ``start``, ``end``),
    which are taken off both figures: the executor is charged for none of the clock calls."""
    physics, clocks = [0.0], [0.0]
    original = world.step

    def timed_step(n: int = PHYSICS_PER_NET) -> None:
        before = clock()
        start = clock()
        world.step_physics_only(n)
        end = clock()
        physics[0] += end - start
        clocks[0] += start - before
        world._read_state()

    world.step = timed_step
    try:
        start = clock()
        run_trial(net, world, "flat", net_steps, seed=1)
        total = clock() - start
    finally:
        world.step = original
    return total - 3 * clocks[0], physics[0] - clocks[0]


def trial_targets(world, net, net_steps: int) -> list[list[float]]:
    """The servo targets a trial sent, one list per net step."""
    targets: list[list[float]] = []
    run_trial(
        net,
        world,
        "flat",
        net_steps,
        seed=1,
        on_step=lambda w, t: targets.append(w._targets.tolist()),
    )
    return targets


def floor(world, targets, every_query: bool, clock=time.perf_counter) -> tuple[float, float]:
    """(loop seconds, seconds inside stepSimulation) of a loop sending ``targets`` that makes
    only pybullet calls: joint states, servo targets, physics; with ``every_query`` also
    the base pose and the contacts, as the executor reads them."""
    world.reset()
    c, body = world.client, world.robot.body_id
    joints, ids, forces = world._state_joints, world._joint_ids, world._forces
    gains, damping = world._position_gains, world._velocity_gains
    physics = 0.0
    start = clock()
    for target in targets:
        p.getJointStates(body, joints, physicsClientId=c)
        if every_query:
            p.getBasePositionAndOrientation(body, physicsClientId=c)
            p.getContactPoints(bodyA=body, physicsClientId=c)
        p.setJointMotorControlArray(
            body,
            ids,
            p.POSITION_CONTROL,
            targetPositions=target,
            forces=forces,
            positionGains=gains,
            velocityGains=damping,
            physicsClientId=c,
        )
        stepping = clock()
        for _ in range(PHYSICS_PER_NET):
            p.stepSimulation(physicsClientId=c)
        physics += clock() - stepping
    return clock() - start, physics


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
    floors = []
    for name, net in cases:
        world = make_world(name)
        run_trial(net, world, "flat", 30, seed=0)  # warm caches
        raw = statistics.median(raw_physics(world, args.steps, clock) for _ in range(args.rounds))
        timings = [full_trial(world, net, args.steps, clock) for _ in range(args.rounds)]
        overheads = sorted(100 * (total - inside) / inside for total, inside in timings)
        trial = statistics.median(total for total, _ in timings)
        physics = statistics.median(inside for _, inside in timings)
        reset = statistics.median(reset_cost(world, clock=clock) for _ in range(args.rounds))
        physics_steps = args.steps * PHYSICS_PER_NET
        per_update = statistics.median(
            1e6 * (total - inside) / args.steps for total, inside in timings
        )
        print(
            f"{name:<10} {raw:7.3f} {trial:8.3f} {physics:19.3f} "
            f"{statistics.median(overheads):8.1f}% {per_update:10.1f} "
            f"{physics_steps / raw:12.0f} "
            f"{physics_steps / trial:9.0f} {1000 * reset:9.2f} {100 * reset / trial:11.2f}%"
            f"   rounds {overheads[0]:.1f}-{overheads[-1]:.1f}%"
        )
        targets = trial_targets(world, net, args.steps)
        line = f"{name:<10}"
        for every_query in (False, True):
            runs = sorted(floor(world, targets, every_query, clock) for _ in range(args.rounds))
            total, stepping = runs[len(runs) // 2]
            per_update = 1e6 * (total - stepping) / args.steps
            line += f" {100 * (total - stepping) / stepping:8.1f}% {per_update:10.1f}"
        floors.append(line)
        world.close()
    print("floor: pybullet calls only, the trial's targets replayed")
    print(f"{'world':<10} {'needed':>9} {'us/update':>10} {'all reads':>9} {'us/update':>10}")
    print("\n".join(floors))


if __name__ == "__main__":
    main()
