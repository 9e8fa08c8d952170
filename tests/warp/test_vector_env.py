"""The batched environments: Gymnasium's vector-env contract, resets of single worlds, and the
task definitions read as the Gymnasium environment reads them (same observation vector,
bounds and rewards for the same world state)."""

from __future__ import annotations

import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.vector import AutoresetMode, VectorEnv  # noqa: E402

from octomj.env import task_config  # noqa: E402
from octomj.env.gym import OctoGymEnv  # noqa: E402
from octomj.tasks import ENV_TASKS  # noqa: E402
from octomj.warp.vector_env import WarpVectorEnv  # noqa: E402
from octomj.warp.world import WARP_TASKS, warp_task_config  # noqa: E402

N = 4  # segments per arm


@pytest.fixture(scope="module", params=["swim", "reach", "crawl", "fetch"])
def pair(request):
    """(Warp vector env of 2 worlds, the Gymnasium env of the same task and arguments)."""
    task = request.param
    env = WarpVectorEnv(task, num_envs=2, n_segments=N, device="cpu", seed=0)
    gym_env = OctoGymEnv(task, n_segments=N)
    yield env, gym_env
    env.close()
    gym_env.close()


def _gym_view(gym_env, env, i):
    """The Gymnasium env's observation and reward of Warp world ``i``'s state (copied into
    its physics; its objective holds the same episode draws; for the crawl and fetch, the
    world's sucker gains, attachments and equality rows copied into its Suckers: the
    decisions themselves are compared with MuJoCo C's in test_batch_suckers.py and
    test_fetch.py)."""
    physics, task = gym_env.physics, gym_env.dm_env.task
    d = physics.data
    for f in ("qpos", "qvel", "act", "ctrl", "mocap_pos", "mocap_quat"):
        if getattr(d, f).size:
            getattr(d, f)[:] = env.sim.get(f)[i]
    if env.suckers is not None:
        s, w = physics.suckers, env.suckers.suckers[i]
        b, m = env.suckers, physics.model.ptr
        physics.data.eq_active[b.eq] = b.active[i]
        m.eq_data[b.eq], m.eq_solref[b.eq], m.eq_obj2id[b.eq] = b.data[i], b.solref[i], b.obj2[i]
        s.set_state(w.gain, w.attached_to)
    physics.forward()
    task.after_step(physics)
    return gym_env._flat(task.get_observation(physics)), task.get_reward(physics)


def test_same_spaces_as_the_gymnasium_env(pair):
    env, gym_env = pair
    assert env.obs_keys == gym_env.obs_keys
    assert env.observation_slices == gym_env.observation_slices
    for a, b in ((env.single_observation_space, gym_env.observation_space),
                 (env.single_action_space, gym_env.action_space)):
        assert a.shape == b.shape and a.dtype == b.dtype == np.float32
        assert np.array_equal(a.low, b.low) and np.array_equal(a.high, b.high)
    assert env.action_names == gym_env.action_names
    assert env.time_limit == gym_env.dm_env._step_limit * gym_env.dm_env.control_timestep()


def test_same_observation_and_reward_as_the_gymnasium_env(pair):
    env, gym_env = pair
    obs, _ = env.reset(seed=5)
    for i in range(env.num_envs):
        # world i starts the Gymnasium env's episode of seed 5 + i (float32 state: rounding)
        g_obs, g_info = gym_env.reset(seed=5 + i)
        np.testing.assert_allclose(obs[i], g_obs, rtol=1e-6, atol=1e-6)
    rng = np.random.default_rng(0)
    for _ in range(3):
        obs, rew, term, trunc, info = env.step(
            rng.uniform(0, 1, (env.num_envs,) + env.single_action_space.shape))
    assert not (term | trunc).any()
    for i in range(env.num_envs):
        gym_env.reset(seed=5 + i)  # the objective's draws of world i
        g_obs, g_rew = _gym_view(gym_env, env, i)
        assert np.abs(obs[i] - g_obs).max() <= 2 * np.finfo(np.float32).eps * np.abs(g_obs).max()
        assert rew[i] == pytest.approx(g_rew, rel=1e-5, abs=1e-7)
        terms = sum(info[k][i] for k in info if k.startswith("reward_"))
        assert terms == pytest.approx(rew[i], abs=1e-12)


@pytest.mark.parametrize("task", ["swim", "reach", "crawl", "fetch"])
def test_vector_env_contract(task):
    env = WarpVectorEnv(task, num_envs=3, n_segments=N, device="cpu", time_limit=0.04)
    assert isinstance(env, VectorEnv)
    assert env.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert env.action_space.shape == (3,) + env.single_action_space.shape
    obs, info = env.reset(seed=3)
    assert obs in env.observation_space and isinstance(info, dict)
    obs2, _ = env.reset(seed=3)
    assert np.array_equal(obs, obs2)  # reset(seed) is deterministic
    assert not np.array_equal(obs[0], obs[1])  # every world its own draws
    env.action_space.seed(0)
    actions = [env.action_space.sample() for _ in range(3)]
    trace = []
    for k, a in enumerate(actions):
        obs, rew, term, trunc, info = env.step(a)
        trace.append((obs, rew))
        assert obs in env.observation_space
        assert rew.shape == term.shape == trunc.shape == (3,)
        assert rew.dtype == np.float64 and term.dtype == bool and trunc.dtype == bool
        if k == 1:
            assert trunc.all()  # time limit 0.04 s = 2 control steps of 0.02 s
    assert not (term | trunc).any() and (rew == 0).all()  # NEXT_STEP: restarted
    assert (info["time"] == 0).all() and (env.sim.time() == 0).all()
    env.reset(seed=3)  # the same seed and actions: the same episodes
    for a, (o, r) in zip(actions, trace):
        obs, rew, *_ = env.step(a)
        assert np.array_equal(obs, o) and np.array_equal(rew, r)
    env.close()


def test_reset_mask_resets_chosen_worlds_only():
    env = WarpVectorEnv("reach", num_envs=3, n_segments=N, device="cpu", seed=1)
    env.reset()
    env.step(np.full((3,) + env.single_action_space.shape, 0.5))
    q = env.sim.get("qpos").copy()
    obs, _ = env.reset(options={"reset_mask": [False, True, False]})
    after = env.sim.get("qpos")
    assert np.array_equal(after[[0, 2]], q[[0, 2]]) and not np.array_equal(after[1], q[1])
    assert env.sim.time()[1] == 0 and env.sim.time()[0] > 0
    env.close()


def test_every_environment_task_runs_on_warp():
    assert set(WARP_TASKS) == set(ENV_TASKS) == {"reach", "swim", "crawl", "fetch"}
    with pytest.raises(ValueError, match="has no environment"):
        WarpVectorEnv("elongate", num_envs=1, n_segments=N, device="cpu")


def test_configuration_is_the_tasks_with_a_warp_solver():
    for task in WARP_TASKS:
        want, got = task_config(task, N), warp_task_config(task, N)
        assert got.sim.solver in ("newton", "cg")
        if want.sim.solver != "pgs":
            assert got == want
    assert task_config("swim", N).sim.solver == "pgs"
    assert warp_task_config("swim", N).sim.solver == "newton"
    assert warp_task_config("swim", N, overrides=["sim.solver=cg"]).sim.solver == "cg"


def _gait_expectation(env, law, a):
    """The gait level's controls of every world from the batch's own state, on a separate
    law of N worlds (time, body pose, each episode's direction; mantle entries aside)."""
    qa, _ = env.world.physics.observer.body_free
    qpos = env.sim.get("qpos").astype(np.float64)
    direction = np.asarray(env.objective.direction, dtype=float)
    heading = np.concatenate([direction, np.zeros((env.num_envs, 1))], axis=1)
    return law(env.sim.time().astype(np.float64), qpos[:, qa + 3:qa + 7], qpos[:, qa:qa + 3],
               heading, correction=a[:, :law.n_arms])


@pytest.mark.parametrize("task", ["swim", "crawl"])
def test_the_gait_level_runs_every_worlds_own_law(task):
    """Each world's controls are the gait's law at its own time, pose, direction and depth
    hold start: resetting one world restarts its depth hold and keeps the other's (the
    swim's depth gain is 10, so a shared start would change the other world's strokes);
    the crawl's gait arms each world's suckers itself (K_c its gait's, per arm)."""
    from octomj.controllers.gaits import GaitArrays
    from octomj.env.environment import task_gait

    env = WarpVectorEnv(task, num_envs=2, action_level="gait", n_segments=N, device="cpu",
                        seed=5, observation_keys=["body_quat", "direction"])
    assert env.single_observation_space.shape == (6,)
    assert env.action_names[0].endswith("stroke" if task == "swim" else "push")
    law = GaitArrays(task_gait(task, "gait"))
    law.reset(env.world.physics.model.ptr, 2)
    actions = env.tasks[0].actions
    arms = np.setdiff1d(np.arange(actions.nu), actions.mantle)
    rng = np.random.default_rng(0)
    env.reset()
    assert not np.allclose(env.objective.direction[0], env.objective.direction[1])
    for k in range(6):
        if k == 3:
            env.reset(options={"reset_mask": [True, False]})
            law.reset_worlds([True, False])
        a = rng.uniform(-1.0, 1.0, (2,) + env.single_action_space.shape)
        want, gains = _gait_expectation(env, law, a)
        env.step(a)
        got = env.sim.get("ctrl").astype(np.float64)
        np.testing.assert_allclose(got[:, arms], want[:, arms], rtol=0, atol=1e-6)
        if task == "crawl":  # each arm's suckers armed with the gait's largest gain
            k_c, _ = env.suckers.state_arrays()
            np.testing.assert_allclose(k_c.max(axis=-1), gains.max(axis=-1), rtol=1e-6)
    assert np.isfinite(env._obs).all()
    env.close()
