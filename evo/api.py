"""The library calls behind the CLI: start, resume and summarise runs.

A notebook does what ``ens3 evolve`` does with::

    from evo import evolve
    state = evolve("configs/quickstart.yaml", "runs/quickstart", jobs=2)
"""

from __future__ import annotations

import re
from dataclasses import replace
from pathlib import Path
from typing import Any

from evo.coevolution import Coevolution, CoevolutionState, start_coevolution
from evo.config import RunConfig
from evo.control import control_text
from evo.evaluate import Evaluator
from evo.run import Evolution, start_run
from evo.setup import prepare
from evo.store import RunState, RunStore, read_log
from nets.errors import InputError
from nets.files import write_atomic


def evolve(
    config_path: str | Path,
    out: str | Path,
    *,
    overrides: dict[str, Any] | None = None,
    jobs: int = 1,
    backend: str = "loky",
    scheduler: str | None = None,
    progress: bool = False,
    overwrite: bool = False,
) -> RunState:
    """Validate the config, create the run directory ``out`` and run it.

    ``overwrite`` replaces an earlier run in ``out`` (a directory with ``setup.pkl``):
    only once the new run's backend is up, only the files ens3 writes (a directory with
    anything else in it is refused, nothing deleted), never while it runs.
    """
    prepared = prepare(config_path, overrides)
    earlier = None
    if overwrite and (Path(out) / "setup.pkl").is_file():
        earlier = RunStore(out)
        earlier.lock()  # refused while the earlier run is running
        earlier.check_discard()
    else:
        RunStore.check_new(out)
    try:
        with Evaluator(jobs, backend, scheduler) as evaluator:
            if earlier is not None:  # deleted only once the new run's backend is up
                earlier.discard()
            if prepared.populations:
                store, state = start_coevolution(prepared, str(out))
            else:
                store, state = start_run(prepared, out)
            try:
                return engine_for(state)(store, state, evaluator, progress=progress).run()
            finally:
                store.release()
    finally:
        if earlier is not None:
            earlier.release()


def engine_for(state: RunState) -> type[Evolution]:
    """The generation loop a run state belongs to: a single run or a co-evolution."""
    return Coevolution if isinstance(state, CoevolutionState) else Evolution


def with_generations(control: Path, config: RunConfig) -> bytes:
    """control.yaml's content with its ``generations`` line set to the config's limit
    (whatever else the file holds, even bytes that are no text, stays as it is)."""
    try:
        content = control.read_bytes()
    except OSError:
        return control_text(config).encode("utf-8")
    line = f"generations: {config.generations}".encode()
    if re.search(rb"^generations:.*$", content, re.M):
        return re.sub(rb"^generations:.*$", line, content, count=1, flags=re.M)
    return content.rstrip(b"\n") + b"\n" + line + b"\n"


def resume(
    run_dir: str | Path,
    *,
    generations: int | None = None,
    jobs: int = 1,
    backend: str = "loky",
    scheduler: str | None = None,
    progress: bool = False,
) -> RunState:
    """Continue a run from its last checkpoint (optionally with a new generation limit)."""
    store, state = RunStore.open(run_dir, lock=True)
    try:
        return _resume(store, state, generations, jobs, backend, scheduler, progress)
    finally:
        store.release()


def _resume(
    store: RunStore,
    state: RunState,
    generations: int | None,
    jobs: int,
    backend: str,
    scheduler: str | None,
    progress: bool,
) -> RunState:
    store.clean_temporary_files()
    if generations is not None:
        if generations < 1:
            raise InputError(f"expected an integer >= 1, got {generations}", key="--generations")
        state.base_config = replace(state.base_config, generations=generations)
        state.config = replace(state.config, generations=generations)
        # control.yaml must agree, or its next edit would bring the old limit back; only
        # its generations line changes, so edits made while the run was stopped survive
        # and are applied (and logged) at the next generation like any other edit
        write_atomic(store.control, with_generations(store.control, state.config))
    state.finished = False  # the loop re-checks the limit (control.yaml may have raised it)
    with Evaluator(jobs, backend, scheduler) as evaluator:
        evolution = engine_for(state)(store, state, evaluator, progress=progress)
        evolution.event(
            f"resumed after generation {state.generation}"
            + (f" with generations={generations}" if generations else "")
        )
        return evolution.run()


def run_status(run_dir: str | Path) -> str:
    """A few lines summarising a run directory."""
    store, state = RunStore.open(run_dir, key=None)
    config = state.config
    rows = read_log(store.path)
    lines = [
        f"run        {store.path}",
        f"world      {config.world}; scenarios {', '.join(config.scenarios)}",
        *seed_lines(state),
        f"state      {'finished' if state.finished else 'not finished'}; "
        f"generations done {state.generation + 1}"
        + (f" of {config.generations}" if config.generations else " (no limit)"),
    ]
    if rows:
        last = rows[-1]
        best = max(rows, key=lambda r: float(r["best_fitness"] or "-inf"))
        seconds = sum(float(r["seconds"]) for r in rows)
        lines += [
            f"last       generation {last['generation']}: population {last['population']}, "
            f"best {last['best_fitness']}, mean {last['mean_fitness']}, "
            f"best net {last['best_hidden']} hidden / {last['best_synapses']} synapses",
            f"best ever  {best['best_fitness']} in generation {best['generation']} "
            f"({store.best_of(int(best['generation'])).relative_to(store.path)})",
            f"time       {seconds:.0f} s evaluated over {len(rows)} generations",
        ]
    policy = getattr(state, "policy", None)
    if policy is not None:
        budget = config.budget.trials
        used = f"{policy.used} of {budget} trials used" if budget else f"{policy.used} trials used"
        result = f"; result {policy.result_fitness:.4g}" if policy.result_net is not None else ""
        lines.append(f"budget     {used}{result} (best-run.yaml when finished)")
    if state.events:
        lines.append(f"last event {state.events[-1]}")
    return "\n".join(lines) + "\n"


def seed_lines(state: RunState) -> list[str]:
    """The 'seeds' line of a single run; one line per population of a co-evolution."""
    config = state.config
    if not isinstance(state, CoevolutionState):
        return [f"seeds      {', '.join(str(s) for s in config.seeds)}"]
    section = config.coevolution
    lines = [
        f"coevolution partners {section.partners}"
        + (f" (k={section.teams})" if section.partners == "mean" else "")
        + f"; coupling mode {section.coupling_mode}"
    ]
    for name, members in state.populations.items():
        best = max((m.fitness for m in members if not m.failed), default=float("nan"))
        seeds = ", ".join(str(s) for s in getattr(section, name))
        lines.append(f"{name:<10} {len(members)} members, best {best:.4g}; seeds {seeds}")
    return lines
