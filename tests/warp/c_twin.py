"""MuJoCo C twins of Warp worlds for the sucker tests: a C physics of the same task and
configuration, and the copy of a world's state and sucker bookkeeping between the two."""

from __future__ import annotations

import numpy as np

from octomj.env import OctoTask, env_task
from octomj.env.physics import make_physics

STATE = ("qpos", "qvel", "act", "ctrl")


def c_twin(env, task_name: str):
    """A MuJoCo C Physics (with the engine plugins) of the env's configuration, and a task
    whose action map runs on it (``Suckers.command`` + ``update``, as the C environment)."""
    physics = make_physics(env_task(task_name), env.cfg)
    task = OctoTask(env_task(task_name).env.objective())
    task.action_spec(physics)
    return physics, task


def snapshot(env, i: int) -> dict:
    """World i's state and sucker bookkeeping (with the second bodies where kept)."""
    s, b = env.suckers.suckers[i], env.suckers
    snap = {"gain": s.gain.copy(), "attached_to": s.attached_to.copy(),
            "releasing": s.releasing(),
            "active": b.active[i].copy(), "data": b.data[i].copy(),
            "solref": b.solref[i].copy(),
            **{f: env.sim.get(f)[i].copy() for f in STATE}, "time": env.sim.time()[i]}
    if hasattr(b, "obj2"):
        snap["obj2"] = b.obj2[i].copy()
    return snap


def load_c(physics, snap: dict, eq):
    """A snapshot's state and sucker bookkeeping into the C ``physics``; its Suckers."""
    d, m = physics.data.ptr, physics.model.ptr
    for f in STATE:
        getattr(d, f)[:] = snap[f]
    d.time = float(snap["time"])
    s = physics.reset_suckers()
    d.eq_active[eq] = snap["active"]
    m.eq_data[eq], m.eq_solref[eq] = snap["data"], snap["solref"]
    if "obj2" in snap:
        m.eq_obj2id[eq] = snap["obj2"]
    s.set_state(snap["gain"], snap["attached_to"], snap["releasing"])  # reads the rows
    physics.forward()
    return s


def lockstep(env, gym_env, a, steps: int = 12):
    """``steps`` control steps of action ``a`` in both worlds of the Warp vector env ``env``
    and in the Gymnasium env ``gym_env`` (MuJoCo C), started from the same state: asserts
    at every step the same suckers held and the two Warp worlds identical, and yields each
    step's largest |x_warp - x_c| / L over bodies and the C env's observation."""
    sl = env.observation_slices["sucker_attached"]
    for _ in range(steps):
        obs, *_ = env.step(np.stack([a, a]))
        g_obs, *_ = gym_env.step(a)
        assert np.array_equal(obs[0, sl], g_obs[sl])  # the same suckers hold
        assert np.array_equal(obs[0], obs[1])  # worlds identical
        if env.suckers is not None:
            assert env.suckers.holding(0) == gym_env.physics.suckers.holding()
        env.world.load(env.world.read(env.sim), 0)  # Warp's xpos lag a step: recompute
        err = np.linalg.norm(env.world.data.xpos - gym_env.physics.data.xpos, axis=1)
        yield float(err.max() / env.cfg.arm.length_m), g_obs
