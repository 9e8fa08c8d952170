"""The octomj force plugins against a numpy oracle and against physics they must obey."""

from __future__ import annotations

import copy
import math
from dataclasses import replace

import mujoco
import mujoco.rollout
import numpy as np
import pytest

import octomj.plugins as plugins
from octomj import mjcf_builder
from octomj.model import scene
from octomj.config import Config
from octomj.plugins import build as plugin_build

from . import oracle
from .conftest import falling_arm_xml, plugin_part, randomize, rel_err, small_config

TOL = 1e-9


def body_volume(cfg: Config) -> dict[str, float]:
    return {"body": 4.0 / 3.0 * math.pi * cfg.body.radius_m**3} if cfg.robot == "octopus" else {}


def check_against_oracle(m, d, cfg, tol=TOL):
    mujoco.mj_forward(m, d)
    got = plugin_part(d)
    want = oracle.plugin_qfrc(m, d, cfg, body_volume(cfg))
    assert np.max(np.abs(want)) > 0
    assert rel_err(got, want) < tol, rel_err(got, want)


# ------------------------------------------------------------------------- build and load


def test_build_is_cached_and_hashed():
    p1 = plugin_build.build_library()
    mtime = p1.stat().st_mtime_ns
    p2 = plugin_build.build_library()
    assert p1 == p2 and p2.stat().st_mtime_ns == mtime
    assert plugin_build.is_up_to_date()
    assert (p1.parent / (p1.name + ".sha256")).read_text().strip() == plugin_build.source_hash()


def test_compiler_error_is_one_clear_paragraph(tmp_path, monkeypatch):
    src = tmp_path / "src"
    src.mkdir()
    (src / "bad.c").write_text("int f(void) { return undefined_thing; }\n")
    monkeypatch.setattr(plugin_build, "SRC", src)
    monkeypatch.setattr(plugin_build, "BUILD_DIR", tmp_path / "_build")
    with pytest.raises(plugin_build.PluginBuildError) as err:
        plugin_build.build_library()
    text = str(err.value)
    assert "\n" not in text and "undefined_thing" in text and "cannot build" in text
    assert not list((tmp_path / "_build").glob("*.so"))


def test_load_twice_is_harmless():
    assert plugins.load() == plugins.load()


def test_attach_declares_the_enabled_instances():
    cfg = small_config()
    xml = mjcf_builder.build_spec(cfg).to_xml()
    for name in (plugins.HYDRODYNAMICS, plugins.BUOYANCY, plugins.ISOVOLUME):
        assert f'plugin="{name}"' in xml
    off = replace(
        cfg, hydrodynamics=replace(cfg.hydrodynamics, enabled=False),
        buoyancy=replace(cfg.buoyancy, enabled=False),
        volume=replace(cfg.volume, mode="constraint"),
    )
    assert mjcf_builder.build_model(off).nplugin == 0
    conf = plugins.plugin_configs(replace(cfg, water=replace(cfg.water, density_kg_m3=0.1 + 0.2)))
    assert float(conf[plugins.HYDRODYNAMICS]["rho_water"]) == 0.1 + 0.2


# ------------------------------------------------------------------------- oracle


@pytest.mark.parametrize("variant", ["default", "table", "single_arm", "no_activation_dyn",
                                     "reduced", "reduced_single_arm"])
def test_forces_equal_oracle_on_random_states(variant):
    cfg = small_config()
    if variant.startswith("reduced"):  # radii from the struts, the radial plugin instead
        cfg = replace(cfg, volume=replace(cfg.volume, mode="exact"))
        variant = variant.removeprefix("reduced").lstrip("_") or "default"
    if variant == "table":
        cfg = replace(cfg, hydrodynamics=replace(
            cfg.hydrodynamics, table_theta_deg=(0.0, 20.0, 45.0, 70.0, 90.0),
            table_cd=(0.05, 0.2, 0.6, 1.0, 1.25), table_cl=(0.0, 0.3, 0.5, 0.3, 0.05)))
    elif variant == "single_arm":
        cfg = replace(cfg, robot="arm")
    elif variant == "no_activation_dyn":
        mus = cfg.muscles
        cfg = replace(cfg, muscles=replace(
            mus, longitudinal=replace(mus.longitudinal, activation_time_s=0.0)))
    m = mjcf_builder.build_model(cfg)
    assert m.nplugin == 3
    d = mujoco.MjData(m)
    rng = np.random.default_rng(1)
    for _ in range(5):
        randomize(m, d, rng)
        check_against_oracle(m, d, cfg)


@pytest.mark.parametrize("which", ["hydrodynamics", "buoyancy", "isovolume", "radial"])
def test_each_plugin_alone_equals_oracle(which):
    cfg = small_config()
    mode = {"isovolume": "penalty", "radial": "exact"}.get(which, "off")
    cfg = replace(
        cfg,
        hydrodynamics=replace(cfg.hydrodynamics, enabled=which == "hydrodynamics"),
        buoyancy=replace(cfg.buoyancy, enabled=which == "buoyancy"),
        volume=replace(cfg.volume, mode=mode),
    )
    m = mjcf_builder.build_model(cfg)
    assert m.nplugin == 1
    d = mujoco.MjData(m)
    rng = np.random.default_rng(2)
    for _ in range(3):
        randomize(m, d, rng)
        check_against_oracle(m, d, cfg)


def test_wrench_accumulation_equals_mj_applyFT():
    """The leaf-to-root wrench sum projected on cdof is mj_applyFT, force by force."""
    cfg = small_config()
    cfg = replace(cfg, hydrodynamics=replace(cfg.hydrodynamics, enabled=False),
                  volume=replace(cfg.volume, mode="off"))
    m = mjcf_builder.build_model(cfg)
    d = mujoco.MjData(m)
    randomize(m, d, np.random.default_rng(3))
    mujoco.mj_forward(m, d)
    ref = np.zeros(m.nv)
    g = np.array(m.opt.gravity)
    rho = cfg.water.density_kg_m3
    for seg in oracle.topology(m):
        f = -rho * oracle.volume(seg, d.qpos) * g
        for b in (seg.pbody, seg.body):  # half at each end of the segment
            mujoco.mj_applyFT(m, d, 0.5 * f, np.zeros(3), d.xpos[b], b, ref)
    b = m.body("body").id
    mujoco.mj_applyFT(m, d, -rho * body_volume(cfg)["body"] * g, np.zeros(3), d.xipos[b], b, ref)
    assert rel_err(plugin_part(d), ref) < 1e-12


def test_every_rk4_stage_equals_oracle():
    """mjcb_control runs after mj_passive (plugins included) at every RK4 stage; in MuJoCo
    4.0.1 mjcb_passive runs *before* the plugins, so it cannot see their forces."""
    cfg = small_config(sim=replace(Config().sim, integrator="rk4"))
    m = mjcf_builder.build_model(cfg)
    d = mujoco.MjData(m)
    randomize(m, d, np.random.default_rng(4))
    stages = []

    def record(m_, d_):
        stages.append((d_.qpos.copy(), d_.qvel.copy(), d_.act.copy(), d_.ctrl.copy(),
                       plugin_part(d_).copy()))

    mujoco.set_mjcb_control(record)
    try:
        for _ in range(2):
            mujoco.mj_step(m, d)
    finally:
        mujoco.set_mjcb_control(None)
    assert len(stages) == 8
    assert not np.allclose(stages[0][0], stages[1][0])  # the stages differ
    scratch = mujoco.MjData(m)
    for qpos, qvel, act, ctrl, got in stages:
        scratch.qpos[:], scratch.qvel[:], scratch.act[:], scratch.ctrl[:] = qpos, qvel, act, ctrl
        mujoco.mj_forward(m, scratch)
        want = oracle.plugin_qfrc(m, scratch, cfg, body_volume(cfg))
        assert rel_err(got, want) < TOL


# ------------------------------------------------------------------------- physics


def _still_arm(cfg):
    """One straight still arm on the free body, hydrodynamics only, no body damping."""
    cfg = replace(
        cfg, arms=replace(cfg.arms, count=1), gravity=0.0,
        body=replace(cfg.body, linear_damping_n_s_per_m=0.0, angular_damping_n_m_s=0.0),
        buoyancy=replace(cfg.buoyancy, enabled=False), volume=replace(cfg.volume, mode="off"),
    )
    m = mjcf_builder.build_model(cfg)
    return cfg, m


def _total_force(cfg, current):
    cfg = replace(cfg, water=replace(cfg.water, current_m_s=tuple(current)))
    cfg, m = _still_arm(cfg)
    d = mujoco.MjData(m)
    mujoco.mj_forward(m, d)
    # the free joint's translational dofs carry the total force on the whole tree
    adr = m.joint("body_free").dofadr[0]
    return m, d, plugin_part(d)[adr:adr + 3].copy(), plugin_part(d).copy()


def _segment_axes(m, d):
    return [(d.xpos[s.body] - d.xpos[s.pbody], oracle.radii(s, d.qpos)) for s in oracle.topology(m)]


def test_drag_opposes_flow_and_lift_is_perpendicular():
    cfg = small_config()
    current = np.array([0.05, 0.02, -0.04])
    m, d, F, _ = _total_force(cfg, current)
    U = -current  # the arm is still: it moves at -current through the water
    u = U / np.linalg.norm(U)
    drag_expected = lift_expected = 0.0
    for axis, (rt, rb) in _segment_axes(m, d):
        length = np.linalg.norm(axis)
        e = axis / length
        cos_t, sin_t = abs(u @ e), np.linalg.norm(np.cross(u, e))
        assert 0.2 < sin_t < 0.98  # a generic incidence
        q = 0.5 * cfg.water.density_kg_m3 * (rt + rb) * length * (U @ U)
        drag_expected += q * (cfg.hydrodynamics.cf + cfg.hydrodynamics.cd90 * sin_t**3)
        lift_expected += q * cfg.hydrodynamics.cd90 * sin_t**2 * cos_t
    along = F @ u
    perp = F - along * u
    assert along < 0  # drag opposes the relative velocity
    assert abs(-along - drag_expected) < 1e-10 * drag_expected
    assert abs(np.linalg.norm(perp) - lift_expected) < 1e-10 * lift_expected
    # flow reversed: both flip
    _, _, F_rev, q_rev = _total_force(cfg, -current)
    _, _, _, q_fwd = _total_force(cfg, current)
    assert rel_err(F_rev, -F) < 1e-12 and rel_err(q_rev, -q_fwd) < 1e-12
    # no flow: nothing
    _, _, F0, q0 = _total_force(cfg, np.zeros(3))
    assert np.all(q0 == 0.0)


def test_drag_plus_lift_is_crossflow_normal_force():
    cfg = small_config(hydrodynamics=replace(Config().hydrodynamics, cf=0.0))
    current = np.array([-0.03, 0.06, 0.02])
    m, d, F, _ = _total_force(cfg, current)
    U = -current
    expected = np.zeros(3)
    for axis, (rt, rb) in _segment_axes(m, d):
        length = np.linalg.norm(axis)
        e = axis / length
        Un = U - (U @ e) * e
        A = (rt + rb) * length
        expected += -0.5 * cfg.water.density_kg_m3 * cfg.hydrodynamics.cd90 * A * np.linalg.norm(Un) * Un
    assert rel_err(F, expected) < 1e-12


def test_terminal_speed_broadside_with_buoyancy():
    xml, info = falling_arm_xml()
    cfg = Config()
    cfg = replace(cfg, volume=replace(cfg.volume, mode="off"))
    spec = mujoco.MjSpec.from_string(xml)
    plugins.attach(spec, cfg)
    m = spec.compile()
    assert m.nplugin == 2
    d = mujoco.MjData(m)
    rho_w, g = cfg.water.density_kg_m3, 9.81
    net_weight = (info["total_mass"] - rho_w * sum(info["volumes"])) * g
    coeff = 0.5 * rho_w * (cfg.hydrodynamics.cf + cfg.hydrodynamics.cd90) * sum(info["areas"])
    v_terminal = math.sqrt(net_weight / coeff)
    tau = v_terminal / (net_weight / info["total_mass"])  # v(t) = v_t tanh(t / tau)
    nstep = int(6 * tau / m.opt.timestep)
    for _ in range(nstep):
        mujoco.mj_step(m, d)
    v = d.qvel[m.joint("drop").dofadr[0]]
    assert abs(v - v_terminal) < 0.02 * v_terminal, (v, v_terminal)
    assert abs(v - v_terminal) < 1e-3 * v_terminal, (v, v_terminal)
    # the arm stayed straight and unloaded, so the prediction's assumptions held
    assert np.allclose(d.qpos[1:], m.qpos0[1:], atol=1e-9)


# ------------------------------------------------------------------------- robustness


def test_xml_round_trip_gives_identical_forces():
    """Plugin attributes survive to_xml() exactly. MuJoCo's XML writer rounds the geometry
    (~1e-7 relative), so the first reload matches to that level and its oracle to 1e-9;
    a second round trip is then exact."""
    cfg = small_config()
    spec = mjcf_builder.build_spec(cfg)
    m1 = spec.compile()
    xml = spec.to_xml()
    m2 = mujoco.MjModel.from_xml_string(xml)
    assert m2.nplugin == m1.nplugin == 3
    assert bytes(m1.plugin_attr) == bytes(m2.plugin_attr)
    spec3 = mujoco.MjSpec.from_string(xml)
    m3 = spec3.compile()
    m3 = mujoco.MjModel.from_xml_string(spec3.to_xml())
    ds = [mujoco.MjData(mm) for mm in (m1, m2, m3)]
    rng = np.random.default_rng(5)
    randomize(m1, ds[0], rng)
    for dd in ds[1:]:
        for f in ("qpos", "qvel", "ctrl", "act"):
            getattr(dd, f)[:] = getattr(ds[0], f)
    for mm, dd in zip((m1, m2, m3), ds):
        mujoco.mj_forward(mm, dd)
    f1, f2, f3 = (plugin_part(dd) for dd in ds)
    assert rel_err(f2, f1) < 1e-4
    assert np.array_equal(f2, f3)
    want = oracle.plugin_qfrc(m2, ds[1], cfg, body_volume(cfg))
    assert rel_err(f2, want) < TOL


def test_two_models_with_different_parameters_do_not_interfere():
    cfg_a = small_config()
    cfg_b = small_config(
        water=replace(Config().water, density_kg_m3=900.0, current_m_s=(-0.1, 0.0, 0.05)),
        hydrodynamics=replace(Config().hydrodynamics, cd90=2.0, cf=0.1),
        volume=replace(Config().volume, mode="both", bulk_modulus_pa=3e5, k_l=5.0, k_r=0.5),
    )
    ma, mb = mjcf_builder.build_model(cfg_a), mjcf_builder.build_model(cfg_b)
    da, db = mujoco.MjData(ma), mujoco.MjData(mb)
    rng = np.random.default_rng(6)
    randomize(ma, da, rng)
    for f in ("qpos", "qvel", "ctrl", "act"):
        getattr(db, f)[:] = getattr(da, f)
    for _ in range(2):
        check_against_oracle(ma, da, cfg_a)
        check_against_oracle(mb, db, cfg_b)
    assert not np.allclose(plugin_part(da), plugin_part(db))


def test_copies_and_rollout_threads_match_serial():
    cfg = small_config()
    m = mjcf_builder.build_model(cfg)
    d = mujoco.MjData(m)
    rng = np.random.default_rng(7)
    randomize(m, d, rng, scale=0.3)
    d2 = copy.copy(d)
    d3 = mujoco.MjData(m)
    mujoco.mj_copyData(d3, m, d)
    for dd in (d, d2, d3):
        for _ in range(5):
            mujoco.mj_step(m, dd)
    assert np.array_equal(d.qpos, d2.qpos) and np.array_equal(d.qpos, d3.qpos)
    del d2, d3

    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    nbatch, nstep = 4, 20
    states = []
    for _ in range(nbatch):
        randomize(m, d, rng, scale=0.3)
        s = np.zeros(mujoco.mj_stateSize(m, spec))
        mujoco.mj_getState(m, d, s, spec)
        states.append(s)
    init = np.array(states)
    ctrl = rng.uniform(0, 1, size=(nbatch, nstep, m.nu))
    serial, _ = mujoco.rollout.rollout(m, mujoco.MjData(m), init, ctrl)
    threaded, _ = mujoco.rollout.rollout(m, [mujoco.MjData(m) for _ in range(2)], init, ctrl)
    assert np.array_equal(serial, threaded)
    # and the same as stepping by hand
    mujoco.mj_setState(m, d, init[0], spec)
    for k in range(nstep):
        d.ctrl[:] = ctrl[0, k]
        mujoco.mj_step(m, d)
    s = np.zeros(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, s, spec)
    assert np.array_equal(s, serial[0, -1])


def test_bulk_term_is_the_gradient_of_its_potential():
    """Finite differences of 1/2 (K/V0) (V - V0)^2 over the strut and radius dofs."""
    cfg = small_config(
        hydrodynamics=replace(Config().hydrodynamics, enabled=False),
        buoyancy=replace(Config().buoyancy, enabled=False),
        volume=replace(Config().volume, mode="penalty", bulk_modulus_pa=2e5, k_l=0.0, k_r=0.0),
    )
    m = mjcf_builder.build_model(cfg)
    d = mujoco.MjData(m)
    randomize(m, d, np.random.default_rng(8))
    mujoco.mj_forward(m, d)
    got = plugin_part(d).copy()
    segs = oracle.topology(m)
    K = cfg.volume.bulk_modulus_pa

    def energy(qpos):
        return sum(0.5 * K / oracle.volume(s, m.qpos0) * (oracle.volume(s, qpos) - oracle.volume(s, m.qpos0)) ** 2
                   for s in segs)

    slide = [(s.strut_q, s.strut_v) for s in segs] + [(s.rad_q, s.rad_v) for s in segs]
    for qa, va in slide:
        eps = 1e-7 * max(abs(d.qpos[qa]), 1e-3)
        qp, qm = d.qpos.copy(), d.qpos.copy()
        qp[qa] += eps
        qm[qa] -= eps
        fd = -(energy(qp) - energy(qm)) / (2 * eps)
        assert abs(got[va] - fd) <= 1e-6 * max(abs(fd), 1e-3 * np.max(np.abs(got)))
    others = np.ones(m.nv, bool)
    others[[va for _, va in slide]] = False
    assert np.max(np.abs(got[others])) < 1e-12 * np.max(np.abs(got))


def test_missing_topology_is_a_clear_error():
    xml = """<mujoco><worldbody><body name="arm1_base"><body name="arm1_seg01">
      <joint name="arm1_seg01_strut" type="slide"/><joint name="arm1_seg01_radius" type="slide"/>
      <geom size="0.01"/></body></body></worldbody></mujoco>"""
    spec = mujoco.MjSpec.from_string(xml)
    plugins.attach(spec, replace(small_config(), robot="arm"))
    with pytest.raises(ValueError, match="init failed|arm1_base_radius"):  # MuJoCo's error
        m = spec.compile()
        mujoco.MjData(m)


@pytest.mark.parametrize("shape, size", [("sphere", (0.022,)), ("box", (0.02, 0.03, 0.01)),
                                         ("cylinder", (0.015, 0.03))])
def test_object_sinks_at_its_terminal_speed(shape, size):
    """A graspable object falling through still water settles at the speed where quadratic
    drag balances weight minus buoyancy, v_t = sqrt(2 (m - rho V) g / (rho C_d A)), within
    0.1 % after 8 time constants (the approach is v_t tanh(t/tau) for a body that does not
    turn; drag at the centre of mass exerts no torque, so it does not)."""
    from octomj.config import ObjectConfig, load_config

    obj = ObjectConfig(name="food", shape=shape, size_m=size, mass_kg=0.2, pos_m=(1.0, 0.0, 8.0))
    cfg = replace(load_config(overrides=["robot='arm'", "arm.n_segments=3"]), objects=(obj,))
    m = mjcf_builder.build_model(cfg)
    d = mujoco.MjData(m)
    rho, g = cfg.water.density_kg_m3, cfg.gravity
    volume = scene.object_volume(shape, size)
    cda = scene.object_drag_area(shape, size)
    net = (obj.mass_kg - rho * volume) * g
    v_t = math.sqrt(2.0 * net / (rho * cda))
    tau = v_t / (net / obj.mass_kg)
    mujoco.mj_step(m, d, int(8 * tau / m.opt.timestep))
    vel = d.qvel[m.joint("food_free").dofadr[0]:][:3]
    assert abs(-vel[2] - v_t) < 1e-3 * v_t, (vel, v_t)
    assert np.hypot(vel[0], vel[1]) < 1e-6 * v_t


def test_object_drag_area_is_a_quarter_of_the_surface():
    """Cauchy: the mean projected area of a convex body is S/4 (pi r^2 for a sphere)."""
    assert math.isclose(scene.object_drag_area("sphere", (0.1,), 1.0), math.pi * 0.01)
    assert math.isclose(scene.object_drag_area("box", (0.1, 0.1, 0.1), 1.0), 0.06)
    # a 0.2 x 0.4 x 0.6 m box: surface 0.88 m^2; default C_d 1.05
    assert scene.object_drag_area("box", (0.1, 0.2, 0.3)) == pytest.approx(1.05 * 0.22)
    # cylinder r 0.1, length 0.4: surface 2 pi r^2 + 2 pi r L = 0.1 pi m^2
    assert scene.object_drag_area("cylinder", (0.1, 0.2), 1.0) == pytest.approx(
        0.025 * math.pi)
    assert scene.object_drag_area("sphere", (0.1,), 0.0) == 0.0


def test_negative_object_drag_area_is_refused():
    """Hand-written MJCF could give a negative C_d A (a drag that adds energy): init fails."""
    from octomj.config import ObjectConfig

    cfg = replace(small_config(), robot="arm", objects=(ObjectConfig(name="food"),))
    spec = mjcf_builder.build_spec(cfg)
    xml = spec.to_xml()
    bad = xml.replace('key="drag_areas" value="', 'key="drag_areas" value="-')
    assert bad != xml
    with pytest.raises(ValueError, match="init failed|drag_areas"):  # MuJoCo's error
        m = mujoco.MjModel.from_xml_string(bad)
        mujoco.MjData(m)
