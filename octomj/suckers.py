"""Suckers: Eq. 25 as run-time point constraints (MuJoCo ``connect`` equalities).

Eq. 25 is a spring-damper *force* between a sucker and the object, with no torque. Each
segment has an inactive connect ``arm{m}_seg{jj}_sucker`` anchored at its sucker point (the
site of the same name, at height s_j below the ventral surface). A sucker with gain K_c > 0
whose segment surface comes within the activation distance A_d of a graspable object (or
the ground) attaches to it: the point of the target under the sucker point is written into
the connect first, so nothing jumps, then it is switched on. The segment may turn freely
about that point, as a real sucker pivots on its stalk. Setting K_c = 0 releases it.

Mapping of Eq. 25 onto the constraint (the "weld" functions keep their names). The paper's sucker force is a spring-damper with the series
stiffness K = K_c K_s K_o / (K_s + K_o) and damping C = K_c C_s C_o / (C_s + C_o). MuJoCo's
soft constraint behaves as a spring-damper on the constraint violation with, per unit
effective mass, stiffness k = 1/(tau^2 zeta^2) and damping b = 2/tau (solref = (tau, zeta),
unit impedance). With the effective mass m_e of the pair (the reduced mass of the segment
tissue and the object; the segment alone for the ground, of infinite mass), matching
k = K/m_e and b = C/m_e gives

    tau = 2 m_e / C,    zeta = C / (2 sqrt(K m_e)).

Stability caps the stiffness: MuJoCo integrates the constraint explicitly, which needs
tau >= 2 dt and k <= 1/(2 dt)^2 (tau zeta >= 2 dt). A sucker stiffer than that on a light
segment is held at the cap, solref = (2 dt, 1): critically damped, the stiffest stable weld
(it holds to ~1e-5 m). Otherwise, if only the damping asks for tau < 2 dt, tau is raised to
2 dt and zeta chosen so that K is kept exactly. A damping ratio below MIN_DAMPING_RATIO
(weak suckers, K_c << 1) is raised to it, keeping K.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from . import naming as nm
from .config import Config
from .kinematics import count_arms, count_segments

GROUND = "ground"
# A weak sucker (small K_c) has the series damping ratio sqrt(K_c) times the full one: at
# K_c ~ 1e-3 an almost undamped weld of ~1 s period that drove the robot unstable. Below
# this ratio the damping is raised (the stiffness K is kept).
MIN_DAMPING_RATIO = 0.3


@dataclass(frozen=True)
class SuckerCommand:
    """Set K_c of suckers ``segments`` (1-based) of ``arm``: > 0 arms them, 0 releases."""

    arm: int
    segments: tuple[int, ...]
    gain: float

    def __post_init__(self):
        if not (math.isfinite(self.gain) and self.gain >= 0.0):
            raise ValueError(f"sucker gain = {self.gain!r}: expected a finite number >= 0")


def series(a: float, b: float) -> float:
    """Series combination a b / (a + b); an infinite partner leaves a unchanged."""
    if math.isinf(b):
        return a
    return a * b / (a + b)


def weld_solref(stiffness: float, damping: float, mass: float,
                timestep: float) -> tuple[float, float]:
    """(tau, zeta) of a MuJoCo soft constraint that acts as spring K and damper C on m_e."""
    tau = 2.0 * mass / damping
    zeta = damping / (2.0 * math.sqrt(stiffness * mass))
    tau_min = 2.0 * timestep
    if stiffness / mass > 1.0 / tau_min**2:
        return tau_min, 1.0
    if tau < tau_min:
        return tau_min, 1.0 / (tau_min * math.sqrt(stiffness / mass))
    if zeta < MIN_DAMPING_RATIO:  # keep K, damp at least this much (see module docs)
        zeta = MIN_DAMPING_RATIO
        tau = max(tau_min, 1.0 / (zeta * math.sqrt(stiffness / mass)))
    return tau, zeta


def scale_solref(tau: float, zeta: float, gain: float, timestep: float) -> tuple[float, float]:
    """Scale a soft constraint's stiffness and damping by ``gain`` (K_c): k = 1/(tau zeta)^2
    and b = 2/tau become gain k and gain b, with the stability cap and damping floor kept."""
    if gain == 1.0:
        return tau, zeta
    k, b = gain / (tau * zeta) ** 2, 2.0 * gain / tau
    tau = max(2.0 * timestep, 2.0 / b)
    zeta = max(MIN_DAMPING_RATIO, 1.0 / (tau * math.sqrt(k)))
    return tau, zeta


@dataclass
class _Target:
    body: int
    geoms: tuple[int, ...]
    stiffness: float
    damping: float
    mass: float  # inf for the ground


class Suckers:
    """Sucker state of one simulation: gains, attachments, and the weld bookkeeping."""

    def __init__(self, model: mujoco.MjModel, cfg: Config):
        self.model = model
        self.cfg = cfg.suckers
        self.n_arms = count_arms(model)
        self.n = count_segments(model, 1) if self.n_arms else 0
        shape = (self.n_arms, self.n)
        self.eq = np.full(shape, -1, dtype=int)
        self.body = np.zeros(shape, dtype=int)
        self.site = np.zeros(shape, dtype=int)
        self.geom = np.zeros(shape, dtype=int)
        for m in range(1, self.n_arms + 1):
            for j in range(1, self.n + 1):
                k = (m - 1, j - 1)
                self.eq[k] = model.equality(nm.sucker(m, j)).id
                self.body[k] = model.body(nm.segment(m, j)).id
                self.site[k] = model.site(nm.sucker(m, j)).id
                self.geom[k] = model.geom(nm.collision(m, j)).id
        self.gain = np.zeros(shape)
        self.attached_to = np.full(shape, -1, dtype=int)  # target body id, -1 = free
        self._held = [0] * self.n_arms  # attached suckers per arm (kept by attach/release)
        self._armed_key: bytes | None = None  # gains and attachments the cache below is for
        self._armed: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
        self._rows: dict[tuple[int, ...], np.ndarray] = {}  # checked segment tuples -> rows
        self._unit_solref: dict[tuple, tuple[float, float]] = {}  # (target, mass, dt) -> K_c=1
        self.targets: dict[str, _Target] = {}
        floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, nm.FLOOR)
        if floor >= 0:
            self.targets[GROUND] = _Target(0, (floor,), math.inf, math.inf, math.inf)
        for obj in cfg.objects:
            b = model.body(obj.name).id
            geoms = tuple(g for g in range(model.ngeom) if model.geom_bodyid[g] == b)
            self.targets[obj.name] = _Target(b, geoms, obj.stiffness_n_per_m,
                                             obj.damping_n_s_per_m, float(model.body_subtreemass[b]))
        self._by_body = {t.body: name for name, t in self.targets.items()}

    # ------------------------------------------------------------------ commands and queries

    def command(self, data: mujoco.MjData, cmd: SuckerCommand) -> None:
        if not 1 <= cmd.arm <= self.n_arms:
            raise ValueError(f"sucker arm = {cmd.arm}: expected 1..{self.n_arms}")
        rows = self._rows.get(cmd.segments)
        if rows is None:
            for j in cmd.segments:
                if not 1 <= j <= self.n:
                    raise ValueError(f"sucker segment = {j}: expected 1..{self.n}")
            rows = self._rows[cmd.segments] = np.asarray(cmd.segments, dtype=int) - 1
        a = cmd.arm - 1
        if not self._held[a]:  # nothing held on this arm: gains only
            self.gain[a, rows] = cmd.gain
            return
        old = self.gain[a, rows]
        self.gain[a, rows] = cmd.gain
        held = self.attached_to[a, rows] >= 0
        if cmd.gain == 0.0:
            for s in rows[held]:
                self.release(data, a, int(s))
            return
        for s in rows[held & (old != cmd.gain)]:  # Eq. 25 scales with K_c: a held sucker
            s = int(s)                             # follows its gain
            name = self._by_body[int(self.attached_to[a, s])]
            self.model.eq_solref[self.eq[a, s]] = self.solref(a, s, name)

    def set_state(self, gain: np.ndarray, attached_to: np.ndarray) -> None:
        """Take another simulation's sucker state (gains, held targets' body ids); the model's
        and data's equality rows are the caller's to copy."""
        self.gain[:] = gain
        self.attached_to[:] = attached_to
        self._held = [int(n) for n in (self.attached_to >= 0).sum(axis=1)]

    def release_all(self, data: mujoco.MjData) -> None:
        for k in zip(*np.nonzero(self.attached_to >= 0)):
            self.release(data, *k)
        self.gain[:] = 0.0

    def holding(self) -> dict[tuple[int, int], str]:
        """{(arm, segment): target name} of every attached sucker (1-based)."""
        return {(int(a) + 1, int(s) + 1): self._by_body[int(self.attached_to[a, s])]
                for a, s in zip(*np.nonzero(self.attached_to >= 0))}

    def holders_of(self, target: str) -> list[tuple[int, int]]:
        body = self.targets[target].body
        return [(int(a) + 1, int(s) + 1) for a, s in zip(*np.nonzero(self.attached_to == body))]

    def active_mask(self) -> np.ndarray:
        """(n_arms, n) bool: which suckers are attached."""
        return self.attached_to >= 0

    # ------------------------------------------------------------------------------ physics

    def distance(self, data: mujoco.MjData, a: int, s: int, target: str) -> float:
        """Surface distance between segment (a, s) (0-based) and a target, capped at A_d."""
        cap = self.cfg.activation_distance_m
        best = math.inf
        for g in self.targets[target].geoms:
            d = mujoco.mj_geomDistance(self.model, data, int(self.geom[a, s]), g, cap, None)
            best = min(best, d)
        return best

    def pulled_off(self, data: mujoco.MjData, a: int, s: int) -> bool:
        """A held sucker torn from its anchor: its point more than 2 A_d from the point of the
        target it attached to (a weak, soft sucker can be dragged that far; a real one lets
        go). It may turn freely about that point, as a real sucker pivots on its stalk."""
        return bool(self._torn(data, np.array([a]), np.array([s]))[0])

    def _torn(self, data: mujoco.MjData, arms: np.ndarray, segs: np.ndarray) -> np.ndarray:
        """:meth:`pulled_off` of the held suckers (arms[i], segs[i]), all at once."""
        return self._stretches(data, arms, segs) > 2.0 * self.cfg.activation_distance_m

    def stretch(self, data: mujoco.MjData, a: int, s: int) -> float:
        """Distance (m) between a held sucker's point and its anchor on the target."""
        return float(self._stretches(data, np.array([a]), np.array([s]))[0])

    def _stretches(self, data: mujoco.MjData, arms: np.ndarray, segs: np.ndarray) -> np.ndarray:
        """:meth:`stretch` of the held suckers (arms[i], segs[i]), all at once."""
        m = self.model
        eq = self.eq[arms, segs]
        b2 = m.eq_obj2id[eq]
        anchor = data.xpos[b2] + np.einsum("nij,nj->ni", data.xmat[b2].reshape(-1, 3, 3),
                                           m.eq_data[eq, 3:6])
        return np.linalg.norm(data.site_xpos[self.site[arms, segs]] - anchor, axis=1)

    def update(self, data: mujoco.MjData) -> list[tuple[int, int, str]]:
        """Attach every armed, free sucker within A_d of a target, and let go of any that has
        been pulled off; returns the new attachments."""
        if not self.cfg.enabled:
            return []
        if any(self._held):
            arms, segs = np.nonzero(self.attached_to >= 0)
            for i in np.flatnonzero(self._torn(data, arms, segs)):
                self.release(data, int(arms[i]), int(segs[i]))
        events = []
        cap = self.cfg.activation_distance_m
        arms, segs, geoms = self._armed_free()
        if not len(arms):
            return events
        near = self._maybe_near(data, geoms, cap)
        close = next(iter(near.values())) if len(near) == 1 else np.any(list(near.values()), axis=0)
        for i in np.flatnonzero(close):
            a, s = arms[i], segs[i]
            for name, close in near.items():
                if close[i] and self.distance(data, a, s, name) < cap:
                    self.attach(data, int(a), int(s), name)
                    events.append((int(a) + 1, int(s) + 1, name))
                    break
        return events

    def _armed_free(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(arms, segments, geoms) of the armed suckers holding nothing; recomputed only
        when the gains or the attachments have changed since the last call."""
        key = self.gain.tobytes() + self.attached_to.tobytes()
        if key != self._armed_key:
            arms, segs = np.nonzero((self.gain > 0.0) & (self.attached_to < 0))
            self._armed = (arms, segs, self.geom[arms, segs])
            self._armed_key = key
        return self._armed

    def _maybe_near(self, data: mujoco.MjData, geoms: np.ndarray,
                    cap: float) -> dict[str, np.ndarray]:
        """{target: (len(geoms),) bool}: False where the segment's bounding sphere is at least
        ``cap`` from the target (a plane's half-space, or each geom's bounding sphere), so
        that the exact distance need not be computed; True means "compute it"."""
        m = self.model
        centre = data.geom_xpos[geoms]
        rb = m.geom_rbound[geoms]
        out = {}
        for name, t in self.targets.items():
            close = np.zeros(len(geoms), dtype=bool)
            for g in t.geoms:
                if m.geom_type[g] == mujoco.mjtGeom.mjGEOM_PLANE:
                    normal = data.geom_xmat[g].reshape(3, 3)[:, 2]
                    gap = (centre - data.geom_xpos[g]) @ normal - rb
                else:
                    gap = np.linalg.norm(centre - data.geom_xpos[g], axis=1) - rb \
                        - m.geom_rbound[g]
                close |= gap < cap
            out[name] = close
        return out

    def attach(self, data: mujoco.MjData, a: int, s: int, target: str) -> None:
        """Hold segment (a, s)'s sucker point where it is on ``target``: the connect's second
        anchor is that point in the target's frame, so that the constraint starts satisfied."""
        m, t = self.model, self.targets[target]
        eq, b2 = int(self.eq[a, s]), t.body
        m.eq_obj2id[eq] = b2
        p = data.site_xpos[self.site[a, s]]
        m.eq_data[eq, 0:3] = m.site_pos[self.site[a, s]]  # the sucker point in the segment
        m.eq_data[eq, 3:6] = data.xmat[b2].reshape(3, 3).T @ (p - data.xpos[b2])
        m.eq_solref[eq] = self.solref(a, s, target)
        data.eq_active[eq] = 1
        if self.attached_to[a, s] < 0:
            self._held[a] += 1
        self.attached_to[a, s] = b2

    def release(self, data: mujoco.MjData, a: int, s: int) -> None:
        data.eq_active[int(self.eq[a, s])] = 0
        if self.attached_to[a, s] >= 0:
            self._held[a] -= 1
        self.attached_to[a, s] = -1

    def solref(self, a: int, s: int, target: str) -> tuple[float, float]:
        """The weld of Eq. 25 at K_c = 1 (stability-capped), then scaled by K_c, so that a
        fading K_c really weakens even a capped weld."""
        seg_mass = float(self.model.body_mass[self.body[a, s]])
        # the cap is tau >= 2 dt; a floor on tau acts as a larger step would
        dt = max(float(self.model.opt.timestep), 0.5 * self.cfg.min_timeconst_s)
        key = (target, seg_mass, dt)
        base = self._unit_solref.get(key)
        if base is None:  # the weld at K_c = 1 depends on these three only
            t = self.targets[target]
            k = series(self.cfg.stiffness_n_per_m, t.stiffness)
            c = series(self.cfg.damping_n_s_per_m, t.damping)
            mass = seg_mass if math.isinf(t.mass) else seg_mass * t.mass / (seg_mass + t.mass)
            base = self._unit_solref[key] = weld_solref(k, c, mass, dt)
        return scale_solref(*base, float(self.gain[a, s]) or 1.0, dt)
