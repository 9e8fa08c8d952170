"""File helpers shared by every writer and reader of octomj's files: atomic writes (a
reader never sees half a file), JSON with non-finite numbers as null, TOML reading with
one-line errors."""

from __future__ import annotations

import json
import math
import os
import tempfile
import tomllib
from pathlib import Path
from typing import Any, Callable

import numpy as np

from .errors import ConfigError


def _umask() -> int:
    old = os.umask(0o022)
    os.umask(old)
    return old


_UMASK = _umask()


def atomic_write_bytes(path: str | os.PathLike, write: Callable[[Any], None],
                       mode: str = "wb") -> Path:
    """Call ``write(fileobj)`` on a temporary file in the target folder, then rename it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, mode) as f:
            write(f)
        os.chmod(tmp, 0o666 & ~_UMASK)  # mkstemp makes 0600; give the usual permissions
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def atomic_write_text(path: str | os.PathLike, text: str) -> Path:
    return atomic_write_bytes(path, lambda f: f.write(text), mode="w")


def json_safe(value):
    """Plain JSON types; non-finite floats become null (JSON has no NaN)."""
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_safe(v) for v in value]
    if isinstance(value, np.ndarray):
        return json_safe(value.tolist())
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        v = float(value)
        return v if math.isfinite(v) else None
    return value


def write_json(path: str | os.PathLike, doc: Any) -> Path:
    """``doc`` as indented JSON (non-finite numbers as null), written atomically."""
    return atomic_write_text(path, json.dumps(json_safe(doc), indent=2, allow_nan=False) + "\n")


def read_json(path: str | os.PathLike):
    """The JSON document at ``path``, or None if it is missing or unreadable."""
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError):
        return None


def csv_cell(value) -> str:
    """A value as octomj's CSV files write it (lists and tables as compact JSON, None empty)."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(json_safe(value), separators=(",", ":"))
    return str(value)


def read_toml(path: str | os.PathLike, key: str = "--config") -> dict:
    """The tables of a TOML file; ConfigError naming ``key`` if it cannot be read or parsed."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise ConfigError(key, str(path), f"cannot read file ({exc.strerror})") from None
    except UnicodeDecodeError as exc:
        raise ConfigError(key, str(path), f"cannot read file ({exc})") from None
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError(key, str(path), f"malformed TOML: {exc}") from None


__all__ = ["atomic_write_bytes", "atomic_write_text", "json_safe", "write_json", "read_json",
           "csv_cell", "read_toml"]
