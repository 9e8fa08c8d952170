"""The dm_control task of every octomj environment: it owns the episode's random state and
the action map, and asks the task's :class:`octomj.tasks.base.Objective` for initial
conditions, task observations and reward terms."""

from __future__ import annotations

import collections

import mujoco
import numpy as np
from dm_control.suite import base

from .. import naming as nm
from ..tasks.base import Objective
from .actions import ACTION_LEVELS, ActionMap
from .physics import Physics


class OctoTask(base.Task):
    """A dm_control ``base.Task`` around an objective: action mapping, initial randomisation
    (bend joints jittered by ``joint_noise_rad``, then the objective's own), observations
    (arm state, then the objective's, then the reward terms as ``reward_<term>``)."""

    def __init__(self, objective: Objective, action_level: str = "muscle", random=None,
                 joint_noise_rad: float = 0.03, bend_width: float = 0.3,
                 sucker_threshold: float = 0.5):
        super().__init__(random=random)
        if action_level not in ACTION_LEVELS:
            raise ValueError(f"action_level = {action_level!r}: expected one of "
                             + ", ".join(ACTION_LEVELS))
        self.objective = objective
        self.uses_suckers = objective.uses_suckers
        self.action_level = action_level
        self.joint_noise_rad = float(joint_noise_rad)
        self._bend_width, self._sucker_threshold = bend_width, sucker_threshold
        self.actions: ActionMap | None = None
        self._terms: dict | None = None  # this state's reward terms

    def _actions(self, physics: Physics) -> ActionMap:
        if self.actions is None:
            self.actions = ActionMap(physics, self.action_level, self.uses_suckers,
                                     self._bend_width, self._sucker_threshold)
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
        self._terms = None
        super().initialize_episode(physics)

    def before_step(self, action, physics):
        self._terms = None
        self._actions(physics).apply(action, physics)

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
        obs = collections.OrderedDict()
        for key in ("h", "alpha", "beta", "radius"):
            obs[key] = getattr(physics, key)()
        for key in ("h_dot", "alpha_dot", "beta_dot", "radius_dot"):
            obs[key] = getattr(physics, key)()
        obs["tip_pos"] = physics.tip_positions()
        if physics.model.ptr.na:
            obs["activation"] = physics.data.act.copy()
        if self.uses_suckers:
            obs["sucker_attached"] = physics.sucker_attached()
            obs["sucker_gain"] = physics.sucker_gain()
        return obs

    def get_observation(self, physics):
        obs = self.arm_observations(physics)
        obs.update(self.objective.task_observations(physics))
        for k, v in self.reward_terms(physics).items():
            obs[f"reward_{k}"] = np.array(v, dtype=np.float64)
        for k, v in obs.items():
            obs[k] = np.asarray(v, dtype=np.float64)
        return obs

    def get_reward(self, physics):
        return float(sum(self.reward_terms(physics).values()))
