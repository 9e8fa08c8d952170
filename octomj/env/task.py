"""The dm_control task of every octomj environment: it owns the episode's random state and
the action map, and asks the task's :class:`octomj.tasks.base.Objective` for initial
conditions, task observations and reward terms.

Observations are float64 arrays in bounded specs (``dm_env.specs.BoundedArray``, named by
their key): natural bounds where they exist (activations, sucker states, quaternions,
directions), the joint ranges widened by one range's span for strut and radius coordinates
and by a whole turn for bends (MuJoCo's limits are soft), and the bounds of :mod:`octomj.tasks.base`
(``MAX_SPEED_M_S``, ``MAX_RATE_RAD_S``, ``WORLD_M``) for velocities and positions; a state
outside them ends the episode as a divergence (:class:`octomj.env.Environment`)."""

from __future__ import annotations

import collections

import mujoco
import numpy as np
from dm_control.suite import base
from dm_env import specs

from .. import naming as nm
from ..kinematics import reduced_radius_scale
from ..tasks.base import MAX_RATE_RAD_S, MAX_SPEED_M_S, Objective, box, position_bounds
from .actions import ACTION_LEVELS, ActionMap
from .physics import Physics


def flatten_observation(obs, keys=None) -> np.ndarray:
    """The flat float32 vector of an observation (the Gymnasium layout): the entries of
    ``keys`` (default: all, in order), each flattened in C order."""
    keys = list(obs) if keys is None else keys
    return np.concatenate([np.asarray(obs[k]).ravel() for k in keys]).astype(np.float32)


def observation_slices(spec) -> dict[str, slice]:
    """{key: slice of the flat observation} of a spec {key: ArraySpec}, in its order."""
    out, start = {}, 0
    for key, s in spec.items():
        size = int(np.prod(s.shape, dtype=int))
        out[key] = slice(start, start + size)
        start += size
    return out


def flat_bounds(spec) -> tuple[np.ndarray, np.ndarray]:
    """float32 (low, high) of the flat observation of a spec {key: BoundedArray}."""
    lo = np.concatenate([s.minimum.ravel() for s in spec.values()])
    hi = np.concatenate([s.maximum.ravel() for s in spec.values()])
    return lo.astype(np.float32), hi.astype(np.float32)


class OctoTask(base.Task):
    """A dm_control ``base.Task`` around an objective: action mapping, initial randomisation
    (bend joints jittered by ``joint_noise_rad``, then the objective's own), observations
    (arm state, then the objective's) in bounded specs; the reward is the sum of the
    objective's reward terms, computed once per step."""

    def __init__(self, objective: Objective, action_level: str = "muscle", random=None,
                 joint_noise_rad: float = 0.03, bend_width: float = 0.3,
                 sucker_threshold: float = 0.5, gait=None, correction_bound=None):
        super().__init__(random=random)
        if action_level not in ACTION_LEVELS:
            raise ValueError(f"action_level = {action_level!r}: expected one of "
                             + ", ".join(ACTION_LEVELS))
        self.objective = objective
        self.uses_suckers = objective.uses_suckers
        self.action_level = action_level
        self.joint_noise_rad = float(joint_noise_rad)
        self._bend_width, self._sucker_threshold = bend_width, sucker_threshold
        self._gait = gait  # the gait level's SwimGait or CrawlGait (octomj.env.actions)
        self._correction_bound = correction_bound  # the gait level's box (None: +-1)
        self.actions: ActionMap | None = None
        self.world_index = 0  # this task's world in an action map shared by a batch
        self._terms: dict | None = None  # this state's reward terms
        self._bounds: tuple | None = None  # (model, {key: (low, high)})
        self._flat_bounds: tuple | None = None  # (bounds, keys, flat low, flat high)
        self.last_observation: collections.OrderedDict | None = None

    def _actions(self, physics: Physics) -> ActionMap:
        if self.actions is None:
            self.actions = ActionMap(physics, self.action_level, self.uses_suckers,
                                     self._bend_width, self._sucker_threshold, self._gait,
                                     self._correction_bound)
        return self.actions

    def action_spec(self, physics):
        return self._actions(physics).spec()

    def initialize_episode(self, physics: Physics) -> None:
        model = physics.model.ptr
        key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
        physics.reset(key if key >= 0 else None)
        physics.reset_suckers()
        obs = physics.observer
        bends = np.concatenate([obs.q["alpha"].ravel(), obs.q["beta"].ravel()])
        physics.data.qpos[bends] += self.random.uniform(
            -self.joint_noise_rad, self.joint_noise_rad, size=bends.size)
        self.objective.randomize(physics, self.random)
        self._actions(physics).begin_episode(self.world_index)
        self._terms = None
        super().initialize_episode(physics)

    def before_step(self, action, physics):
        self._terms = None
        self._actions(physics).apply(action, physics,
                                     getattr(self.objective, "direction", None))

    def after_step(self, physics):
        self._terms = None  # a new state: the reward terms are computed once for it
        super().after_step(physics)

    def reward_terms(self, physics: Physics) -> dict:
        """The objective's reward terms of the current state, computed once per step (the
        reward and the observation both report them)."""
        if self._terms is None:
            self._terms = self.objective.reward_terms(physics)
        return self._terms

    def arm_observations(self, physics: Physics) -> collections.OrderedDict:
        obs = collections.OrderedDict(physics.arm_state())
        act = physics.activation()
        if act is not None:
            obs["activation"] = act
        mantle = physics.mantle_state()
        if mantle is not None:
            obs["mantle"] = mantle
        if self.uses_suckers:
            # the state of every sucker, and per arm the K_c its suckers are armed with: what
            # the arm's one sucker action sets
            obs["sucker_attached"] = physics.sucker_attached()
            obs["sucker_gain"] = physics.sucker_gain().max(axis=-1)
        return obs

    def get_observation(self, physics):
        obs = self.arm_observations(physics)
        obs.update(self.objective.task_observations(physics))
        for k, v in obs.items():
            obs[k] = np.asarray(v, dtype=np.float64)
        self.last_observation = obs
        return obs

    # -- bounds

    def _arm_bounds(self, physics: Physics) -> dict:
        model = physics.model.ptr
        o = physics.observer
        joint_of = {int(model.jnt_qposadr[j]): j for j in range(model.njnt)}

        def widened(q: np.ndarray, margin=None):
            """The joints' ranges widened by ``margin`` (default: one range's span), a slide
            kept above half its lower limit."""
            j = np.vectorize(joint_of.__getitem__)(q)
            lo, hi = model.jnt_range[j, 0], model.jnt_range[j, 1]
            pad = hi - lo if margin is None else margin
            return np.maximum(lo - pad, 0.5 * lo) if margin is None else lo - pad, hi + pad

        shape = o.q["h"].shape
        h_lo, h_hi = widened(o.q["h"])
        # a bend past its soft limit by a whole turn has flipped over (random bang-bang
        # actions drive a light tip segment up to ~2.5 rad past the 1.2 rad limit, measured)
        turn = 2.0 * np.pi
        out = {"h": (h_lo, h_hi), "alpha": widened(o.q["alpha"], turn),
               "beta": widened(o.q["beta"], turn)}
        if o.reduced:  # R = R0 sqrt(h0 / h): the strut's bounds give the radius's
            out["radius"] = (o.nominal_radii * reduced_radius_scale(h_hi, o.nominal_struts),
                             o.nominal_radii * reduced_radius_scale(h_lo, o.nominal_struts))
        else:
            out["radius"] = widened(o.q["radius"])
        out["h_dot"] = box(shape, -MAX_SPEED_M_S, MAX_SPEED_M_S)
        out["alpha_dot"] = box(shape, -MAX_RATE_RAD_S, MAX_RATE_RAD_S)
        out["beta_dot"] = box(shape, -MAX_RATE_RAD_S, MAX_RATE_RAD_S)
        out["radius_dot"] = box(shape, -MAX_SPEED_M_S, MAX_SPEED_M_S)
        out["tip_pos"] = position_bounds((o.n_arms, 3))
        if model.na:
            out["activation"] = box((model.na,), 0.0, 1.0)
        if o.mantle is not None:
            q, _ = o.mantle
            j = np.vectorize(joint_of.__getitem__)(q)
            pad = model.jnt_range[j, 1] - model.jnt_range[j, 0]
            out["mantle"] = (np.append(model.jnt_range[j, 0] - pad, -MAX_SPEED_M_S),
                             np.append(model.jnt_range[j, 1] + pad, MAX_SPEED_M_S))
        if self.uses_suckers:
            out["sucker_attached"] = box(shape, 0.0, 1.0)
            out["sucker_gain"] = box((o.n_arms,), 0.0, physics.suckers.cfg.gain)
        return out

    def observation_bounds(self, physics: Physics) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """{key: (low, high)} of every observation entry, in observation order."""
        model = physics.model.ptr
        if self._bounds is None or self._bounds[0] is not model:
            bounds = self._arm_bounds(physics)
            bounds.update(self.objective.observation_bounds(physics))
            self._bounds = (model, bounds)
        return self._bounds[1]

    def observation_spec(self, physics: Physics) -> collections.OrderedDict:
        bounds = self.observation_bounds(physics)
        out = collections.OrderedDict()
        for key in self.get_observation(physics):
            lo, hi = bounds[key]
            out[key] = specs.BoundedArray(lo.shape, np.float64, lo, hi, name=key)
        return out

    def out_of_bounds(self, physics: Physics, obs) -> str | None:
        """The first observation entry outside its bounds, as text; None if all are in (one
        comparison of the whole observation; the entry is looked for only when one is out)."""
        bounds = self.observation_bounds(physics)
        flat = self._flat_bounds
        if flat is None or flat[0] is not bounds or flat[1] != tuple(obs):
            lo = np.concatenate([np.broadcast_to(bounds[k][0], np.shape(v)).ravel()
                                 for k, v in obs.items()])
            hi = np.concatenate([np.broadcast_to(bounds[k][1], np.shape(v)).ravel()
                                 for k, v in obs.items()])
            flat = self._flat_bounds = (bounds, tuple(obs), lo, hi)
        values = np.concatenate([np.ravel(v) for v in obs.values()])
        if ((values >= flat[2]) & (values <= flat[3])).all():  # NaN fails both
            return None
        for key, value in obs.items():
            lo, hi = bounds[key]
            bad = ~((value >= lo) & (value <= hi))
            if bad.any():
                k = tuple(int(i) for i in np.unravel_index(int(np.flatnonzero(bad)[0]),
                                                           value.shape))
                return (f"observation {key}{list(k)} = {value[k]:.4g} outside "
                        f"[{lo[k]:.4g}, {hi[k]:.4g}]")
        return None

    def get_reward(self, physics):
        return float(sum(self.reward_terms(physics).values()))
