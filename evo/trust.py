"""Run state is pickled; a pickle from elsewhere could run code when read. Each state file
a run writes carries a signature (HMAC-SHA256 under a key of this user's, kept 0600 in
``~/.config/ens3/state.key`` or ``$ENS3_STATE_KEY``) in front of its data, and ens3
unpickles only files whose signature it verifies: runs made by this user on this machine
(or where the key was copied). A run directory received from someone else is refused,
with the way out: start it afresh from its config.yaml.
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


MAGIC = b"ens3-signed-1\n"
"""First bytes of a signed state file; the 32-byte signature follows, then the data."""


def sign(data: bytes) -> bytes:
    return hmac.new(state_key(), data, hashlib.sha256).digest()


def write_signed(path: Path, data: bytes) -> None:
    """``data`` with its signature in front, in one atomic write: a kill leaves the old
    signed file or the new one, never a file and a signature that disagree."""
    write_atomic(path, MAGIC + sign(data) + data)


def read_verified(path: Path) -> bytes:
    """The data of a signed state file if the signature is this user's; InputError
    otherwise (before anything is unpickled)."""
    content = path.read_bytes()
    head = len(MAGIC)
    recorded, data = content[head : head + 32], content[head + 32 :]
    if not (content.startswith(MAGIC) and hmac.compare_digest(recorded, sign(data))):
        raise InputError(
            f"{path.name} is not signed with this user's ens3 key ({key_path()}), so it was "
            "not written by a run of this user here; ens3 reads no foreign run state (it "
            "could run code): start the run afresh from its config.yaml",
            file=path.parent,
        )
    return data
