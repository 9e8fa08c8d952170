import os
import subprocess
import sys
import warnings
from dataclasses import replace
from pathlib import Path

import mujoco
import numpy as np
import pytest

import octomj  # noqa: F401  (registers the plugins needed to load written models)
from octomj import naming as nm
from octomj.config import Config, load_config
from octomj.errors import ConfigError
from octomj.kinematics import ArmIndex, ArmState
from octomj.mjcf_builder import build_model, damping_inertia_dt, physical_armature, to_xml
from octomj.model.params import segment_params

GOLDEN = Path(__file__).parent / "data" / "golden_2arms_3segments.xml"


@pytest.fixture(scope="module")
def default_model():
    return build_model(Config())


def _id(model, objtype, name):
    return mujoco.mj_name2id(model, objtype, name)


def test_default_model_has_every_element_named(default_model):
    m = default_model
    o = mujoco.mjtObj
    assert _id(m, o.mjOBJ_BODY, nm.BODY) >= 0 and _id(m, o.mjOBJ_JOINT, nm.BODY_FREE) >= 0
    for a in range(1, 9):
        assert _id(m, o.mjOBJ_BODY, nm.arm_base(a)) >= 0
        assert _id(m, o.mjOBJ_NUMERIC, nm.base_radius(a)) >= 0
        assert len(m.numeric(nm.nominal_radii(a)).data) == 21
        assert len(m.numeric(nm.nominal_struts(a)).data) == 20
        for j in range(1, 21):
            assert _id(m, o.mjOBJ_BODY, nm.segment(a, j)) >= 0
            for joint in (nm.strut, nm.bend_u, nm.bend_v):
                assert _id(m, o.mjOBJ_JOINT, joint(a, j)) >= 0, joint(a, j)
            # the reduced arm: no radius joint, the radial actuator drives the strut
            assert _id(m, o.mjOBJ_JOINT, nm.radius(a, j)) < 0
            radial = _id(m, o.mjOBJ_ACTUATOR, nm.radial(a, j))
            assert radial >= 0 and m.actuator_trnid[radial, 0] == _id(m, o.mjOBJ_JOINT,
                                                                       nm.strut(a, j))
            for name in [nm.longitudinal(a, j, i) for i in nm.LONGITUDINAL]:
                assert _id(m, o.mjOBJ_TENDON, name) >= 0, name
                assert _id(m, o.mjOBJ_ACTUATOR, name) >= 0, name
            eq = _id(m, o.mjOBJ_EQUALITY, nm.sucker(a, j))
            assert eq >= 0 and m.eq_type[eq] == mujoco.mjtEq.mjEQ_CONNECT and not m.eq_active0[eq]
    assert _id(m, o.mjOBJ_BODY, nm.segment(1, 21)) < 0
    assert m.nu == 8 * 20 * 5
    assert _id(m, o.mjOBJ_KEY, nm.HOME_KEY) >= 0


def test_radius_joint_form_has_its_radius_joints_and_radial_tendons():
    m = build_model(load_config(overrides=["arm.n_segments=3", "volume.mode='constraint'"]))
    o = mujoco.mjtObj
    for a in range(1, 9):
        for j in range(1, 4):
            assert _id(m, o.mjOBJ_JOINT, nm.radius(a, j)) >= 0
            assert _id(m, o.mjOBJ_BODY, nm.ring(a, j)) >= 0
            assert _id(m, o.mjOBJ_TENDON, nm.radial(a, j)) >= 0
            assert _id(m, o.mjOBJ_ACTUATOR, nm.radial(a, j)) >= 0
            assert _id(m, o.mjOBJ_EQUALITY, nm.volume(a, j)) >= 0


def test_qpos_means_strut_length_and_platform_radius(default_model):
    m, sp = default_model, segment_params(Config())
    for a in (1, 8):
        idx = ArmIndex.from_model(m, a)
        np.testing.assert_allclose(m.qpos0[idx.strut], sp.h0, rtol=1e-6)  # MJCF keeps 6 digits
        np.testing.assert_allclose(idx.nominal_radii, sp.radii, rtol=1e-6)
        np.testing.assert_allclose(idx.nominal_struts, sp.h0, rtol=1e-6)
        assert idx.base_radius == pytest.approx(sp.radii[0], rel=1e-6)
        v = ArmState.from_qpos(idx, m.qpos0).volumes()
        np.testing.assert_allclose(v, sp.volume0, rtol=1e-5)


def test_compiles_and_steps_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model = build_model(load_config(overrides=["arm.n_segments=6"]))
    data = mujoco.MjData(model)
    for _ in range(50):
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    assert np.isfinite(data.qpos).all()


def test_written_xml_loads_in_mujoco_and_dm_control(tmp_path, small_cfg):
    model = build_model(small_cfg)
    path = tmp_path / "model.xml"
    path.write_text(to_xml(small_cfg))
    again = mujoco.MjModel.from_xml_path(str(path))
    assert (again.nq, again.nv, again.nu, again.ntendon, again.neq) == (
        model.nq, model.nv, model.nu, model.ntendon, model.neq)
    np.testing.assert_array_equal(again.qpos0, model.qpos0)
    for attr in ("tendon_stiffness", "jnt_stiffness", "dof_damping", "dof_armature",
                 "qpos_spring"):
        np.testing.assert_array_equal(getattr(again, attr), getattr(model, attr), attr)
    np.testing.assert_array_equal(again.body_mass, model.body_mass)

    from dm_control import mjcf

    root = mjcf.from_path(str(path))
    physics = mjcf.Physics.from_mjcf_model(root)
    assert physics.model.nq == model.nq
    assert physics.named.data.qpos[nm.strut(2, 3)] == pytest.approx(model.qpos0[
        model.jnt_qposadr[model.joint(nm.strut(2, 3)).id]])


@pytest.mark.parametrize("n", [1, 5, 20, 40])
def test_any_segment_count_builds(n):
    model = build_model(load_config(overrides=[f"arm.n_segments={n}", "arms.count=2"]))
    assert _id(model, mujoco.mjtObj.mjOBJ_BODY, nm.segment(2, n)) >= 0
    assert _id(model, mujoco.mjtObj.mjOBJ_BODY, nm.segment(2, n + 1)) < 0


def test_single_arm_on_fixed_base(arm_cfg):
    model = build_model(arm_cfg)
    assert _id(model, mujoco.mjtObj.mjOBJ_JOINT, nm.BODY_FREE) < 0
    assert model.body_parentid[model.body(nm.arm_base(1)).id] == 0
    assert model.nu == 20 * 5


def test_building_twice_gives_identical_xml(small_cfg):
    assert to_xml(small_cfg) == to_xml(small_cfg)


def test_golden_xml(small_cfg):
    """Catches unintended builder changes. Regenerate with OCTOMJ_REGEN_GOLDEN=1."""
    xml = to_xml(small_cfg)
    if os.environ.get("OCTOMJ_REGEN_GOLDEN"):
        GOLDEN.write_text(xml)
    assert GOLDEN.exists(), "golden file missing: run with OCTOMJ_REGEN_GOLDEN=1"
    assert xml == GOLDEN.read_text(), "builder output changed; if intended, regenerate"


def test_collision_and_visual_geoms_in_separate_groups(small_cfg):
    model = build_model(small_cfg)
    skin = model.skin(nm.skin(1))
    col = model.geom(nm.collision(1, 1))
    assert model.skin_group[skin.id] == 2 and col.group[0] == 3  # what is seen, what collides
    # a skin per arm, bound to the arm base and every platform; no segment mesh geoms
    assert model.nskin == small_cfg.n_arms and model.nmesh == 0
    assert model.skin_bonenum[skin.id] == small_cfg.arm.n_segments + 1
    body_geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == col.bodyid[0]]
    assert body_geoms == [col.id]
    # robot geoms do not collide with each other, they do with the floor: through an
    # explicit pair by default (no collision bits), by their bits with sim.contacts = dynamic
    floor = model.geom(nm.FLOOR)
    assert col.contype[0] == 0 and col.conaffinity[0] == 0
    pairs = {frozenset(p) for p in zip(model.pair_geom1.tolist(), model.pair_geom2.tolist())}
    assert frozenset((col.id, floor.id)) in pairs
    dynamic = build_model(replace(small_cfg, sim=replace(small_cfg.sim, contacts="dynamic")))
    col, floor = dynamic.geom(nm.collision(1, 1)), dynamic.geom(nm.FLOOR)
    assert dynamic.npair == 0
    assert not (col.contype[0] & col.conaffinity[0])
    assert col.contype[0] & floor.conaffinity[0]


def test_fixed_tendon_springs_dampers_and_masses_sit_on_the_joints():
    """With fixed tendons the four longitudinal muscles' K_l, C_l, M_l are folded onto the
    strut and bend joints; the result must equal the muscles' own spring-dampers (Eq. 7)
    acting through their tendon moment arms, plus the strut's: checked at a random state,
    to the 6 significant digits the written MJCF keeps."""
    # rest lengths off their defaults (strut and muscles unequal), so that the combined
    # rest length of the strut is tested too
    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=4", "gravity=0",
                                 "muscles.strut.rest_length_m=0.058",
                                 "muscles.longitudinal.rest_length_m=0.066",
                                 # the bend-rate bound's floor and the hinges'
                                 # segment inertia: test_stability
                                 "muscles.max_curvature_rate_rad_m_s=0",
                                 "arm.hinge_inertia=platform",
                                 "volume.mode='constraint'"])  # radial terms: test_radial
    model = build_model(cfg)
    sp = segment_params(cfg)
    data = mujoco.MjData(model)
    rng = np.random.default_rng(3)
    data.qpos[:] = model.qpos0 + rng.uniform(-0.05, 0.05, model.nq) * np.abs(model.qpos0).clip(0.01)
    data.qvel[:] = rng.normal(0.0, 0.1, model.nv)
    mujoco.mj_forward(model, data)
    passive = data.qfrc_spring + data.qfrc_damper
    expected = np.zeros(model.nv)
    armature = np.zeros((model.nv, model.nv))  # sum of M J^T J over the muscles, + strut
    for j in range(1, sp.n + 1):
        k = j - 1
        strut = model.jnt_dofadr[model.joint(nm.strut(1, j)).id]
        h = data.qpos[model.jnt_qposadr[model.joint(nm.strut(1, j)).id]]
        expected[strut] += (-sp.strut_stiffness[k] * (h - sp.strut_rest[k])
                            - sp.strut_damping[k] * data.qvel[strut])
        armature[strut, strut] += sp.strut_mass[k]
        taper = np.hypot(sp.h0[k], sp.radii[j] - sp.radii[k]) - sp.h0[k]
        for i in nm.LONGITUDINAL:
            t = model.tendon(nm.longitudinal(1, j, i)).id
            assert model.tendon_stiffness[t] == 0.0 and model.tendon_damping[t] == 0.0
            moment = _tendon_moment(model, data, t)
            tension = (sp.long_stiffness[k] * (data.ten_length[t] - (sp.long_rest[k] - taper))
                       + sp.long_damping[k] * data.ten_velocity[t])
            expected -= moment * tension
            armature += sp.long_mass[k] * np.outer(moment, moment)
    dofs = [model.jnt_dofadr[model.joint(f(1, j)).id] for j in range(1, sp.n + 1)
            for f in (nm.strut, nm.bend_u, nm.bend_v)]
    # atol: the written MJCF keeps 6 digits of the combined rest length, ~1e-4 of the
    # largest force here; a wrong rest length combination is off by ~1 x that force
    np.testing.assert_allclose(passive[dofs], expected[dofs], rtol=1e-5,
                               atol=1e-4 * np.abs(expected).max())
    # diagonal: the joint armature; off-diagonal: the muscles' cross terms cancel
    block = armature[np.ix_(dofs, dofs)]
    np.testing.assert_allclose(physical_armature(model)[dofs], np.diag(block), rtol=1e-5)
    off = block - np.diag(np.diag(block))
    assert np.abs(off).max() < 1e-12 * np.abs(np.diag(block)).max()


def _tendon_moment(model, data, t):
    """Row t of the tendon Jacobian (moment arms), dense."""
    moment = np.zeros(model.nv)
    adr, nnz = model.ten_J_rowadr[t], model.ten_J_rownnz[t]
    moment[model.ten_J_colind[adr:adr + nnz]] = data.ten_J[adr:adr + nnz]
    return moment


def test_each_longitudinal_muscle_moves_its_strut_and_one_bend_joint():
    """Muscles at 0, 90, 180, 270 deg lie on one bend axis each: the fixed tendon wraps the
    strut (moment 1) and one bend joint (moment -R cos th or R sin th, exactly +-R); no wrap
    is left that only rounding of cos(90 deg) made nonzero."""
    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=3"])
    model = build_model(cfg)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    sp = segment_params(cfg)
    want = {1: ("bend_v", -1.0), 2: ("bend_u", 1.0), 3: ("bend_v", 1.0), 4: ("bend_u", -1.0)}
    for j in range(1, 4):
        for i, (axis, sign) in want.items():
            t = model.tendon(nm.longitudinal(1, j, i)).id
            assert model.tendon_num[t] == 2
            moment = _tendon_moment(model, data, t)
            strut = model.jnt_dofadr[model.joint(nm.strut(1, j)).id]
            bend = model.jnt_dofadr[model.joint(getattr(nm, axis)(1, j)).id]
            assert moment[strut] == 1.0 and np.count_nonzero(moment) == 2
            np.testing.assert_allclose(moment[bend], sign * sp.radii[j], rtol=1e-6)


@pytest.mark.parametrize("overrides, dense", [
    (["robot='arm'", "arm.n_segments=3"], True),
    (["arms.count=2", "arm.n_segments=3"], False),
    (["robot='arm'", "arm.n_segments=3", "sim.jacobian='sparse'"], False),
    (["arms.count=2", "arm.n_segments=3", "sim.jacobian='dense'"], True),
])
def test_constraint_jacobian_dense_for_one_arm_sparse_for_several(overrides, dense):
    model = build_model(load_config(overrides=overrides))
    want = mujoco.mjtJacobian.mjJAC_DENSE if dense else mujoco.mjtJacobian.mjJAC_SPARSE
    assert model.opt.jacobian == want


@pytest.mark.parametrize("overrides, center", [
    (["body.height_m=1.5", "arm.n_segments=2"], [0.0, 0.0, 1.5]),
    (["robot='arm'", "arm.n_segments=2", "single_arm.base_pos_m=[0, 0, 0.3]"], [0.125, 0.0, 0.3]),
])
def test_free_camera_looks_at_the_robot(overrides, center):
    """MuJoCo's free camera (dm_control's camera_id=-1, the viewer) centres on stat.center."""
    model = build_model(load_config(overrides=overrides))
    np.testing.assert_allclose(model.stat.center, center, atol=1e-9)


def _fresh_python(code: str) -> subprocess.CompletedProcess:
    """``code`` in a new interpreter that has not imported octomj."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=120)


def test_written_model_says_what_it_needs_and_loads_in_a_bare_host(tmp_path):
    """The comment at the top names the plugins; a fresh interpreter that only calls
    mujoco.mj_loadPluginLibrary on the library's path loads and steps the model."""
    from octomj.plugins import library_path

    xml = to_xml(load_config(overrides=["robot='arm'", "arm.n_segments=3"]))
    head = xml.splitlines()[0]
    assert head.startswith("<!--") and "octomj.radial" in head and "octomj plugins" in head
    path = tmp_path / "model.xml"
    path.write_text(xml)
    code = (f"import mujoco; mujoco.mj_loadPluginLibrary({str(library_path())!r}); "
            f"m = mujoco.MjModel.from_xml_path({str(path)!r}); d = mujoco.MjData(m); "
            "mujoco.mj_step(m, d); print(m.nplugin, m.nv)")
    out = _fresh_python(code)
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["3", "9"]  # three plugins; strut + two hinges per segment
    bare = _fresh_python(f"import mujoco; mujoco.MjModel.from_xml_path({str(path)!r})")
    assert bare.returncode != 0 and "octomj" in bare.stderr  # without the library: refused


@pytest.mark.parametrize("form", ["volume.radial_forces='linear'", "volume.mode='constraint'"])
def test_model_without_plugins_loads_in_plain_mujoco(tmp_path, form):
    """No water, no buoyancy, and the reduced arm's radial forces linearised (or radius
    joints): no plugin at all, plain MuJoCo loads it."""
    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=3", form,
                                 "hydrodynamics.enabled=false", "buoyancy.enabled=false"])
    xml = to_xml(cfg)
    assert "no engine plugins" in xml.splitlines()[0]
    path = tmp_path / "plain.xml"
    path.write_text(xml)
    out = _fresh_python(f"import mujoco; m = mujoco.MjModel.from_xml_path({str(path)!r}); "
                        "d = mujoco.MjData(m); mujoco.mj_step(m, d); print(m.nplugin)")
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "0"


def _step_both(overrides, state_seed=5):
    """One step of the damping-in-inertia model and of the same model left to implicitfast,
    from the same random state: (qvel after, folded model, reference model)."""
    folded = build_model(load_config(overrides=overrides))
    ref = build_model(load_config(overrides=[*overrides, "sim.implicit_damping='integrator'"]))
    assert damping_inertia_dt(folded) == folded.opt.timestep and damping_inertia_dt(ref) == 0.0
    assert ref.opt.integrator == mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    out = []
    for model in (folded, ref):
        data = mujoco.MjData(model)
        r = np.random.default_rng(state_seed)
        data.qpos[:] = model.qpos0
        data.qpos[7:] += r.uniform(-0.02, 0.02, model.nq - 7) * np.abs(model.qpos0[7:]).clip(0.01)
        data.qvel[:] = r.normal(0.0, 0.2, model.nv)
        data.ctrl[:] = r.uniform(0.0, 1.0, model.nu)
        mujoco.mj_step(model, data)
        out.append(data.qvel.copy())
    return out, folded, ref


def test_damping_in_inertia_is_implicitfasts_update():
    """Joint damping folded into the armature (the default) takes implicitfast's step: with
    no constraint active, (M + dt C) dv = dt f is the same equation, so one step from the
    same state, muscles on, drag, buoyancy and gravity in, gives the same velocities to the
    rounding of the written MJCF, which keeps 6 digits of each armature + dt C (2e-5 of the
    largest velocity; measured 4.8e-7, and the same with one side's armature copied into
    the other 1e-16)."""
    (v_folded, v_ref), folded, ref = _step_both(["arms.count=2", "arm.n_segments=4",
                                                 "body.height_m=0.5"])
    assert folded.opt.integrator == mujoco.mjtIntegrator.mjINT_EULER
    assert folded.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_EULERDAMP
    damped = ref.dof_damping > 0
    np.testing.assert_allclose(folded.dof_armature[damped], ref.dof_armature[damped]
                               + ref.opt.timestep * ref.dof_damping[damped], rtol=1e-5)
    # the written armature + dt C keeps 6 digits, so the physical part recovered from it is
    # good to 1e-6 of the sum (dt C dominates the bend-rate bound's distal hinges)
    assert np.all(np.abs(physical_armature(folded) - ref.dof_armature)
                  <= 1e-5 * ref.dof_armature + 1e-6 * folded.dof_armature + 1e-12)
    scale = np.abs(v_ref).max()
    np.testing.assert_allclose(v_folded, v_ref, rtol=0, atol=2e-5 * scale)


def test_damping_in_inertia_choices():
    assert load_config().sim.damping_in_inertia()
    for over in (["sim.integrator='rk4'"], ["sim.tendon_model='spatial'"],
                 ["sim.implicit_damping='integrator'"]):
        assert not load_config(overrides=over).sim.damping_in_inertia(), over
    assert load_config(overrides=["sim.integrator='euler'"]).sim.damping_in_inertia()
    for over, words in ((["sim.implicit_damping='inertia'", "sim.integrator='rk4'"], "rk4"),
                        (["sim.implicit_damping='inertia'", "sim.tendon_model='spatial'"],
                         "spatial")):
        with pytest.raises(ConfigError) as err:
            load_config(overrides=over)
        assert "sim.implicit_damping" in str(err.value) and words in str(err.value)


def test_a_changed_step_or_added_damping_keeps_the_inertia_consistent():
    """A model built for one step refuses another (its armature carries dt * C for the step
    it was built for); damping added through add_dof_damping joins the armature too."""
    from octomj.mjcf_builder import add_dof_damping
    from octomj.sim.simulation import Simulation

    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=3"])
    model = build_model(cfg)
    model.opt.timestep = 0.001
    with pytest.raises(ValueError, match="sim.timestep_s = 0.001"):
        Simulation(model, cfg)
    model = build_model(cfg)
    dof = model.jnt_dofadr[model.joint(nm.bend_u(1, 3)).id]
    before = physical_armature(model)[dof]
    add_dof_damping(model, dof, 0.003)
    assert physical_armature(model)[dof] == pytest.approx(before, abs=1e-15)
    sim = Simulation(model, cfg)
    sim.run(0.2)
    assert not sim.diverged


def test_damping_edits_and_integrator_changes_are_checked():
    from octomj.mjcf_builder import add_dof_damping
    from octomj.sim.simulation import Simulation

    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=3"])
    model = build_model(cfg)
    for dof, damping, words in ((model.nv, 1.0, "dof = "), (True, 1.0, "dof = "),
                                (0, -1e9, "damping = "), (0, float("nan"), "damping = ")):
        with pytest.raises(ValueError, match=words):
            add_dof_damping(model, dof, damping)
    model.opt.integrator = mujoco.mjtIntegrator.mjINT_RK4
    with pytest.raises(ValueError, match="sim.implicit_damping = 'integrator'"):
        Simulation(model, cfg)


def test_build_refuses_a_config_changed_in_code_with_a_bad_value(small_cfg):
    """dataclasses.replace skips the fields' checks: the build makes them, as --set would."""
    bad = replace(small_cfg, sim=replace(small_cfg.sim, contacts="foo"))
    with pytest.raises(ConfigError, match="sim.contacts = 'foo': expected one of 'pairs'"):
        build_model(bad)
    bad = replace(small_cfg, arm=replace(small_cfg.arm, length_m=-1.0))
    with pytest.raises(ConfigError, match="arm.length_m"):
        build_model(bad)
