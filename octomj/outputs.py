"""Output folders with one writer, and runs that stop cleanly on SIGINT / SIGTERM.

* :class:`OutputLock`: a run claims its output folder with a lock file created
  exclusively; a second run into the same folder fails at once, naming the first. A lock
  whose process is gone (a killed run) is taken over.
* ``STATUS_*``: the words for how a run ended (ok, diverged, failed; running, interrupted).
* :class:`SignalCatcher`: while active, SIGINT and SIGTERM do not raise; they are recorded
  and passed to a callback (the simulation's ``request_stop``), so that the run stops at its
  next control step and its outputs are written as for a finished run. The process then
  exits with 128 + the signal number (130, 143), as a shell expects.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from pathlib import Path
from typing import Callable

from .errors import ConfigError

LOCK_NAME = ".octomj-run.lock"
#: every file a run writes into its folder (octomj run, Scenario.save)
RUN_OUTPUT_NAMES = ("model.xml", "trajectory.npz", "metrics.json", "arm_snapshots.png",
                    "volume_error.png", "body_path.png", "bend_point.png", "video.mp4")


def clear_run_outputs(out: Path) -> list[str]:
    """Remove what an earlier run left in ``out`` (only the files a run writes: a user's own
    files stay), so that the folder holds one run's outputs; returns the names removed."""
    gone = []
    for name in RUN_OUTPUT_NAMES:
        path = Path(out) / name
        if path.is_file() or path.is_symlink():
            path.unlink()
            gone.append(name)
    return gone

#: how a run ended (a sweep records one per run)
STATUS_OK, STATUS_DIVERGED, STATUS_FAILED, STATUS_RUNNING = "ok", "diverged", "failed", "running"
STATUS_INTERRUPTED = "interrupted"  # stopped by SIGINT / SIGTERM: runs again on resume


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # exists, someone else's
        return True
    return True


class OutputLock:
    """``with OutputLock(folder):`` the folder is this process's until the block ends."""

    def __init__(self, folder: str | os.PathLike, key: str = "--out"):
        self.folder, self.key = Path(folder), key
        self.path = self.folder / LOCK_NAME

    def __enter__(self) -> "OutputLock":
        self.folder.mkdir(parents=True, exist_ok=True)
        info = json.dumps({"pid": os.getpid(), "command": " ".join(sys.argv),
                           "started": time.strftime("%Y-%m-%d %H:%M:%S")})
        for _ in range(2):
            try:
                fd = os.open(self.path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                other = self._holder()
                if other is not None and other.get("pid") != os.getpid() \
                        and _alive(int(other.get("pid", -1))):
                    raise ConfigError(
                        self.key, str(self.folder),
                        f"in use by another octomj run (pid {other['pid']}, "
                        f"'{other.get('command', '?')}', started {other.get('started', '?')});"
                        " wait for it or choose another folder") from None
                self.path.unlink(missing_ok=True)  # left by a run that is gone
                continue
            with os.fdopen(fd, "w") as f:
                f.write(info)
            return self
        raise ConfigError(self.key, str(self.folder), "could not claim the folder (lock file)")

    def _holder(self) -> dict | None:
        try:
            return json.loads(self.path.read_text())
        except (OSError, ValueError):
            return None

    def __exit__(self, *exc) -> None:
        holder = self._holder()
        if holder is None or holder.get("pid") == os.getpid():
            self.path.unlink(missing_ok=True)


class SignalCatcher:
    """``with SignalCatcher() as caught:`` SIGINT and SIGTERM set ``caught.signum`` and call
    ``caught.callback`` (if set) instead of ending the process."""

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self, callback: Callable[[], None] | None = None):
        self.callback = callback
        self.signum: int | None = None
        self._previous: dict = {}

    def _handle(self, signum, frame) -> None:
        if self.signum is None:
            self.signum = int(signum)
        if self.callback is not None:
            self.callback()

    def __enter__(self) -> "SignalCatcher":
        for s in self.SIGNALS:
            try:
                self._previous[s] = signal.signal(s, self._handle)
            except ValueError:  # not the main thread: signals stay as they were
                pass
        return self

    def __exit__(self, *exc) -> None:
        for s, previous in self._previous.items():
            signal.signal(s, previous)

    @property
    def exit_status(self) -> int | None:
        """128 + the signal number, or None if none came."""
        return None if self.signum is None else 128 + self.signum
