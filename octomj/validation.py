"""One validator for every input: the configuration, scenario files, controller tables and
the arguments of the library's functions (:func:`check_number`, :func:`check_integer`,
:func:`check_seed`, :func:`check_substeps`, :func:`check_choice`).

An input table is checked against a dataclass: each field's annotation gives its type (bool,
int, float, str, a tuple, a union with None, a free-form ``dict`` table, a nested dataclass)
and :func:`setting` attaches its rules (bounds, choices, length, ...). Every failure is an
:class:`octomj.errors.ConfigError`, one line naming the key, the value and what is allowed::

    @dataclass(frozen=True)
    class Arm:
        n_segments: int = setting(20, ge=1, le=200)

    merge(Arm(), {"n_segments": 12}, "arm.")   # Arm(n_segments=12)
    build(Arm, {"n_segments": 0}, "arm.")      # ConfigError: arm.n_segments = 0: expected ...
"""

from __future__ import annotations

import dataclasses
import math
import numbers
import types
import typing
from dataclasses import MISSING, fields, is_dataclass, replace
from typing import Any

import numpy as np

from .errors import ConfigError

#: the strings that a ``derived=True`` field reads as None ("derived from other settings")
DERIVED_WORDS = ("none", "auto", "derived")
#: the default wording of an unknown key's error (followed by the allowed keys, sorted)
UNKNOWN_KEY = "unknown key; allowed here"
#: what a point's ``expected`` says: three coordinates
XYZ = "a list of 3 numbers [x, y, z] in metres"


def setting(default: Any = MISSING, *, gt=None, ge=None, le=None, lt=None, choices=None,
            length=None, inf: bool = False, derived: bool = False, expected: str | None = None,
            unknown: str | None = None, default_factory=MISSING, doc: str = ""):
    """A dataclass field with its validation rules attached as metadata.

    ``gt``/``ge``/``lt``/``le`` bound a number (or every number of a list); ``choices`` are
    the strings allowed; ``length`` is the number of items a list must have; ``inf``: +inf
    passes too (e.g. "for ever"); ``derived``: the strings none/auto/derived mean None;
    ``expected`` says what a list must be when it has the wrong shape (instead of "a list
    of 3 numbers"); ``unknown`` words the error for an unknown key of a nested table
    (default :data:`UNKNOWN_KEY`). A list default becomes a tuple.
    """
    meta = dict(gt=gt, ge=ge, le=le, lt=lt, choices=choices, length=length, inf=inf,
                derived=derived, expected=expected, unknown=unknown, doc=doc)
    if default_factory is not MISSING:
        return dataclasses.field(default_factory=default_factory, metadata=meta)
    if isinstance(default, (list, tuple)):
        default = tuple(default)
    return dataclasses.field(default=default, metadata=meta)


# ----------------------------------------------------------------------------- values


def _bounds_text(meta) -> str:
    parts = []
    for key, sym in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<=")):
        if meta.get(key) is not None:
            parts.append(f"{sym} {meta[key]:g}")
    return " and ".join(parts)


def _suffix(meta) -> str:
    b = _bounds_text(meta)
    return f" {b}" if b else ""


def _number(key: str, value, meta, integer: bool = False, argument: bool | None = None):
    kind = "an integer" if integer else "a number"
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ConfigError(key, value, f"expected {kind}" + _suffix(meta), argument)
    if integer and not isinstance(value, numbers.Integral):
        if float(value).is_integer():
            value = int(value)
        else:
            raise ConfigError(key, value, "expected an integer" + _suffix(meta), argument)
    if not math.isfinite(value) and not (meta.get("inf") and value == math.inf):
        raise ConfigError(key, value, "expected a finite number" + _suffix(meta), argument)
    lo_ok = (meta.get("gt") is None or value > meta["gt"]) and (
        meta.get("ge") is None or value >= meta["ge"])
    hi_ok = (meta.get("lt") is None or value < meta["lt"]) and (
        meta.get("le") is None or value <= meta["le"])
    if not (lo_ok and hi_ok):
        raise ConfigError(key, value, f"expected {kind} {_bounds_text(meta)}", argument)
    return int(value) if integer else float(value)


def check_number(key: str, value, *, gt=None, ge=None, lt=None, le=None,
                 integer: bool = False, inf: bool = False, argument: bool | None = None):
    """``value`` as a float (or int), or a ConfigError naming the key and the bounds
    (``argument=True``: a function's argument, not a configuration key)."""
    return _number(key, value, dict(gt=gt, ge=ge, lt=lt, le=le, inf=inf), integer=integer,
                   argument=argument)


def check_integer(key: str, value, *, gt=None, ge=None, lt=None, le=None,
                  argument: bool | None = True) -> int:
    """``value`` as an int (numpy integers and whole floats too), else a ConfigError."""
    return _number(key, value, dict(gt=gt, ge=ge, lt=lt, le=le), integer=True,
                   argument=argument)


def check_seed(key: str, value, *, none: bool = False, upper: int = 2**32,
               argument: bool | None = True) -> int | None:
    """A random seed: an integer in [0, ``upper``) (or None if ``none``)."""
    if value is None and none:
        return None
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral) \
            or not 0 <= value < upper:
        bound = "2**32" if upper == 2**32 else "2**31" if upper == 2**31 else str(upper)
        raise ConfigError(key, value, ("expected None or " if none else "expected ")
                          + f"an integer in [0, {bound})", argument)
    return int(value)


def check_substeps(key: str, control_dt, timestep_s: float, *,
                   argument: bool | None = None) -> int:
    """The physics steps in one control step ``control_dt`` (s): a whole number >= 1 of the
    step ``timestep_s`` (to 1e-6 of a step), else a ConfigError."""
    dt = _number(key, control_dt, {"gt": 0.0}, argument=argument)
    n = dt / timestep_s
    if not (n >= 1.0 - 1e-9 and abs(n - round(n)) < 1e-6):
        raise ConfigError(key, control_dt, "expected a whole multiple (>= 1) of the physics "
                          f"step sim.timestep_s = {timestep_s:g} s", argument)
    return int(round(n))


def check_choice(key: str, value, choices, argument: bool | None = None) -> str:
    """``value`` if it is one of the strings ``choices``, else a ConfigError listing them."""
    return _string(key, value, {"choices": tuple(choices)}, argument)


def _string(key: str, value, meta, argument: bool | None = None) -> str:
    choices = meta.get("choices")
    if not isinstance(value, str) or (choices and value not in choices):
        allowed = "one of " + ", ".join(map(repr, choices)) if choices else "a string"
        raise ConfigError(key, value, f"expected {allowed}", argument)
    return value


def _is_table_type(tp) -> bool:
    return is_dataclass(tp) or tp is dict or typing.get_origin(tp) is dict


def _sequence(key: str, value, args, meta) -> tuple:
    """A list checked item by item: ``tuple[T, ...]`` (``length`` items if set) or
    ``tuple[T1, T2]`` (exactly those)."""
    if not isinstance(value, (list, tuple)):
        if _is_table_type(args[0]):
            raise ConfigError(key, value, f"expected an array of tables ([[{key}]] in TOML)")
        raise ConfigError(key, value, "expected " + (meta.get("expected") or "a list of numbers"))
    variadic = len(args) == 2 and args[1] is Ellipsis
    n = meta.get("length") if variadic else len(args)
    if n is not None and len(value) != n:
        raise ConfigError(key, value, "expected " + (meta.get("expected")
                                                     or f"a list of {n} numbers"))
    item_types = args[:1] * len(value) if variadic else args
    return tuple(check_value(f"{key}[{i}]", v, tp, meta)
                 for i, (v, tp) in enumerate(zip(value, item_types)))


def check_value(key: str, value: Any, tp, meta=None) -> Any:
    """``value`` checked against the type ``tp`` and the rules ``meta`` (a field's metadata),
    converted as the field stores it (an int as float for a float field, a list as tuple)."""
    meta = meta or {}
    if tp is bool:
        if not isinstance(value, bool):
            raise ConfigError(key, value, "expected true or false")
        return value
    if tp is int:
        return _number(key, value, meta, integer=True)
    if tp is float:
        return _number(key, value, meta)
    if tp is str:
        return _string(key, value, meta)
    if tp is dict or typing.get_origin(tp) is dict:  # a free-form table, checked elsewhere
        if not isinstance(value, dict):
            raise ConfigError(key, value, "expected a table")
        return value
    if is_dataclass(tp):
        return merge(tp(), value, key + ".", unknown=meta.get("unknown"))
    origin, args = typing.get_origin(tp), typing.get_args(tp)
    if origin is tuple:
        return _sequence(key, value, args, meta)
    if origin in (typing.Union, types.UnionType):
        optional = type(None) in args
        rest = [a for a in args if a is not type(None)]
        if value is None and optional:
            return None
        if isinstance(value, str):
            if str in rest:
                return _string(key, value, meta)
            if optional and meta.get("derived") and value.lower() in DERIVED_WORDS:
                return None
        seq = next((a for a in rest if typing.get_origin(a) is tuple), None)
        if seq is not None and isinstance(value, (list, tuple)):
            return _sequence(key, value, typing.get_args(seq), meta)
        if len(rest) == 1:
            return check_value(key, value, rest[0], meta)
        if float in rest:  # e.g. a number or a list of numbers: not a list here
            if isinstance(value, (list, tuple)):
                raise ConfigError(key, value, "expected a number" + _suffix(meta))
            return _number(key, value, meta)
    raise ConfigError(key, value, f"expected {getattr(tp, '__name__', str(tp))}")


# ----------------------------------------------------------------------------- tables


def _field_default(f, tp):
    if f.default_factory is not MISSING:
        return f.default_factory()
    if f.default is not MISSING:
        return f.default
    return tp()


def check_table(cls, data, prefix: str = "", base=None, *, unknown: str | None = None) -> dict:
    """The entries of the table ``data`` checked against the (init) fields of dataclass
    ``cls``: a dict of the keys it gives, in field order, with their values converted
    (:func:`check_value`). A nested dataclass field is merged into ``base``'s value (or the
    field's default). Unknown keys are refused first, naming the allowed ones after
    ``unknown`` (default :data:`UNKNOWN_KEY`); ``prefix`` is prepended to every key."""
    if not isinstance(data, dict):
        raise ConfigError(prefix.rstrip(".") or "<root>", data, "expected a table")
    known = {f.name: f for f in fields(cls) if f.init}
    for key, value in data.items():
        if key not in known:
            raise ConfigError(prefix + key, value,
                              f"{unknown or UNKNOWN_KEY}: " + ", ".join(sorted(known)))
    hints = typing.get_type_hints(cls)
    out = {}
    for name, f in known.items():
        if name not in data:
            continue
        tp, key = hints[name], prefix + name
        if is_dataclass(tp):
            sub = getattr(base, name) if base is not None else _field_default(f, tp)
            out[name] = merge(sub, data[name], key + ".", unknown=f.metadata.get("unknown"))
        else:
            out[name] = check_value(key, data[name], tp, f.metadata)
    return out


def merge(base, data, prefix: str = "", *, unknown: str | None = None):
    """``base`` (a dataclass instance) with the entries of the table ``data`` checked and
    applied (:func:`check_table`)."""
    changes = check_table(type(base), data, prefix, base, unknown=unknown)
    return replace(base, **changes) if changes else base


def build(cls, data, prefix: str = "", *, unknown: str | None = None):
    """A ``cls`` from the table ``data``, checked (:func:`check_table`); defaults elsewhere."""
    return cls(**check_table(cls, data, prefix, unknown=unknown))


def check_fields(obj, prefix: str) -> None:
    """The bounded number fields of the dataclass instance ``obj`` within their bounds (for
    objects made in Python rather than from a table)."""
    for f in fields(obj):
        if any(f.metadata.get(b) is not None for b in ("gt", "ge", "lt", "le")):
            value = getattr(obj, f.name)
            if isinstance(value, numbers.Real) and not isinstance(value, (bool, int, float)):
                value = float(value)  # a numpy scalar
            _number(prefix + f.name, value, f.metadata)


__all__ = ["setting", "check_value", "check_number", "check_choice", "check_table", "merge",
           "build", "check_fields", "DERIVED_WORDS", "UNKNOWN_KEY", "XYZ"]
