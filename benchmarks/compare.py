"""ENS3 vs NEAT (neat-python) vs CMA-ES (pycma) on the same walking tasks and budget.

    python benchmarks/compare.py --budget 1500 --seeds 5 --jobs 1 [--tasks rail:hind hexapod]
    python benchmarks/compare.py --budget rail:hind=1500 hexapod=200 --seeds 5

Every method is scored by one fitness function (``benchmarks/peers/common.py``) on the
project's evaluator: same scenarios, steps, noise and trial seeds; the budget counts
trials (a net scored on two scenarios costs two). Per task and method it writes, to
``--out`` (default benchmarks/results):

* ``compare.json``  every run: settings, best fitness against trials used, net size, time;
* ``compare.png``   best fitness so far against trials used: median and quartiles over seeds;
* ``compare.md``    the table, the command that made it, and whether ENS3 met the goal
  (at least the best peer's median fitness, with a smaller net than NEAT's), each
  difference with its bootstrap interval over seeds and A12 (``analysis/stats.py``).
  Text below the ``NOTES_MARKER`` line in an existing compare.md is kept.

``--resume`` reuses the runs of an existing compare.json that match (task, method,
seed, budget), so an interrupted benchmark continues where it stopped; a run whose
method settings have changed since is run again (the message says which settings).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import shlex
import sys
import time
from dataclasses import asdict
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

from analysis.stats import compare_medians  # noqa: E402
from benchmarks.peers.common import TASKS, Evaluation, RunResult  # noqa: E402

DEFAULT_METHODS = ("ens3", "neat", "cma")
PEERS = ("neat", "cma")
COLORS = {
    "ens3": "tab:red",
    "ens3-cost": "tab:orange",
    "ens3-prune": "tab:purple",
    "ens3-phase": "tab:brown",
    "ens3-cost-phase": "tab:pink",
    "ens3-relcost-phase": "tab:olive",
    "ens3-islands-phase": "tab:cyan",
    "ens3-islands-merge": "tab:gray",
    "ens3-grow-prune-tune": "black",
    "ens3-grow-prune20-tune": "gold",
    "ens3-grow-prune10-tune": "darkred",
    "ens3-cost-restart-phase": "plum",
    "ens3-cost-restart-tune": "darkviolet",
    "neat": "tab:blue",
    "cma": "tab:green",
}
ENS3_COST = {"cost_neuron": 0.02, "cost_synapse": 0.01, "connectivity": 0.25, "max_hidden": 2}
"""ens3-cost: ENS3 with EvoSun-style size costs in its selection (not in the recorded
fitness) and sparser, fewer inserted neurons (the best of the tuning runs, see compare.md)."""
ENS3_PRUNE = {"prune_share": 0.1, "prune_tolerance": 0.04}
"""ens3-prune: ENS3 (the ens3 settings) that keeps back at most this share of its budget for
greedily pruning its best net (``evo.prune``); it reports the pruned net with its own fitness."""
ENS3_PHASE = {**ENS3_PRUNE, "parameter_phase": 0.3, "parameter_sigma": 0.3}
"""ens3-phase: ens3-prune whose last 30 % of the evolution budget before pruning varies
weights and biases only, with weight sigma 0.3 (structure first, then parameters, as in
EvoSun; the best of the session-4c tuning runs, T3s, on seeds 101-110)."""
ENS3_COST_PHASE = {**ENS3_COST, **ENS3_PHASE}
"""ens3-cost-phase: ens3-cost's size costs and sparser insertions with ens3-phase's
parameter phase and pruning (the best of the session-5 tuning runs on seeds 101-110, with
the foot sensor on the current frame: S5fk-phase-cost-small)."""
ENS3_RELCOST_PHASE = {
    **ENS3_PHASE,
    "cost_neuron": 0.02,
    "cost_synapse": 0.005,
    "cost_relative": True,
}
"""ens3-relcost-phase: ens3-phase with size costs as shares of the raw fitness (2 % per
hidden neuron, 0.5 % per synapse: ``cost.relative``), so poor early nets grow almost
freely and the costs mean the same on the rail leg and the hexapod, whose fitness scales
differ (S6-phase-rel-mild on the tuning seeds; untuned on the hexapod)."""
ENS3_ISLANDS_PHASE = {**ENS3_PHASE, "islands": 2, "migration_interval": 10}
"""ens3-islands-phase: ens3-phase with its population split into two islands of 10 that
exchange their best nets every 10 generations (``population.islands``), against runs that
settle early on a poor structure (S7-phase-isl2-i10 on the tuning seeds: no seed below
0.9)."""
ENS3_ISLANDS_MERGE = {**ENS3_ISLANDS_PHASE, "merge_islands": True}
"""ens3-islands-merge: ens3-islands-phase whose islands become one population when the
parameter phase begins, so the tuning goes to the best structures of either island
(S7-phase-isl2-i10-merge on the tuning seeds)."""
ENS3_GROW_PRUNE_TUNE = {
    **ENS3_ISLANDS_PHASE,
    "parameter_optimizer": "cma",
    "prune_before_tuning": True,
}
"""ens3-grow-prune-tune, a hybrid: ens3-islands-phase's structural search (60 % of the
budget), then its best net pruned (at most 10 %), then CMA-ES tuning the pruned net's
weights and biases for the rest; it reports the best tuned net (S8-isl-gpt-tol04 on the
tuning seeds)."""
ENS3_GROW_PRUNE20_TUNE = {
    **ENS3_GROW_PRUNE_TUNE,
    "parameter_phase": 0.4,
    "prune_tolerance": 0.2,
}
"""ens3-grow-prune20-tune, a hybrid: ens3-grow-prune-tune with a coarse pruning (each
removal may cost up to 20 % of the fitness) and a longer tuning (40 % of the budget) that
wins the fitness back, for smaller nets (S8-isl-gpt-p40-tol20 on the tuning seeds)."""
ENS3_GROW_PRUNE10_TUNE = {**ENS3_GROW_PRUNE20_TUNE, "prune_tolerance": 0.1}
"""ens3-grow-prune10-tune, a hybrid: ens3-grow-prune20-tune with a pruning tolerance of 10 %
(S8-isl-gpt-p40-tol10, the best median of the session-8 tuning runs on seeds 101-110)."""
ENS3_COST_RESTART_PHASE = {**ENS3_COST_PHASE, "restart_after": 10}
"""ens3-cost-restart-phase: ens3-cost-phase whose population starts afresh after 10
generations without progress (S6-costphase-restart10 on the tuning seeds); ENS3 alone, the
reference for ens3-cost-restart-tune."""
ENS3_COST_RESTART_TUNE = {
    **ENS3_COST_RESTART_PHASE,
    "parameter_optimizer": "cma",
    "prune_before_tuning": True,
}
"""ens3-cost-restart-tune, a hybrid: ens3-cost-phase's structural search under size costs
(60 % of the budget), its population started afresh after 10 generations without progress,
then its best net pruned (at most 10 %) and CMA-ES tuning the pruned net for the rest
(S9-cost-restart-gpt on the tuning seeds)."""
ENS3_SETTINGS: dict[str, dict[str, Any]] = {
    "ens3": {},
    "ens3-cost": ENS3_COST,
    "ens3-prune": ENS3_PRUNE,
    "ens3-phase": ENS3_PHASE,
    "ens3-cost-phase": ENS3_COST_PHASE,
    "ens3-relcost-phase": ENS3_RELCOST_PHASE,
    "ens3-islands-phase": ENS3_ISLANDS_PHASE,
    "ens3-islands-merge": ENS3_ISLANDS_MERGE,
    "ens3-grow-prune-tune": ENS3_GROW_PRUNE_TUNE,
    "ens3-grow-prune20-tune": ENS3_GROW_PRUNE20_TUNE,
    "ens3-grow-prune10-tune": ENS3_GROW_PRUNE10_TUNE,
    "ens3-cost-restart-phase": ENS3_COST_RESTART_PHASE,
    "ens3-cost-restart-tune": ENS3_COST_RESTART_TUNE,
}
"""Each ENS3 variant's settings that differ from :class:`Ens3Settings`' defaults."""
ENS3_VARIANTS = tuple(ENS3_SETTINGS)
METHODS = (*ENS3_VARIANTS, *PEERS)
"""Every method the benchmark knows, in table order."""
PEER_PACKAGES = {"neat": "neat-python", "cma": "cma"}
"""Import name -> distribution name of the optional peers."""
NOTES_MARKER = "<!-- notes: text below this line is kept when the table is regenerated -->"
GRID_POINTS = 50


def missing_peers() -> list[str]:
    """Distribution names of the peer libraries that are not installed."""
    return [
        dist for module, dist in PEER_PACKAGES.items() if importlib.util.find_spec(module) is None
    ]


def parse_per_task(
    items: list[str], tasks: list[str], flag: str, required: bool = True
) -> dict[str, int | None]:
    """``['1500']`` -> every task 1500; ``['rail:hind=1500', 'hexapod=200']`` -> per task.

    A task given no value gets None, or is an error when ``required``.
    """
    values: dict[str, int] = {}
    default: int | None = None
    for item in items:
        name, _, value = item.rpartition("=")
        try:
            number = int(value)
        except ValueError:
            raise SystemExit(f"compare: {flag} {item!r}: expected N or TASK=N") from None
        if number < 1:
            raise SystemExit(f"compare: {flag} {item!r}: expected a number >= 1")
        if name:
            values[name] = number
        else:
            default = number
    for task in tasks:
        if task not in values:
            if default is None and required:
                raise SystemExit(f"compare: no {flag} for task {task!r}")
            values[task] = default
    return {task: values.get(task) for task in tasks}


def make_method(name: str, args: argparse.Namespace, population: int | None) -> Any:
    """The adapter of a method, with the command line's settings (None: its default)."""
    if name in ENS3_VARIANTS:
        from benchmarks.peers.ens3_adapter import Ens3Method, Ens3Settings

        options = dict(ENS3_SETTINGS[name])
        if population is not None:
            options["population_size"] = population
        return Ens3Method(Ens3Settings(**options), name=name)
    if name == "neat":
        from benchmarks.peers.neat_adapter import NeatMethod, NeatSettings

        if population is None:
            return NeatMethod()
        return NeatMethod(NeatSettings(pop_size=population))
    from benchmarks.peers.cma_adapter import CmaMethod, CmaSettings

    return CmaMethod(CmaSettings(hidden=args.cma_hidden))


# ---- results file ----------------------------------------------------------------------
def result_to_dict(result: RunResult) -> dict[str, Any]:
    data = asdict(result)
    data["evaluations"] = [  # rows, not objects, and 6 digits: the file stays small
        [e.trials_used, round(e.fitness, 6), e.hidden, e.synapses] for e in result.evaluations
    ]
    return data


def result_from_dict(data: dict[str, Any]) -> RunResult:
    evaluations = tuple(Evaluation(*row) for row in data["evaluations"])
    return RunResult(**{**data, "evaluations": evaluations})


def load_results(path: Path) -> list[RunResult]:
    if not path.exists():
        return []
    return [result_from_dict(d) for d in json.loads(path.read_text(encoding="utf-8"))["runs"]]


def save_results(path: Path, results: list[RunResult], command: str) -> None:
    data = {"command": command, "runs": [result_to_dict(r) for r in results]}
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(data, indent=None, separators=(",", ":")), encoding="utf-8")
    tmp.replace(path)


# ---- summaries -------------------------------------------------------------------------
def settings_change(
    stored: dict[str, Any], current: dict[str, Any], defaults: dict[str, Any]
) -> str | None:
    """How a stored run's settings differ from what the method would run now, or None.

    A key the stored run lacks (a setting added since) counts only if its current value is
    not the method's default, which by convention keeps the earlier behaviour."""
    stored, current, defaults = json.loads(json.dumps([stored, current, defaults]))
    changes = [
        f"{key}: {stored[key]!r} -> {value!r}" if key in stored else f"{key}: {value!r} (new)"
        for key, value in current.items()
        if (stored[key] != value if key in stored else defaults.get(key) != value)
    ]
    return ", ".join(changes) or None


def quartiles(values: list[float]) -> tuple[float, float, float]:
    finite = [v for v in values if math.isfinite(v)]
    if not finite:
        return (math.nan, math.nan, math.nan)
    q1, median, q3 = np.percentile(finite, [25, 50, 75])
    return float(median), float(q1), float(q3)


def curves(runs: list[RunResult], budget: int) -> tuple[np.ndarray, np.ndarray]:
    """(grid of trials, best-so-far per run on it: runs x grid)."""
    grid = np.unique(np.linspace(0, budget, GRID_POINTS + 1).astype(int))[1:]
    return grid, np.array([r.best_so_far(list(grid)) for r in runs])


def fmt(value: float, digits: int = 3) -> str:
    return "-" if not math.isfinite(value) else f"{value:.{digits}f}"


def method_rows(task: str, runs: list[RunResult], budget: int) -> list[dict[str, Any]]:
    """One summary per method: fitness quartiles at the budget and on the way, size, time."""
    rows = []
    for method in METHODS:
        mine = [r for r in runs if r.method == method]
        if not mine:
            continue
        at = {}
        for share in (0.25, 0.5):
            point = max(1, int(budget * share))
            at[share] = quartiles([r.best_so_far([point])[0] for r in mine])
        rows.append(
            {
                "method": method,
                "seeds": len(mine),
                "best": quartiles([r.best_fitness for r in mine]),
                "best_values": [r.best_fitness for r in mine],
                "size_values": [float(r.hidden + r.synapses) for r in mine],
                "retest": quartiles([r.retest_fitness for r in mine]),
                "quarter": at[0.25],
                "half": at[0.5],
                "hidden": quartiles([float(r.hidden) for r in mine]),
                "synapses": quartiles([float(r.synapses) for r in mine]),
                "seconds": quartiles([r.seconds for r in mine]),
                "trials": max(r.trials_used for r in mine),
            }
        )
    return rows


def verdict(rows: list[dict[str, Any]], variant: str = "ens3") -> str:
    """Whether an ENS3 variant met the issue's goal on a task, in one sentence.

    Goal: median best fitness at the budget at least the best peer's, and a smaller median
    best net (hidden neurons + synapses, :func:`net_size`) than NEAT's. The re-test medians
    are quoted too, and each difference with its 95 % bootstrap interval over seeds and A12
    (:mod:`analysis.stats`), so that a "met" by a hair reads as a tie.
    """
    by = {row["method"]: row for row in rows}
    peers = {m: by[m] for m in PEERS if m in by}
    if variant not in by or not peers:
        return f"{variant}: goal not assessed (it and at least one peer are needed)."
    mine = by[variant]
    best_peer = max(peers, key=lambda m: _or_low(peers[m]["best"][0]))
    retest_peer = max(peers, key=lambda m: _or_low(peers[m]["retest"][0]))
    fit_ok = mine["best"][0] >= peers[best_peer]["best"][0]
    parts = [
        f"fitness {fmt(mine['best'][0])} vs best peer ({best_peer}) "
        f"{fmt(peers[best_peer]['best'][0])} -> {'met' if fit_ok else 'NOT met'}"
        + seed_noise(mine, peers[best_peer], "best_values", 3)
        + f" (re-test {fmt(mine['retest'][0])} vs the best peer's, {retest_peer}, "
        f"{fmt(peers[retest_peer]['retest'][0])})"
    ]
    size_ok = True
    if "neat" in by:
        my_size, neat_size = net_size(mine), net_size(by["neat"])
        size_ok = my_size < neat_size
        parts.append(
            f"size {fmt(my_size, 1)} neurons+synapses vs NEAT {fmt(neat_size, 1)}"
            f" -> {'met' if size_ok else 'NOT met'}"
            + seed_noise(mine, by["neat"], "size_values", 1)
        )
    goal = "goal met" if fit_ok and size_ok else "goal NOT met"
    kind = " (a hybrid: CMA-ES tunes the weights of ENS3's net)" if is_hybrid(variant) else ""
    return f"**{variant}: {goal}**{kind}: " + "; ".join(parts) + "."


def net_size(row: dict[str, Any]) -> float:
    """A row's median net size: the median over seeds of hidden neurons + synapses."""
    return quartiles(row["size_values"])[0]


def seed_noise(mine: dict[str, Any], other: dict[str, Any], key: str, digits: int) -> str:
    """', difference +0.006 [-0.081, +0.094], A12 0.52: within seed noise' for two rows'
    per-seed ``key`` values (95 % bootstrap interval of the difference of medians), or ''
    where either has no finite value."""
    comparison = compare_medians(mine[key], other[key])
    if not math.isfinite(comparison.difference):
        return ""
    judged = "clear" if comparison.clear else "within seed noise"
    return f", difference {comparison.describe(digits)}: {judged}"


def is_hybrid(variant: str) -> bool:
    """Whether an ENS3 variant hands its weights to CMA-ES (``parameter_optimizer: cma``)."""
    return ENS3_SETTINGS.get(variant, {}).get("parameter_optimizer") == "cma"


def _or_low(value: float) -> float:
    return value if math.isfinite(value) else -math.inf


def quart(q: tuple[float, float, float], digits: int = 3) -> str:
    median, q1, q3 = q
    return f"{fmt(median, digits)} [{fmt(q1, digits)}, {fmt(q3, digits)}]"


def code_version() -> str:
    """The git commit the code ran from (with '+changes' if the work tree differs)."""
    import subprocess

    def git(*args: str) -> str:
        done = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)
        return done.stdout.strip() if done.returncode == 0 else ""

    commit = git("rev-parse", "--short", "HEAD") or "unknown"
    dirty = git(
        "status",
        "--porcelain",
        "--",
        "evo",
        "nets",
        "sim",
        "scenarios",
        "benchmarks",
        ":!benchmarks/results",  # the files being written are not the code that ran
    )
    return commit + (" + uncommitted changes" if dirty else "")


def markdown(
    results: list[RunResult],
    budgets: dict[str, int],
    commands: list[str],
    plot: str,
    version: str = "",
) -> str:
    lines = [
        "# ENS3 vs NEAT vs CMA-ES",
        "",
        "Made by (from the repository root):",
        "",
        *[f"    {command}" for command in commands],
        "",
        *([f"Last written from commit {version}.", ""] if version else []),
        "All methods are scored by the same ens3 evaluator (`evo.evaluate.run_job`): same "
        "scenarios, steps, noise, trial seeds (`trial_seed(run seed, generation, individual, "
        "scenario, trial)`) and fitness weights; **one evaluation = one trial**, and every "
        "trial a method asks for counts against its budget, re-evaluations included (NEAT "
        "re-evaluates its elites every generation; ENS3's `reevaluate` setting below says "
        "whether it re-evaluates its survivors). Fitness values are medians "
        "[first quartile, third quartile] over seeds. *Best* is the best fitness any evaluated "
        "net reached (for the variants that prune, `prune_share` > 0: the pruned net's own "
        "fitness, which may be lower); *re-test* is that net's mean fitness on 3 held-out "
        "trial sets (the same for every method, not counted in the budget) - the honest "
        "number, since *best* is a maximum over noisy evaluations. Net size is that net's. "
        "Each verdict gives the difference of medians to the peer with its 95 % bootstrap "
        "interval over seeds and Vargha-Delaney A12 (the chance that a seed of the variant "
        "scores higher, or has the larger net, than a seed of the peer; 0.5: no difference); "
        "*clear* where the interval excludes zero, *within seed noise* where it does not.",
        "",
        f"![best fitness against trials used]({plot})",
        "",
    ]
    for task_name, budget in budgets.items():
        runs = [r for r in results if r.task == task_name and r.budget == budget]
        if not runs:
            continue
        task = TASKS[task_name]
        rows = method_rows(task_name, runs, budget)
        lines += [
            f"## {task_name}: {', '.join(task.scenarios)}; budget {budget} trials",
            "",
            f"World `{task.world}`, {task.steps} steps after {task.warmup} warm-up, "
            f"noise {task.noise}, {task.trials} trial per scenario, fitness "
            + " + ".join(f"{w} x {k}" for k, w in task.weights.items())
            + ".",
            "",
            "| method | seeds | best @ 1/4 budget | best @ 1/2 budget | best @ budget "
            "| re-test of best | hidden | synapses | wall time (s) |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for row in rows:
            lines.append(
                f"| {row['method']} | {row['seeds']} | {quart(row['quarter'])} "
                f"| {quart(row['half'])} | {quart(row['best'])} | {quart(row['retest'])} "
                f"| {fmt(row['hidden'][0], 1)} | {fmt(row['synapses'][0], 1)} "
                f"| {fmt(row['seconds'][0], 0)} |"
            )
        lines.append("")
        for variant in ENS3_VARIANTS:
            if any(row["method"] == variant for row in rows):
                lines += [verdict(rows, variant), ""]
        lines += ["Settings:", ""]
        for method in METHODS:
            mine = [r for r in runs if r.method == method]
            if mine:
                text = ", ".join(f"{k}={v}" for k, v in mine[0].settings.items())
                lines.append(f"- {method}: {text}")
        lines.append("")
    return "\n".join(lines) + "\n"


def plot_curves(results: list[RunResult], budgets: dict[str, int], path: Path) -> None:
    """Best fitness so far against trials used, median line and quartile band per method."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    tasks = [t for t in budgets if any(r.task == t for r in results)]
    count = max(1, len(tasks))
    figure, axes = plt.subplots(1, count, figsize=(4.6 * count + 2.0, 3.6), squeeze=False)
    labels: dict[str, Any] = {}
    for axis, task in zip(axes[0], tasks, strict=False):
        seeds = sorted({sum(r.method == m for r in results if r.task == task) for m in METHODS})
        seeds = [n for n in seeds if n > 0]
        counts = f"{seeds[0]}" if len(seeds) == 1 else f"{seeds[0]}-{seeds[-1]}"
        for method in METHODS:
            color = COLORS[method]
            runs = [r for r in results if r.task == task and r.method == method]
            if not runs:
                continue
            grid, values = curves(runs, budgets[task])
            with np.errstate(all="ignore"):
                import warnings

                with warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)
                    q1, median, q3 = np.nanpercentile(values, [25, 50, 75], axis=0)
            # the peers stand out (thick), hybrids are dashed; bands faint, there are many
            (line,) = axis.plot(
                grid,
                median,
                color=color,
                linewidth=2.4 if method in PEERS else 1.3,
                linestyle="--" if is_hybrid(method) else "-",
            )
            axis.fill_between(grid, q1, q3, color=color, alpha=0.08, linewidth=0)
            labels.setdefault(method, line)
        axis.set_title(f"{task} ({counts} seeds per method)", fontsize=10)
        axis.set_xlabel("trials used")
        axis.set_ylabel("best fitness so far (median, quartile band)")
        axis.grid(alpha=0.3)
    ordered = [m for m in METHODS if m in labels]
    figure.legend(
        [labels[m] for m in ordered], ordered, loc="center right", fontsize=8, frameon=False
    )
    figure.tight_layout(rect=(0.0, 0.0, 1.0 - 2.0 / figure.get_figwidth(), 1.0))
    figure.savefig(path, dpi=90)
    plt.close(figure)


def write_report(
    out: Path, results: list[RunResult], budgets: dict[str, int], commands: list[str]
) -> None:
    plot = out / "compare.png"
    plot_curves(results, budgets, plot)
    table = out / "compare.md"
    notes = ""
    if table.exists():
        old = table.read_text(encoding="utf-8")
        if NOTES_MARKER in old:
            notes = old.split(NOTES_MARKER, 1)[1]
    text = markdown(results, budgets, commands, plot.name, code_version())
    text += "\n" + NOTES_MARKER + (notes or "\n")
    table.write_text(text, encoding="utf-8")


def report_budgets(results: list[RunResult], budgets: dict[str, int]) -> dict[str, int]:
    """The tasks and budgets to report: this command's and earlier runs' (with --resume),
    in the order of ``TASKS`` (the same table order whichever task a run added)."""
    merged = dict(budgets)
    for result in results:
        merged.setdefault(result.task, result.budget)
    order = list(TASKS)
    return dict(sorted(merged.items(), key=lambda item: order.index(item[0])))


def progress_line(result: RunResult, seconds: float) -> str:
    """One line per finished run, for the log."""
    return (
        f"{result.task:10s} {result.method:5s} seed {result.seed}: best {result.best_fitness:.4f}"
        f" re-test {result.retest_fitness:.4f} size {result.hidden}/{result.synapses}"
        f" {result.trials_used} trials {seconds:.0f} s"
    )


# ---- command line ----------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--budget", nargs="+", required=True, help="trials per run: N or TASK=N")
    parser.add_argument(
        "--seeds", type=int, default=5, help="runs per method and task (seeds 1..K)"
    )
    parser.add_argument("--jobs", type=int, default=1, help="evaluation workers")
    parser.add_argument(
        "--tasks", nargs="+", default=["rail:hind", "hexapod"], choices=sorted(TASKS)
    )
    parser.add_argument("--methods", nargs="+", default=list(DEFAULT_METHODS), choices=METHODS)
    parser.add_argument(
        "--population",
        nargs="+",
        default=[],
        help="ENS3 N and NEAT pop_size, N or TASK=N (default: each method's own, 20 and 30)",
    )
    parser.add_argument("--cma-hidden", type=int, default=2, help="hidden neurons of CMA's net")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    parser.add_argument(
        "--resume", action="store_true", help="reuse compare.json's runs with the same settings"
    )
    args = parser.parse_args(argv)

    missing = missing_peers()
    if missing:
        print(
            f"compare: {' and '.join(missing)} not installed; install the peers with\n"
            "    pip install -e '.[compare]'",
            file=sys.stderr,
        )
        return 2
    budgets = parse_per_task(args.budget, args.tasks, "--budget")
    populations = parse_per_task(args.population, args.tasks, "--population", required=False)
    args.out.mkdir(parents=True, exist_ok=True)
    command = "python benchmarks/compare.py " + " ".join(
        shlex.quote(a) for a in (argv if argv is not None else sys.argv[1:])
    )
    data_path = args.out / "compare.json"
    previous = load_results(data_path) if args.resume else []
    commands = [command]
    if previous and data_path.exists():
        earlier = json.loads(data_path.read_text(encoding="utf-8")).get("command") or ""
        commands = [c for c in earlier.split(" && ") if c] or commands
        if command not in commands:
            commands.append(command)
    results: list[RunResult] = list(previous)

    from benchmarks.peers.common import run_method
    from evo.evaluate import Evaluator

    with Evaluator(args.jobs) as evaluator:
        for task_name, budget in budgets.items():
            for seed in range(1, args.seeds + 1):
                for method_name in args.methods:
                    task = TASKS[task_name]
                    method = make_method(method_name, args, populations[task_name])
                    done = [
                        r
                        for r in previous
                        if (r.task, r.method, r.seed, r.budget)
                        == (task_name, method_name, seed, budget)
                    ]
                    if done:
                        change = settings_change(
                            done[0].settings, method.settings(task), type(method)().settings(task)
                        )
                        if change is None:
                            continue
                        print(
                            f"compare: {task_name} {method_name} seed {seed}: settings changed "
                            f"since it ran ({change}); running it again",
                            flush=True,
                        )
                        results.remove(done[0])
                    started = time.perf_counter()
                    result = run_method(
                        method,
                        task,
                        budget=budget,
                        seed=seed,
                        evaluator=evaluator,
                    )
                    results.append(result)
                    print(progress_line(result, time.perf_counter() - started), flush=True)
                    save_results(data_path, results, " && ".join(commands))
                    write_report(args.out, results, report_budgets(results, budgets), commands)
    save_results(data_path, results, " && ".join(commands))
    write_report(args.out, results, report_budgets(results, budgets), commands)
    print(f"wrote {args.out / 'compare.md'}", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
