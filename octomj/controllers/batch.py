"""The gaits for many worlds at once, as arrays: what :class:`~octomj.controllers.cns.Gait`
computes for one robot, computed for N robots in one call, each with its own time, body
orientation and height (batched simulation, :mod:`octomj.warp`).

``BatchGait(SwimGait(...))`` or ``BatchGait(CrawlGait(...))``; ``reset(model, n_worlds)``;
``ctrl, gains = gait(t, body_quat, body_pos)`` with ``t`` (N,) simulated times, ``body_quat``
(N, 4) and ``body_pos`` (N, 3) (None: no feedback, as ``Gait`` without those observations).
``ctrl`` is (N, nu); ``gains`` (N, n_arms, n) is every sucker's K_c the gait asks for (the
crawl; zeros for the swim), as ``Gait``'s sucker commands would set them. World i's row
equals ``Gait`` on world i's observation (tested to 1e-12).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..kinematics import quat_to_mat
from .cns import PUSH_CUTOFF, CrawlGait, Gait, SwimGait, _heading
from .pns import RING, direction_weights, smoothstep


class BatchGait:
    """A gait for N worlds (module docstring)."""

    def __init__(self, gait: SwimGait | CrawlGait):
        if not isinstance(gait, (SwimGait, CrawlGait)):
            raise TypeError(f"gait: expected SwimGait or CrawlGait, got {type(gait).__name__}")
        self.gait = gait
        self._one = Gait(gait)  # the arms' frames and actuator indices, shared

    def reset(self, model: mujoco.MjModel, n_worlds: int) -> None:
        self._one.reset(model, np.random.default_rng(0))
        self.n_worlds = int(n_worlds)
        self.nu = model.nu
        self.frames = self._one.frames
        self.n_arms, self.n = len(self._one.arms), self._one.arms[0].n
        self.start_height = np.full(self.n_worlds, np.nan)  # each world's first height

    def reset_worlds(self, mask) -> None:
        """Forget the starting height of the worlds in ``mask`` (their episodes restart)."""
        self.start_height[np.asarray(mask, bool)] = np.nan

    def _headings(self, rot):
        wh = _heading(self.gait.direction_deg)
        if rot is None:
            return np.tile(wh, (self.n_worlds, 1))
        return np.einsum("nji,j->ni", rot, wh)  # rot^T @ heading, per world

    def __call__(self, t, body_quat=None, body_pos=None) -> tuple[np.ndarray, np.ndarray]:
        t = np.broadcast_to(np.asarray(t, dtype=float), (self.n_worlds,))
        rot = None if body_quat is None else quat_to_mat(np.asarray(body_quat, dtype=float))
        heading = self._headings(rot)
        ctrl = np.zeros((self.n_worlds, self.nu))
        gains = np.zeros((self.n_worlds, self.n_arms, self.n))
        if isinstance(self.gait, SwimGait):
            rise = np.zeros(self.n_worlds)
            if body_pos is not None:
                z = np.asarray(body_pos, dtype=float)[:, 2]
                new = np.isnan(self.start_height)
                self.start_height[new] = z[new]
                rise = z - self.start_height
            self._swim(ctrl, t, heading, None if rot is None else rot[:, 2, :], rise)
        else:
            self._crawl(ctrl, gains, t, heading)
        return ctrl, gains

    def stroke(self, t: np.ndarray) -> np.ndarray:
        g = self.gait
        phase = ((t - g.start_s) / g.period_s) % 1.0
        p = g.power_fraction
        s = np.where(phase < p, smoothstep(phase / p), 1.0 - smoothstep((phase - p) / (1.0 - p)))
        return np.where((t < g.start_s) | (t > g.stop_s), 0.0, s)

    def _swim(self, ctrl, t, heading, up, rise) -> None:
        g = self.gait
        s = self.stroke(t)
        n = self.n_worlds
        lean = np.zeros((n, 3)) if up is None else np.column_stack([up[:, 0], up[:, 1],
                                                                    np.zeros(n)])
        back = -heading
        if up is not None and g.depth_gain:
            back = back + np.clip(g.depth_gain * rise, -1.0, 1.0)[:, None] * up
        righting = np.clip(1.0 + g.righting_gain * (lean @ self.frames[:, :, 2].T), 0.0, 2.0)
        px, py = back @ self.frames[:, :, 0].T, back @ self.frames[:, :, 1].T  # (N, arms)
        weight = np.hypot(px, py)
        pulls = np.maximum(0.0, np.cos(np.radians(RING)[None, None, :]
                                       - np.arctan2(py, px)[:, :, None]))
        weight = np.where(weight < 1e-6, 0.0, weight)
        long_idx, radial_idx = self._one._stroke_actuators()
        ctrl[:, long_idx] = np.clip((g.level * s[:, None] * weight * righting)[:, :, None, None]
                                    * pulls[:, :, None, :], 0.0, 1.0)
        ctrl[:, radial_idx] = (g.radial_level * s[:, None] * weight)[:, :, None]

    def _crawl(self, ctrl, gains, t, heading) -> None:
        g = self.gait
        on = (t >= g.start_s) & (t < g.start_s + g.cycles * g.period_s)
        phase = ((t - g.start_s) / g.period_s) % 1.0
        along = heading @ self.frames[:, :, 2].T  # (N, arms)
        weights = np.clip((-along - PUSH_CUTOFF) / (1.0 - PUSH_CUTOFF), 0.0, 1.0)
        weights = np.where(on[:, None], weights, 0.0)
        x_push = (phase - g.bend_until) / (g.push_until - g.bend_until)
        x_let = (phase - g.push_until) / (1.0 - g.push_until)
        bending, pushing = phase < g.bend_until, (phase >= g.bend_until) & (phase < g.push_until)
        bend = np.select([bending, pushing], [smoothstep(phase / g.bend_until),
                                              1.0 - smoothstep(x_push)], 0.0)
        hold = np.select([bending, pushing], [smoothstep(phase / g.bend_until), 1.0],
                         1.0 - smoothstep(x_let))
        push = np.select([bending, pushing], [0.0, smoothstep(x_push)], 1.0 - smoothstep(x_let))
        gain = np.select([bending, pushing], [0.0, 1.0],
                         np.where(x_let < 0.6, np.maximum(0.0, 1.0 - x_let / 0.6), 0.0))
        pattern = (1.0 - g.ventral_bias) + g.ventral_bias * direction_weights(270.0)
        lo, hi = g.sucker_segments
        blo, bhi = g.bend_segments
        plo, phi = g.push_segments or (1, lo - 1)
        for k, muscles in enumerate(self._one.arms):
            n = muscles.n
            w = weights[:, k]
            region = muscles.long[max(blo, 1) - 1:min(bhi, n)]
            ctrl[:, region] = (w * g.bend_level * bend)[:, None, None] * pattern
            if g.hold_from is not None:
                held = muscles.long[max(g.hold_from, blo) - 1:min(bhi, n)]
                ctrl[:, held] = (w * g.bend_level * hold)[:, None, None] * pattern
            ctrl[:, muscles.radial[max(plo, 1) - 1:min(phi, n)]] = (w * g.push_level * push)[:, None]
            gains[:, k, lo - 1:min(hi, n)] = np.where(w > 0.0, gain, 0.0)[:, None]
