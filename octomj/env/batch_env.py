"""A dm_env-style environment of N worlds: ``load_batch(task, num_envs, backend=...)``.

``reset()`` and ``step(actions)`` return one :class:`dm_env.TimeStep` whose fields carry a
leading world axis: ``step_type`` (N,) int, :class:`dm_env.StepType` values (compare with
``ts.step_type == dm_env.StepType.LAST``), ``reward`` and
``discount`` (N,) float64, ``observation`` {key: (N, ...)} float64 with the keys, shapes and
bounds of the dm_control environment (:func:`octomj.env.load`). ``action_spec()`` and
``observation_spec()`` are that environment's specs with the world axis in front.

Each world follows dm_env's episode rules on its own: a world whose last step was ``LAST``
starts a new episode at the next ``step`` (its action ignored) and reports ``FIRST``. A
batched field cannot hold dm_env's ``None``, so a ``FIRST`` world reports reward 0 and
discount 1. ``LAST`` has discount 0 where the episode ended (a divergence, reward 0) and 1
where the time limit cut it.

Backends: ``"warp"`` steps the worlds together on MuJoCo Warp
(:class:`octomj.warp.WarpVectorEnv`; the ``warp`` extra), ``"mujoco"`` steps N MuJoCo C
environments (no extra needed; the reference the Warp backend is tested against) on
``threads`` threads: MuJoCo's step releases Python's lock, so the worlds' physics runs in
parallel while their Python parts (actions, suckers, observations) take turns. Each world
owns its model and data, so the result is the same bit for bit on any number of threads.
World i of either backend starts the episode of ``load(task, seed=seed + i)``; with
``seed=None`` the batch draws its base seed from the system's entropy (``batch.seed``).
"""

from __future__ import annotations

import collections
import os
import time
from concurrent.futures import ThreadPoolExecutor

import dm_env
import numpy as np
from dm_env import specs

from .environment import env_task

BACKENDS = ("mujoco", "warp")


def available_cores() -> int:
    """The CPU cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on every platform
        return os.cpu_count() or 1


def _batched(spec: specs.Array, n: int) -> specs.Array:
    shape = (n,) + tuple(spec.shape)
    if isinstance(spec, specs.BoundedArray):
        return specs.BoundedArray(shape, spec.dtype, np.broadcast_to(spec.minimum, shape),
                                  np.broadcast_to(spec.maximum, shape), name=spec.name)
    return specs.Array(shape, spec.dtype, name=spec.name)


class BatchEnvironment:
    """N worlds of one task behind one dm_env-style interface (module docstring)."""

    def __init__(self, task: str = "swim", num_envs: int = 4, backend: str = "mujoco",
                 seed: int | None = None, threads: int | None = None, **kwargs):
        if isinstance(num_envs, bool) or not isinstance(num_envs, (int, np.integer)) \
                or num_envs < 1:
            raise ValueError(f"num_envs = {num_envs!r}: expected an integer >= 1")
        if backend not in BACKENDS:
            raise ValueError(f"backend = {backend!r}: expected one of {', '.join(BACKENDS)}")
        task = env_task(task).name  # checked, in its own case
        if threads is not None:
            if isinstance(threads, bool) or not isinstance(threads, (int, np.integer)) \
                    or threads < 1:
                raise ValueError(f"threads = {threads!r}: expected an integer >= 1 or None "
                                 "(one per core, at most one per world)")
            if backend != "mujoco":
                raise ValueError(f"threads = {threads!r}: the MuJoCo C backend's option "
                                 "(backend = 'mujoco'); Warp steps its worlds together")
        self.threads = 1 if backend != "mujoco" else \
            min(int(num_envs), available_cores() if threads is None else int(threads))
        self._pool = ThreadPoolExecutor(self.threads) if self.threads > 1 else None
        if backend == "mujoco" and "device" in kwargs:
            raise ValueError(f"device = {kwargs['device']!r}: a Warp device, expected with "
                             "backend = 'warp' only")
        self.task, self.num_envs, self.backend = task, int(num_envs), backend
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, (int, np.integer))
                                 or not 0 <= seed < 2**31):
            raise ValueError(f"seed = {seed!r}: expected None or an integer in [0, 2**31) "
                             "(world i gets seed + i)")
        # None: a fresh base seed from the operating system's entropy (as ``load`` draws a
        # fresh random state), kept in ``seed`` so that the batch can be made again
        self.seed = int(np.random.SeedSequence().entropy % 2**31) if seed is None else int(seed)
        if backend == "warp":
            from ..warp.vector_env import WarpVectorEnv  # the warp extra
            self._vec = WarpVectorEnv(task, self.num_envs, seed=self.seed, **kwargs)
            one_obs, one_action = self._vec.obs_spec, self._vec.tasks[0].action_spec(
                self._vec.world.physics)
        else:
            from .environment import load
            self._envs = [load(task, seed=self.seed + i, **kwargs)
                          for i in range(self.num_envs)]
            one_obs, one_action = self._envs[0].observation_spec(), self._envs[0].action_spec()
        self._obs_spec = collections.OrderedDict(
            (k, _batched(s, self.num_envs)) for k, s in one_obs.items())
        self._action_spec = _batched(one_action, self.num_envs)
        self._last = np.ones(self.num_envs, bool)  # every world starts a new episode

    def observation_spec(self) -> collections.OrderedDict:
        return self._obs_spec

    def action_spec(self) -> specs.BoundedArray:
        return self._action_spec

    def reward_spec(self) -> specs.Array:
        return specs.Array((self.num_envs,), np.float64, name="reward")

    def discount_spec(self) -> specs.BoundedArray:
        return specs.BoundedArray((self.num_envs,), np.float64, 0.0, 1.0, name="discount")

    # ------------------------------------------------------------------ the loop
    def reset(self) -> dm_env.TimeStep:
        """Every world starts a new episode (seeds ``seed + i`` on the first reset, then each
        world's random state goes on)."""
        n = self.num_envs
        if self.backend == "warp":
            self._vec.reset()
            obs = self._vec.observation_dict()
        else:
            steps = self._each(lambda e: e.reset())
            obs = self._stack([s.observation for s in steps])
        self._last[:] = False
        return dm_env.TimeStep(np.full(n, int(dm_env.StepType.FIRST)), np.zeros(n),
                               np.ones(n), obs)

    def step(self, actions) -> dm_env.TimeStep:
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != self._action_spec.shape:
            raise ValueError(f"actions of shape {a.shape}: expected {self._action_spec.shape} "
                             "(num_envs, action size)")
        first = self._last.copy()
        if self.backend == "warp":
            _, reward, terminated, truncated, _ = self._vec.step(a)
            obs = self._vec.observation_dict()
            reward = np.asarray(reward, dtype=np.float64)
            last = terminated | truncated
            discount = np.where(terminated, 0.0, 1.0)
        else:
            steps = self._each(lambda e, i: e.step(a[i]), with_index=True)
            obs = self._stack([s.observation for s in steps])
            reward = np.array([0.0 if s.reward is None else s.reward for s in steps])
            discount = np.array([1.0 if s.discount is None else s.discount for s in steps])
            last = np.array([s.last() for s in steps])
        step_type = np.where(first, int(dm_env.StepType.FIRST),
                             np.where(last, int(dm_env.StepType.LAST), int(dm_env.StepType.MID)))
        reward[first], discount[first] = 0.0, 1.0
        self._last = last & ~first
        return dm_env.TimeStep(step_type, reward, discount, obs)

    def _each(self, fn, with_index: bool = False) -> list:
        """fn(env) (or fn(env, i)) of every MuJoCo C world, in world order, on the threads."""
        envs = self._envs
        call = (lambda i: fn(envs[i], i)) if with_index else (lambda i: fn(envs[i]))
        if self._pool is None:
            return [call(i) for i in range(len(envs))]
        return list(self._pool.map(call, range(len(envs))))

    def _stack(self, observations) -> collections.OrderedDict:
        return collections.OrderedDict(
            (k, np.stack([np.asarray(o[k], dtype=np.float64) for o in observations]))
            for k in self._obs_spec)

    def close(self) -> None:
        if self.backend == "warp":
            self._vec.close()
        else:
            for e in self._envs:
                e.close()
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


def load_batch(task: str = "swim", num_envs: int = 4, backend: str = "mujoco",
               seed: int | None = None, threads: int | None = None,
               **kwargs) -> BatchEnvironment:
    """A :class:`BatchEnvironment` of ``num_envs`` worlds of ``task``; ``threads`` (MuJoCo C
    backend): how many worlds step at once (default: one per core, at most one per world;
    1 steps them one after another). Other keyword arguments (``n_segments``,
    ``action_level``, ``overrides``, ...) go to each world's environment as for
    :func:`octomj.env.load`."""
    return BatchEnvironment(task, num_envs, backend, seed, threads, **kwargs)


def batch_steps_per_second(task: str, num_envs: int | None = None, threads: int | None = None,
                           n_steps: int = 100, seed: int = 0, **kwargs) -> float:
    """World steps per wall-clock second of a MuJoCo C batch (default: one world and one
    thread per core) under a uniform random policy; build and the first reset not timed."""
    if isinstance(n_steps, bool) or not isinstance(n_steps, (int, np.integer)) or n_steps < 1:
        raise ValueError(f"n_steps = {n_steps!r}: expected a positive integer")
    n = available_cores() if num_envs is None else num_envs
    batch = load_batch(task, n, "mujoco", seed, threads, **kwargs)
    spec = batch.action_spec()
    actions = np.random.default_rng(seed).uniform(spec.minimum, spec.maximum,
                                                   size=(n_steps,) + spec.shape)
    batch.reset()
    t0 = time.perf_counter()
    for a in actions:
        batch.step(a)
    wall = time.perf_counter() - t0
    batch.close()
    return n_steps * batch.num_envs / wall
