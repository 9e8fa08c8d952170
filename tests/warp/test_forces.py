"""The Warp kernels against the C plugins, state by state (float32 against float64).

Tolerance: float32 has a relative resolution of 6e-8; the generalized forces sum up to ~170
body wrenches (torques about the subtree centre of mass, lever arms ~0.3 m) per dof, so a
relative error of a few 1e-7 is rounding. We require 2e-5 of the largest entry (measured:
<= 3e-7 on 8 random states, docs/performance.md).
"""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
import warp as wp

from octomj.warp.forces import PassiveForces
from octomj.warp.model import force_params, split_plugins, topology
from plugins import oracle  # tests/plugins (tests/ is on sys.path)
from plugins.conftest import plugin_part, randomize, rel_err

import mujoco_warp as mjw

TOL = 2e-5
N = 6


def _states(models, seed=0):
    mc = models.c
    rng = np.random.default_rng(seed)
    dc = mujoco.MjData(mc)
    out = []
    for _ in range(N):
        randomize(mc, dc, rng)
        mujoco.mj_forward(mc, dc)
        d2 = mujoco.MjData(mc)
        d2.qpos[:], d2.qvel[:], d2.ctrl[:] = dc.qpos, dc.qvel, dc.ctrl
        mujoco.mj_forward(mc, d2)
        out.append(d2)
    return out


@pytest.fixture(scope="module")
def evaluated(swim_models):
    mjm = swim_models.bare
    topo = topology(mjm)
    forces = PassiveForces(mjm, topo, force_params(mjm, swim_models.configs, topo), "cpu")
    states = _states(swim_models)
    m = mjw.put_model(mjm)
    d = mjw.put_data(mjm, mujoco.MjData(mjm), nworld=N)
    d.qpos.assign(np.array([s.qpos for s in states], np.float32))
    d.qvel.assign(np.array([s.qvel for s in states], np.float32))
    d.ctrl.assign(np.array([s.ctrl for s in states], np.float32))
    mjw.fwd_position(m, d)
    mjw.fwd_velocity(m, d)
    qfrc = wp.zeros((N, mjm.nv), dtype=float)
    forces.compute(d, qfrc)
    return forces, states, qfrc.numpy(), forces.seg_force.numpy()


def test_plugins_removed(swim_models):
    xml, configs = split_plugins(swim_models.xml)
    assert "<extension" not in xml and set(configs) >= {"octomj.hydrodynamics",
                                                       "octomj.buoyancy", "octomj.radial"}
    assert swim_models.bare.nplugin == 0 and swim_models.c.nplugin == 3


def test_generalized_forces_equal_c_plugins(evaluated):
    _, states, qfrc, _ = evaluated
    errs = [rel_err(qfrc[i], plugin_part(s)) for i, s in enumerate(states)]
    assert max(errs) < TOL, errs


def test_segment_forces_per_body_equal_oracle(evaluated, swim_models):
    """Per segment (the force its two end bodies share): drag + lift + buoyancy against the
    independent numpy oracle of the plugin tests."""
    forces, states, _, seg_force = evaluated
    cfg = swim_models.cfg
    segs = oracle.topology(swim_models.c)
    g = np.asarray(swim_models.c.opt.gravity)
    worst = 0.0
    for i, s in enumerate(states):
        ref = []
        for seg in segs:
            drag, lift, *_ = oracle.segment_flow_forces(swim_models.c, s, cfg, seg)
            ref.append(drag + lift - cfg.water.density_kg_m3 * oracle.volume(seg, s.qpos) * g)
        ref = np.array(ref)
        scale = np.abs(ref).max()
        worst = max(worst, float(np.abs(seg_force[i] - ref).max() / scale))
    assert worst < TOL, worst
