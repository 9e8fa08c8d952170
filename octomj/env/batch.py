"""Many worlds of one environment at once: named state queries over a leading world axis
(:class:`BatchPhysics`), and the task's observations, bounds and reward terms computed for
all worlds in one pass of array operations (:func:`batch_observation`,
:func:`batch_out_of_bounds`, :func:`batch_reward_terms`).

The objectives (:mod:`octomj.tasks`) and :class:`OctoTask`'s arm observations are written
once, for one world's :class:`Physics` or a batch's: every query here returns what the
Physics method of the same name returns, with the world axis in front, and a stacked
objective (:meth:`octomj.tasks.base.Objective.stacked`) carries each world's episode state in
its rows. So a batch's observation of world i is the single environment's for that world's
state (tested).
"""

from __future__ import annotations

import collections
from dataclasses import dataclass

import numpy as np

from ..kinematics import quat_to_mat
from ..sim.observation import mantle_state
from .physics import Physics


@dataclass
class BatchState:
    """Host arrays of N worlds: state (qpos, qvel, act, ctrl), the kinematics the tasks read
    (xpos, site_xpos of that state) and the suckers' state (gain, attached_to as body ids or
    -1), each with the world axis first."""

    qpos: np.ndarray
    qvel: np.ndarray
    ctrl: np.ndarray
    xpos: np.ndarray
    site_xpos: np.ndarray
    act: np.ndarray | None = None
    sucker_gain: np.ndarray | None = None
    sucker_target: np.ndarray | None = None
    time: np.ndarray | None = None  # (N,) simulated seconds since each world's reset


def free_pose(observer, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Each world's body position (N, 3) and quaternion (N, 4): views of its free joint's
    entries in ``qpos`` (N, nq)."""
    qa, _ = observer.body_free
    return qpos[:, qa:qa + 3], qpos[:, qa + 3:qa + 7]


class BatchPhysics:
    """The :class:`Physics` queries the tasks use, for N worlds: ``physics`` (one world of
    the same model) gives the indices, configuration and suckers' layout; ``state`` the
    values."""

    def __init__(self, physics: Physics, state: BatchState):
        self.one, self.state = physics, state
        self.cfg = physics.cfg
        self.observer = physics.observer
        self.n_worlds = state.qpos.shape[0]

    # -- segment state
    def arm_state(self) -> dict[str, np.ndarray]:
        """:meth:`Physics.arm_state` with a leading world axis."""
        s = self.state
        return self.observer.arm_state(s.qpos, s.qvel, s.xpos)

    def mantle_state(self):
        if self.observer.mantle is None:
            return None
        return mantle_state(self.observer, self.state.qpos, self.state.qvel)

    def tip_positions(self):
        return self.state.xpos[:, self.observer.tip_bodies]

    def activation(self):
        a = self.state.act
        return None if a is None or a.shape[-1] == 0 else a.copy()

    # -- suckers
    def sucker_positions(self):
        site = self.one.suckers.site
        return self.state.site_xpos[:, site.ravel()].reshape((self.n_worlds,) + site.shape + (3,))

    def sucker_attached(self):
        return (self.state.sucker_target >= 0).astype(float)

    def sucker_gain(self):
        return self.state.sucker_gain.copy()

    def holds(self, name: str) -> np.ndarray:
        body = self.one.suckers.targets[name].body
        return (self.state.sucker_target == body).any(axis=(1, 2))

    def time(self) -> np.ndarray:
        """(N,) each world's simulated time (s)."""
        if self.state.time is None:
            raise ValueError("this batch state carries no time")
        return self.state.time.copy()

    # -- body, objects, mouth
    def body_position(self):
        return free_pose(self.observer, self.state.qpos)[0].copy()

    def body_quaternion(self):
        return free_pose(self.observer, self.state.qpos)[1].copy()

    def body_velocity(self):
        _, da = self.observer.body_free
        return self.state.qvel[:, da:da + 6].copy()

    def body_rotation(self):
        return quat_to_mat(self.body_quaternion())

    def object_position(self, name: str):
        return self.state.xpos[:, self.one.model.ptr.body(name).id].copy()

    def object_velocity(self, name: str):
        _, (_, da) = self.observer.objects[name]
        return self.state.qvel[:, da:da + 6].copy()

    def mouth_position(self):
        sid = self.observer.mouth
        if sid < 0:
            raise ValueError("the model has no mouth site")
        return self.state.site_xpos[:, sid].copy()

    def control_effort(self):
        ctrl = self.state.ctrl
        return np.mean(np.square(ctrl), axis=-1) if ctrl.shape[-1] else np.zeros(self.n_worlds)

    def state_is_finite(self) -> np.ndarray:
        s = self.state
        ok = np.isfinite(s.qpos).all(axis=1) & np.isfinite(s.qvel).all(axis=1)
        if s.act is not None and s.act.size:
            ok &= np.isfinite(s.act).all(axis=1)
        return ok


def batch_observation(task, objective, physics: BatchPhysics) -> collections.OrderedDict:
    """``task.get_observation`` for every world: the arm observations of the
    :class:`OctoTask` ``task`` and the stacked ``objective``'s, float64, world axis first."""
    obs = task.arm_observations(physics)
    obs.update(objective.task_observations(physics))
    for k, v in obs.items():
        obs[k] = np.asarray(v, dtype=np.float64)
        if obs[k].shape[:1] != (physics.n_worlds,):
            raise ValueError(f"observation {k!r} of shape {obs[k].shape}: expected the world "
                             f"axis ({physics.n_worlds}) first")
    return obs


def batch_out_of_bounds(task, physics: Physics, obs: dict) -> list[str | None]:
    """Per world, the first observation entry outside its bounds (as
    ``OctoTask.out_of_bounds`` words it), or None; ``physics`` is one world's, for the
    bounds."""
    bounds = task.observation_bounds(physics)
    n = next(iter(obs.values())).shape[0]
    bad = np.zeros(n, bool)
    for key, value in obs.items():
        lo, hi = bounds[key]
        bad |= ~((value >= lo) & (value <= hi)).reshape(n, -1).all(axis=1)
    out: list[str | None] = [None] * n
    for i in np.flatnonzero(bad):
        out[int(i)] = task.out_of_bounds(physics, {k: v[i] for k, v in obs.items()})
    return out


def batch_reward_terms(objective, physics: BatchPhysics, names) -> np.ndarray:
    """(N, len(names)) the stacked ``objective``'s reward terms of every world."""
    terms = objective.reward_terms(physics)
    n = physics.n_worlds
    return np.stack([np.broadcast_to(np.asarray(terms[k], dtype=np.float64), (n,))
                     for k in names], axis=1)
