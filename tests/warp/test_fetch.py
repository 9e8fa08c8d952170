"""Fetch on MuJoCo Warp: suckers that hold the object in one world and the floor in another.

The Warp model gives each segment one inactive connect per target (the world body, and
``…_sucker@object``); each world's ``octomj.sim.suckers.Suckers`` decides on its own state as on
MuJoCo C, and its decision is switched onto the connect of the target it holds.

* decisions: 3 worlds x 10 control steps (world 0 grasps the object, worlds 1 and 2 the
  floor; the object pulled 3 cm off world 0's sucker; world 1 disarmed) equal MuJoCo C's
  ``Suckers`` on the same states, and the batch holds them on the right connect;
* a world holding the object leaves the other worlds bit for bit;
* observation and reward equal the Gymnasium environment's for the same world state;
* rollout against MuJoCo C with the object held (ROLLOUT_TOL; the deviation is MuJoCo Warp
  4.0.0's connect J-dot-v term, as for the crawl's floor suckers, test_batch_suckers.py).
"""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("gymnasium")

from octomj.env.gym import OctoGymEnv  # noqa: E402
from octomj.sim.suckers import GROUND  # noqa: E402
from octomj.tasks.fetch import FETCH_OBJECT  # noqa: E402
from octomj.warp.model import target_equality  # noqa: E402
from octomj.warp.vector_env import WarpVectorEnv  # noqa: E402

from c_twin import c_twin, load_c, lockstep, snapshot  # noqa: E402

N = 4  # segments per arm
ROLLOUT_TOL = 1e-3  # the object held (measured 1.1e-5)
FREE_TOL = 1e-5  # nothing held (measured 1.3e-7)


@pytest.fixture(scope="module")
def fetch():
    # the platforms' slice inertia: the model on which these seeds and draws grasp and
    # hold (the rules compared do not depend on it)
    env = WarpVectorEnv("fetch", num_envs=3, n_segments=N, device="cpu", seed=0,
                        sucker_decisions="host", overrides=["arm.hinge_inertia=platform"])
    yield env
    env.close()


def _actions(env):
    """Muscle levels, suckers armed, under which seed 2's world grasps the object in 5
    control steps and seeds 3, 4's worlds curl down and hold the floor in 5 (on MuJoCo C as
    on Warp): world 0 one draw of levels, the others another."""
    out = []
    for i in range(env.num_envs):
        a = np.random.default_rng(2 if i == 0 else 44).uniform(0, 1,
                                                               env.single_action_space.shape)
        a[-1] = 1.0
        out.append(a)
    return np.stack(out)


def test_warp_model_has_a_connect_per_target(fetch):
    bare, c = fetch.models.bare, c_twin(fetch, 'fetch')[0].model.ptr
    bs = fetch.suckers
    assert c.neq == N and bare.neq == 2 * N  # MuJoCo C's model unchanged
    assert list(bs.bodies) == [0, bare.body(FETCH_OBJECT).id]
    for k, e in enumerate(bs.eq):
        name = bare.equality(int(e)).name
        assert c.equality(int(e)).name == name  # the original ids kept
        e2 = bs.target_eq[k, 1]
        assert bare.equality(int(e2)).name == target_equality(name, FETCH_OBJECT)
        assert bare.eq_obj1id[e2] == bare.eq_obj1id[e] and bare.eq_obj2id[e] == 0
        assert bare.eq_obj2id[e2] == bare.body(FETCH_OBJECT).id
        assert np.array_equal(bare.eq_data[e2, :3], c.eq_data[e, :3])  # anchor in segment
        for f in ("eq_solref", "eq_solimp", "eq_type", "eq_active0"):
            assert np.array_equal(getattr(bare, f)[e2], getattr(c, f)[e]), f


def test_decisions_equal_c_suckers_object_in_one_world_floor_in_another(fetch):
    env = fetch
    physics, task = c_twin(env, 'fetch')
    bs, eq = env.suckers, env.suckers.eq
    obj = env.models.bare.body(FETCH_OBJECT).id
    env.reset(seed=2)
    rng = np.random.default_rng(5)
    seen = {"object": 0, "ground": 0, "release": 0, "pull_off": 0, "both": 0}
    for k in range(12):  # world 1 released 40 ms (2 steps) after its command
        a = _actions(env)
        if k >= 8:
            a[1, -1] = 0.0  # world 1 lets go of the floor
        a[2, -1] = 0.9 if rng.uniform() < 0.7 else 0.1  # world 2 armed, sometimes not
        if k == 6:  # world 0's object moved 3 cm (> 2 A_d) away: pulled off its sucker
            q = env.sim.get("qpos")
            q[0, env.world.physics.observer.objects[FETCH_OBJECT][1][0] + 2] -= 0.03
            env.sim.set_worlds("qpos", {0: q[0]})
        snaps = [snapshot(env, i) for i in range(env.num_envs)]
        env.step(a)
        for i, snap in enumerate(snaps):
            s = load_c(physics, snap, eq)
            task.before_step(a[i], physics)  # C: command + update on the same state
            w = bs.suckers[i]
            m = physics.model.ptr
            assert w.holding() == s.holding(), (k, i)
            assert np.array_equal(w.gain, s.gain) and np.array_equal(w.attached_to,
                                                                      s.attached_to)
            assert np.array_equal(bs.active[i], physics.data.ptr.eq_active[eq])
            assert np.array_equal(bs.data[i], m.eq_data[eq])
            assert np.array_equal(bs.solref[i], m.eq_solref[eq])
            assert np.array_equal(bs.obj2[i], m.eq_obj2id[eq])
            # the batch: each held sucker on its target's connect, every other one off
            act = env.sim.get("eq_active")[i]
            want = np.zeros_like(act)
            for j in np.flatnonzero(bs.active[i]):
                e = bs.target_eq[j, list(bs.bodies).index(bs.obj2[i, j])]
                want[e] = True
                np.testing.assert_allclose(env.sim.get_model("eq_data")[i, e], bs.data[i, j],
                                           rtol=1e-7, atol=1e-9)
                np.testing.assert_allclose(env.sim.get_model("eq_solref")[i, e],
                                           bs.solref[i, j], rtol=1e-7)
            assert np.array_equal(act, want), (k, i)
            before, after = snap["attached_to"] >= 0, s.attached_to >= 0
            new = after & ~before
            seen["object"] += int((new & (s.attached_to == obj)).sum())
            seen["ground"] += int((new & (s.attached_to == 0)).sum())
            gone = before & ~after
            seen["release"] += int((gone & (s.gain == 0)).sum())
            seen["pull_off"] += int((gone & (s.gain > 0)).sum())
        held = [set(bs.holding(i).values()) for i in range(env.num_envs)]
        seen["both"] += int(FETCH_OBJECT in held[0] and held[1] == {GROUND})
    print(f"fetch decisions equal to MuJoCo C's: {seen}")
    assert all(v > 0 for v in seen.values()), seen  # every kind of decision was checked


def _place_object(env, q, i, seg=3):
    """qpos of world ``i`` with the object 4 mm under sucker ``seg`` (world loaded)."""
    physics = env.world.physics
    env.world.load(env.world.read(env.sim), i)
    p = physics.sucker_positions()[0, seg - 1]
    qa = physics.observer.objects[FETCH_OBJECT][1][0]
    q = q.copy()
    q[qa:qa + 3] = p - [0.0, 0.0, physics.cfg.objects[0].size_m[0] + 0.004]
    return q


def test_object_held_in_one_world_leaves_the_others_bit_for_bit(fetch):
    env, sim = fetch, fetch.sim
    a = _actions(env)
    a[:, -1] = [0.0, 1.0, 0.0]

    def run(hold):
        env.reset(seed=[2, 2, 2])
        if hold:
            sim.set_worlds("qpos", {1: _place_object(env, sim.get("qpos")[1], 1)})
        for _ in range(4):
            env.step(a)
        out = {f: sim.get(f).copy() for f in ("qpos", "qvel", "eq_active")}
        out.update({f: sim.get_model(f).copy() for f in ("eq_data", "eq_solref")})
        return out

    ref, held = run(False), run(True)
    assert FETCH_OBJECT in env.suckers.holding(1).values()
    for f, v in held.items():
        assert np.array_equal(v[[0, 2]], ref[f][[0, 2]]), f
    assert held["eq_active"][1].any() and not ref["eq_active"].any()


def test_observation_and_reward_equal_the_gymnasium_env(fetch):
    env = fetch
    env.reset(seed=2)
    for _ in range(6):
        obs, rew, term, trunc, info = env.step(_actions(env))
    assert not (term | trunc).any()
    assert FETCH_OBJECT in env.suckers.holding(0).values()  # the grasp term counts
    assert GROUND in env.suckers.holding(1).values()
    gym_env = OctoGymEnv("fetch", n_segments=N, overrides=["arm.hinge_inertia=platform"])
    physics, task = gym_env.physics, gym_env.dm_env.task
    bs = env.suckers
    for i in range(env.num_envs):
        gym_env.reset(seed=2 + i)  # the objective's draws of world i
        d, m = physics.data, physics.model.ptr
        for f in ("qpos", "qvel", "act", "ctrl"):
            getattr(d, f)[:] = env.sim.get(f)[i]
        s, w = physics.suckers, bs.suckers[i]
        d.eq_active[bs.eq] = bs.active[i]
        m.eq_data[bs.eq], m.eq_solref[bs.eq] = bs.data[i], bs.solref[i]
        m.eq_obj2id[bs.eq] = bs.obj2[i]
        s.set_state(w.gain, w.attached_to)
        physics.forward()
        task.after_step(physics)
        g_obs = gym_env._flat(task.get_observation(physics))
        assert np.abs(obs[i] - g_obs).max() <= 2 * np.finfo(np.float32).eps * np.abs(g_obs).max()
        assert rew[i] == pytest.approx(task.get_reward(physics), rel=1e-5, abs=1e-7)
        assert info["reward_grasp"][i] == (0.3 if i == 0 else 0.0)
    gym_env.close()


def _rollout(env, gym_env, hold):
    """12 control steps (muscles 0.3) from seed 7 with the object placed 4 mm under sucker 3
    and the suckers armed (``hold``) or not: the largest |x_warp - x_c| / L over bodies
    (the object included) and steps, and the steps at which the object was held."""
    env.reset(seed=[7, 7])
    gym_env.reset(seed=7)
    q = _place_object(env, env.sim.get("qpos")[0], 0)
    env.sim.set_worlds("qpos", {0: q, 1: q})
    physics = gym_env.physics
    physics.data.qpos[:] = q
    physics.forward()
    a = np.full(env.single_action_space.shape, 0.3, np.float32)
    a[-1] = 1.0 if hold else 0.0
    worst, held = 0.0, 0
    for err, _ in lockstep(env, gym_env, a):
        worst = max(worst, err)
        held += FETCH_OBJECT in physics.suckers.holding().values()
    return worst, held


def test_fetch_rollout_with_the_object_held_follows_mujoco_c():
    env = WarpVectorEnv("fetch", num_envs=2, n_segments=N, device="cpu")
    gym_env = OctoGymEnv("fetch", n_segments=N)
    free, none = _rollout(env, gym_env, hold=False)
    dev, held = _rollout(env, gym_env, hold=True)
    print(f"fetch rollout: max |x_warp - x_c| / L = {free:.2g} free, {dev:.2g} with the "
          f"object held ({held} of 12 steps)")
    assert none == 0 and held == 12
    assert free < FREE_TOL, free
    assert dev < ROLLOUT_TOL, dev
    env.close()
    gym_env.close()
