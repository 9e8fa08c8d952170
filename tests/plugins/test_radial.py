"""The reduced arm's radial piston (octomj.radial): forces on the strut by virtual work.

With R_t = R_t0 sqrt(h0/h) the radial muscle force F, the spring K_r (R - R_o) and the damper
C_r Rdot act on the strut as generalized forces Q = F dR/dh. Checked here against oracles
that do not use the plugin's formulas: finite differences of the potential and of the
radius map (octomj.kinematics), power balance, energy decay of a passive arm, and the
radius-joint form of the paper on the same slow elongation.
"""

from dataclasses import replace

import mujoco
import numpy as np
import pytest

from octomj import kinematics as kin
from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import build_model
from octomj.model.params import segment_params

from .conftest import plugin_part

DRY = ["robot='arm'", "arm.n_segments=5", "gravity=0", "hydrodynamics.enabled=false",
       "buoyancy.enabled=false"]


@pytest.fixture(scope="module")
def arm():
    cfg = load_config(overrides=DRY)
    return cfg, build_model(cfg)


def _random_struts(model, rng, spread=0.25):
    idx = kin.ArmIndex.from_model(model, 1)
    qpos = model.qpos0.copy()
    qpos[idx.strut] *= rng.uniform(1 - spread, 1 + spread, idx.n)
    qpos[idx.bend_u] = rng.uniform(-0.3, 0.3, idx.n)
    qpos[idx.bend_v] = rng.uniform(-0.3, 0.3, idx.n)
    return idx, qpos


def _radial_potential(cfg, model, qpos) -> float:
    """1/2 K_r (R_t - R_o)^2 summed over the segments, radii from octomj.kinematics."""
    sp = segment_params(cfg)
    top, _ = kin.segment_radii(model, qpos)
    return float(0.5 * np.sum(sp.radial_stiffness * (top[0] - sp.radial_rest) ** 2))


def test_radial_spring_is_the_gradient_of_its_potential(arm):
    """Q_h = -dU/dh with U = 1/2 K_r (R(h) - R_o)^2; central differences, rel. error < 1e-6."""
    cfg, model = arm
    data = mujoco.MjData(model)
    rng = np.random.default_rng(0)
    for _ in range(5):
        idx, qpos = _random_struts(model, rng)
        data.qpos[:], data.qvel[:], data.ctrl[:] = qpos, 0.0, 0.0
        mujoco.mj_forward(model, data)
        got = plugin_part(data)[model.jnt_dofadr[[model.joint(nm.strut(1, j)).id
                                                   for j in range(1, idx.n + 1)]]]
        want = np.empty(idx.n)
        for k, adr in enumerate(idx.strut):
            eps = 1e-6 * qpos[adr]
            up, down = qpos.copy(), qpos.copy()
            up[adr] += eps
            down[adr] -= eps
            want[k] = -(_radial_potential(cfg, model, up)
                        - _radial_potential(cfg, model, down)) / (2 * eps)
        assert np.abs(want).max() > 0
        np.testing.assert_allclose(got, want, rtol=1e-6, atol=1e-9 * np.abs(want).max())


def test_radial_muscle_does_the_virtual_work_of_its_force(arm):
    """MuJoCo's part (gear dR/dh at h0) plus the plugin's remainder is F dR/dh at the current
    h: the power Q . qdot equals F dR/dt, dR/dt by differencing the radius map."""
    cfg, model = arm
    data = mujoco.MjData(model)
    radial = [model.actuator(nm.radial(1, j)).id for j in range(1, 6)]
    rng = np.random.default_rng(1)
    for _ in range(5):
        idx, qpos = _random_struts(model, rng)
        qvel = np.zeros(model.nv)
        dofs = model.jnt_dofadr[[model.joint(nm.strut(1, j)).id for j in range(1, 6)]]
        qvel[dofs] = rng.normal(0.0, 0.05, 5)
        ctrl = np.zeros(model.nu)
        ctrl[radial] = rng.uniform(0.1, 1.0, 5)
        forces = []
        for c in (np.zeros(model.nu), ctrl):
            data.qpos[:], data.qvel[:], data.ctrl[:] = qpos, qvel, c
            mujoco.mj_forward(model, data)
            forces.append(plugin_part(data) + data.qfrc_actuator)
        q_muscle = forces[1] - forces[0]  # the radial muscles' generalized force alone
        f = model.actuator_gainprm[radial, 0] * ctrl[radial]  # N, negative = squeezing
        eps = 1e-7
        r_up = kin.segment_radii(model, qpos + eps * _qpos_rate(model, qvel))[0][0]
        r_dn = kin.segment_radii(model, qpos - eps * _qpos_rate(model, qvel))[0][0]
        rdot = (r_up - r_dn) / (2 * eps)
        np.testing.assert_allclose(q_muscle @ qvel, f @ rdot, rtol=1e-6)
        # squeezing (F < 0) lengthens: the struts are pushed outwards
        assert np.all(q_muscle[dofs] > 0)


def _qpos_rate(model, qvel):
    """qpos velocity for a model of hinges and slides only (nq == nv)."""
    assert model.nq == model.nv
    return qvel


def test_radial_damper_dissipates_c_r_rdot_squared(arm):
    """Power of every strut damper (joint damping + plugin) equals
    -sum((C_s + 4 C_l) hdot^2 + C_r Rdot^2) with Rdot from the radius map."""
    cfg, model = arm
    sp = segment_params(cfg)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(2)
    idx, qpos = _random_struts(model, rng)
    dofs = model.jnt_dofadr[[model.joint(nm.strut(1, j)).id for j in range(1, 6)]]
    qvel = np.zeros(model.nv)
    qvel[dofs] = rng.normal(0.0, 0.1, 5)
    data.qpos[:], data.qvel[:], data.ctrl[:] = qpos, 0.0, 0.0
    mujoco.mj_forward(model, data)
    at_rest = plugin_part(data)  # the radial spring alone
    data.qvel[:] = qvel
    mujoco.mj_forward(model, data)
    damper_power = (data.qfrc_damper + plugin_part(data) - at_rest) @ qvel
    eps = 1e-7
    rdot = (kin.segment_radii(model, qpos + eps * qvel)[0][0]
            - kin.segment_radii(model, qpos - eps * qvel)[0][0]) / (2 * eps)
    hdot = qvel[dofs]
    want = -np.sum((sp.strut_damping + 4 * sp.long_damping) * hdot**2
                   + sp.radial_damping * rdot**2)
    assert damper_power == pytest.approx(want, rel=1e-6)


def test_passive_arm_energy_only_decreases():
    """No water, no gravity, no activation: from a strained, bent and moving state the
    energy (kinetic + joint springs + the radial springs' potential) never rises by more
    than 1e-9 of its start between samples (RK4 at 0.25 ms), and falls by > 50 % in 1 s."""
    cfg = load_config(overrides=DRY + ["sim.integrator='rk4'", "sim.timestep_s=0.00025"])
    model = build_model(cfg)
    model.opt.enableflags |= mujoco.mjtEnableBit.mjENBL_ENERGY
    data = mujoco.MjData(model)
    idx, qpos = _random_struts(model, np.random.default_rng(3), spread=0.15)
    data.qpos[:] = qpos
    data.qvel[:] = np.random.default_rng(4).normal(0.0, 0.05, model.nv)
    energies = []
    for k in range(4000):
        if k % 20 == 0:
            mujoco.mj_forward(model, data)
            energies.append(data.energy.sum() + _radial_potential(cfg, model, data.qpos))
        mujoco.mj_step(model, data)
    e = np.array(energies)
    assert np.all(np.diff(e) <= 1e-9 * e[0]), np.diff(e).max() / e[0]
    assert e[-1] < 0.5 * e[0]


def _elongation(overrides, level: float, steps: int, plugins: int | None = None) -> float:
    """Relative arm length change of a dry arm after ``steps`` steps at radial activation
    ``level`` on every segment (``plugins``: the plugin count the model must have)."""
    model = build_model(load_config(overrides=DRY + list(overrides)))
    if plugins is not None:
        assert model.nplugin == plugins
    data = mujoco.MjData(model)
    idx = kin.ArmIndex.from_model(model, 1)
    for j in range(1, idx.n + 1):
        data.ctrl[model.actuator(nm.radial(1, j)).id] = level
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return float(np.sum(data.qpos[idx.strut]) / np.sum(idx.nominal_struts) - 1.0)


def test_both_forms_agree_on_a_slow_elongation():
    """Constant radial activation 0.4 on every segment, in air without gravity, settled for
    3 s: the reduced arm's length against the paper's radius-joint form (volume held by the
    solver) within 1 % of the nominal length (measured: 0.35 %, docs/model.md)."""
    lengths = {form: _elongation([f"volume.mode='{form}'", "arm.n_segments=10"], 0.4, 3000)
               for form in ("exact", "constraint")}
    assert lengths["exact"] > 0.1  # it does elongate
    assert abs(lengths["exact"] - lengths["constraint"]) < 0.01, lengths  # of the nominal


def test_linear_radial_forces_need_no_plugin_and_agree_at_small_strains():
    """``volume.radial_forces = 'linear'``: the radial terms as joint terms at the nominal
    pose, no plugin. At the nominal pose both forms give the same strut force; a small
    radial activation (0.05) elongates both alike within 3 % of the elongation (measured
    +14.8 / +17.3 % at activation 0.4, +31.4 / +43.3 % at full: linear is approximate)."""
    results = {rf: _elongation([f"volume.radial_forces='{rf}'"], 0.05, 1200,
                               plugins=1 if rf == "exact" else 0) for rf in ("exact", "linear")}
    assert results["exact"] > 0.005
    assert results["linear"] == pytest.approx(results["exact"], rel=0.03)
