"""Gymnasium interface to the octomj dm_control tasks.

``OctoGymEnv(task, action_level="muscle", render_mode=None, seed=None, width=480,
height=360, camera=None, **load_kwargs)`` wraps :func:`octomj.env.load`.

Spaces
    Both float32 (the dm_control environment underneath is float64 in both).
    ``action_space``: ``Box(float32)`` with the dm_control action spec's bounds ([0, 1] per
    muscle; the CNS layout of :mod:`octomj.env.actions`). Actions are clipped to the bounds.
    ``observation_space``: one flat ``Box(float32)`` with the bounds of the dm_control
    observation spec (every entry bounded, see :mod:`octomj.env.task`): the entries in their
    order, each flattened (C order); ``observation_keys`` (a list of names) keeps those
    entries only, in the same order (a smaller input for a policy that needs no more). ``env.observation_slices`` maps each name to its slice
    of the flat vector and ``env.action_names`` labels each action entry (the same labels
    as the dm_control action spec's name, which joins them by tabs).

Episodes
    ``reset(seed=s)`` reseeds the task's random state (``numpy.random.RandomState(s)``), so
    the same seed gives the same episode bit for bit. ``truncated`` is True when the time
    limit ends an episode, ``terminated`` when the physics diverged (the dm_env discount 0).
    ``info`` carries the reward terms (``reward_<term>``, summing to the reward), the
    simulated ``time``, ``diverged`` (with ``divergence_message`` when it is True) and
    ``divergence_count``, the episodes this environment has lost to a divergence.

Rendering
    ``render_mode="rgb_array"``: ``render()`` returns an (height, width, 3) uint8 frame from
    :class:`octomj.render.Renderer` (headless through EGL or OSMesa, ``quality="fast"``).
"""

from __future__ import annotations

import collections

import gymnasium
import numpy as np
from gymnasium import spaces

from ..errors import ConfigError
from ..render import Renderer
from ..tasks import TASKS as _ALL_TASKS
from ..validation import check_choice
from .environment import TASKS, load
from .task import flat_bounds, flatten_observation, observation_slices

#: {task: Gymnasium id}, from each task's definition
ENV_IDS = {task: _ALL_TASKS[task].env.gym_id for task in TASKS}
REWARD_PREFIX = "reward_"


class OctoGymEnv(gymnasium.Env):
    """A gymnasium.Env over one octomj dm_control task (see the module docstring)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(self, task: str = "reach", action_level: str = "muscle",
                 render_mode: str | None = None, seed=None, width: int = 480,
                 height: int = 360, camera=None, observation_keys=None, **load_kwargs):
        check_choice("task", task, TASKS, argument=True)
        if render_mode is not None:
            check_choice("render_mode", render_mode, self.metadata["render_modes"],
                         argument=True)
        self.task_name = task
        self.render_mode = render_mode
        self.width, self.height, self.camera = int(width), int(height), camera
        self._env = load(task, seed=seed, action_level=action_level, **load_kwargs)
        self.metadata = dict(self.metadata,
                             render_fps=int(round(1.0 / self._env.control_timestep())))
        a = self._env.action_spec()
        self.action_space = spaces.Box(a.minimum.astype(np.float32),
                                       a.maximum.astype(np.float32), dtype=np.float32)
        self.action_names = self._env.task.actions.names(self._env.physics.model.ptr)

        spec = self._env.observation_spec()
        if observation_keys is not None:  # a subset, in the environment's order
            spec = collections.OrderedDict(
                (k, spec[k]) for k in select_keys(observation_keys, list(spec)))
        self.obs_keys = list(spec)
        self.observation_slices = observation_slices(spec)
        low, high = flat_bounds(spec)
        self.observation_space = spaces.Box(low, high, dtype=np.float32)
        self._renderer = None
        self._time_step = None

    # -- access to the dm_control side

    @property
    def dm_env(self):
        """The wrapped ``dm_control.rl.control.Environment``."""
        return self._env

    @property
    def physics(self):
        return self._env.physics

    # -- gymnasium API

    def _flat(self, obs) -> np.ndarray:
        return flatten_observation(obs, self.obs_keys)

    def _info(self, obs) -> dict:
        info = {REWARD_PREFIX + k: float(v) for k, v in self._env.reward_terms.items()}
        info["time"] = float(self._env.physics.data.time)
        info["diverged"] = bool(self._env.diverged)
        info["divergence_count"] = int(self._env.divergence_count)
        if self._env.diverged:
            info["divergence_message"] = self._env.divergence_message
        return info

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        ts = self._env.reset(seed)
        self._time_step = ts
        return self._flat(ts.observation), self._info(ts.observation)

    def step(self, action):
        if self._time_step is None:
            raise gymnasium.error.ResetNeeded("call reset() before step()")
        ts = self._env.step(action)  # checked (shape, numbers) and clipped by the action map
        self._time_step = ts
        terminated = bool(ts.last() and ts.discount == 0.0)
        truncated = bool(ts.last() and not terminated)
        reward = float(ts.reward) if ts.reward is not None else 0.0
        return self._flat(ts.observation), reward, terminated, truncated, self._info(
            ts.observation)

    def render(self):
        if self.render_mode is None:
            gymnasium.logger.warn("render() called without a render_mode; "
                                  "pass render_mode='rgb_array'")
            return None
        if self._renderer is None:
            self._renderer = Renderer(self._env.physics.model.ptr, self.width, self.height,
                                      camera=self.camera, quality="fast")
        return self._renderer.render(self._env.physics.data.ptr)

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        super().close()


def select_keys(keys, available: list[str]) -> list[str]:
    """The entries of ``available`` named in ``keys`` (a list of names), in their order;
    a ConfigError names an unknown or repeated one and what is allowed."""
    if isinstance(keys, str) or not all(isinstance(k, str) for k in keys) or not keys:
        raise ConfigError("observation_keys", keys, "expected a non-empty list of observation "
                          "names: " + ", ".join(available), argument=True)
    for k in keys:
        if k not in available:
            raise ConfigError("observation_keys", k, "expected one of " + ", ".join(available),
                              argument=True)
    if len(set(keys)) != len(keys):
        raise ConfigError("observation_keys", list(keys), "expected each name once",
                          argument=True)
    return [k for k in available if k in keys]


def register_envs() -> list[str]:
    """Register ``octomj/Reach-v0``, ``Fetch-v0``, ``Swim-v0``, ``Crawl-v0`` (idempotent).

    Keyword arguments given to ``gymnasium.make`` (``action_level``, ``n_segments``,
    ``overrides``, ``time_limit``, ``render_mode``, ...) reach :class:`OctoGymEnv`.
    Episodes end by the dm_control time limit (``truncated``), so no TimeLimit wrapper is
    added."""
    registered = []
    for task, env_id in ENV_IDS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point="octomj.env.gym:OctoGymEnv",
                               kwargs={"task": task}, disable_env_checker=False)
        registered.append(env_id)
    return registered
