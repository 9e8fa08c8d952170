"""Every exception octomj raises on purpose, in one leaf module (it imports nothing of
octomj), so that the library and the command line agree on them without importing each
other. The command line prints each as one line on stderr; see ``octomj.cli``."""

from __future__ import annotations

from typing import Any


class ConfigError(ValueError):
    """Bad input: ``str()`` is one line naming key, value and what is allowed. The one error
    type for bad configuration values and bad arguments alike: a command-line argument
    (``--seed``, ``SCENARIO``) or a function's (``argument=True``) is called an argument."""

    def __init__(self, key: str, value: Any, allowed: str, argument: bool | None = None):
        self.key, self.value, self.allowed = key, value, allowed
        if argument is None:
            argument = key.startswith("--") or key.isupper()
        what = "argument" if argument else "configuration"
        super().__init__(f"invalid {what}: {key} = {value!r}: {allowed}")


class UsageError(Exception):
    """A user-facing error that is not about a configuration key."""


class SweepError(Exception):
    """A user-facing error about a sweep itself (its folder, its grid, its workers)."""


class ControllerError(RuntimeError):
    """A controller returned something the simulation cannot apply (shape, NaN, type)."""


class VideoUnavailable(RuntimeError):
    """No video can be made here (no OpenGL, or nothing was recorded)."""


__all__ = ["ConfigError", "UsageError", "SweepError", "ControllerError", "VideoUnavailable"]
