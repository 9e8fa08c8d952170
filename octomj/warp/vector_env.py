"""Batched environments on MuJoCo Warp: ``WarpVectorEnv``, a ``gymnasium.vector.VectorEnv``.

``WarpVectorEnv(task="swim", num_envs=4, n_segments=None, device=None, seed=None,
control_dt=0.01, time_limit=None)``: ``num_envs`` worlds of one :class:`BatchSim`, one
environment each. ``octomj.warp.make_vector_env(task, num_envs, backend="warp")`` picks
this (``backend="mujoco"`` gives Gymnasium's SyncVectorEnv over the MuJoCo C environments).

Spaces: action ``Box(0, 1, (nu,))`` per world (the muscle activations, clipped to each
actuator's ctrlrange); observation ``Box(float32)``: ``qpos``, ``qvel`` and, for reach, the
target and the tip-to-target offset. Rewards: ``swim`` the body's speed along +x (m/s,
the displacement over the control period); ``reach`` ``-|tip - target|`` (m) plus 1 within
``target_radius`` (the target drawn per world at its reset, 40-90 % of the arm length
along a direction within 60 deg of the arm's rest axis). ``terminated``: the world
diverged; ``truncated``: the time limit (5 s reach, 10 s swim).

Autoreset (``metadata["autoreset_mode"] = NEXT_STEP``, Gymnasium's default): a world that
ended is reset at the next ``step`` (its action ignored, reward 0), the others step on
untouched. ``reset(seed=s)`` reseeds the target draws: the same seed, the same episodes.
"""

from __future__ import annotations

import math

import gymnasium  # optional dependency: the gym extra
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from .. import naming as nm
from ..config import Config
from .batch import BatchSim
from .compare import reach_config, swim_config

TASKS = {"swim": (swim_config, 10.0), "reach": (reach_config, 5.0)}


class WarpVectorEnv(VectorEnv):
    """N worlds of one task on MuJoCo Warp (module docstring)."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, task: str = "swim", num_envs: int = 4, n_segments: int | None = None,
                 device=None, seed=None, control_dt: float = 0.01,
                 time_limit: float | None = None, target_radius: float = 0.01,
                 config: Config | None = None):
        if task not in TASKS:
            raise ValueError(f"task = {task!r}: expected one of {', '.join(TASKS)} "
                             "(crawl and fetch have no Warp environment yet)")
        make_cfg, limit = TASKS[task]
        cfg = config or make_cfg(n_segments or Config().arm.n_segments)
        self.task, self.num_envs = task, int(num_envs)
        self.sim = BatchSim(cfg, nworld=self.num_envs, device=device)
        m = self.sim.mjm
        self.substeps = max(1, int(round(control_dt / self.sim.dt)))
        self.control_dt = self.substeps * self.sim.dt
        self.max_steps = int(round((time_limit or limit) / self.control_dt))
        self.target_radius = float(target_radius)
        self.arm_length = float(cfg.arm.length_m)
        self.lo = m.actuator_ctrlrange[:, 0].astype(np.float32)
        self.hi = m.actuator_ctrlrange[:, 1].astype(np.float32)
        nobs = m.nq + m.nv + (6 if task == "reach" else 0)
        self.single_action_space = spaces.Box(0.0, 1.0, (m.nu,), np.float32)
        self.single_observation_space = spaces.Box(-np.inf, np.inf, (nobs,), np.float32)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        if task == "swim":
            self._body = m.body(nm.BODY).id
        else:
            self._tip = m.body(f"arm1_seg{cfg.arm.n_segments:02d}").id
            self._base = m.body("arm1_base").id
        self._rng = np.random.default_rng(seed)
        self.targets = np.zeros((self.num_envs, 3))
        self._t = np.zeros(self.num_envs, int)
        self._ended = np.zeros(self.num_envs, bool)
        self._prev_x = np.zeros(self.num_envs)

    # ------------------------------------------------------------------ helpers
    def _draw_targets(self, mask: np.ndarray) -> None:
        d0 = self.sim.d0
        base = d0.xpos[self._base]
        axis = d0.xmat[self._base].reshape(3, 3)[:, 2]
        for w in np.nonzero(mask)[0]:
            while True:
                u = self._rng.normal(size=3)
                u /= np.linalg.norm(u)
                if u @ axis >= math.cos(math.radians(60.0)):
                    break
            self.targets[w] = base + self.arm_length * self._rng.uniform(0.4, 0.9) * u

    def _obs(self) -> np.ndarray:
        parts = [self.sim.get("qpos"), self.sim.get("qvel")]
        if self.task == "reach":
            tip = self.sim.get("xpos")[:, self._tip]
            parts += [self.targets, self.targets - tip]
        return np.nan_to_num(np.concatenate(parts, axis=1), nan=0.0, posinf=0.0,
                             neginf=0.0).astype(np.float32)

    def _reset_worlds(self, mask: np.ndarray) -> None:
        self.sim.reset(mask)
        self._t[mask] = 0
        if self.task == "reach":
            self._draw_targets(mask)
        else:
            self._prev_x[mask] = self.sim.d0.xpos[self._body, 0]

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        self._reset_worlds(np.ones(self.num_envs, bool))
        self._ended[:] = False
        return self._obs(), {}

    def step(self, actions):
        a = np.clip(np.asarray(actions, np.float32).reshape(self.num_envs, -1), self.lo,
                    self.hi)
        restart = self._ended.copy()
        if restart.any():
            self._reset_worlds(restart)
        ctrl = self.sim.get("ctrl")
        ctrl[~restart] = a[~restart]
        ctrl[restart] = 0.0
        self.sim.set_ctrl(ctrl)
        self.sim.step(self.substeps)
        self._t[~restart] += 1
        xpos = self.sim.get("xpos")
        if self.task == "swim":
            x = xpos[:, self._body, 0]
            reward = (x - self._prev_x) / self.control_dt
            self._prev_x = x.copy()
        else:
            dist = np.linalg.norm(xpos[:, self._tip] - self.targets, axis=1)
            reward = -dist + (dist < self.target_radius)
        terminated = self.sim.diverged()
        truncated = (self._t >= self.max_steps) & ~terminated
        reward = np.where(restart | terminated, 0.0, np.nan_to_num(reward)).astype(np.float64)
        terminated &= ~restart
        truncated &= ~restart
        self._ended = terminated | truncated
        info = {"time": self.sim.time().astype(np.float64), "diverged": terminated.copy()}
        return self._obs(), reward, terminated, truncated, info


def make_vector_env(task: str = "swim", num_envs: int = 4, backend: str = "warp", **kwargs):
    """The batched environment of ``task``: ``backend="warp"`` a :class:`WarpVectorEnv`,
    ``"mujoco"`` Gymnasium's ``SyncVectorEnv`` over the MuJoCo C environments."""
    if backend == "warp":
        return WarpVectorEnv(task, num_envs, **kwargs)
    if backend == "mujoco":
        from ..env.gym import OctoGymEnv  # imported only for this backend (dm_control, EGL)
        return gymnasium.vector.SyncVectorEnv(
            [lambda: OctoGymEnv(task, **kwargs) for _ in range(num_envs)])
    raise ValueError(f"backend = {backend!r}: expected 'warp' or 'mujoco'")
