"""The Gymnasium wrapper: gymnasium's own env checker on every registered env, spaces,
seeding, info and rendering."""

import warnings

import numpy as np
import pytest

gym = pytest.importorskip("gymnasium", reason="gymnasium is not installed (optional: "
                          "pip install 'gymnasium>=1.0,<2')")

from gymnasium.utils.env_checker import check_env  # noqa: E402

import octomj.env  # noqa: E402,F401  (registers the envs)
from octomj.env.gym import ENV_IDS, OctoGymEnv, register_envs  # noqa: E402
from octomj.errors import ConfigError  # noqa: E402
from octomj.render import gl_unavailable_reason  # noqa: E402

SMALL = dict(n_segments=3, time_limit=0.2)


def test_registered():
    assert set(register_envs()) == set(ENV_IDS.values())  # idempotent
    for env_id in ENV_IDS.values():
        assert env_id in gym.registry
        assert gym.registry[env_id].entry_point == "octomj.env.gym:OctoGymEnv"


@pytest.mark.parametrize("level", ["muscle", "cns"])
@pytest.mark.parametrize("env_id", list(ENV_IDS.values()))
def test_check_env_with_warnings_as_errors(env_id, level):
    env = gym.make(env_id, action_level=level, **SMALL)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=True)
    env.close()


@pytest.mark.skipif(gl_unavailable_reason() is not None,
                    reason=f"no headless OpenGL: {gl_unavailable_reason()}")
def test_check_env_with_rendering():
    env = gym.make("octomj/Reach-v0", render_mode="rgb_array", width=64, height=48, **SMALL)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (48, 64, 3) and frame.dtype == np.uint8 and frame.std() > 0
    env.close()
    env.close()


def test_spaces_and_layout():
    env = OctoGymEnv("crawl", action_level="cns", **SMALL)
    assert env.action_space.shape == (6 * 8 + 8,)
    assert env.action_space.dtype == np.float32
    assert env.observation_space.dtype == np.float32
    assert np.isfinite(env.observation_space.low).all()
    assert np.isfinite(env.observation_space.high).all()
    obs, info = env.reset(seed=1)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    assert env.observation_space.contains(obs)
    sl = env.observation_slices
    assert not any(k.startswith("reward_") for k in sl)
    dm_obs = env.dm_env.task.get_observation(env.physics)
    for k, s in sl.items():
        np.testing.assert_array_equal(obs[s], np.ravel(dm_obs[k]).astype(np.float32))
    # bounded where the quantity is: quaternion, sucker states, activations
    for key, (lo, hi) in {"body_quat": (-1, 1), "sucker_attached": (0, 1),
                          "activation": (0, 1)}.items():
        assert env.observation_space.low[sl[key]].min() == lo
        assert env.observation_space.high[sl[key]].max() == hi
    # one sucker action per arm, one armed-gain observation per arm
    assert sl["sucker_gain"].stop - sl["sucker_gain"].start == 8
    # the same labels as the dm_control action spec's name
    assert env.dm_env.action_spec().name.split("\t") == list(env.action_names)
    assert list(sl)[0] == "h" and sl["h"] == slice(0, 24)
    assert len(env.action_names) == env.action_space.shape[0]
    assert env.action_names[-1] == "arm8_sucker"


def test_info_terms_sum_to_reward_and_truncation():
    env = OctoGymEnv("reach", **SMALL)
    env.reset(seed=0)
    rng = np.random.default_rng(0)
    for k in range(10):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        terms = [v for key, v in info.items() if key.startswith("reward_")]
        assert reward == pytest.approx(sum(terms), abs=1e-12)
        assert not terminated and info["diverged"] is False
        assert truncated == (k == 9)
    del rng


def test_reset_seed_reproduces_episode():
    env = OctoGymEnv("fetch", action_level="muscle", **SMALL)
    actions = np.random.default_rng(4).uniform(0, 1, (8,) + env.action_space.shape)

    def run(seed):
        obs = [env.reset(seed=seed)[0]]
        obs += [env.step(a)[0] for a in actions]
        return np.array(obs)

    a, b = run(5), run(5)
    assert np.array_equal(a, b)
    assert not np.array_equal(run(6)[0], a[0])


def test_render_without_mode_returns_none():
    env = OctoGymEnv("reach", **SMALL)
    env.reset(seed=0)
    assert env.render() is None


def test_make_vec_async_worlds_equal_the_sync_ones():
    """Gymnasium's process-parallel vector env of a registered task (a world per process,
    every core busy) steps the same worlds as the serial one."""
    envs = {mode: gym.make_vec("octomj/Crawl-v0", num_envs=2, vectorization_mode=mode,
                               **SMALL) for mode in ("sync", "async")}
    try:
        out = {mode: [e.reset(seed=4)[0]] for mode, e in envs.items()}
        space = envs["sync"].action_space
        actions = np.random.default_rng(0).uniform(space.low, space.high,
                                                   size=(3,) + space.shape).astype(space.dtype)
        for a in actions:
            for mode, e in envs.items():
                out[mode].append(e.step(a)[0])
        for one, two in zip(out["sync"], out["async"]):
            assert np.array_equal(one, two)
    finally:
        for e in envs.values():
            e.close()


def test_a_wrongly_shaped_action_is_refused_not_reshaped():
    env = OctoGymEnv("reach", **SMALL)
    env.reset(seed=0)
    n = env.action_space.shape[0]
    for shape in ((1, n), (n, 1), (n - 1,)):
        with pytest.raises(ValueError, match=r"action of shape .*: expected \(%d,\)" % n):
            env.step(np.zeros(shape, dtype=np.float32))
    env.step(np.full(n, 2.0, dtype=np.float32))  # outside the box: clipped, as documented
    np.testing.assert_array_equal(env.physics.data.ctrl, 1.0)


def test_observation_keys_keep_a_subset_in_the_environments_order():
    full = OctoGymEnv("swim", seed=1, n_segments=3)
    part = OctoGymEnv("swim", seed=1, n_segments=3,
                      observation_keys=["forward_speed", "body_quat", "direction_body"])
    assert part.obs_keys == [k for k in full.obs_keys
                             if k in ("forward_speed", "body_quat", "direction_body")]
    a, _ = full.reset(seed=4)
    b, _ = part.reset(seed=4)
    want = np.concatenate([a[full.observation_slices[k]] for k in part.obs_keys])
    np.testing.assert_array_equal(b, want)
    assert part.observation_space.shape == (8,) and part.observation_space.contains(b)
    with pytest.raises(ConfigError, match="observation_keys = 'tip'.*expected one of"):
        OctoGymEnv("swim", n_segments=3, observation_keys=["tip"])
    with pytest.raises(ConfigError, match="observation_keys.*non-empty list"):
        OctoGymEnv("swim", n_segments=3, observation_keys="body_quat")
