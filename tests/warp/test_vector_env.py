"""The batched environments: Gymnasium's vector-env contract, resets of single worlds."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.vector import AutoresetMode, VectorEnv  # noqa: E402

from octomj.warp.vector_env import WarpVectorEnv  # noqa: E402


@pytest.mark.parametrize("task", ["swim", "reach"])
def test_vector_env_contract(task):
    env = WarpVectorEnv(task, num_envs=3, n_segments=4, device="cpu", time_limit=0.02)
    assert isinstance(env, VectorEnv)
    assert env.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert env.action_space.shape == (3,) + env.single_action_space.shape
    obs, info = env.reset(seed=3)
    assert obs in env.observation_space and isinstance(info, dict)
    obs2, _ = env.reset(seed=3)
    assert np.array_equal(obs, obs2)  # reset(seed) is deterministic
    env.action_space.seed(0)
    ended = None
    for k in range(3):
        obs, rew, term, trunc, info = env.step(env.action_space.sample())
        assert obs in env.observation_space
        assert rew.shape == term.shape == trunc.shape == (3,)
        assert rew.dtype == np.float64 and term.dtype == bool and trunc.dtype == bool
        if k == 1:
            ended = trunc.copy()
    assert ended.all()  # time limit 0.02 s = 2 control steps
    assert not (term | trunc).any()  # the next step restarted them (NEXT_STEP)
    assert (env.sim.time() < 0.02).all()
    env.close()
