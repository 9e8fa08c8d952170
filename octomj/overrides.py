"""Configuration overrides: ``--set KEY=VALUE`` strings and dotted-key mappings turned into
the nested tables that the configuration is merged from."""

from __future__ import annotations

import tomllib
from collections.abc import Mapping
from typing import Any

from .errors import ConfigError


def parse_literal(key: str, text: str) -> Any:
    """A --set value: a TOML literal (number, bool, string, list) or a bare word."""
    try:
        return tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        if text.strip() and all(c not in text for c in "[]{}=\"'"):
            return text.strip()
        raise ConfigError(key, text, "expected a TOML value (number, true/false, string or list)")


def _set_dotted(out: dict, key, value, what: str) -> None:
    """``out[a][b] = value`` for ``key = "a.b"``; ``what`` names the override in errors."""
    if not isinstance(key, str) or not key or any(not part for part in key.split(".")):
        raise ConfigError(str(key), value, "expected a dotted key, e.g. arm.n_segments")
    node = out
    parts = key.split(".")
    for part in parts[:-1]:
        node = node.setdefault(part, {})
        if not isinstance(node, dict):
            raise ConfigError(key, value, f"conflicts with an earlier {what} of its parent")
    old = node.get(parts[-1])
    node[parts[-1]] = deep_update(old, value) \
        if isinstance(value, Mapping) and isinstance(old, dict) else value


def parse_overrides(items) -> dict:
    """``["a.b=1", "c=x"]`` -> nested dict ``{"a": {"b": 1}, "c": "x"}``; a mapping
    ``{"a.b": 1, "c": "x"}`` (values as Python values, dotted or nested keys) gives the same."""
    out: dict = {}
    if isinstance(items, Mapping):
        for key, value in items.items():
            _set_dotted(out, key, value, "override")
        return out
    if isinstance(items, str):
        items = [items]
    for item in items:
        if "=" not in item:
            raise ConfigError("override", item, "expected KEY=VALUE, e.g. arm.n_segments=12")
        key, text = item.split("=", 1)
        key = key.strip()
        if not key or any(not part for part in key.split(".")):
            raise ConfigError(key, text, "expected a dotted key, e.g. hydrodynamics.enabled")
        _set_dotted(out, key, parse_literal(key, text), "--set")
    return out


def deep_update(base: dict, extra: dict) -> dict:
    out = dict(base)
    for k, v in extra.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = deep_update(out[k], v)
        else:
            out[k] = v
    return out
