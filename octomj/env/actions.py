"""Actions of the octomj environments: a flat vector -> actuator activations (muscle level),
stereotyped PNS commands per arm (CNS level) or corrections of the task's scripted gait per
arm (gait level), then one sucker value per arm.

The map is written once, over a leading world axis (:meth:`ActionMap.controls`); one world
(:meth:`ActionMap.apply`) is a batch of one."""

from __future__ import annotations

from typing import NamedTuple

import mujoco
import numpy as np
from dm_env import specs

from .. import naming as nm
from ..controllers.gaits import CrawlGait, GaitArrays, SwimGait
from ..controllers.pns import ArmMuscles, Bend, direction_weights
from ..arrays import clip
from ..errors import ConfigError
from ..kinematics import count_arms
from ..validation import check_choice, check_number
from .physics import Physics

ACTION_LEVELS = ("muscle", "cns", "gait")
CNS_PARAMS = ("elongate", "shorten", "bend", "bend_cos", "bend_sin", "bend_centre")
#: the mantle's actuators, a CNS-level action each where the model has the mantle
MANTLE = (nm.MANTLE_MUSCLE, nm.FUNNEL_X, nm.FUNNEL_Y)


def arm_sucker_values(arm_gain: np.ndarray, full_gain: float) -> np.ndarray:
    """The per-arm sucker action that arms each arm with ``arm_gain`` (its suckers' largest
    K_c, any leading axes): the gain over the configured full gain, at most 1 (a controller
    that gives per-sucker gains drives the environment's per-arm sucker entries so)."""
    arm_gain = np.asarray(arm_gain, dtype=np.float64)
    return np.minimum(arm_gain / full_gain if full_gain > 0 else arm_gain, 1.0)


class GaitState(NamedTuple):
    """What the gait level's law reads of each world: simulated time (N,), body quaternion
    (N, 4) and position (N, 3), the commanded heading (N, 3) in the world frame."""

    time: np.ndarray
    body_quat: np.ndarray
    body_pos: np.ndarray
    heading: np.ndarray

    @classmethod
    def of(cls, time, body_pos, body_quat, direction) -> "GaitState":
        """From each world's commanded horizontal direction (N, 2): the heading level."""
        direction = np.asarray(direction, dtype=float).reshape(-1, 2)
        return cls(np.asarray(time, dtype=np.float64), body_quat, body_pos,
                   np.concatenate([direction, np.zeros((len(direction), 1))], axis=1))


class ActionMap:
    """Turns a flat action vector into actuator activations and per-arm sucker gains."""

    def __init__(self, physics: Physics, level: str, suckers: bool, bend_width: float = 0.3,
                 sucker_threshold: float = 0.5, gait: SwimGait | CrawlGait | None = None,
                 correction_bound: float | None = None):
        check_choice("action_level", level, ACTION_LEVELS, argument=True)
        if level == "gait" and not isinstance(gait, (SwimGait, CrawlGait)):
            raise ValueError("action_level = 'gait' needs the task's gait (a SwimGait or "
                             "CrawlGait); got " + type(gait).__name__)
        if correction_bound is not None and level != "gait":
            raise ConfigError("correction_bound", correction_bound, "a bound of the gait's "
                              f"corrections: at action_level 'gait' only (this one: "
                              f"{level!r})", argument=True)
        # the gait level's box: each arm's correction within +-bound (default 1, the whole
        # stroke drive or push weight); a smaller box keeps a learner's exploration near the
        # gait it corrects
        self.correction_bound = 1.0 if correction_bound is None else check_number(
            "correction_bound", correction_bound, gt=0.0, le=1.0, argument=True)
        bend_width = check_number("bend_width", bend_width, gt=0.0, le=1.0, argument=True)
        sucker_threshold = check_number("sucker_threshold", sucker_threshold, ge=0.0, le=1.0,
                                        argument=True)
        model = physics.model.ptr
        self.level, self.suckers = level, suckers
        self.bend_width, self.sucker_threshold = bend_width, sucker_threshold
        self.nu = model.nu
        self.n_arms = count_arms(model)
        self.muscles = [ArmMuscles(model, m) for m in range(1, self.n_arms + 1)]
        self.n = self.muscles[0].n
        self._long_idx = np.array([m.long for m in self.muscles])  # (arms, n, 4)
        self._radial_idx = np.array([m.radial for m in self.muscles])  # (arms, n)
        self._regions = self._region_table()
        # the mantle (mantle.enabled): its muscle and the funnel's aim, after the arms' at
        # the CNS level (the muscle level has them among the actuators)
        ids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name) for name in MANTLE]
        self.mantle = np.array(ids if min(ids) >= 0 else [], dtype=int)
        # the gait level: the gait's law on this robot, for one world until bind_worlds (each
        # world keeps its depth hold's start); the gait works the suckers itself (the
        # crawl's), through the per-arm values the environment takes: each arm's largest
        # K_c over the full gain
        self.gait = None
        self._model = model
        if level == "gait":
            self.gait = GaitArrays(gait)
            self.gait.reset(model, 1)
            self.full_gain = physics.suckers.cfg.gain if suckers else 0.0
        self.n_arm_params = (len(CNS_PARAMS) if level != "gait" else 1) * self.n_arms
        n_main = self.nu if level == "muscle" else self.n_arm_params + len(self.mantle)
        self.n_main = n_main
        self.size = n_main + (self.n_arms if suckers and level != "gait" else 0)
        lo = np.zeros(self.size)
        hi = np.ones(self.size)
        if level == "muscle":
            lim = model.actuator_ctrllimited.astype(bool)
            lo[:n_main] = np.where(lim, model.actuator_ctrlrange[:, 0], 0.0)
            hi[:n_main] = np.where(lim, model.actuator_ctrlrange[:, 1], 1.0)
        else:
            per = np.array([[0, 1], [0, 1], [0, 1], [-1, 1], [-1, 1], [0, 1]], dtype=float)
            if level == "gait":  # an arm's stroke drive (push weight) lowered or raised
                per = np.array([[-1.0, 1.0]]) * self.correction_bound
            k = self.n_arm_params
            lo[:k] = np.tile(per[:, 0], self.n_arms)
            hi[:k] = np.tile(per[:, 1], self.n_arms)
            if len(self.mantle):
                lo[k:n_main] = model.actuator_ctrlrange[self.mantle, 0]
                hi[k:n_main] = model.actuator_ctrlrange[self.mantle, 1]
        self.minimum, self.maximum = lo, hi
        self.labels = tuple(self.names(model))

    def spec(self) -> specs.BoundedArray:
        """float64, bounded; named as dm_control names multi-actuator specs: every entry's
        label (:meth:`names`) joined by tabs."""
        return specs.BoundedArray((self.size,), np.float64, self.minimum, self.maximum,
                                  name="\t".join(self.labels))

    def names(self, model: mujoco.MjModel) -> list[str]:
        """A label for every action entry."""
        if self.level == "muscle":
            out = [model.actuator(i).name for i in range(self.nu)]
        elif self.level == "gait":
            what = "stroke" if isinstance(self.gait.gait, SwimGait) else "push"
            out = [f"arm{m}_{what}" for m in range(1, self.n_arms + 1)]
            out += [model.actuator(int(i)).name for i in self.mantle]
        else:
            out = [f"arm{m}_{p}" for m in range(1, self.n_arms + 1) for p in CNS_PARAMS]
            out += [model.actuator(int(i)).name for i in self.mantle]
        if self.suckers and self.level != "gait":
            out += [f"arm{m}_sucker" for m in range(1, self.n_arms + 1)]
        return out

    def bend_region(self, centre: float) -> tuple[int, int]:
        """1-based inclusive segment range of width ``bend_width`` centred at ``centre``."""
        lo, hi = self.bend_regions(np.asarray(centre, dtype=float))
        return int(lo), int(hi)

    def bend_regions(self, centre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """:meth:`bend_region` of every entry of ``centre`` (integer arrays lo, hi)."""
        k = self._centre_segment(centre)
        return self._regions[0][k], self._regions[1][k]

    def _centre_segment(self, centre: np.ndarray) -> np.ndarray:
        """The 0-based segment nearest ``centre`` (0 = base, 1 = tip) along the arm."""
        return np.rint(clip(centre, 0.0, 1.0) * (self.n - 1)).astype(int)

    def _region_table(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """For each centre segment: the bent region's first and last segments (1-based) and
        its mask over the arm (n, n): ``bend_width`` of the arm, shifted inside it at the
        ends."""
        n = self.n
        w = max(1, int(round(self.bend_width * n)))
        jc = np.arange(1, n + 1)
        hi = np.minimum(n, np.maximum(1, jc - (w - 1) // 2) + w - 1)
        lo = np.maximum(1, hi - w + 1)
        j = np.arange(1, n + 1)
        return lo, hi, (j >= lo[:, None]) & (j <= hi[:, None])

    def _checked(self, action, batch: bool) -> np.ndarray:
        try:
            a = np.asarray(action, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"action of type {type(action).__name__}: expected an array of "
                             "numbers") from None
        if a.ndim != (2 if batch else 1) or a.shape[-1] != self.size:
            raise ValueError(f"action of shape {np.shape(action)}: expected "
                             + (f"(N, {self.size})" if batch else f"({self.size},)"))
        if not np.isfinite(a).all():
            where = (f" (world {int(np.flatnonzero(~np.isfinite(a).all(axis=1))[0])})"
                     if batch else "")
            raise ValueError(f"action has non-finite entries{where}")
        return clip(a, self.minimum, self.maximum)

    def bind_worlds(self, n_worlds: int) -> None:
        """Map the actions of ``n_worlds`` worlds at once (a batch; default one): the gait
        level's law keeps a depth-hold start per world, the other levels nothing."""
        if self.gait is not None:
            self.gait.reset(self._model, n_worlds)

    def begin_episode(self, world: int = 0) -> None:
        """A new episode of world ``world`` (the gait level's depth hold takes its new
        start there; the other worlds keep theirs)."""
        if self.gait is not None:
            mask = np.zeros(self.gait.n_worlds, bool)
            mask[world] = True
            self.gait.reset_worlds(mask)

    def apply(self, action, physics: Physics, direction=None) -> None:
        """Write one world's action: :meth:`controls` on a batch of one (``direction``, the
        commanded horizontal direction (2,): the gait level's)."""
        state = None
        if self.gait is not None:
            state = GaitState.of([physics.data.time], physics.body_position()[None],
                                 physics.body_quaternion()[None], direction)
        ctrl, suck = self._controls(self._checked(action, batch=False)[None], state)
        physics.data.ctrl[:] = ctrl[0]
        if self.suckers:
            self.apply_suckers(suck[0], physics)

    def apply_suckers(self, values: np.ndarray, physics: Physics) -> None:
        """Arm (K_c = value x the configured gain, at or above the threshold) or release
        each arm's suckers, then attach any armed one within reach: one world."""
        s = physics.suckers
        data = physics.data.ptr
        s.command_arms(data, self.sucker_gains(values, s.cfg.gain), write=False)
        s.update(data)  # writes the rows once, for both

    def sucker_gains(self, values: np.ndarray, gain: float) -> np.ndarray:
        """K_c of each arm's suckers for sucker action ``values`` (any leading axes): the
        value times the configured ``gain`` at or above the threshold, else 0 (release)."""
        values = np.asarray(values, dtype=np.float64)
        return np.where(values >= self.sucker_threshold, values * gain, 0.0)

    def controls(self, actions, state: "GaitState | None" = None) -> tuple[np.ndarray,
                                                                              np.ndarray]:
        """(ctrl (N, nu), sucker values (N, n_arms), clipped) of N worlds' actions: at the
        CNS level each arm's Elongate, Shorten and Bend commands of Table 1, fully on (the
        PNS command classes' activations, written over arrays); at the gait level the gait
        at each world's ``state``, each arm's stroke drive corrected by its entry."""
        return self._controls(self._checked(actions, batch=True), state)

    def _controls(self, a: np.ndarray, state=None) -> tuple[np.ndarray, np.ndarray]:
        n_worlds = a.shape[0]
        if self.level == "muscle":
            return a[:, :self.nu].copy(), a[:, self.n_main:]
        if self.level == "gait":
            bound = self.gait.n_worlds
            if state is None or len(state.time) != n_worlds or bound != n_worlds:
                raise ValueError(f"the gait level: actions and state of the {bound} world(s) "
                                 f"the map is bound to (bind_worlds), got {n_worlds} actions "
                                 f"and {'no' if state is None else len(state.time)} states")
            ctrl, gains = self.gait(state.time, state.body_quat, state.body_pos,
                                    state.heading, correction=a[:, :self.n_arm_params])
            ctrl[:, self.mantle] = a[:, self.n_arm_params:self.n_main]
            if not self.suckers:
                return ctrl, a[:, self.n_main:]
            return ctrl, arm_sucker_values(gains.max(axis=-1), self.full_gain)
        p = a[:, :self.n_arm_params].reshape(n_worlds, self.n_arms, len(CNS_PARAMS))
        elong, short, bend, c, s, centre = (p[..., k] for k in range(len(CNS_PARAMS)))
        # the bend's level scaled by min(1, |(cos, sin)|): continuous through (0, 0)
        level = bend * np.minimum(1.0, np.hypot(c, s))  # (N, arms)
        weights = direction_weights((np.degrees(np.arctan2(s, c)) % 360.0)[..., None])
        mask = self._regions[2][self._centre_segment(centre)] & (level > 0.0)[..., None]
        bent = np.where(mask, level[..., None], 0.0)  # (N, arms, n)
        long = short[..., None, None] + bent[..., None] * weights[..., None, :]
        radial = elong[..., None] + bent * Bend.radial_fraction
        ctrl = np.zeros((n_worlds, self.nu))
        ctrl[:, self._long_idx] = clip(long, 0.0, 1.0, out=long)
        ctrl[:, self._radial_idx] = clip(radial, 0.0, 1.0, out=radial)
        ctrl[:, self.mantle] = a[:, self.n_arm_params:self.n_main]
        return ctrl, a[:, self.n_main:]
