"""The grid language of a sweep: ``--grid KEY=V1,V2,...`` texts to ``{key: [values]}``, its
combinations, the names of their runs and their text forms. Pure functions, no I/O."""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import tomllib
from typing import Any, Iterable, Mapping

from ..overrides import parse_literal
from ..errors import ConfigError


def parse_grid_item(item: str) -> tuple[str, list]:
    """``"key=1,2,3"`` -> ``("key", [1, 2, 3])`` (see ``octomj.sweep`` for the forms)."""
    if "=" not in item:
        raise ConfigError("--grid", item, "expected KEY=V1,V2,..., e.g. arm.n_segments=8,12")
    key, text = item.split("=", 1)
    key = key.strip()
    if not key or any(not part.strip() or part != part.strip() for part in key.split(".")):
        raise ConfigError("--grid", item, "expected a dotted key, e.g. sim.timestep_s=0.002,0.004")
    if not text.strip():
        raise ConfigError(key, text, "expected one or more values, e.g. 1,2,3")
    if ";" in text:
        parts = text.split(";")
        if any(not p.strip() for p in parts):
            raise ConfigError(key, text, "expected values separated by ';' with none empty")
        return key, [parse_literal(key, p.strip()) for p in parts]
    try:
        values = tomllib.loads(f"v = [{text}]")["v"]
    except tomllib.TOMLDecodeError:
        parts = text.split(",")
        if any(not p.strip() for p in parts):
            raise ConfigError(key, text, "expected values separated by ',' with none empty") \
                from None
        values = [parse_literal(key, p.strip()) for p in parts]
    if not values:
        raise ConfigError(key, text, "expected one or more values, e.g. 1,2,3")
    return key, values


def parse_grid(items: Iterable[str]) -> dict[str, list]:
    """``--grid`` arguments -> ``{key: [values]}`` in the order given."""
    grid: dict[str, list] = {}
    for item in items:
        key, values = parse_grid_item(item)
        if key in grid:
            raise ConfigError("--grid", item, f"{key} is given twice; list all its values once")
        grid[key] = values
    return check_grid(grid)


def check_grid(grid: Mapping[str, Any]) -> dict[str, list]:
    """Validate the shape of a grid (keys, non-empty value lists without repeats)."""
    if not isinstance(grid, Mapping):
        raise ConfigError("grid", grid, "expected a table {key: [values]}")
    out: dict[str, list] = {}
    for key, values in grid.items():
        if not isinstance(key, str) or not key or any(not p for p in key.split(".")):
            raise ConfigError("grid", key, "expected dotted configuration keys")
        if isinstance(values, (str, bytes)) or not isinstance(values, (list, tuple)) or \
                not values:
            raise ConfigError(key, values, "expected a non-empty list of values")
        values = [list(v) if isinstance(v, tuple) else v for v in values]
        seen = set()
        for v in values:
            c = canonical(v)
            if c in seen:
                raise ConfigError(key, v, "value repeated in the grid")
            seen.add(c)
        out[key] = values
    keys = list(out)
    for a in keys:
        for b in keys:
            if a != b and b.startswith(a + "."):
                raise ConfigError(b, out[b], f"conflicts with the grid of its parent {a}")
    return out


def combinations(grid: Mapping[str, list]) -> list[dict]:
    """Every combination, the last key varying fastest: ``[{key: value, ...}, ...]``."""
    keys = list(grid)
    return [dict(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]


def canonical(value) -> str:
    """The canonical JSON text of a value: what run names hash and resuming compares."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=True)


def run_hash(overrides: Mapping[str, Any]) -> str:
    """8 hex digits naming a run by its overrides (independent of its place in the grid)."""
    return hashlib.sha1(canonical(dict(overrides)).encode()).hexdigest()[:8]


def grid_contains(new: Mapping[str, list], old: Mapping[str, list]) -> bool:
    """Whether every combination of ``old`` is one of ``new`` (same keys, more values)."""
    if set(new) != set(old):
        return False
    return all({canonical(v) for v in old[k]} <= {canonical(v) for v in new[k]} for k in old)


def grid_text(grid: Mapping[str, list]) -> str:
    """A grid as ``key=v1,v2 key2=...`` (values as JSON), for messages."""
    return " ".join(f"{k}={','.join(json.dumps(v) for v in vals)}" for k, vals in grid.items())


def toml_literal(value) -> str:
    """A ``--set`` value text that parses back to ``value``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k} = {toml_literal(v)}" for k, v in value.items()) + "}"
    raise ConfigError("grid", value, "expected numbers, true/false, strings or lists")


def set_args(overrides: Mapping[str, Any]) -> list[str]:
    """``{"a.b": 1}`` -> ``["a.b=1"]``, the ``octomj run --set`` arguments of a run: its text
    form, shown to people (status.json's ``set``, log.txt, the command's progress lines)."""
    return [f"{k}={toml_literal(v)}" for k, v in overrides.items()]


__all__ = ["parse_grid_item", "parse_grid", "check_grid", "combinations", "canonical",
           "run_hash", "grid_contains", "grid_text", "toml_literal", "set_args"]
