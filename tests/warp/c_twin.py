"""MuJoCo C twins of Warp worlds for the sucker tests: a C physics of the same task and
configuration, and the copy of a world's state and sucker bookkeeping between the two."""

from __future__ import annotations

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
    s.set_state(snap["gain"], snap["attached_to"])
    d.eq_active[eq] = snap["active"]
    m.eq_data[eq], m.eq_solref[eq] = snap["data"], snap["solref"]
    if "obj2" in snap:
        m.eq_obj2id[eq] = snap["obj2"]
    physics.forward()
    return s
