"""Shape measures of recorded arms: zig-zag between adjacent segments, and the bend point.

Both read only qpos (a trajectory's ``qpos``, (T, nq)) and the model's joint layout, so they
apply to any run's ``trajectory.npz`` with its ``model.xml``.
"""

from __future__ import annotations

import mujoco
import numpy as np

from . import naming as nm
from .kinematics import count_segments


def bend_angles(model: mujoco.MjModel, qpos: np.ndarray, arm: int) -> np.ndarray:
    """(T, n, 2) rad: each segment's universal-joint bend (beta, alpha) over a trajectory."""
    qpos = np.atleast_2d(qpos)
    n = count_segments(model, arm)
    adr = np.array([[model.jnt_qposadr[model.joint(f(arm, j)).id] for f in (nm.bend_u, nm.bend_v)]
                    for j in range(1, n + 1)])
    return qpos[:, adr]


def opposite_bend(model: mujoco.MjModel, qpos: np.ndarray, arm: int) -> np.ndarray:
    """(T, n - 1) rad: how far each adjacent pair (j, j + 1) bends in opposite directions.

    -(b_j . b_j+1) / max(|b_j|, |b_j+1|), floored at 0: the smaller bend when the two point
    exactly opposite ways (a zig-zag), 0 for bends in one direction or at right angles."""
    b = bend_angles(model, qpos, arm)
    dot = np.einsum("tjk,tjk->tj", b[:, :-1], b[:, 1:])
    big = np.maximum(np.linalg.norm(b[:, :-1], axis=2), np.linalg.norm(b[:, 1:], axis=2))
    return np.maximum(0.0, -dot / np.maximum(big, 1e-12))


def bend_point(model: mujoco.MjModel, qpos: np.ndarray, arm: int,
               smooth_segments: float = 1.5, first_segment: int = 1) -> np.ndarray:
    """(T,) the bend point's arc length from the base (m) over a trajectory.

    The point of largest bend along the arm (Gutfreund et al. 1996): the curvature per segment
    |b_j| / h_j, smoothed along the arm with a Gaussian of ``smooth_segments`` (so that one
    segment's jitter does not make the point jump), its maximum refined to sub-segment
    precision by a parabola through the peak and its two neighbours. Segments before
    ``first_segment`` are left out (the reach's aim bend at the base is not the bend point)."""
    qpos = np.atleast_2d(qpos)
    n = count_segments(model, arm)
    h = qpos[:, [model.jnt_qposadr[model.joint(nm.strut(arm, j)).id] for j in range(1, n + 1)]]
    kappa = np.linalg.norm(bend_angles(model, qpos, arm), axis=2) / h  # rad/m at each platform
    if smooth_segments > 0:  # normalised over the arm only: no pull towards either end
        half = 3 * int(np.ceil(smooth_segments))
        w = np.exp(-0.5 * (np.arange(-half, half + 1) / smooth_segments) ** 2)
        norm = np.convolve(np.ones(n), w, mode="same")
        kappa = np.stack([np.convolve(row, w, mode="same") for row in kappa]) / norm
    s = np.cumsum(h, axis=1)  # arc length of each platform from the base
    i = np.clip(np.argmax(kappa[:, first_segment - 1:], axis=1) + first_segment - 1, 1, n - 2)
    rows = np.arange(len(i))
    y0, y1, y2 = kappa[rows, i - 1], kappa[rows, i], kappa[rows, i + 1]
    denom = y0 - 2.0 * y1 + y2
    off = np.where(np.abs(denom) > 1e-12, 0.5 * (y0 - y2) / np.where(denom == 0, 1, denom), 0.0)
    off = np.clip(off, -1.0, 1.0)
    lo = np.where(off < 0, i - 1, i)
    frac = np.where(off < 0, 1.0 + off, off)
    return s[rows, lo] + frac * (s[rows, lo + 1] - s[rows, lo])


def bend_point_profile(model: mujoco.MjModel, time_s: np.ndarray, qpos: np.ndarray, arm: int,
                       start_s: float, duration_s: float, first_segment: int = 1,
                       smooth_s: float = 0.05) -> dict:
    """The bend point over the reach's front travel [start_s, start_s + duration_s]: its arc
    length (m) and speed (m/s, from the track averaged over ``smooth_s``, about the frame
    rate at which octopus reaching was filmed), and the peak's time and speed."""
    time_s = np.asarray(time_s, dtype=float)
    s = bend_point(model, qpos, arm, first_segment=first_segment)
    dt = float(np.median(np.diff(time_s))) if len(time_s) > 1 else 1.0
    k = max(1, int(round(smooth_s / dt)))
    smooth = np.convolve(np.pad(s, (k // 2, k - 1 - k // 2), mode="edge"), np.ones(k) / k,
                         mode="valid")
    speed = np.gradient(smooth, time_s)
    window = (time_s >= start_s) & (time_s <= start_s + duration_s)
    i = int(np.argmax(np.where(window, speed, -np.inf)))
    return {"time_s": time_s, "bend_point_m": s, "speed_m_s": speed, "window": window,
            "peak_time_s": float(time_s[i]), "peak_speed_m_s": float(speed[i]),
            "peak_fraction": float((time_s[i] - start_s) / duration_s)}
