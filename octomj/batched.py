"""Batched worlds of either backend, behind one small protocol.

``load_batch(task, num_envs, backend="mujoco" | "warp")`` gives a dm_env-style batch
(:class:`BatchedWorlds`: one ``TimeStep`` with a leading world axis per step); ``backend =
"mujoco"`` steps MuJoCo C worlds on threads (:class:`octomj.env.batch_env.BatchEnvironment`),
``"warp"`` steps them together on MuJoCo Warp
(:class:`octomj.warp.batch_env.WarpBatchEnvironment`, the ``warp`` extra).
``make_vector_env(task, num_envs, backend=...)`` gives the same worlds as a Gymnasium vector
environment. The backends depend on the environments, never the reverse: this module is the
one place that knows both.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import dm_env

from .validation import check_choice, check_integer

BACKENDS = ("mujoco", "warp")


@runtime_checkable
class BatchedWorlds(Protocol):
    """N worlds of one task stepped as one: dm_env's methods with a leading world axis."""

    num_envs: int
    task: str
    seed: int
    backend: str

    def reset(self) -> dm_env.TimeStep: ...

    def step(self, actions) -> dm_env.TimeStep: ...

    def action_spec(self): ...

    def observation_spec(self): ...

    def close(self) -> None: ...


def load_batch(task: str = "swim", num_envs: int = 4, backend: str = "mujoco",
               seed: int | None = None, threads: int | None = None,
               **kwargs) -> BatchedWorlds:
    """``num_envs`` worlds of ``task`` on ``backend``; world i starts the episode of
    ``octomj.env.load(task, seed=seed + i)``. ``threads`` (MuJoCo C): how many worlds step at
    once (default: one per core, at most one per world). Other keyword arguments
    (``n_segments``, ``action_level``, ``overrides``, Warp's ``device``, ...) go to each
    world's environment as for :func:`octomj.env.load`."""
    check_choice("backend", backend, BACKENDS, argument=True)
    if backend == "warp":
        from .warp.batch_env import WarpBatchEnvironment  # the warp extra

        return WarpBatchEnvironment(task, num_envs, seed, threads, **kwargs)
    from .env.batch_env import BatchEnvironment

    return BatchEnvironment(task, num_envs, seed, threads, **kwargs)


def make_vector_env(task: str = "swim", num_envs: int = 4, backend: str = "warp", **kwargs):
    """The worlds of ``task`` as a Gymnasium vector environment: ``backend="warp"`` a
    :class:`octomj.warp.WarpVectorEnv`, ``"mujoco"`` Gymnasium's ``SyncVectorEnv`` over the
    MuJoCo C environments (:class:`octomj.env.gym.OctoGymEnv`)."""
    num_envs = check_integer("num_envs", num_envs, ge=1)
    check_choice("backend", backend, BACKENDS, argument=True)
    if backend == "warp":
        from .warp.vector_env import WarpVectorEnv  # the warp extra

        return WarpVectorEnv(task, num_envs, **kwargs)
    import gymnasium

    from .env.gym import OctoGymEnv

    return gymnasium.vector.SyncVectorEnv(
        [lambda: OctoGymEnv(task, **kwargs) for _ in range(num_envs)])


__all__ = ["BACKENDS", "BatchedWorlds", "load_batch", "make_vector_env"]
