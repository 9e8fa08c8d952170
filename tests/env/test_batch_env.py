"""The dm_env-style batch (octomj.batched.load_batch), MuJoCo C backend: world i is the
environment load(task, seed=seed + i), step for step; episodes restart per world."""

import dm_env
import numpy as np
import pytest

from octomj import env as octo_env
from octomj.batched import BatchedWorlds, load_batch
from octomj.errors import ConfigError

N_SEG = 4


def test_worlds_are_the_single_environments_bit_for_bit():
    batch = load_batch("reach", 3, backend="mujoco", seed=7, n_segments=N_SEG,
                                time_limit=0.05, threads=1)
    assert batch.threads == 1
    singles = [octo_env.load("reach", seed=7 + i, n_segments=N_SEG, time_limit=0.05)
               for i in range(3)]
    spec = batch.action_spec()
    assert spec.shape == (3, singles[0].action_spec().shape[0])
    for k, s in batch.observation_spec().items():
        one = singles[0].observation_spec()[k]
        assert s.shape == (3,) + one.shape and s.dtype == one.dtype
        assert np.array_equal(s.minimum[1], one.minimum)
    ts = batch.reset()
    assert (ts.step_type == dm_env.StepType.FIRST).all()
    firsts = [e.reset() for e in singles]
    for i, f in enumerate(firsts):
        for k in f.observation:
            assert np.array_equal(ts.observation[k][i], f.observation[k]), k
    rng = np.random.default_rng(0)
    kinds = set()
    for _ in range(8):  # 0.05 s episodes of 5 steps: two restarts in 8 steps
        a = rng.uniform(spec.minimum, spec.maximum)
        ts = batch.step(a)
        for i, e in enumerate(singles):
            one = e.step(a[i])
            assert ts.step_type[i] == one.step_type
            kinds.add(dm_env.StepType(int(ts.step_type[i])))
            assert ts.reward[i] == (0.0 if one.reward is None else one.reward)
            assert ts.discount[i] == (1.0 if one.discount is None else one.discount)
            for k in one.observation:
                assert np.array_equal(ts.observation[k][i], one.observation[k]), k
    assert kinds == {dm_env.StepType.FIRST, dm_env.StepType.MID, dm_env.StepType.LAST}


def test_threaded_worlds_equal_the_serial_ones_bit_for_bit():
    """Worlds stepped on threads (suckers attaching and letting go, episodes restarting) give
    the serial batch's time steps exactly: each world owns its model and data."""
    kw = dict(seed=3, n_segments=N_SEG, time_limit=0.1)
    serial = load_batch("crawl", 3, backend="mujoco", threads=1, **kw)
    threaded = load_batch("crawl", 3, backend="mujoco", threads=3, **kw)
    assert threaded.threads == 3 and load_batch(
        "reach", 2, backend="mujoco", n_segments=N_SEG, threads=8).threads == 2  # per world
    spec = serial.action_spec()
    rng = np.random.default_rng(1)
    for ts in range(12):  # 0.1 s episodes of 5 steps: restarts inside the run
        a = rng.uniform(spec.minimum, spec.maximum)
        one, two = (serial.reset(), threaded.reset()) if ts == 0 else \
            (serial.step(a), threaded.step(a))
        for field in ("step_type", "reward", "discount"):
            assert np.array_equal(getattr(one, field), getattr(two, field)), field
        for k in one.observation:
            assert np.array_equal(one.observation[k], two.observation[k]), k
    assert threaded._envs[0].physics.suckers.active_mask().any() or \
        serial._envs[1].physics.suckers.active_mask().any(), "the test must attach suckers"
    threaded.close()
    assert threaded._pool is None


@pytest.mark.parametrize("kwargs, words", [
    ({"backend": "jax"}, "backend = 'jax'"), ({"num_envs": 0}, "num_envs = 0"),
    ({"device": "cuda:0"}, "device = 'cuda:0'"), ({"threads": 0}, "threads = 0"),
    ({"threads": 1.5}, "threads = 1.5"), ({"threads": True}, "threads = True"),
    ({"seed": "a"}, "seed = 'a'"), ({"seed": -1}, "seed = -1"),
    ({"backend": "warp", "threads": 2}, "threads = 2: the MuJoCo C backend's option")])
def test_bad_arguments_are_named(kwargs, words):
    args = {"task": "reach", "num_envs": 2, "backend": "mujoco", **kwargs}
    with pytest.raises(ConfigError, match=words):  # one error type for bad input
        load_batch(**args)


def test_wrong_action_shapes_and_unknown_arguments_are_named():
    batch = load_batch("reach", 2, backend="mujoco", n_segments=N_SEG)
    batch.reset()
    size = batch.action_spec().shape[1]
    for shape in ((size,), (2, size - 1), (2 * size,), (2, 1, size)):
        with pytest.raises(ValueError, match=r"actions of shape .*: expected \(2, "):
            batch.step(np.zeros(shape))
    bad = np.zeros((2, size))
    bad[1, 0] = np.nan
    with pytest.raises(ValueError, match=r"non-finite entries \(world 1\)"):
        batch._envs[0].task.actions.controls(bad)
    with pytest.raises(ValueError, match="tolerance_m = 1: not an argument"):
        octo_env.load("reach", n_segments=N_SEG, tolerance_m=1)
    with pytest.raises(ValueError, match="target_radius_m"):  # what it takes is listed
        load_batch("reach", 2, backend="mujoco", n_segments=N_SEG, radius=1)


def test_no_seed_draws_a_fresh_base_seed_that_remakes_the_batch():
    one = load_batch("reach", 2, backend="mujoco", n_segments=N_SEG)
    two = load_batch("reach", 2, backend="mujoco", n_segments=N_SEG)
    assert one.seed != two.seed  # 2^-31 odds of a clash
    again = load_batch("reach", 2, backend="mujoco", n_segments=N_SEG, seed=one.seed)
    a, b = one.reset(), again.reset()
    for k in a.observation:
        assert np.array_equal(a.observation[k], b.observation[k]), k
    assert load_batch("Reach", 1, backend="mujoco", n_segments=N_SEG).task == "reach"


def test_batch_steps_per_second_runs_and_checks_its_arguments():
    assert octo_env.batch_steps_per_second("reach", 2, threads=2, n_steps=2,
                                           n_segments=N_SEG) > 0.0
    with pytest.raises(ValueError, match="n_steps = 0"):
        octo_env.batch_steps_per_second("reach", 2, n_steps=0)


def test_the_batch_is_the_protocols():
    batch = load_batch("reach", 1, backend="mujoco", n_segments=N_SEG)
    assert isinstance(batch, BatchedWorlds) and batch.backend == "mujoco"
    batch.close()
