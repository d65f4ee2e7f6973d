"""Shared test helpers."""

from __future__ import annotations

import subprocess
import sys

import pytest


def run_cli(*args: str, cwd=None) -> subprocess.CompletedProcess:
    """Run ``ens3`` in a subprocess, as a user would, capturing text output."""
    return subprocess.run(
        [sys.executable, "-m", "evo.cli", *args],
        capture_output=True,
        text=True,
        cwd=cwd,
        timeout=600,
    )


@pytest.fixture
def cli():
    return run_cli
