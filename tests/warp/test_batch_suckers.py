"""Per-world suckers on MuJoCo Warp (crawl): the attach / release / pull-off decisions equal
MuJoCo C's ``Suckers`` on the same state, a sucker held in one world leaves the others bit for
bit, and a rollout with suckers holding the floor follows MuJoCo C's.

Rollout tolerance: 12 control steps (0.24 s, 96 physics steps) of the crawl with 4 segments
per arm, from the same initial state and actions (muscles at 0.3), against the MuJoCo C
(Gymnasium) environment: the same suckers attached at every step, body positions ``xpos``
within FREE_TOL of the arm length with no sucker holding (float32 rounding), within
ROLLOUT_TOL with the suckers of four arms holding the floor. The larger deviation with
suckers is MuJoCo Warp 4.0.0's, not float32's: its connect rows' J-dot-v term (the
reference-acceleration shift) differs from MuJoCo C's ``mj_jacDot`` (which a finite
difference of ``mj_jac`` confirms) by ~20 % on a moving arm; every other row quantity
(position error, velocity, D) agrees to float32 (docs/performance.md).
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

pytest.importorskip("gymnasium")

from octomj.env.gym import OctoGymEnv  # noqa: E402
from octomj.sim.suckers import SuckerCommand  # noqa: E402
from octomj.warp.batch import BatchSim  # noqa: E402
from octomj.warp.model import Models, split_plugins  # noqa: E402
from octomj.warp.suckers import BatchSuckers  # noqa: E402
from octomj.warp.vector_env import WarpVectorEnv  # noqa: E402

from c_twin import c_twin, load_c, lockstep, snapshot  # noqa: E402
from octomj.warp.world import WorldPhysics, warp_task_config, warp_task_models  # noqa: E402

N = 4  # segments per arm
ROLLOUT_TOL = 1e-3  # suckers holding (measured 2.3e-4)
FREE_TOL = 1e-5  # no sucker holding (measured 4.3e-7)


@pytest.fixture(scope="module")
def crawl():
    env = WarpVectorEnv("crawl", num_envs=3, n_segments=N, device="cpu", seed=0,
                        sucker_decisions="host")
    yield env
    env.close()


def test_attachment_decisions_equal_c_suckers(crawl):
    env = crawl
    physics, task = c_twin(env, 'crawl')
    eq = env.suckers.eq
    assert np.array_equal(physics.suckers.eq.ravel(), eq)  # the same equalities
    env.reset(seed=2)
    rng = np.random.default_rng(4)
    n_act = env.single_action_space.shape[0]
    seen = {"attach": 0, "release": 0, "pull_off": 0}
    for k in range(8):
        a = rng.uniform(0, 1, (env.num_envs, n_act))
        a[0, -8:] = 1.0  # world 0 armed, world 1 disarmed, world 2 mixed and changing
        a[1, -8:] = 0.0
        a[2, -8:] = np.where(rng.uniform(size=8) < 0.5, 0.9, 0.1)
        if k == 5:  # lift world 0's body 3 cm (> 2 A_d): its held suckers are pulled off
            q = env.sim.get("qpos")
            q[0, 2] += 0.03
            env.sim.set_worlds("qpos", {0: q[0]})
        snaps = [snapshot(env, i) for i in range(env.num_envs)]
        env.step(a)
        for i, snap in enumerate(snaps):
            s = load_c(physics, snap, eq)
            task.before_step(a[i], physics)  # C: command + update on the same state
            w = env.suckers.suckers[i]
            assert w.holding() == s.holding(), (k, i)
            assert np.array_equal(w.gain, s.gain)
            assert np.array_equal(env.suckers.active[i], physics.data.ptr.eq_active[eq])
            assert np.array_equal(env.suckers.data[i], physics.model.ptr.eq_data[eq])
            assert np.array_equal(env.suckers.solref[i], physics.model.ptr.eq_solref[eq])
            # ... and the batch holds them (float32 on the device)
            assert np.array_equal(env.sim.get("eq_active")[i, eq], env.suckers.active[i])
            np.testing.assert_allclose(env.sim.get_model("eq_data")[i, eq],
                                       env.suckers.data[i], rtol=1e-7, atol=1e-9)
            before, after = snap["attached_to"] >= 0, s.attached_to >= 0
            seen["attach"] += int((after & ~before).sum())
            gone = before & ~after
            seen["release"] += int((gone & (s.gain == 0)).sum())
            seen["pull_off"] += int((gone & (s.gain > 0)).sum())
    assert all(v > 0 for v in seen.values()), seen  # every kind of decision was checked
    assert not env.suckers.holding(1)


def test_sucker_in_one_world_leaves_the_others_bit_for_bit(crawl):
    env = crawl
    sim, bs = env.sim, env.suckers
    ctrl = np.random.default_rng(1).uniform(0, 1, (sim.nworld, sim.mjm.nu))

    def run(hold_in=None):
        sim.reset()
        bs.sync()
        if hold_in is not None:  # arm every sucker of world hold_in on its home state
            env.world.load(env.world.read(sim), hold_in)
            cmds = [SuckerCommand(m, tuple(range(1, N + 1)), 1.0) for m in range(1, 9)]
            assert bs.apply(hold_in, cmds)  # attachments
            assert bs.flush() == [hold_in]
        sim.set_ctrl(ctrl)
        sim.step(8)
        out = {f: sim.get(f).copy() for f in ("qpos", "qvel", "eq_active")}
        out.update({f: sim.get_model(f).copy() for f in ("eq_data", "eq_solref")})
        return out

    ref, held = run(), run(hold_in=1)
    for f, v in held.items():
        assert np.array_equal(v[[0, 2]], ref[f][[0, 2]]), f
    assert held["eq_active"][1].any() and not ref["eq_active"].any()
    assert not np.array_equal(held["qpos"][1], ref["qpos"][1])
    env.reset(seed=0)


def _rollout(env, gym_env, suckers):
    """12 control steps of muscle level 0.3 from seed 7, suckers of arms 1, 3, 5, 7 armed (or
    none): the largest |x_warp - x_c| / L over bodies and steps, and the most suckers held."""
    obs, _ = env.reset(seed=[7, 7])
    g_obs, _ = gym_env.reset(seed=7)
    np.testing.assert_allclose(obs[0], g_obs, rtol=1e-6, atol=1e-6)
    a = np.full(env.single_action_space.shape, 0.3, np.float32)
    a[-8:] = [1.0, 0.0] * 4 if suckers else 0.0
    sl = env.observation_slices["sucker_attached"]
    worst, held = 0.0, 0
    for err, g_obs in lockstep(env, gym_env, a):
        worst = max(worst, err)
        held = max(held, int(g_obs[sl].sum()))
    return worst, held


def test_crawl_rollout_follows_mujoco_c():
    env = WarpVectorEnv("crawl", num_envs=2, n_segments=N, device="cpu")
    gym_env = OctoGymEnv("crawl", n_segments=N)
    free, none = _rollout(env, gym_env, suckers=False)
    held_dev, held = _rollout(env, gym_env, suckers=True)
    print(f"crawl rollout: max |x_warp - x_c| / L = {free:.2g} free, {held_dev:.2g} with "
          f"{held} suckers holding the floor")
    assert none == 0 and held >= 4
    assert free < FREE_TOL, free
    assert held_dev < ROLLOUT_TOL, held_dev
    env.close()
    gym_env.close()


def test_object_targets_get_a_connect_each_or_are_refused():
    """An object added to the crawl gets a connect per sucker in the Warp model; a model
    without them (not from octomj.warp.model.build) is refused, with the reason."""
    cfg = warp_task_config("crawl", N, overrides={"objects": [{"name": "ball",
                                                              "pos_m": [0.3, 0.0, 0.03]}]})
    models = warp_task_models("crawl", cfg)
    sim = BatchSim(models=models, nworld=1, device="cpu")
    bs = BatchSuckers(sim, WorldPhysics(models))
    assert list(bs.bodies) == [0, models.bare.body("ball").id]
    assert bs.target_eq.shape == (8 * N, 2) and models.bare.neq == 2 * 8 * N
    bare_xml, _ = split_plugins(models.xml)  # without the target connects
    plain = Models(cfg, models.xml, bare_xml, models.configs,
                   mujoco.MjModel.from_xml_string(bare_xml))
    sim = BatchSim(models=plain, nworld=1, device="cpu")
    with pytest.raises(ValueError, match="eq_obj2id.*connect of its own"):
        BatchSuckers(sim, WorldPhysics(plain))
