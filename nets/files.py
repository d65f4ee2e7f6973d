"""Reading files with user-facing errors, and writing them atomically.

Every file the project reads on a user's behalf goes through :func:`read_text`, so a
missing or unreadable file is one :class:`~nets.errors.InputError` naming it; every
file a run writes goes through :func:`write_atomic`, so a reader (or a resumed run after
a kill) sees the old file or the complete new one, never a part.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from nets.errors import InputError, suggest


def read_text(path: str | Path, what: str = "file") -> str:
    """The UTF-8 text of ``path``; InputError('<what> not found', ...) otherwise."""
    path = Path(path)
    try:
        return path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise InputError(f"{what} not found", file=path) from None
    except IsADirectoryError:
        raise InputError(f"is a directory, expected a {what}", file=path) from None
    except (OSError, UnicodeDecodeError) as err:
        raise InputError(f"cannot read {what}: {err}", file=path) from None


def file_mode() -> int:
    """The mode a new file gets under the process' umask (0o644 under umask 022), as
    ``open`` would give it: colleagues may read a run the umask lets them read."""
    try:  # Linux says it without changing it (os.umask sets it, for every thread)
        status = Path("/proc/self/status").read_text()
        mask = int(
            next(line for line in status.splitlines() if line.startswith("Umask:")).split()[1], 8
        )
    except (OSError, StopIteration, ValueError):
        mask = os.umask(0)
        os.umask(mask)
    return 0o666 & ~mask


def write_atomic(path: str | Path, data: str | bytes) -> Path:
    """Write text (UTF-8) or bytes via a temporary file in the same folder and a rename;
    the file's mode follows the umask (a temporary file is created 0600)."""
    path = Path(path)
    payload = data.encode("utf-8") if isinstance(data, str) else data
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        os.fchmod(fd, file_mode())
        with os.fdopen(fd, "wb") as handle:
            handle.write(payload)
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def library_names(folder: Path) -> list[str]:
    """Names (file stems) of the YAML files shipped in a library folder, sorted."""
    return sorted(path.stem for path in Path(folder).glob("*.yaml"))


def library_path(folder: Path, name_or_path: str | Path, kind: str) -> Path:
    """The file for a shipped name in ``folder``, or the path itself when it names a file
    (ends in .yaml/.yml or contains a '/'); an unknown name is an InputError with hints."""
    text = str(name_or_path)
    if text.endswith((".yaml", ".yml")) or "/" in text:
        return Path(text)
    path = Path(folder) / f"{text}.yaml"
    if not path.is_file():
        names = library_names(folder)
        raise InputError(
            f"unknown {kind} {text!r}{suggest(text, names)}; known: {', '.join(names)}"
        )
    return path
