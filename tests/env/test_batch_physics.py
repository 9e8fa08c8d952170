"""Many worlds at once (octomj.env.batch, ActionMap.controls): the batch's observation, bounds
verdict and reward terms of world i equal the single environment's for that world's state,
and the batched controls equal what the action map writes for each world."""

import copy

import numpy as np
import pytest

from octomj import env as octo_env
from octomj.env.batch import (BatchPhysics, BatchState, batch_observation, batch_out_of_bounds,
                              batch_reward_terms)
from octomj.kinematics import quat_to_mat

N_SEG = 4
WORLDS = 3


def _worlds(task, level="muscle"):
    """WORLDS states of ``task`` (seeds 0, 1, 2 and a few random actions each), with each
    world's single-environment observation, reward terms and bounds verdict, and the batch
    made of them."""
    env = octo_env.load(task, seed=0, action_level=level, n_segments=N_SEG)
    physics, task_ = env.physics, env.task
    spec = env.action_spec()
    rng = np.random.default_rng(1)
    rows, singles, objectives = [], [], []
    for w in range(WORLDS):
        env.task._random = np.random.RandomState(w)
        env.reset()
        for _ in range(3 + w):
            env.step(rng.uniform(spec.minimum, spec.maximum))
        d = physics.data
        rows.append({"qpos": d.qpos.copy(), "qvel": d.qvel.copy(), "ctrl": d.ctrl.copy(),
                     "act": d.act.copy(), "xpos": d.xpos.copy(),
                     "site_xpos": d.site_xpos.copy(),
                     "gain": physics.suckers.gain.copy(),
                     "target": physics.suckers.attached_to.copy()})
        obs = task_.get_observation(physics)
        singles.append((obs, dict(task_.objective.reward_terms(physics)),
                        task_.out_of_bounds(physics, obs)))
        objectives.append(copy.deepcopy(task_.objective))
    state = BatchState(**{k: np.stack([r[k] for r in rows])
                          for k in ("qpos", "qvel", "ctrl", "act", "xpos", "site_xpos")})
    state.sucker_gain = np.stack([r["gain"] for r in rows])
    state.sucker_target = np.stack([r["target"] for r in rows])
    stacked = type(objectives[0]).stacked(objectives)
    return env, BatchPhysics(physics, state), stacked, singles


@pytest.mark.parametrize("task", octo_env.TASKS)
def test_batch_observation_and_rewards_equal_each_worlds(task):
    env, batch, objective, singles = _worlds(task)
    obs = batch_observation(env.task, objective, batch)
    names = list(singles[0][1])
    terms = batch_reward_terms(objective, batch, names)
    verdicts = batch_out_of_bounds(env.task, env.physics, obs)
    assert list(obs) == list(singles[0][0])
    for i, (o, t, verdict) in enumerate(singles):
        for k in o:
            # the same expressions on a world axis; the body's rotation from the quaternion
            # instead of the kinematics' xmat (1e-15)
            np.testing.assert_allclose(obs[k][i], o[k], rtol=1e-12, atol=1e-14, err_msg=k)
        np.testing.assert_allclose(terms[i], [t[k] for k in names], rtol=1e-12, atol=1e-15)
        assert verdicts[i] == verdict


def test_a_world_out_of_bounds_is_named_alone():
    env, batch, objective, singles = _worlds("swim")
    obs = batch_observation(env.task, objective, batch)
    obs["alpha_dot"][1, 0, 2] = 1e9
    verdicts = batch_out_of_bounds(env.task, env.physics, obs)
    assert verdicts[0] is None and verdicts[2] is None
    assert verdicts[1].startswith("observation alpha_dot[0, 2] = 1e+09 outside")


def test_quaternion_rotation_matches_mujoco():
    import mujoco
    rng = np.random.default_rng(0)
    q = rng.normal(size=(5, 4))
    want = np.zeros((5, 9))
    for i in range(5):
        mujoco.mju_quat2Mat(want[i], q[i] / np.linalg.norm(q[i]))
    np.testing.assert_allclose(quat_to_mat(q).reshape(5, 9), want, atol=1e-15)


# the gait level's law keeps one world's depth hold: a batch of one (tests/env/test_gait_level.py)
@pytest.mark.parametrize("level", ("muscle", "cns"))
@pytest.mark.parametrize("task, mantle", [("reach", False), ("crawl", False),
                                          ("swim", True)])
def test_batched_controls_equal_the_action_maps(task, mantle, level):
    """Random actions, clipped ones and bends at both ends of the arm: the batch's controls
    are what ``apply`` writes, world by world, bit for bit (no product mixes worlds); with
    the mantle, its three actions too."""
    env = octo_env.load(task, seed=0, action_level=level, n_segments=N_SEG,
                        overrides={"mantle.enabled": True} if mantle else ())
    env.reset()
    actions = env.task.actions
    if mantle:
        assert actions.labels[actions.n_main - 3:actions.n_main] == (
            "mantle_circular", "funnel_x", "funnel_y")
        assert list(actions.minimum[actions.n_main - 3:actions.n_main]) == [0, -1, -1]
    rng = np.random.default_rng(2)
    lo, hi = actions.minimum, actions.maximum
    a = rng.uniform(lo - 0.3, hi + 0.3, size=(16, actions.size))
    if level == "cns":
        p = a[:, :actions.n_arm_params].reshape(16, actions.n_arms, -1)
        p[0, :, 2] = 0.0  # no bend
        p[1, :, 5] = 0.0  # bend at the base
        p[2, :, 5] = 1.0  # at the tip
        p[3, :, 3:5] = 0.0  # no direction
    ctrl, suck = actions.controls(a)
    for i in range(len(a)):
        actions.apply(a[i], env.physics)
        # one world is a batch of one: the same numbers, bit for bit
        np.testing.assert_array_equal(ctrl[i], env.physics.data.ctrl)
    np.testing.assert_array_equal(suck, np.clip(a, lo, hi)[:, actions.n_main:])
    with pytest.raises(ValueError, match="non-finite"):
        actions.controls(np.full((2, actions.size), np.nan))
    with pytest.raises(ValueError, match=r"expected \(N, "):
        actions.controls(np.zeros((2, actions.size + 1)))
