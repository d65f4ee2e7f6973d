"""Run state is pickled; a pickle from elsewhere could run code when read. Each state file
a run writes gets a signature (HMAC-SHA256 under a key of this user's, kept 0600 in
``~/.config/ens3/state.key`` or ``$ENS3_STATE_KEY``), and ens3 unpickles only files whose
signature it verifies: runs made by this user on this machine (or where the key was
copied). A run directory received from someone else is refused, with the way out: start
it afresh from its config.yaml.
"""

from __future__ import annotations

import hashlib
import hmac
import os
import secrets
from pathlib import Path

from nets.errors import InputError
from nets.files import write_atomic

KEY_ENV = "ENS3_STATE_KEY"


def key_path() -> Path:
    override = os.environ.get(KEY_ENV)
    if override:
        return Path(override)
    base = Path(os.environ.get("XDG_CONFIG_HOME") or Path.home() / ".config")
    return base / "ens3" / "state.key"


def state_key() -> bytes:
    """This user's key, made on first use (32 random bytes, readable by the user only)."""
    path = key_path()
    try:
        return bytes.fromhex(path.read_text().strip())
    except FileNotFoundError:
        pass
    except (OSError, ValueError) as err:
        raise InputError(f"cannot read the run-state key: {err}", file=path) from None
    path.parent.mkdir(parents=True, exist_ok=True)
    key = secrets.token_bytes(32)
    descriptor = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
    with os.fdopen(descriptor, "w") as handle:
        handle.write(key.hex() + "\n")
    return key


def signature_path(path: Path) -> Path:
    return path.with_name(path.name + ".sig")


def sign(data: bytes) -> str:
    return hmac.new(state_key(), data, hashlib.sha256).hexdigest()


def write_signed(path: Path, data: bytes) -> None:
    """``data`` to ``path`` and its signature to ``path.sig`` (the signature first: a kill
    between the two leaves an old file with a new signature, refused, never trusted)."""
    write_atomic(signature_path(path), sign(data) + "\n")
    write_atomic(path, data)


def read_verified(path: Path) -> bytes:
    """``path``'s bytes if its signature is this user's; InputError otherwise."""
    data = path.read_bytes()
    try:
        recorded = signature_path(path).read_text().strip()
    except OSError:
        recorded = ""
    if not hmac.compare_digest(recorded, sign(data)):
        raise InputError(
            f"{path.name} is not signed with this user's ens3 key ({key_path()}), so it was "
            "not written by a run of this user here; ens3 reads no foreign run state (it "
            "could run code): start the run afresh from its config.yaml",
            file=path.parent,
        )
    return data
