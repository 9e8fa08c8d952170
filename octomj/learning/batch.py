"""Training on batched worlds: a Gymnasium vector environment of octomj worlds (the MuJoCo
Warp batch, :class:`octomj.warp.vector_env.WarpVectorEnv`) as Stable-Baselines3 steps one
(``octomj train TASK --backend warp --envs N``).

Stable-Baselines3's vector environments reset an ended world within the step that ended
it, the last observation in ``info["terminal_observation"]`` and ``info["TimeLimit.truncated"]``
true where a time limit, not a divergence, ended it (it bootstraps there); the Warp batch
resets an ended world at the next step instead (Gymnasium's next-step autoreset).
:class:`BatchVecEnv` resets the ended worlds of a step at once (the batch's masked reset),
so that every transition a learner stores is one the worlds took, as in DummyVecEnv.
"""

from __future__ import annotations

import numpy as np
from stable_baselines3.common.vec_env import VecEnv

from .policy import from_symmetric


class BatchVecEnv(VecEnv):
    """``venv`` (a Gymnasium VectorEnv with next-step autoreset and ``reset_mask``) as a
    Stable-Baselines3 VecEnv; ``action_scale = "symmetric"`` takes actions in [-1, 1]."""

    def __init__(self, venv, action_scale: str = "native"):
        import gymnasium

        self.venv = venv
        space = venv.single_action_space
        self.low = space.low.astype(np.float64)
        self.high = space.high.astype(np.float64)
        self.symmetric = action_scale == "symmetric"
        if self.symmetric:
            space = gymnasium.spaces.Box(-1.0, 1.0, space.shape, np.float32)
        super().__init__(venv.num_envs, venv.single_observation_space, space)
        self._actions = None

    def reset(self):
        seeds = None if all(s is None for s in self._seeds) else list(self._seeds)
        obs, _ = self.venv.reset(seed=seeds)
        self._reset_seeds()
        self._reset_options()
        return obs.copy()

    def step_async(self, actions: np.ndarray) -> None:
        self._actions = np.asarray(actions, np.float64)

    def step_wait(self):
        a = self._actions
        if self.symmetric:
            a = from_symmetric(np.clip(a, -1.0, 1.0), self.low, self.high)
        obs, reward, terminated, truncated, info = self.venv.step(a)
        done = np.asarray(terminated | truncated, bool)
        infos = [self._world_info(info, i) for i in range(self.num_envs)]
        for i in range(self.num_envs):
            infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
        if done.any():
            for i in np.flatnonzero(done):
                infos[i]["terminal_observation"] = obs[i].copy()
            obs, _ = self.venv.reset(options={"reset_mask": done})
        return obs.copy(), np.asarray(reward, np.float32), done, infos

    @staticmethod
    def _world_info(info: dict, i: int) -> dict:
        """World ``i``'s entries of a vector info dict (Gymnasium's ``_key`` masks obeyed)."""
        out = {}
        for k, v in info.items():
            if k.startswith("_"):
                continue
            mask = info.get("_" + k)
            if mask is None or mask[i]:
                out[k] = v[i]
        return out

    def close(self) -> None:
        self.venv.close()

    def get_attr(self, attr_name: str, indices=None) -> list:
        return [getattr(self.venv, attr_name) for _ in self._get_indices(indices)]

    def set_attr(self, attr_name: str, value, indices=None) -> None:
        setattr(self.venv, attr_name, value)  # one object holds every world

    def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list:
        out = getattr(self.venv, method_name)(*method_args, **method_kwargs)
        return [out for _ in self._get_indices(indices)]

    def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
        return [False for _ in self._get_indices(indices)]
