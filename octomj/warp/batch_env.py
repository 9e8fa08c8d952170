"""The dm_env-style batch of N worlds on MuJoCo Warp: :class:`WarpBatchEnvironment`.

The episode rules and specs are :class:`octomj.env.batch_env.BatchTimeSteps`'s (the same as
the MuJoCo C batch's); the worlds step together in one :class:`~octomj.warp.WarpVectorEnv`.
"""

from __future__ import annotations

import numpy as np

from ..env.batch_env import BatchTimeSteps, batch_arguments
from ..errors import ConfigError
from .vector_env import WarpVectorEnv


class WarpBatchEnvironment(BatchTimeSteps):
    """N worlds of one task on MuJoCo Warp behind the dm_env-style batch interface."""

    backend = "warp"
    threads = 1  # the worlds step together on the device

    def __init__(self, task: str = "swim", num_envs: int = 4, seed: int | None = None,
                 threads: int | None = None, **kwargs):
        task, num_envs, self.seed = batch_arguments(task, num_envs, seed)
        if threads is not None:
            raise ConfigError("threads", threads, "the MuJoCo C backend's option (backend = "
                              "'mujoco'); Warp steps its worlds together", argument=True)
        self.task = task
        self._vec = WarpVectorEnv(task, num_envs, seed=self.seed, **kwargs)
        super().__init__(num_envs, self._vec.obs_spec,
                         self._vec.tasks[0].action_spec(self._vec.world.physics))

    def _reset_worlds(self):
        self._vec.reset()
        return self._vec.observation_dict()

    def _step_worlds(self, a):
        _, reward, terminated, truncated, _ = self._vec.step(a)
        return (self._vec.observation_dict(), np.asarray(reward, dtype=np.float64),
                np.where(terminated, 0.0, 1.0), terminated | truncated)

    def close(self) -> None:
        self._vec.close()
