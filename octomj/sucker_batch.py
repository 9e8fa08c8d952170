"""The suckers of N worlds decided in array operations: :class:`SuckerArrays`.

The rules are :class:`octomj.suckers.Suckers`'s, applied to every world at once from the
worlds' poses: a command sets each sucker's K_c (0 releases a held one; a held one that
changes K_c gets the solref of its new gain); an update lets go of every held sucker pulled
more than 2 A_d from its anchor, then attaches every armed, free sucker whose segment is
within A_d of a target (the first target in the order of ``Suckers.targets``), at its
current point. The segment-to-target distance is MuJoCo's capsule against a plane or a
sphere in closed form (the targets octomj builds: the floor and sphere objects; other
object shapes are refused at construction). The equality rows (``eq_active``, ``eq_data``,
``eq_solref``, ``eq_obj2id`` of each sucker's connect) are the arrays :meth:`rows` returns,
as ``Suckers`` would leave them in a MuJoCo C model (a released sucker keeps its last
target and anchor, switched off).
"""

from __future__ import annotations

import mujoco
import numpy as np

from .config import Config
from .suckers import MIN_DAMPING_RATIO, Suckers

_PLANE, _SPHERE = int(mujoco.mjtGeom.mjGEOM_PLANE), int(mujoco.mjtGeom.mjGEOM_SPHERE)


def scale_solrefs(tau: np.ndarray, zeta: np.ndarray, gain: np.ndarray, timestep: float):
    """:func:`octomj.suckers.scale_solref` over arrays (gain 1 leaves (tau, zeta) as is)."""
    k, b = gain / (tau * zeta) ** 2, 2.0 * gain / tau
    with np.errstate(divide="ignore", invalid="ignore"):
        t = np.maximum(2.0 * timestep, 2.0 / b)
        z = np.maximum(MIN_DAMPING_RATIO, 1.0 / (t * np.sqrt(k)))
    one = gain == 1.0
    return np.where(one, tau, t), np.where(one, zeta, z)


class SuckerArrays:
    """Sucker state of ``n_worlds`` worlds of one model: ``gain`` (N, arms, n) K_c and
    ``target`` (N, arms, n) the body each sucker holds (-1: free), with the rows of their
    connect equalities; :meth:`command` and :meth:`update` decide for chosen worlds."""

    def __init__(self, model: mujoco.MjModel, cfg: Config, n_worlds: int):
        self.one = s = Suckers(model, cfg)
        self.model, self.cfg, self.n_worlds = model, s.cfg, int(n_worlds)
        shape = (self.n_worlds,) + s.eq.shape
        self.gain = np.zeros(shape)
        self.target = np.full(shape, -1, dtype=int)
        eq = s.eq
        self.eq_data = np.broadcast_to(model.eq_data[eq], shape + model.eq_data.shape[1:]).copy()
        self.eq_solref = np.broadcast_to(model.eq_solref[eq], shape + (2,)).copy()
        self.eq_obj2 = np.broadcast_to(model.eq_obj2id[eq], shape).copy()
        self.site_pos = model.site_pos[s.site]  # (arms, n, 3): the sucker point, segment frame
        self.radius = model.geom_size[s.geom, 0]
        self.half = model.geom_size[s.geom, 1]
        self.names = list(s.targets)
        self.bodies = np.array([s.targets[t].body for t in self.names])
        # each target's geoms and kind; the solref at K_c = 1 of each sucker on each target
        self.geoms = []
        for name in self.names:
            t = s.targets[name]
            kinds = [int(model.geom_type[g]) for g in t.geoms]
            if any(k not in (_PLANE, _SPHERE) for k in kinds):
                raise ValueError(f"sucker target {name!r}: batched sucker decisions know "
                                 "planes and spheres only; use sucker_decisions='host' for "
                                 "other object shapes")
            self.geoms.append(list(zip(t.geoms, kinds)))
        base = np.zeros(s.eq.shape + (len(self.names), 2))
        for a in range(s.n_arms):  # the fresh Suckers' K_c = 0 reads as 1 in solref
            for j in range(s.n):
                for c, name in enumerate(self.names):
                    base[a, j, c] = s.solref(a, j, name)
        self.base_solref = base
        self.dt = max(float(model.opt.timestep), 0.5 * s.cfg.min_timeconst_s)

    # ------------------------------------------------------------------ decisions
    def reset(self, worlds) -> None:
        """All free, K_c = 0 (the rows keep their last values, switched off)."""
        self.gain[worlds] = 0.0
        self.target[worlds] = -1

    def _set_solref(self, w, a, j, column) -> None:
        """The solref of suckers (w, a, j) (world, arm, segment index arrays) on the targets
        of ``column``, at their gain."""
        base = self.base_solref[a, j, column]
        tau, zeta = scale_solrefs(base[:, 0], base[:, 1], self.gain[w, a, j], self.dt)
        self.eq_solref[w, a, j] = np.stack([tau, zeta], axis=1)

    def command(self, worlds: np.ndarray, gains: np.ndarray) -> None:
        """K_c per world and arm, (len(worlds), arms), for every segment of the arm: a zero
        releases the arm's held suckers, a new K_c re-scales their solref."""
        worlds = np.asarray(worlds, dtype=int)
        new = np.broadcast_to(gains[:, :, None], (len(worlds),) + self.gain.shape[1:])
        held = self.target[worlds] >= 0
        changed = self.gain[worlds] != new
        self.gain[worlds] = new
        release = held & (new == 0.0)
        if release.any():
            t = self.target[worlds]
            t[release] = -1
            self.target[worlds] = t
        rescale = held & (new > 0.0) & changed
        if rescale.any():
            w, a, j = np.nonzero(rescale)
            w = worlds[w]
            self._set_solref(w, a, j, _column_of(self.bodies, self.target[w, a, j]))

    def update(self, worlds: np.ndarray, poses: dict) -> None:
        """Pull-off, then attachment, for ``worlds`` from their ``poses``: arrays (len(worlds),
        ...) of ``site_xpos``, ``geom_xpos``, ``geom_xmat`` (9 per geom), ``xpos`` and
        ``xmat`` of the model."""
        if not self.cfg.enabled:
            return
        worlds = np.asarray(worlds, dtype=int)
        s = self.one
        cap = self.cfg.activation_distance_m
        site = poses["site_xpos"][:, s.site]  # (W, arms, n, 3)
        target = self.target[worlds]
        held = target >= 0
        if held.any():  # pulled off: the point more than 2 A_d from its anchor
            w, a, j = np.nonzero(held)
            b2 = target[w, a, j]
            rot = poses["xmat"][w, b2].reshape(-1, 3, 3)
            anchor = poses["xpos"][w, b2] + np.einsum("kij,kj->ki", rot,
                                                      self.eq_data[worlds[w], a, j, 3:6])
            off = np.linalg.norm(site[w, a, j] - anchor, axis=1) > 2.0 * cap
            target[w[off], a[off], j[off]] = -1
        free = (self.gain[worlds] > 0.0) & (target < 0)
        if free.any():
            w, a, j = np.nonzero(free)
            g = s.geom[a, j]
            centre = poses["geom_xpos"][w, g]
            axis = poses["geom_xmat"][w, g].reshape(-1, 3, 3)[:, :, 2]
            r, hl = self.radius[a, j], self.half[a, j]
            chosen = np.full(len(w), -1)
            for c, geoms in enumerate(self.geoms):
                dist = np.full(len(w), np.inf)
                for gid, kind in geoms:
                    p0 = poses["geom_xpos"][w, gid]
                    if kind == _PLANE:
                        n = poses["geom_xmat"][w, gid].reshape(-1, 3, 3)[:, :, 2]
                        ends = np.stack([centre - hl[:, None] * axis, centre + hl[:, None] * axis])
                        d = np.min(np.einsum("ekj,kj->ek", ends - p0, n), axis=0) - r
                    else:  # sphere: the segment's axis against the centre
                        t = np.clip(np.einsum("kj,kj->k", p0 - centre, axis), -hl, hl)
                        d = np.linalg.norm(p0 - (centre + t[:, None] * axis), axis=1) - r \
                            - self.model.geom_size[gid, 0]
                    dist = np.minimum(dist, d)
                pick = (chosen < 0) & (dist < cap)
                chosen[pick] = c
            k = chosen >= 0
            if k.any():
                w, a, j, c = w[k], a[k], j[k], chosen[k]
                b2 = self.bodies[c]
                ww = worlds[w]
                target[w, a, j] = b2
                rot = poses["xmat"][w, b2].reshape(-1, 3, 3)
                rel = site[w, a, j] - poses["xpos"][w, b2]
                self.eq_obj2[ww, a, j] = b2
                self.eq_data[ww, a, j, 0:3] = self.site_pos[a, j]
                self.eq_data[ww, a, j, 3:6] = np.einsum("kji,kj->ki", rot, rel)
                self._set_solref(ww, a, j, c)
        self.target[worlds] = target

    # ------------------------------------------------------------------ what it leaves
    def rows(self, worlds) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """(active, eq_data, eq_solref, eq_obj2id) of ``worlds``' sucker connects, flattened
        arm by arm as ``Suckers.eq.ravel()``."""
        n = len(np.atleast_1d(worlds))
        k = self.gain.shape[1] * self.gain.shape[2]
        return ((self.target[worlds] >= 0).reshape(n, k),
                self.eq_data[worlds].reshape(n, k, -1),
                self.eq_solref[worlds].reshape(n, k, 2),
                self.eq_obj2[worlds].reshape(n, k))


def _column_of(bodies: np.ndarray, target: np.ndarray) -> np.ndarray:
    """The column of each held target's body in ``bodies``."""
    out = np.zeros(target.shape, dtype=int)
    for c, b in enumerate(bodies):
        out[target == b] = c
    return out
