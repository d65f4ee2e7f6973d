"""A batch: one config run on several seeds, into one directory, with statistics.

    DIR/seed-N/     one ordinary run directory per seed
    DIR/batch.yaml  the config and the seeds (what --resume continues)
    DIR/summary.csv one row per seed: final and best-ever fitness, size, generations, time
    DIR/bands.png   median and quartiles of the best fitness over generations

A claim in evolutionary robotics rests on many independent runs and a statistic; a
batch gives the runs, :func:`compare_batches` the statistic (difference of medians with a
bootstrap interval, and A12, from :mod:`analysis.stats`). Seeds run one after another,
each on the given workers; a killed batch resumes seed by seed to the result an
uninterrupted one gives.
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import yaml

from nets.errors import InputError
from nets.files import write_atomic

if TYPE_CHECKING:
    from evo.store import RunState

SUMMARY_COLUMNS = (
    "seed",
    "generations",
    "final_fitness",
    "best_fitness",
    "hidden",
    "synapses",
    "seconds",
)
MEASURES = ("final_fitness", "best_fitness", "hidden", "synapses", "generations", "seconds")
"""The summary columns a comparison of two batches reports."""


def parse_seeds(text: str) -> tuple[int, ...]:
    """``'0-9'``, ``'1,3,5'`` or ``'0-4,10'`` as seeds (each >= 0, no repeats)."""
    seeds: list[int] = []
    for part in text.split(","):
        match = re.fullmatch(r"\s*(\d+)\s*(?:-\s*(\d+)\s*)?", part)
        if not match:
            raise InputError(f"expected seeds like 0-9 or 1,3,5, got {text!r}", key="--seeds")
        low = int(match.group(1))
        high = int(match.group(2)) if match.group(2) else low
        if high < low or high - low > 10_000:
            raise InputError(f"expected an ascending range, got {part.strip()!r}", key="--seeds")
        seeds += range(low, high + 1)
    if len(set(seeds)) != len(seeds):
        raise InputError(f"a seed is named twice in {text!r}", key="--seeds")
    return tuple(seeds)


def run_batch(
    config: str | Path | None,
    out: str | Path,
    seeds: Sequence[int] | None,
    *,
    resume: bool = False,
    jobs: int = 1,
    backend: str = "loky",
    scheduler: str | None = None,
    echo: Callable[[str], None] = print,
) -> list[dict] | None:
    """Run ``config`` on every seed into ``out`` (or continue the batch there): the summary
    rows, or None if Ctrl-C stopped the batch (``resume=True`` continues it)."""
    from evo.setup import prepare
    from evo.store import RunStore

    out = Path(out)
    if resume:
        recorded = _read_batch(out)
        config_text, seeds = recorded["config"], tuple(recorded["seeds"])
        config_path = out / "config.yaml"
    else:
        if config is None or seeds is None:
            raise InputError("give CONFIG and --seeds, or --resume DIR", key="config")
        prepare(config)  # every error before anything is written
        RunStore.check_new(out)
        from evo.pipeline import with_absolute_refs

        config_text = with_absolute_refs(Path(config))
        out.mkdir(parents=True, exist_ok=True)
        write_atomic(out / "config.yaml", config_text)
        write_atomic(
            out / "batch.yaml", yaml.safe_dump({"config": config_text, "seeds": list(seeds)})
        )
        config_path = out / "config.yaml"
    parallel = {"jobs": jobs, "backend": backend, "scheduler": scheduler}
    if not _run_seeds(config_path, out, seeds, echo, parallel):
        echo(f"interrupted; the batch stops here (continue it with --resume {out})")
        return None
    rows = summarise_batch(out, seeds)
    plot_bands(out, seeds, out / "bands.png")
    echo(f"wrote {out / 'summary.csv'} and {out / 'bands.png'}")
    return rows


def _run_seeds(
    config_path: Path,
    out: Path,
    seeds: Sequence[int],
    echo: Callable[[str], None],
    parallel: dict,
) -> bool:
    """Run every seed not finished yet, one after another; False once Ctrl-C stops one
    (inside a seed's run, which then stops at its last checkpoint, or between runs)."""
    try:
        for k, seed in enumerate(seeds):
            prefix = f"seed {seed} ({k + 1} of {len(seeds)})"
            state = _run_seed(config_path, out / f"seed-{seed}", seed, prefix, echo, parallel)
            if state is not None and not state.finished:
                return False
    except KeyboardInterrupt:
        return False
    return True


def _run_seed(
    config_path: Path,
    run_dir: Path,
    seed: int,
    prefix: str,
    echo: Callable[[str], None],
    parallel: dict,
) -> RunState | None:
    """Run (or resume) one seed's run; its final state, None if it had finished earlier."""
    from evo.api import evolve, resume
    from evo.store import RunStore

    if (run_dir / "setup.pkl").is_file():
        _, state = RunStore.open(run_dir)
        if state.finished:
            echo(f"{prefix}: finished earlier")
            return None
        echo(f"{prefix}: resuming {run_dir}")
        return resume(run_dir, **parallel)
    echo(f"{prefix}: evolving into {run_dir}")
    return evolve(config_path, run_dir, overrides={"seed": seed}, **parallel)


def _read_batch(out: Path) -> dict:
    path = out / "batch.yaml"
    if not path.is_file():
        raise InputError("not a batch directory (no batch.yaml)", file=out, key="--resume")
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    if not isinstance(data, dict) or not isinstance(data.get("seeds"), list):
        raise InputError("batch.yaml is damaged", file=path)
    return data


def _log(run_dir: Path) -> list[dict[str, str]]:
    with (run_dir / "log.csv").open(newline="", encoding="utf-8") as handle:
        return [row for row in csv.DictReader(handle) if row.get("generation")]


def summarise_batch(out: Path, seeds: Sequence[int]) -> list[dict]:
    """summary.csv: one row per seed whose run has logged a generation."""
    rows = []
    for seed in seeds:
        run_dir = out / f"seed-{seed}"
        if not (run_dir / "log.csv").is_file():
            continue
        log = _log(run_dir)
        if not log:
            continue
        best = [float(r["best_fitness"]) for r in log]
        last = log[-1]
        rows.append(
            {
                "seed": seed,
                "generations": len(log),
                "final_fitness": best[-1],
                "best_fitness": max(best),
                "hidden": int(float(last["best_hidden"] or "nan")) if last["best_hidden"] else "",
                "synapses": int(float(last["best_synapses"])) if last["best_synapses"] else "",
                "seconds": round(sum(float(r["seconds"]) for r in log), 1),
            }
        )
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=SUMMARY_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    write_atomic(out / "summary.csv", buffer.getvalue())
    return rows


def plot_bands(out: Path, seeds: Sequence[int], path: Path) -> Path | None:
    """Median and quartile band of the best fitness over generations, over the seeds."""
    from analysis._figure import new_figure, save_figure

    curves = [
        [float(r["best_fitness"]) for r in _log(out / f"seed-{seed}")]
        for seed in seeds
        if (out / f"seed-{seed}" / "log.csv").is_file()
    ]
    curves = [c for c in curves if c]
    if not curves:
        return None
    length = max(len(c) for c in curves)
    grid = np.full((len(curves), length), np.nan)
    for k, curve in enumerate(curves):
        grid[k, : len(curve)] = curve
    generations = np.arange(length)
    q1, median, q3 = np.nanpercentile(grid, [25, 50, 75], axis=0)
    figure = new_figure(7.0, 4.0)
    ax = figure.add_subplot()
    ax.fill_between(generations, q1, q3, color="#9ecae1", alpha=0.6, label="quartiles")
    ax.plot(generations, median, color="#08519c", lw=1.6, label=f"median of {len(curves)} seeds")
    ax.set_xlabel("generation")
    ax.set_ylabel("best fitness")
    ax.grid(alpha=0.3)
    ax.legend(fontsize="small")
    ax.set_title(f"{out.name}: best fitness over generations")
    return save_figure(figure, path)


@dataclass(frozen=True)
class MeasureComparison:
    measure: str
    median_a: float
    median_b: float
    text: str


def compare_batches(a: str | Path, b: str | Path) -> list[MeasureComparison]:
    """Each summary measure of batch ``a`` against batch ``b``: medians, the difference of
    medians with a 95 % bootstrap interval over seeds, and A12."""
    from analysis.stats import compare_medians

    tables = []
    for folder in (Path(a), Path(b)):
        path = folder / "summary.csv"
        if not path.is_file():
            raise InputError("not a batch directory (no summary.csv)", file=folder)
        with path.open(newline="", encoding="utf-8") as handle:
            tables.append(list(csv.DictReader(handle)))
    out = []
    for measure in MEASURES:
        values = [[_number(row[measure]) for row in table] for table in tables]
        result = compare_medians(*values)
        out.append(
            MeasureComparison(
                measure=measure,
                median_a=float(np.nanmedian(values[0])) if values[0] else math.nan,
                median_b=float(np.nanmedian(values[1])) if values[1] else math.nan,
                text=result.describe(),
            )
        )
    return out


def _number(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        return math.nan
