"""Local worker processes (loky) that end with their run and keep their helpers quiet.

Two things loky does not do on its own:

- **A worker ends with its main process.** loky's workers wait for work for 300 s
  (``idle_worker_timeout``) and do not notice that the process that started them is gone:
  after ``kill -9`` of a run its workers lived on for about 5.5 minutes, 200 MB each.
  :func:`watch_parent`, the workers' initializer, ends a worker within
  :data:`PARENT_POLL` seconds of its main process.
- **The resource tracker's output stays off the user's terminal.** loky's resource tracker
  (a helper process that unlinks semaphores and temporary folders a crashed run leaves)
  inherits the run's stderr. If it is killed, loky starts a new one, which then prints a
  ``KeyError`` traceback for every resource the dead one had registered. With
  :func:`quiet_resource_trackers` trackers start with stderr on /dev/null, and the
  relaunch warning is counted (:func:`tracker_relaunches`, for events.log), not printed.
"""

from __future__ import annotations

import functools
import os
import threading
import time
import warnings
from collections.abc import Callable
from typing import Any

PARENT_POLL = 0.5
"""Seconds between a worker's checks that its main process is still there."""
RELAUNCH_WARNING = "resource_tracker: process died unexpectedly"
"""The start of the warning loky gives when it relaunches a dead resource tracker."""

_launches: dict[str, int] = {}
"""Resource tracker launches in this process, per tracker (loky's and multiprocessing's)."""


def watch_parent(parent: int) -> None:
    """Worker initializer: exit this worker once process ``parent`` is no longer its parent
    (the main process ended, however; the worker was re-parented)."""

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL)
        os._exit(1)

    threading.Thread(target=watch, name="ens3-parent-watch", daemon=True).start()


def _trackers() -> dict[str, Any]:
    """The resource tracker singletons of this process: loky's and multiprocessing's."""
    from multiprocessing import resource_tracker as stdlib

    from joblib.externals.loky.backend import resource_tracker as loky

    return {
        "loky": getattr(loky, "_resource_tracker", None),
        "multiprocessing": getattr(stdlib, "_resource_tracker", None),
    }


def _without_stderr(launch: Callable[[], Any], name: str) -> Callable[[], Any]:
    """``launch`` run with file descriptor 2 on /dev/null (the child inherits it), counted."""

    @functools.wraps(launch)
    def quiet_launch() -> Any:
        saved = os.dup(2)
        devnull = os.open(os.devnull, os.O_WRONLY)
        try:
            os.dup2(devnull, 2)
            return launch()
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            os.close(devnull)
            _launches[name] = _launches.get(name, 0) + 1

    quiet_launch.ens3_quiet = True  # type: ignore[attr-defined]
    return quiet_launch


def quiet_resource_trackers() -> None:
    """Start this process's resource trackers (from now on) with stderr on /dev/null and
    silence loky's relaunch warning (idempotent; a tracker without ``_launch`` - another
    loky version - is left as it is)."""
    for name, tracker in _trackers().items():
        launch = getattr(tracker, "_launch", None)
        if launch is not None and not getattr(launch, "ens3_quiet", False):
            tracker._launch = _without_stderr(launch, name)
    warnings.filterwarnings("ignore", message=RELAUNCH_WARNING, category=UserWarning)


def tracker_relaunches() -> int:
    """How often a resource tracker of this process was started again after its first start."""
    return sum(max(0, count - 1) for count in _launches.values())
