"""The gait action level: the swim (crawl) gait of its scenario, aimed at each episode's
direction, with a correction of each arm's stroke drive (push weight) per control step."""

import numpy as np
import pytest

from octomj import env as octo_env
from octomj.controllers.gaits import GaitArrays, SwimGait, heading
from octomj.errors import ConfigError
from octomj.learning.policy import Scripted

N_SEG = 4


def _steps(env, actions):
    env.reset()
    out = []
    for a in actions:
        env.step(a(env) if callable(a) else a)
        out.append(env.physics.data.qpos.copy())
    return np.array(out)


@pytest.mark.parametrize("task, label", [("swim", "arm1_stroke"), ("crawl", "arm1_push")])
def test_zero_correction_is_the_scripted_gait(task, label):
    """Zero corrections drive the muscles (and the crawl's suckers) as the task's scripted
    controller does on the muscle level, episode for episode (same seed: the same direction
    and start); the trajectories agree to 1e-12 over 1 s (the two read the body pose from
    different arrays: data.qpos and the observer's)."""
    # the crawl's suckers are on segments 17-19: the whole arm, 1.5 s (its grip from 0.7 s)
    n_seg, steps = (N_SEG, 50) if task == "swim" else (20, 75)
    gait = octo_env.load(task, seed=4, action_level="gait", n_segments=n_seg)
    muscle = octo_env.load(task, seed=4, action_level="muscle", n_segments=n_seg)
    assert gait.action_spec().shape == (8,)  # one entry per arm: the gait works the suckers
    np.testing.assert_array_equal(gait.action_spec().minimum, -1.0)
    np.testing.assert_array_equal(gait.action_spec().maximum, 1.0)
    assert gait.task.actions.labels[0] == label
    a = _steps(gait, [np.zeros(8)] * steps)

    class Env:  # what the scripted policy reads of a Gymnasium wrapper
        dm_env, physics = muscle, muscle.physics

    scripted = Scripted(task)
    muscle.reset()
    scripted.begin(Env, 4)
    b = []
    for _ in range(steps):
        muscle.step(scripted.act(None))
        b.append(muscle.physics.data.qpos.copy())
    b = np.array(b)
    assert np.abs(a - a[0]).max() > 0.01  # the arms move
    if task == "crawl":  # the gait's suckers held, as the scripted controller's
        assert gait.physics.sucker_attached().any()
        np.testing.assert_array_equal(gait.physics.sucker_attached(),
                                      muscle.physics.sucker_attached())
    np.testing.assert_allclose(a, b, rtol=0, atol=1e-12)


def test_correction_raises_one_arm_and_is_clipped():
    """An arm's entry adds to its stroke drive alone; the drive stays in [0, 1]."""
    env = octo_env.load("swim", seed=0, action_level="gait", n_segments=N_SEG)
    env.reset()
    amap = env.task.actions
    long_idx, _ = amap.gait.stroke_actuators()
    base = env.physics.data.ctrl.copy()
    env.task.before_step(np.zeros(8), env.physics)
    zero = env.physics.data.ctrl.copy()
    a = np.zeros(8)
    a[2] = 0.5
    env.task.before_step(a, env.physics)
    one = env.physics.data.ctrl.copy()
    changed = np.flatnonzero(one != zero)
    assert set(changed) <= set(long_idx[2].ravel()) and len(changed) > 0
    env.task.before_step(np.full(8, 1.0), env.physics)
    assert env.physics.data.ctrl.max() <= 1.0
    env.task.before_step(np.full(8, -1.0), env.physics)  # drives at 0: the arms relax
    np.testing.assert_array_equal(env.physics.data.ctrl[long_idx.ravel()], 0.0)
    assert base.shape == zero.shape


def test_batch_of_worlds_with_own_headings_equals_each_world():
    """GaitArrays with per-world headings and corrections: world i of the batch equals a
    batch of one on world i's input, bit for bit."""
    env = octo_env.load("swim", seed=0, action_level="muscle", n_segments=N_SEG)
    model = env.physics.model.ptr
    rng = np.random.default_rng(2)
    n = 3
    law = GaitArrays(SwimGait(depth_gain=10.0))
    law.reset(model, n)
    t = rng.uniform(0, 2, n)
    quat = rng.normal(size=(n, 4))
    quat /= np.linalg.norm(quat, axis=1, keepdims=True)
    pos = rng.normal(size=(n, 3))
    head = np.array([heading(d) for d in (0.0, 100.0, 250.0)])
    off = rng.uniform(-1, 1, (n, 8))
    ctrl, _ = law(t, quat, pos, head, off)
    for i in range(n):
        one = GaitArrays(SwimGait(depth_gain=10.0))
        one.reset(model, 1)
        c1, _ = one(t[i:i + 1], quat[i:i + 1], pos[i:i + 1], head[i:i + 1], off[i:i + 1])
        np.testing.assert_array_equal(ctrl[i], c1[0])
    with pytest.raises(ValueError, match="correction of shape"):
        law(t, quat, pos, head, off[:, :3])


def test_bang_bang_corrections_swim_without_diverging():
    """Each entry at a bound (p = 0.5 each control step) through a 10 s episode of the
    20-segment robot: no divergence."""
    env = octo_env.load("swim", seed=7, action_level="gait")
    spec = env.action_spec()
    rng = np.random.default_rng(7)
    ts = env.reset()
    while not ts.last():
        ts = env.step(np.where(rng.random(spec.shape) < 0.5, spec.minimum, spec.maximum))
    assert not env.diverged, env.divergence_message
    assert env.physics.data.time > 9.99


def test_tasks_without_a_gait_refuse_the_level():
    with pytest.raises(ConfigError, match="action_level.*gait.*reach.*exists for crawl, swim"):
        octo_env.load("reach", action_level="gait")


def test_same_seed_same_trajectory():
    rng = np.random.default_rng(1)
    actions = list(rng.uniform(-1, 1, (30, 8)))
    a = _steps(octo_env.load("swim", seed=9, action_level="gait", n_segments=N_SEG), actions)
    b = _steps(octo_env.load("swim", seed=9, action_level="gait", n_segments=N_SEG), actions)
    np.testing.assert_array_equal(a, b)


def test_a_crawl_correction_changes_one_arms_part():
    """The crawl: an arm's entry adds to its push weight alone (its bend, push and sucker
    hold); -1 everywhere takes every arm out of the cycle."""
    env = octo_env.load("crawl", seed=0, action_level="gait", n_segments=N_SEG)
    env.reset()
    env.physics.data.time = 0.3  # within the bend phase
    env.task.before_step(np.zeros(8), env.physics)
    zero = env.physics.data.ctrl.copy()
    muscles = env.task.actions.muscles
    ids = [np.concatenate([np.ravel(m.long), np.ravel(m.radial)]) for m in muscles]
    resting = [k for k in range(8) if not zero[ids[k]].any()]
    assert 0 < len(resting) < 8  # the rear arms push, the others rest
    k = resting[0]
    a = np.zeros(8)
    a[k] = 1.0  # a resting arm joins the cycle
    env.task.before_step(a, env.physics)
    changed = np.flatnonzero(env.physics.data.ctrl != zero)
    assert len(changed) > 0 and set(changed) <= set(ids[k])
    env.task.before_step(np.full(8, -1.0), env.physics)
    np.testing.assert_array_equal(env.physics.data.ctrl, 0.0)


def test_another_scenarios_gait_is_corrected_and_its_clock_follows(tmp_path):
    """``gait``: another scenario's gait (a file, or its [controller] table) replaces the
    task's own under the corrections, all zeros driving it as the scripted controller of
    that file does; ``clock_period_s = "gait"`` takes its period; a gait of the other kind,
    or one below the gait level, is refused by name."""
    f = tmp_path / "fast.toml"
    f.write_text('name = "fast"\nduration_s = 1.0\n[controller]\ntype = "swim"\n'
                 'direction_deg = 10.0\nperiod_s = 0.55\npower_fraction = 0.2\nlevel = 0.9\n')
    env = octo_env.load("swim", seed=3, action_level="gait", n_segments=N_SEG, gait=f,
                        clock_period_s="gait")
    law = env.task.actions.gait.gait
    assert (law.period_s, law.power_fraction, law.level) == (0.55, 0.2, 0.9)
    assert env.task.objective.clock_period_s == 0.55
    table = octo_env.load("swim", seed=3, action_level="gait", n_segments=N_SEG,
                          gait={"type": "swim", "period_s": 0.55, "power_fraction": 0.2,
                                "level": 0.9})
    a = _steps(env, [np.zeros(8)] * 20)
    np.testing.assert_array_equal(a, _steps(table, [np.zeros(8)] * 20))
    own = octo_env.load("swim", seed=3, action_level="gait", n_segments=N_SEG)
    assert np.abs(_steps(own, [np.zeros(8)] * 20) - a).max() > 1e-4  # another stroke
    with pytest.raises(ConfigError, match="gait = 'crawl'.*'swim' controller"):
        octo_env.load("swim", action_level="gait", n_segments=N_SEG, gait="crawl")
    with pytest.raises(ConfigError, match="gait = 'swim'.*action_level 'gait' only"):
        octo_env.load("swim", action_level="cns", n_segments=N_SEG, gait="swim")
    with pytest.raises(ConfigError, match="clock_period_s = 'gait'.*action_level 'gait'"):
        octo_env.load("swim", action_level="cns", n_segments=N_SEG, clock_period_s="gait")


def test_a_crawl_correction_holds_with_the_part_it_leaves():
    """The crawl's sucker K_c is continuous in the correction: a resting arm raised by 0.1
    holds at 0.1 of the full K_c (under the environment's arming threshold, 0.5: random
    corrections of +0.1 anchored the resting arms at full K_c and slowed the crawl fivefold),
    raised fully at all of it; a pushing arm holds with the share of its part that is left,
    all of it at zero correction (the scripted gait) and when raised."""
    env = octo_env.load("crawl", seed=0, action_level="gait")  # suckers on segments 17-19
    law = env.task.actions.gait
    g = law.gait
    t = np.array([g.start_s + g.period_s * 0.5 * (g.bend_until + g.push_until)])  # pushing
    head = np.array([[1.0, 0.0, 0.0]])
    own = law.push_weights(head)[0]
    resting, pushing = np.flatnonzero(own == 0.0), np.flatnonzero(own > 0.0)
    assert len(resting) and len(pushing)
    r, p = resting[0], pushing[np.argmin(own[pushing])]

    def hold(correction):
        _, gains = law(t, None, None, head, correction=np.asarray(correction)[None])
        return gains[0].max(axis=-1)

    np.testing.assert_array_equal(hold(np.zeros(8)), np.where(own > 0.0, 1.0, 0.0))
    c = np.zeros(8)
    c[r] = 0.1
    assert hold(c)[r] == pytest.approx(0.1)
    assert env.task.actions.sucker_gains(hold(c), 1.0)[r] == 0.0  # not armed
    c[r] = 1.0
    assert hold(c)[r] == 1.0
    c[:] = 0.0
    c[p] = -0.5 * own[p]
    assert hold(c)[p] == pytest.approx(0.5)
    c[p] = 0.3
    assert hold(c)[p] == 1.0


def test_correction_bound_shrinks_the_box_and_clips_to_it():
    """``correction_bound`` b: the gait level's box is [-b, b] per arm, an action beyond it
    acts as the bound itself; other levels refuse the key, as do bounds outside (0, 1]."""
    env = octo_env.load("swim", seed=0, action_level="gait", n_segments=N_SEG,
                        correction_bound=0.25)
    np.testing.assert_array_equal(env.action_spec().minimum, -0.25)
    np.testing.assert_array_equal(env.action_spec().maximum, 0.25)
    env.reset()
    ctrl = []
    for a in (0.25, 0.9):
        env.task.before_step(np.full(8, a), env.physics)
        ctrl.append(env.physics.data.ctrl.copy())
    np.testing.assert_array_equal(ctrl[0], ctrl[1])
    env.task.before_step(np.zeros(8), env.physics)
    assert not np.array_equal(env.physics.data.ctrl, ctrl[0])  # the bound does correct
    with pytest.raises(ConfigError, match="correction_bound = 0.5: .*action_level 'gait'"):
        octo_env.load("reach", action_level="cns", n_segments=N_SEG, correction_bound=0.5)
    for bad in (0.0, 1.5):
        with pytest.raises(ConfigError, match=f"correction_bound = {bad}"):
            octo_env.load("crawl", action_level="gait", n_segments=N_SEG,
                          correction_bound=bad)
