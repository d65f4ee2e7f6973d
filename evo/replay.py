"""The replay artefact: the run's best net re-run on every scenario of the run.

``replay.json`` holds the net's id, generation, fitness and, per scenario, the fitness
terms of one fresh trial (seeded from the run seed, independent of the generations);
``replay-trace.csv`` holds the per-step trace of the first scenario when the task
records one (sensor, motor and position columns).
"""

from __future__ import annotations

import json

import numpy as np

from evo.store import RunState, RunStore, to_csv
from evo.streams import Stream
from evo.tasks import option_items, task_for
from nets.files import write_atomic

REPLAY_STREAM = Stream.REPLAY


def replay_seed(run_seed: int, scenario: int) -> int:
    sequence = np.random.SeedSequence([run_seed, REPLAY_STREAM, scenario])
    return int(sequence.generate_state(1, np.uint32)[0])


def write_replay(store: RunStore, state: RunState) -> dict:
    """Re-run the best net of the last generation; write replay.json (and the trace)."""
    alive = [ind for ind in state.population if not ind.failed]
    if not alive:
        return {}
    best = max(alive, key=lambda ind: ind.fitness)
    config = state.config.at(max(state.generation, 0))
    task = task_for(config.world, option_items(config.world_options))
    scenarios = {}
    trace = None
    for index, scenario in enumerate(config.scenarios):
        outcome = task.run_trial(
            best.net,
            scenario,
            steps=config.steps,
            warmup=config.warmup,
            noise=config.noise,
            seed=replay_seed(config.seed, index),
            record=index == 0,
        )
        scenarios[scenario] = outcome.terms
        if index == 0:
            trace = outcome.traces
    report = {
        "net": "best.yaml",
        "world": config.world,
        "generation": state.generation,
        "individual": best.id,
        "fitness": best.fitness,
        "hidden": best.net.size[0],
        "synapses": best.net.size[1],
        "steps": config.steps,
        "scenarios": scenarios,
    }
    if trace:
        columns = list(trace)
        length = min(len(v) for v in trace.values())
        rows = [{"step": i, **{c: trace[c][i] for c in columns}} for i in range(length)]
        write_atomic(store / "replay-trace.csv", to_csv(rows, ["step", *columns]))
        report["trace"] = "replay-trace.csv"
    write_atomic(store / "replay.json", json.dumps(report, indent=2) + "\n")
    return report
