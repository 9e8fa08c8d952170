"""Small array helpers for the control steps' hot paths."""

from __future__ import annotations

import numpy as np


def clamp(x: float, lo: float, hi: float) -> float:
    """``np.clip`` of one number in plain floats (NaN stays NaN), without numpy's per-call
    cost."""
    return lo if x < lo else (hi if x > hi else x)


def clip(x, lo, hi, out=None):
    """``np.clip(x, lo, hi, out=out)``'s values (NaN stays NaN) from two ufuncs: np.clip's
    argument handling costs about 2 µs a call, which every control step pays several times."""
    return np.minimum(np.maximum(x, lo, out=out), hi, out=out)
