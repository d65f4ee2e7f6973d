"""The run directory: everything a run writes, and reading it back.

Layout (``DIR``)::

    config.yaml      copy of the config as given (plus the CLI overrides, as a comment)
    control.yaml     live keys; edit during the run, applied at the next generation
    setup.pkl        config and seed nets, written once: what --resume starts from
    checkpoint.pkl   population and run state after the last evaluated generation
    log.csv          one row per generation (see LOG_COLUMNS)
    lineage.csv      one row per individual: id, parent, birth, island, size, first fitness
    events.log       resumes, control changes, failed individuals, interruptions, worker
                     deaths and cancelled trials and their retries
    best/gen-NNNNN.yaml   best net of each generation
    best/top/gen-NNNNN/rank-KK.yaml   its best ``keep_nets`` nets, ranked (when above 1)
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
import fcntl
import io
import os
import pickle
import shutil
import socket
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from evo.config import RunConfig
from evo.population import Individual
from evo.trust import read_verified, write_signed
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
LOCK_NAME = "run.lock"
"""The run's lock file: pid and host of the process that runs it (see :class:`RunLock`)."""
WRITTEN_FILES = (
    "config.yaml",
    "control.yaml",
    "setup.pkl",
    "checkpoint.pkl",
    "log.csv",
    "lineage.csv",
    "events.log",
    "best.yaml",
    "best-*.yaml",
    "fitness.png",
    "replay.json",
    "replay-trace.csv",
    LOCK_NAME,
    ".*.tmp",
)
"""Names (glob patterns) of the files ens3 writes at the top of a run directory; below
``best/`` everything is its own."""


def _written_by_ens3(relative: Path) -> bool:
    if relative.parts[0] == "best":
        return True
    return len(relative.parts) == 1 and any(relative.match(p) for p in WRITTEN_FILES)


def _umask() -> int:
    from nets.files import file_mode

    return 0o666 & ~file_mode()


class RunLock:
    """An exclusive ``flock`` on the run's lock file, held while a process runs the run.
    The file says who holds it; the kernel releases the lock when the holder dies (kill -9
    included), so a stale lock is never in the way. Local file systems only: over NFS
    ``flock`` may not exclude other hosts."""

    def __init__(self, handle: Any) -> None:
        self.handle = handle

    @classmethod
    def acquire(cls, path: Path) -> RunLock:
        handle = open(path, "a+", encoding="utf-8")  # noqa: SIM115 - held for the run
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            handle.seek(0)
            holder = handle.read().strip() or "another process"
            handle.close()
            raise InputError(
                f"{path.parent} is in use by {holder}; wait for it to end or stop it",
                key="--out",
            ) from None
        handle.seek(0)
        handle.truncate()
        handle.write(f"pid {os.getpid()} on host {socket.gethostname()}\n")
        handle.flush()
        return cls(handle)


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
    policy: Any = None
    """The search policies' state (:class:`evo.policies.PolicyState`); None for a run
    without search policies (and for every run directory written before they existed)."""


class RunStore:
    """Paths and writers of one run directory."""

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        self._lock: RunLock | None = None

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
        """Write the set-up into a staging folder beside ``path`` and rename it into place:
        a kill leaves either no run or a whole one, and of two processes creating the
        same run one gets a clear error. The new run is locked (:meth:`lock`)."""
        self.path.parent.mkdir(parents=True, exist_ok=True)
        staging = Path(
            tempfile.mkdtemp(prefix=f".{self.path.name}.", suffix=".setup", dir=self.path.parent)
        )
        try:
            self._lock = RunLock.acquire(staging / LOCK_NAME)
            (staging / "best").mkdir()
            write_atomic(staging / "config.yaml", config_text)
            write_atomic(staging / self.control.name, control_text)
            write_signed(staging / self.setup.name, pickle.dumps(state))
            os.chmod(staging, 0o777 & ~_umask())
            try:
                os.rename(staging, self.path)  # replaces an empty folder, never a full one
            except OSError:
                raise InputError(
                    f"{self.path} was created by another process meanwhile; choose another --out",
                    key="--out",
                ) from None
        except BaseException:
            shutil.rmtree(staging, ignore_errors=True)
            raise

    def lock(self) -> None:
        """Take the run's lock for this process (InputError naming the holder if another
        live process has it; a dead holder's lock is free: the kernel drops it)."""
        self._lock = RunLock.acquire(self.path / LOCK_NAME)

    def release(self) -> None:
        """Give the run's lock back (the process no longer runs the run)."""
        if self._lock is not None:
            self._lock.handle.close()
            self._lock = None

    def clean_temporary_files(self) -> list[Path]:
        """Remove the temporary files of writes a kill interrupted (``.NAME.*.tmp``)."""
        found = [p for p in self.path.rglob(".*.tmp") if p.is_file()]
        for path in found:
            path.unlink(missing_ok=True)
        return found

    def check_discard(self) -> None:
        """InputError unless :meth:`discard` may delete the run: the directory holds only
        what ens3 writes, and it is not the current folder or one that holds it."""
        where = self.path.resolve()
        if where == Path.cwd() or where in Path.cwd().parents:
            raise InputError(
                f"{self.path} holds the current folder; --overwrite will not delete it",
                key="--overwrite",
            )
        foreign = [
            p for p in self.path.rglob("*") if not _written_by_ens3(p.relative_to(self.path))
        ]
        if foreign:
            raise InputError(
                f"{self.path} holds {foreign[0].relative_to(self.path)}, which ens3 did not "
                "write; nothing deleted (move it, or choose another --out)",
                key="--overwrite",
            )

    def discard(self) -> None:
        """Delete the run (after :meth:`check_discard`; the caller holds its lock)."""
        self.check_discard()
        trash = Path(
            tempfile.mkdtemp(prefix=f".{self.path.name}.", suffix=".old", dir=self.path.parent)
        )
        os.rename(self.path, trash / "run")
        shutil.rmtree(trash)

    @classmethod
    def open(
        cls, path: str | Path, key: str | None = "--resume", *, lock: bool = False
    ) -> tuple[RunStore, RunState]:
        """An existing run and its latest state; InputError if ``path`` is not a run. With
        ``lock`` the run's lock is taken first (to run it: see :meth:`lock`)."""
        store = cls(path)
        if not store.path.is_dir():
            raise InputError("not a run directory (does not exist)", file=path, key=key)
        if lock:
            store.lock()
        source = store.checkpoint if store.checkpoint.exists() else store.setup
        if not source.exists():
            raise InputError(
                "not a run directory (no setup.pkl or checkpoint.pkl)", file=path, key=key
            )
        data = read_verified(source)  # never unpickle what this user's runs did not write
        try:
            state = pickle.loads(data)
        except Exception as err:  # noqa: BLE001 - a damaged file is the user's to know about
            raise InputError(f"cannot read {source.name}: {err}", file=path) from None
        if not isinstance(state, RunState) or state.version != CHECKPOINT_VERSION:
            raise InputError(f"{source.name} is not an ens3 run state of this version", file=path)
        return store, state

    # ---- writing ---------------------------------------------------------------------
    def save_checkpoint(self, state: RunState) -> None:
        write_signed(self.checkpoint, pickle.dumps(state, protocol=pickle.HIGHEST_PROTOCOL))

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

    def save_ranked(self, net: Net, generation: int, rank: int) -> None:
        """best/top/gen-NNNNN/rank-KK.yaml: the generation's ``rank``-th net (``keep_nets``)."""
        from nets import dumps_net

        target = self.path / "best" / "top" / f"gen-{generation:05d}" / f"rank-{rank:02d}.yaml"
        target.parent.mkdir(parents=True, exist_ok=True)
        write_atomic(target, dumps_net(net))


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
