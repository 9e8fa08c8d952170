"""The sucker rules over arrays with closed-form distances (octomj.sim.suckers.SuckerArrays, what
the Warp batch runs) against octomj.sim.suckers.Suckers (the same rules, MuJoCo's exact distances)
on the same states: the same attachments, releases and pull-offs, the same equality rows."""

import numpy as np
import pytest

from octomj import env as octo_env
from octomj.sim.suckers import MIN_DAMPING_RATIO, SuckerArrays, scale_solrefs


def _poses(d):
    return {k: getattr(d, k)[None].copy() for k in ("site_xpos", "geom_xpos", "xpos")} | {
        "geom_xmat": d.geom_xmat[None].copy(), "xmat": d.xmat[None].copy(),
        "time": np.array([d.time])}


def _load(arrays, s, m, d):
    """World 0 of ``arrays`` := the state of ``s`` (a Suckers) and its rows in model m."""
    eq = s.eq
    arrays.gain[0], arrays.target[0] = s.gain, s.attached_to
    arrays.eq_data[0], arrays.eq_solref[0] = m.eq_data[eq], m.eq_solref[eq]
    arrays.eq_obj2[0] = m.eq_obj2id[eq]


def test_scaled_solrefs_scale_stiffness_and_damping_by_the_gain():
    """k = 1/(tau zeta)^2 and b = 2/tau become gain k and gain b (to 1e-12), unless the
    time constant would fall below 2 dt (then tau = 2 dt, k kept) or the damping ratio below
    its floor (then zeta = the floor, tau from k)."""
    rng = np.random.default_rng(0)
    dt = 0.0025
    tau, zeta = rng.uniform(0.005, 0.05, 200), rng.uniform(0.3, 2.0, 200)
    gain = np.concatenate([rng.uniform(0.0, 3.0, 198), [1.0, 1e-3]])
    t, z = scale_solrefs(tau, zeta, gain, dt)
    k, b = 1.0 / (tau * zeta) ** 2, 2.0 / tau
    k2, b2 = 1.0 / (t * z) ** 2, 2.0 / t
    free = (2.0 / (gain * b) > 2.0 * dt) & (z > MIN_DAMPING_RATIO)
    np.testing.assert_allclose(k2[free], gain[free] * k[free], rtol=1e-12)
    np.testing.assert_allclose(b2[free], gain[free] * b[free], rtol=1e-12)
    capped = ~free & (z > MIN_DAMPING_RATIO)
    assert np.all(t[capped] == 2.0 * dt)
    np.testing.assert_allclose(k2[capped], gain[capped] * k[capped], rtol=1e-12)
    assert np.all(z >= MIN_DAMPING_RATIO) and np.all(t >= 2.0 * dt)
    assert (t[-2], z[-2]) == (tau[-2], zeta[-2])
    assert free.sum() > 20 and capped.sum() > 10


@pytest.mark.parametrize("task", ["crawl", "fetch"])
def test_batched_decisions_equal_the_suckers_class(task):
    """40 control steps of random actions (crawl: the floor; fetch: the floor and the
    object; every 10th step every bend turned 0.3 rad, tearing held suckers off),
    every step's sucker command and update made both ways on the same state."""
    # the platforms' slice inertia: the model these draws were chosen on to attach, release,
    # pull off and rescale (the rules compared do not depend on it)
    env = octo_env.load(task, seed=0, n_segments=4, overrides=["arm.hinge_inertia=platform"])
    physics = env.physics
    m, d = physics.model.ptr, physics.data.ptr
    spec = env.action_spec()
    actions = env.task.actions
    arrays = SuckerArrays(m, physics.cfg, 1)
    rng = np.random.default_rng(3)
    env.reset()
    seen = {"attach": 0, "release": 0, "pull_off": 0, "rescale": 0}
    for step in range(40):
        a = rng.uniform(spec.minimum, spec.maximum)
        values = np.clip(a, actions.minimum, actions.maximum)[actions.n_main:]
        s = physics.suckers
        if step % 10 == 9 and (s.attached_to >= 0).any():  # tear the held suckers off
            o = physics.observer
            d.qpos[o.q["alpha"]] += 0.3  # every arm bent away from its anchors
            physics.forward()
        _load(arrays, s, m, d)
        before, gain_before = s.attached_to.copy(), s.gain.copy()
        gains = np.where(values >= actions.sucker_threshold, values * s.cfg.gain, 0.0)
        actions.apply_suckers(values, physics)  # Suckers.command + update, MuJoCo C
        arrays.command(np.array([0]), gains[None, :, None], time=np.array([d.time]))
        arrays.update(np.array([0]), _poses(d))
        assert np.array_equal(arrays.gain[0], s.gain), step
        assert np.array_equal(arrays.target[0], s.attached_to), step
        active, data, solref, obj2 = arrays.rows([0])
        eq = s.eq.ravel()
        assert np.array_equal(active[0], d.eq_active[eq].astype(bool)), step
        np.testing.assert_allclose(data[0], m.eq_data[eq], rtol=0, atol=1e-15)
        np.testing.assert_allclose(solref[0], m.eq_solref[eq], rtol=1e-15)
        assert np.array_equal(obj2[0], m.eq_obj2id[eq])
        new, gone = (s.attached_to >= 0) & (before < 0), (before >= 0) & (s.attached_to < 0)
        seen["attach"] += int(new.sum())
        seen["release"] += int((gone & (s.gain == 0)).sum())
        seen["pull_off"] += int((gone & (s.gain > 0)).sum())
        seen["rescale"] += int(((before >= 0) & (s.attached_to >= 0)
                                & (gain_before != s.gain)).sum())
        env.step(a)
    print(f"{task}: batched sucker decisions equal to Suckers': {seen}")
    assert all(seen.values()), seen


def test_an_object_shape_without_a_closed_form_is_refused_by_name():
    from octomj.config import load_config
    from octomj.mjcf_builder import build_model
    cfg = load_config(overrides={"robot": "arm", "arm.n_segments": 3, "objects": [
        {"name": "box", "shape": "box", "size_m": [0.02, 0.02, 0.02], "pos_m": [0.1, 0, 0.02]}]})
    with pytest.raises(ValueError, match="sucker_decisions='host'"):
        SuckerArrays(build_model(cfg), cfg, 2)
