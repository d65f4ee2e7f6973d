"""The run directory: everything a run writes, and reading it back.

Layout (``DIR``)::

    config.yaml      copy of the config as given (plus the CLI overrides, as a comment)
    control.yaml     live keys; edit during the run, applied at the next generation
    setup.pkl        config and seed nets, written once: what --resume starts from
    checkpoint.pkl   population and run state after the last evaluated generation
    log.csv          one row per generation (see LOG_COLUMNS)
    lineage.csv      one row per individual: id, parent, birth, island, size, first fitness
    events.log       resumes, control changes, failed individuals, interruptions
    best/gen-NNNNN.yaml   best net of each generation
    best.yaml        best net of the last evaluated generation
    best-pruned.yaml that net pruned (config section ``prune``; after the generation limit)
    best/POP/gen-NNNNN.yaml, best-POP.yaml   the same per population (co-evolution only,
                     where best.yaml is the best team's assembled hexapod net)
    fitness.png      best / mean / median fitness over generations
    replay.json      the best net re-run on every scenario: its fitness terms
    replay-trace.csv per-step trace of that replay on the first scenario (when recorded)

Files other than checkpoint.pkl are rewritten whole from the run state (temporary file,
then rename), so a run killed at any moment and resumed leaves the same files as one
that was never interrupted.
"""

from __future__ import annotations

import csv
import io
import pickle
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from evo.config import RunConfig
from evo.population import Individual
from nets import Net
from nets.errors import InputError
from nets.files import write_atomic

LOG_COLUMNS = (
    "generation",
    "population",
    "best_fitness",
    "mean_fitness",
    "median_fitness",
    "best_hidden",
    "best_synapses",
    "mean_hidden",
    "sd_hidden",
    "mean_synapses",
    "sd_synapses",
    "best_id",
    "best_age",
    "failed",
    "evaluations",
    "seconds",
    "island_best",
)
"""Fixed log columns; ``best_<term>`` columns for the fitness terms follow. ``mean_`` and
``sd_`` hidden / synapses: the population's net sizes (failed individuals included).
``island_best``: each island's best fitness, space-separated (empty without islands)."""
LINEAGE_COLUMNS = ("id", "parent", "born", "island", "hidden", "synapses", "fitness")
CHECKPOINT_VERSION = 1


@dataclass
class RunState:
    """Everything needed to continue a run exactly where it stood."""

    config: RunConfig
    """Effective config: the file's, with control.yaml changes applied."""
    base_config: RunConfig
    """The config as started (control.yaml overlays are applied to this)."""
    seeds: list[Net]
    generation: int = -1
    """Last generation whose evaluation is complete (-1: none yet)."""
    population: list[Individual] = field(default_factory=list)
    next_id: int = 1
    control_text: str | None = None
    """control.yaml text last looked at (a change in the text triggers an update)."""
    log_rows: list[dict[str, Any]] = field(default_factory=list)
    lineage_rows: list[dict[str, Any]] = field(default_factory=list)
    events: list[str] = field(default_factory=list)
    finished: bool = False
    version: int = CHECKPOINT_VERSION


class RunStore:
    """Paths and writers of one run directory."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)

    # ---- paths ---------------------------------------------------------------------
    def __truediv__(self, name: str) -> Path:
        return self.path / name

    @property
    def checkpoint(self) -> Path:
        return self.path / "checkpoint.pkl"

    @property
    def setup(self) -> Path:
        return self.path / "setup.pkl"

    @property
    def control(self) -> Path:
        return self.path / "control.yaml"

    def best_of(self, generation: int, population: str | None = None) -> Path:
        folder = self.path / "best" if population is None else self.path / "best" / population
        return folder / f"gen-{generation:05d}.yaml"

    # ---- creating and opening ------------------------------------------------------------
    @staticmethod
    def check_new(path: str | Path) -> None:
        """InputError if ``path`` cannot become a new run directory (checked before writing)."""
        path = Path(path)
        if path.exists() and (not path.is_dir() or any(path.iterdir())):
            raise InputError(
                f"{path} already exists and is not empty; choose another --out "
                f"or continue it with --resume {path}",
                key="--out",
            )

    def create(self, state: RunState, config_text: str, control_text: str) -> None:
        self.path.mkdir(parents=True, exist_ok=True)
        (self.path / "best").mkdir(exist_ok=True)
        write_atomic(self / "config.yaml", config_text)
        write_atomic(self.control, control_text)
        write_atomic(self.setup, pickle.dumps(state))

    @classmethod
    def open(cls, path: str | Path, key: str | None = "--resume") -> tuple[RunStore, RunState]:
        """An existing run and its latest state; InputError if ``path`` is not a run."""
        store = cls(path)
        if not store.path.is_dir():
            raise InputError("not a run directory (does not exist)", file=path, key=key)
        source = store.checkpoint if store.checkpoint.exists() else store.setup
        if not source.exists():
            raise InputError(
                "not a run directory (no setup.pkl or checkpoint.pkl)", file=path, key=key
            )
        try:
            state = pickle.loads(source.read_bytes())
        except Exception as err:  # noqa: BLE001 - a damaged file is the user's to know about
            raise InputError(f"cannot read {source.name}: {err}", file=path) from None
        if not isinstance(state, RunState) or state.version != CHECKPOINT_VERSION:
            raise InputError(f"{source.name} is not an ens3 run state of this version", file=path)
        return store, state

    # ---- writing ---------------------------------------------------------------------
    def save_checkpoint(self, state: RunState) -> None:
        write_atomic(self.checkpoint, pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL))

    def write_logs(
        self,
        state: RunState,
        term_columns: list[str],
        columns: Sequence[str] = LOG_COLUMNS,
        lineage_columns: Sequence[str] = LINEAGE_COLUMNS,
    ) -> None:
        """log.csv (``columns``, then ``best_<term>``), lineage.csv and events.log."""
        header = [*columns, *(f"best_{t}" for t in term_columns)]
        write_atomic(self / "log.csv", to_csv(state.log_rows, header))
        write_atomic(self / "lineage.csv", to_csv(state.lineage_rows, list(lineage_columns)))
        write_atomic(self / "events.log", "".join(f"{line}\n" for line in state.events))

    def save_best(self, net: Net, generation: int, population: str | None = None) -> None:
        """best/[POP/]gen-NNNNN.yaml and best.yaml (best-POP.yaml for a population)."""
        from nets import dumps_net

        text = dumps_net(net)
        target = self.best_of(generation, population)
        target.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(target, text)
        write_atomic(
            self / ("best.yaml" if population is None else f"best-{population}.yaml"), text
        )


def to_csv(rows: list[dict[str, Any]], columns: list[str]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=columns, extrasaction="ignore", lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow({k: _cell(row.get(k, "")) for k in columns})
    return buffer.getvalue()


def _cell(value: Any) -> Any:
    if isinstance(value, float):
        return f"{value:.6g}"
    return "" if value is None else value


def read_log(path: str | Path) -> list[dict[str, str]]:
    """Rows of a run's log.csv (empty if there is none yet)."""
    file = Path(path) / "log.csv"
    if not file.exists():
        return []
    with file.open(newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))
