"""A dm_env-style environment of N worlds (:func:`octomj.batched.load_batch` makes one of
either backend).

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

:class:`BatchTimeSteps` holds these rules and the specs; a backend gives it each step's
worlds. :class:`BatchEnvironment` (here) steps N MuJoCo C environments (no extra needed; the
reference the Warp backend is tested against) on ``threads`` threads: MuJoCo's step releases Python's lock, so the worlds' physics runs in
parallel while their Python parts (actions, suckers, observations) take turns. Each world
owns its model and data, so the result is the same bit for bit on any number of threads.
:class:`octomj.warp.batch_env.WarpBatchEnvironment` steps the worlds together on MuJoCo Warp
(the ``warp`` extra). World i of either backend starts the episode of ``load(task, seed=seed +
i)``; with ``seed=None`` the batch draws its base seed from the system's entropy
(``batch.seed``).
"""

from __future__ import annotations

import abc
import collections
import os
import time
from concurrent.futures import ThreadPoolExecutor

import dm_env
import numpy as np
from dm_env import specs

from ..errors import ConfigError
from ..validation import check_integer, check_seed
from .environment import env_task, load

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


def batch_arguments(task: str, num_envs, seed) -> tuple[str, int, int]:
    """A batch's checked task name (in its own case), world count and base seed (world i
    gets seed + i; None: a fresh one from the operating system's entropy, as ``load`` draws
    a fresh random state, kept so that the batch can be made again)."""
    num_envs = check_integer("num_envs", num_envs, ge=1)
    task = env_task(task).name
    seed = check_seed("seed", seed, none=True, upper=2**31)
    seed = int(np.random.SeedSequence().entropy % 2**31) if seed is None else seed
    return task, num_envs, seed


class BatchTimeSteps(abc.ABC):
    """dm_env's episode rules and specs over a world axis (module docstring); a backend
    implements :meth:`_reset_worlds` and :meth:`_step_worlds`."""

    def __init__(self, num_envs: int, one_obs_spec, one_action_spec):
        self.num_envs = num_envs
        self._obs_spec = collections.OrderedDict(
            (k, _batched(s, num_envs)) for k, s in one_obs_spec.items())
        self._action_spec = _batched(one_action_spec, num_envs)
        self._last = np.ones(num_envs, bool)  # every world starts a new episode

    def observation_spec(self) -> collections.OrderedDict:
        return self._obs_spec

    def action_spec(self) -> specs.BoundedArray:
        return self._action_spec

    def reward_spec(self) -> specs.Array:
        return specs.Array((self.num_envs,), np.float64, name="reward")

    def discount_spec(self) -> specs.BoundedArray:
        return specs.BoundedArray((self.num_envs,), np.float64, 0.0, 1.0, name="discount")

    def reset(self) -> dm_env.TimeStep:
        """Every world starts a new episode (seeds ``seed + i`` on the first reset, then each
        world's random state goes on)."""
        n = self.num_envs
        obs = self._reset_worlds()
        self._last[:] = False
        return dm_env.TimeStep(np.full(n, int(dm_env.StepType.FIRST)), np.zeros(n),
                               np.ones(n), obs)

    def step(self, actions) -> dm_env.TimeStep:
        a = np.asarray(actions, dtype=np.float64)
        if a.shape != self._action_spec.shape:
            raise ValueError(f"actions of shape {a.shape}: expected {self._action_spec.shape} "
                             "(num_envs, action size)")
        first = self._last.copy()
        obs, reward, discount, last = self._step_worlds(a)
        step_type = np.where(first, int(dm_env.StepType.FIRST),
                             np.where(last, int(dm_env.StepType.LAST), int(dm_env.StepType.MID)))
        reward[first], discount[first] = 0.0, 1.0
        self._last = last & ~first
        return dm_env.TimeStep(step_type, reward, discount, obs)

    @abc.abstractmethod
    def _reset_worlds(self) -> collections.OrderedDict:
        """Every world reset; their observations."""

    @abc.abstractmethod
    def _step_worlds(self, actions: np.ndarray) -> tuple:
        """One step of every world: (observations, reward (N,), discount (N,), last (N,))."""

    def close(self) -> None:
        pass


class BatchEnvironment(BatchTimeSteps):
    """N MuJoCo C worlds of one task on ``threads`` threads (module docstring)."""

    backend = "mujoco"

    def __init__(self, task: str = "swim", num_envs: int = 4, seed: int | None = None,
                 threads: int | None = None, **kwargs):
        task, num_envs, self.seed = batch_arguments(task, num_envs, seed)
        if threads is not None:
            threads = check_integer("threads", threads, ge=1)
        if "device" in kwargs:
            raise ConfigError("device", kwargs["device"], "a Warp device: expected with "
                              "backend = 'warp' only", argument=True)
        self.task = task
        self.threads = min(num_envs, available_cores() if threads is None else threads)
        self._pool = ThreadPoolExecutor(self.threads) if self.threads > 1 else None
        self._envs = [load(task, seed=self.seed + i, **kwargs) for i in range(num_envs)]
        super().__init__(num_envs, self._envs[0].observation_spec(),
                         self._envs[0].action_spec())

    def _reset_worlds(self):
        steps = self._each(lambda e: e.reset())
        return self._stack([s.observation for s in steps])

    def _step_worlds(self, a):
        steps = self._each(lambda e, i: e.step(a[i]), with_index=True)
        obs = self._stack([s.observation for s in steps])
        reward = np.array([0.0 if s.reward is None else s.reward for s in steps])
        discount = np.array([1.0 if s.discount is None else s.discount for s in steps])
        return obs, reward, discount, np.array([s.last() for s in steps])

    def _each(self, fn, with_index: bool = False) -> list:
        """fn(env) (or fn(env, i)) of every world, in world order, on the threads."""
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
        for e in self._envs:
            e.close()
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None


def batch_steps_per_second(task: str, num_envs: int | None = None, threads: int | None = None,
                           n_steps: int = 100, seed: int = 0, **kwargs) -> float:
    """World steps per wall-clock second of a MuJoCo C batch (default: one world and one
    thread per core) under a uniform random policy; build and the first reset not timed."""
    n_steps = check_integer("n_steps", n_steps, ge=1)
    n = available_cores() if num_envs is None else num_envs
    batch = BatchEnvironment(task, n, seed, threads, **kwargs)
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
