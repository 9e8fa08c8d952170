"""dm_control environments: dm_env's own contract tests, determinism, long random runs,
action mapping and reward terms. Models are small (few segments) and episodes short."""

import math
import unittest

import mujoco
import numpy as np
import pytest
from dm_env import test_utils

from octomj import env as octo_env
from octomj.errors import ConfigError
from octomj.controllers.pns import Bend, Elongate, Shorten

from octomj import tasks
from octomj.tasks.fetch import single_arm_mouth
from octomj.kinematics import segment_radii
from octomj.render import gl_unavailable_reason

N_SEG = 4
TASKS = octo_env.TASKS
LEVELS = octo_env.ACTION_LEVELS


def _make(task, level="muscle", seed=0, **kw):
    kw.setdefault("n_segments", N_SEG)
    return octo_env.load(task, seed=seed, action_level=level, **kw)


# ------------------------------------------------------------------- dm_env contract


class _Contract(test_utils.EnvironmentTestMixin):
    task = "reach"
    level = "muscle"

    def make_object_under_test(self):
        # 0.2 s episodes (10 control steps) so that the 20-step sequences cross episode ends
        return _make(self.task, self.level, seed=3, time_limit=0.2)

    def make_action_sequence(self):
        spec = self.environment.action_spec()
        rng = np.random.default_rng(0)
        for _ in range(25):
            yield rng.uniform(spec.minimum, spec.maximum).astype(spec.dtype)


def _contract_case(task, level):
    name = f"TestContract_{task}_{level}"
    cls = type(name, (_Contract, unittest.TestCase), {"task": task, "level": level})
    globals()[name] = cls


for _t in TASKS:
    _contract_case(_t, "muscle")
_contract_case("reach", "cns")
_contract_case("crawl", "cns")


def test_time_limit_and_control_step():
    env = _make("reach", time_limit=0.1, control_dt=0.02)
    assert env.control_timestep() == pytest.approx(0.02)
    ts = env.reset()
    assert ts.first()
    n = 0
    while not ts.last():
        ts = env.step(np.zeros(env.action_spec().shape))
        n += 1
    assert n == 5 and ts.discount == 1.0
    assert env.physics.data.time == pytest.approx(0.1)


def test_default_time_limits():
    limits = {name: tasks.TASKS[name].env.time_limit_s for name in octo_env.TASKS}
    assert limits == {"reach": 5.0, "fetch": 5.0, "swim": 10.0, "crawl": 10.0}


# ------------------------------------------------------------------- determinism and runs


def _rollout(task, level, seed, n=50):
    env = _make(task, level, seed=seed)
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    obs = [env.reset().observation]
    for _ in range(n):
        obs.append(env.step(rng.uniform(spec.minimum, spec.maximum)).observation)
    return obs


@pytest.mark.parametrize("task", TASKS)
def test_same_seed_same_trajectory(task):
    level = "cns" if task in ("swim", "fetch") else "muscle"
    a = _rollout(task, level, seed=7)
    b = _rollout(task, level, seed=7)
    for oa, ob in zip(a, b):
        assert oa.keys() == ob.keys()
        for k in oa:
            assert np.array_equal(oa[k], ob[k]), k  # bitwise


def test_different_seed_different_episode():
    a = _make("reach", seed=1).reset().observation["target"]
    b = _make("reach", seed=2).reset().observation["target"]
    assert not np.array_equal(a, b)


@pytest.mark.parametrize("task,level", [(t, lv) for t in TASKS for lv in LEVELS
                                        if lv != "gait" or t in ("swim", "crawl")])
def test_random_policy_1000_steps_finite(task, level):
    # 3 segments for the octopus tasks keeps the test affordable on two cores
    n_seg = 3 if task in ("swim", "crawl") else N_SEG
    env = _make(task, level, seed=11, n_segments=n_seg)
    spec = env.action_spec()
    rng = np.random.default_rng(11)
    env.reset()
    for i in range(1000):
        ts = env.step(rng.uniform(spec.minimum, spec.maximum))
        assert not env.diverged, env.divergence_message
        for k, v in ts.observation.items():
            assert np.isfinite(v).all(), (i, k)
        if ts.reward is not None:
            assert math.isfinite(ts.reward)


# ------------------------------------------------------------------- tasks and rewards


@pytest.mark.parametrize("task", TASKS)
def test_reward_is_sum_of_terms(task):
    env = _make(task)
    spec = env.action_spec()
    env.reset()
    ts = env.step(np.full(spec.shape, 0.6))
    terms = env.reward_terms
    assert terms and "control" in terms
    assert ts.reward == pytest.approx(sum(terms.values()), abs=1e-12)
    assert not any(k.startswith("reward_") for k in ts.observation)


def test_reach_target_within_reach_and_reward_peaks_at_target():
    env = _make("reach", seed=5)
    cfg = env.cfg
    base = np.asarray(cfg.single_arm.base_pos_m)
    for _ in range(20):
        obs = env.reset().observation
        d = np.linalg.norm(obs["target"] - base)
        assert 0.4 * cfg.arm.length_m - 1e-9 <= d <= 0.9 * cfg.arm.length_m + 1e-9
        np.testing.assert_allclose(env.physics.data.mocap_pos[0], obs["target"])
    physics, task = env.physics, env.task.objective
    task.target = physics.tip_positions()[0].copy()
    assert task.reward_terms(physics)["reach"] == pytest.approx(1.0)
    task.target = task.target + np.array([0.0, 0.0, 0.3])
    assert task.reward_terms(physics)["reach"] < 0.1


def test_fetch_observations_and_mouth():
    env = _make("fetch", seed=2)
    obs = env.reset().observation
    for k in ("object_pos", "object_vel", "mouth_pos", "object_to_mouth", "sucker_attached"):
        assert k in obs
    np.testing.assert_allclose(obs["mouth_pos"], single_arm_mouth(env.cfg))
    np.testing.assert_allclose(obs["object_to_mouth"], obs["mouth_pos"] - obs["object_pos"])
    assert env.physics.model.body_mass[env.physics.model.name2id("object", "body")] == \
        pytest.approx(0.05)


def test_locomotion_speed_reward_and_direction():
    env = _make("swim", seed=0, direction_deg=90.0, target_speed_m_s=0.1)
    obs = env.reset().observation
    np.testing.assert_allclose(obs["direction"], [0.0, 1.0], atol=1e-12)
    physics, task = env.physics, env.task.objective
    _, da = physics.observer.body_free
    physics.data.qvel[da:da + 3] = [0.0, 0.2, 0.0]
    assert task.reward_terms(physics)["speed"] == pytest.approx(1.0)
    physics.data.qvel[da:da + 3] = [0.0, 0.05, 0.0]
    assert task.reward_terms(physics)["speed"] == pytest.approx(0.5)
    physics.data.qvel[da:da + 3] = [0.3, 0.0, 0.0]  # across the direction: nothing
    assert task.reward_terms(physics)["speed"] == pytest.approx(0.0)
    physics.data.qvel[da:da + 3] = [0.3, -0.05, 0.0]  # against it: as much below zero
    assert task.reward_terms(physics)["speed"] == pytest.approx(-0.5)
    physics.data.qvel[da:da + 3] = [0.0, -0.4, 0.0]
    assert task.reward_terms(physics)["speed"] == pytest.approx(-1.0)
    # random direction by default, drawn by the task's RNG
    dirs = {tuple(_make("swim", seed=s).reset().observation["direction"]) for s in (1, 2)}
    assert len(dirs) == 2


def test_crawl_starts_on_the_floor_and_suckers_attach():
    env = _make("crawl", seed=0, direction_deg=0.0)
    ts = env.reset()
    assert ts.observation["body_height"][0] < 0.06
    n_arms = env.physics.n_arms
    spec = env.action_spec()
    a = np.zeros(spec.shape)
    a[-n_arms:] = 1.0  # arm every sucker; the arms sag onto the sand
    for _ in range(25):
        ts = env.step(a)
    assert ts.observation["sucker_attached"].sum() > 0
    assert set(env.physics.suckers.holding().values()) == {"ground"}
    a[-n_arms:] = 0.2  # below the threshold: release, over suckers.release_time_s (40 ms)
    ts = env.step(a)
    assert ts.observation["sucker_attached"].sum() > 0  # letting go
    for _ in range(int(round(0.04 / env.control_timestep()))):
        ts = env.step(a)
    assert ts.observation["sucker_attached"].sum() == 0


# ------------------------------------------------------------------- action levels


def test_muscle_action_is_the_ctrl():
    env = _make("reach")
    env.reset()
    spec = env.action_spec()
    assert spec.shape == (env.physics.model.nu,)
    np.testing.assert_array_equal(spec.minimum, 0.0)
    np.testing.assert_array_equal(spec.maximum, 1.0)
    a = np.linspace(0, 1, spec.shape[0])
    env.step(a)
    np.testing.assert_array_equal(env.physics.data.ctrl, a)
    env.step(a + 5.0)  # clipped to the bounds
    np.testing.assert_array_equal(env.physics.data.ctrl, 1.0)


def test_cns_action_matches_pns_commands():
    env = _make("swim", level="cns", n_segments=10)
    env.reset()
    amap = env.task.actions
    n_arms, n = env.physics.n_arms, amap.n
    assert env.action_spec().shape == (6 * n_arms,)
    p = np.zeros((n_arms, 6))
    p[0] = [0.3, 0.2, 0.8, 0.0, -1.0, 0.95]  # arm 1: bend to the sucker side near the tip
    p[1] = [1.0, 0.0, 0.0, 1.0, 0.0, 0.5]  # arm 2: elongate only
    env.step(p.ravel())
    ctrl = env.physics.data.ctrl
    m1 = amap.muscles[0]
    on = dict(start_s=0.0, duration_s=1e-9)
    lo, hi = amap.bend_region(0.95)
    assert (lo, hi) == (8, 10)
    ref = [Elongate(level=0.3, **on), Shorten(level=0.2, **on),
           Bend(level=0.8, direction_deg=270.0, segments=(lo, hi), **on)]
    long = sum(c.activations(1.0, n)[0] for c in ref)
    radial = sum(c.activations(1.0, n)[1] for c in ref)
    np.testing.assert_allclose(ctrl[m1.long], np.clip(long, 0, 1), atol=1e-12)
    np.testing.assert_allclose(ctrl[m1.radial], np.clip(radial, 0, 1), atol=1e-12)
    m2 = amap.muscles[1]
    np.testing.assert_array_equal(ctrl[m2.long], 0.0)
    np.testing.assert_array_equal(ctrl[m2.radial], 1.0)
    # arms with zero parameters are relaxed
    for m in amap.muscles[2:]:
        assert not ctrl[m.long].any() and not ctrl[m.radial].any()


def test_cns_bend_direction_is_continuous_through_zero():
    env = _make("reach", level="cns")
    amap = env.task.actions
    m = amap.muscles[0]
    lo, hi = amap.bend_region(0.5)
    # (cos, sin) = (0, 0): no bend at any level; (0.5, 0): half the level towards muscle 1
    ctrl, _ = amap.controls(np.array([[0.0, 0.0, 1.0, 0.0, 0.0, 0.5],
                                      [0.0, 0.0, 1.0, 0.5, 0.0, 0.5]]))
    assert not ctrl[0].any()
    long, radial = ctrl[1][m.long], ctrl[1][m.radial]
    np.testing.assert_allclose(long[lo - 1:hi, 0], 0.5, rtol=0, atol=1e-15)
    np.testing.assert_allclose(long[lo - 1:hi, 1:], 0.0, rtol=0, atol=1e-15)
    np.testing.assert_allclose(radial[lo - 1:hi], 0.5 * Bend.radial_fraction, rtol=0, atol=0)
    assert not long[:lo - 1].any() and not long[hi:].any() and not radial[hi:].any()


def test_bend_region_covers_the_arm():
    env = _make("reach", level="cns", n_segments=20)
    amap = env.task.actions
    assert amap.bend_region(0.0) == (1, 6)
    assert amap.bend_region(1.0) == (15, 20)
    lo, hi = amap.bend_region(0.5)
    assert hi - lo + 1 == 6 and lo <= 11 <= hi


def test_bad_arguments():
    with pytest.raises(ValueError, match="task"):
        octo_env.load("dance")
    with pytest.raises(ValueError, match="action_level"):
        octo_env.load("reach", action_level="brain", n_segments=2)
    with pytest.raises(ValueError, match="robot"):
        octo_env.load("swim", n_segments=2, overrides=["robot='arm'"])
    env = _make("reach")
    env.reset()
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(3))
    size = env.action_spec().shape[0]
    for shape in ((1, size), (size, 1)):  # the right size in another shape is refused too
        with pytest.raises(ValueError, match=rf"action of shape \({shape[0]}, {shape[1]}\)"):
            env.step(np.zeros(shape))
    assert octo_env.load("Reach", n_segments=2).task_name == "reach"  # names in any case
    with pytest.raises(ValueError, match="expected an array of numbers"):
        env.step(np.array(["a"] * size))
    for bad, words in ((dict(n_segments=2.5), "arm.n_segments = 2.5"),
                       (dict(n_segments=True), "arm.n_segments = True"),
                       (dict(seed="a"), "seed = 'a'"), (dict(seed=-1), "seed = -1"),
                       (dict(overrides=["sim.timestep_s=0.003"]),
                        r"control_dt = 0.02: expected a whole multiple \(>= 1\) of the physics "
                        r"step sim.timestep_s = 0.003 s"),
                       (dict(control_dt=0.021), "control_dt = 0.021"),
                       (dict(radius=1), "the environment also takes joint_noise_rad")):
        with pytest.raises(ConfigError, match=words):  # one error type for bad input
            octo_env.load("reach", **{"n_segments": 2, **bad})
    with pytest.raises(ValueError, match="'elongate' is a scenario with no environment"):
        octo_env.load("elongate")


def test_overrides_reach_the_model():
    env = _make("reach", overrides=["arm.length_m=0.3", "gravity=0"])
    assert env.cfg.arm.length_m == pytest.approx(0.3)
    assert env.physics.model.opt.gravity[2] == 0.0
    assert env.physics.n_segments == N_SEG


def test_divergence_ends_the_episode_cleanly():
    env = _make("reach")
    env.reset()
    env.physics.data.qvel[:] = 1e30  # force MuJoCo's instability warning
    ts = env.step(np.zeros(env.action_spec().shape))
    assert ts.last() and ts.discount == 0.0 and ts.reward == 0.0
    assert env.diverged and "diverged" in env.divergence_message
    assert all(np.isfinite(v).all() for v in ts.observation.values())
    assert env.step(np.zeros(env.action_spec().shape)).first()
    assert not env.diverged


def test_physics_named_queries():
    env = _make("crawl", n_segments=3)
    env.reset()
    ph = env.physics
    assert ph.h().shape == (8, 3) and ph.alpha_dot().shape == (8, 3)
    assert ph.tip_positions().shape == (8, 3)
    assert ph.body_velocity().shape == (6,) and ph.body_quaternion().shape == (4,)
    assert ph.sucker_attached().shape == (8, 3)
    # the reduced arm: each radius follows from its strut, R_t = R_t0 sqrt(h0 / h)
    top, _ = segment_radii(ph.model.ptr, ph.data.qpos)
    np.testing.assert_allclose(ph.radius(), top)
    h0 = ph.model.ptr.numeric("arm1_nominal_struts").data[-1]
    r0 = ph.model.ptr.numeric("arm1_nominal_radii").data[-1]
    np.testing.assert_allclose(ph.radius()[0, -1], r0 * np.sqrt(h0 / ph.h()[0, -1]))
    assert ph.radius_dot().shape == (8, 3)
    # arm_state (the observations' one pass) gives what the named queries give, as copies
    ph.data.qvel[:] = np.random.default_rng(1).normal(size=ph.model.nv)
    state = ph.arm_state()
    assert list(state) == ["h", "alpha", "beta", "radius", "h_dot", "alpha_dot", "beta_dot",
                           "radius_dot", "tip_pos"]
    for key, value in state.items():
        query = ph.tip_positions() if key == "tip_pos" else getattr(ph, key)()
        np.testing.assert_array_equal(value, query)
        assert not np.shares_memory(value, ph.data.qpos) and \
            not np.shares_memory(value, ph.data.qvel) and not np.shares_memory(value, ph.data.xpos)


def test_steps_per_second_counts_the_steps_it_times(monkeypatch):
    """The rate is n_steps over the timed wall time: with a clock that advances 0.5 s per
    reading, 20 steps read as 20 / 0.5 = 40 steps/s whatever the machine."""
    clock = iter(range(1000))
    monkeypatch.setattr("octomj.env.environment.time.perf_counter",
                        lambda: 0.5 * next(clock))
    assert octo_env.steps_per_second("reach", n_steps=20, n_segments=3) == 40.0


# ------------------------------------------------------------------- spaces


@pytest.mark.parametrize("task", TASKS)
def test_observations_lie_in_their_bounded_specs(task):
    env = _make(task)
    spec = env.observation_spec()
    ts = env.reset()
    assert list(spec) == list(ts.observation)
    rng = np.random.default_rng(0)
    a = env.action_spec()
    for _ in range(5):
        for key, value in ts.observation.items():
            s = spec[key]
            assert np.isfinite(s.minimum).all() and np.isfinite(s.maximum).all(), key
            s.validate(value)  # shape, dtype and bounds
        ts = env.step(rng.uniform(a.minimum, a.maximum))


def test_a_state_outside_the_bounds_ends_the_episode():
    env = _make("reach")
    env.reset()
    task, physics = env.task, env.physics
    obs = dict(task.get_observation(physics))
    assert task.out_of_bounds(physics, obs) is None
    obs["alpha_dot"] = obs["alpha_dot"].copy()
    obs["alpha_dot"][0, 1] = 1e6
    assert "alpha_dot[0, 1] = 1e+06 outside" in task.out_of_bounds(physics, obs)
    obs["alpha_dot"][0, 1] = 0.0
    assert task.out_of_bounds(physics, obs) is None
    obs["tip_pos"] = obs["tip_pos"].copy()
    obs["tip_pos"][0, 2] = np.nan  # NaN is outside every bound
    assert "tip_pos[0, 2] = nan outside" in task.out_of_bounds(physics, obs)
    physics.data.qvel[physics.observer.v["alpha_dot"][0, 1]] = 1e6  # a runaway joint
    ts = env.step(np.zeros(env.action_spec().shape))
    assert ts.last() and ts.discount == 0.0 and env.diverged


def test_cns_crawl_steps_at_the_default_step_and_holds_through_tip_whips():
    """Whole-arm commands whip sucker-held tips about their sucker points; with the bend-rate
    bound and the 10 ms sucker welds the CNS crawl steps at the default 2.5 ms like every
    other task, and an episode that diverged at that step (at step 20, a tip at 24000
    rad/s, before the bound) runs on."""
    env = octo_env.load("crawl", seed=5, action_level="cns")
    assert env.physics.model.opt.timestep == 0.0025
    spec = env.action_spec()
    rng = np.random.default_rng(5)
    env.reset()
    for _ in range(60):
        env.step(rng.uniform(spec.minimum, spec.maximum))
        assert not env.diverged, env.divergence_message


def test_action_spec_names_every_entry():
    env = _make("crawl", level="cns")
    names = env.action_spec().name.split("\t")
    assert len(names) == env.action_spec().shape[0]
    assert names[:2] == ["arm1_elongate", "arm1_shorten"] and names[-1] == "arm8_sucker"


@pytest.mark.skipif(gl_unavailable_reason() is not None, reason="needs headless OpenGL")
@pytest.mark.parametrize("task", ["swim", "reach"])
def test_dm_control_render_shows_whole_arms_after_random_actions(task):
    """dm_control's own ``physics.render`` draws the arms' skins: after random actions the
    robot is one connected red shape (no separate segments, nothing floating), far larger
    than without the skins."""
    from scipy import ndimage
    from dm_control.mujoco.wrapper.core import MjvOption

    env = _make(task, n_segments=20)
    rng = np.random.default_rng(0)
    a = env.action_spec()
    env.reset()
    for _ in range(30):
        env.step(rng.uniform(a.minimum, a.maximum))

    def robot(option=None):
        img = env.physics.render(240, 320, scene_option=option).astype(int)
        return (img[..., 0] - img[..., 2] > 60) & (img[..., 0] > 120)

    with_skins = robot()
    off = MjvOption()
    off.flags[mujoco.mjtVisFlag.mjVIS_SKIN] = 0
    without = robot(off)
    assert with_skins.sum() > 3 * max(without.sum(), 1)
    labels, n = ndimage.label(ndimage.binary_closing(with_skins, iterations=2))
    sizes = np.bincount(labels.ravel())[1:]
    assert sizes.max() >= 0.97 * sizes.sum(), sizes  # one piece


def test_reach_precision_term_is_a_sharper_tolerance():
    """``precision_margin_m`` adds a term: 1 within the target radius, 0.1 at the radius plus
    the margin (dm_control's gaussian tolerance), beside the wide ``reach`` term."""
    env = octo_env.load("reach", seed=0, n_segments=3, precision_margin_m=0.03)
    env.reset()
    obj = env.task.objective
    tip = env.physics.tip_positions()[0]
    for d, want in ((0.005, 1.0), (0.04, 0.1)):
        obj.target = tip + np.array([d, 0.0, 0.0])
        terms = obj.reward_terms(env.physics)
        assert terms["precision"] == pytest.approx(want, rel=1e-9), d
        assert terms["reach"] > terms["precision"] or d < 0.01
    assert "precision" not in octo_env.load("reach", n_segments=3).task.objective.reward_terms(
        env.physics)


def test_fetch_precision_term_is_a_sharper_tolerance():
    """The fetch's ``precision_margin_m``, as the reach's: 1 within the deliver radius (3 cm),
    0.1 at the radius plus the margin, beside the arm-wide ``deliver`` term; refused by name
    when negative."""
    import mujoco

    env = octo_env.load("fetch", seed=0, n_segments=3, precision_margin_m=0.04)
    env.reset()
    physics, obj = env.physics, env.task.objective
    qa = physics.observer.objects["object"][1][0]
    mouth = physics.mouth_position()
    for d, want in ((0.02, 1.0), (0.07, 0.1)):
        physics.data.qpos[qa:qa + 3] = mouth + np.array([0.0, 0.0, d])
        mujoco.mj_forward(physics.model.ptr, physics.data.ptr)
        terms = obj.reward_terms(physics)
        assert terms["precision"] == pytest.approx(want, rel=1e-9), d
        assert terms["deliver"] > terms["precision"] or d < 0.03
    assert "precision" not in octo_env.load("fetch", n_segments=3).task.objective.reward_terms(
        physics)
    with pytest.raises(ValueError, match="precision_margin_m"):
        octo_env.load("fetch", n_segments=3, precision_margin_m=-0.01)


def test_locomotion_clock_observation():
    """clock_period_s adds (sin, cos) of the phase 2 pi t / period; without it the
    observation has no clock (the environment as before)."""
    env = octo_env.load("swim", seed=0, n_segments=4, clock_period_s=0.5)
    ts = env.reset()
    np.testing.assert_allclose(ts.observation["clock"], [0.0, 1.0], atol=1e-12)
    for _ in range(5):  # 5 control steps of 20 ms: t = 0.1 s, a fifth of the period
        ts = env.step(np.zeros(env.action_spec().shape))
    t = env.physics.data.time
    assert t == pytest.approx(0.1)
    np.testing.assert_allclose(ts.observation["clock"],
                               [math.sin(2 * math.pi * t / 0.5), math.cos(2 * math.pi * t / 0.5)],
                               rtol=0, atol=1e-12)
    assert "clock" in env.observation_spec()
    assert "clock" not in octo_env.load("swim", seed=0, n_segments=4).observation_spec()
    with pytest.raises(ConfigError, match="clock_period_s = -1"):
        octo_env.load("swim", n_segments=4, clock_period_s=-1.0)
