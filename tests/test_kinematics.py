import math

import mujoco
import numpy as np
import pytest

from octomj import kinematics as kin
from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import build_model


def _random_state(model, rng, bend=0.5, radius_scale=(0.8, 1.2)):
    qpos = model.qpos0.copy()
    if _has_body(model):
        adr = model.jnt_qposadr[model.joint(nm.BODY_FREE).id]
        qpos[adr:adr + 3] = rng.normal(size=3)
        q = rng.normal(size=4)
        qpos[adr + 3:adr + 7] = q / np.linalg.norm(q)
    for m in range(1, kin.count_arms(model) + 1):
        idx = kin.ArmIndex.from_model(model, m)
        qpos[idx.strut] *= rng.uniform(0.7, 1.3, idx.n)
        qpos[idx.bend_u] = rng.uniform(-bend, bend, idx.n)
        qpos[idx.bend_v] = rng.uniform(-bend, bend, idx.n)
        if idx.radius is not None:
            qpos[idx.radius] *= rng.uniform(*radius_scale, idx.n)
    return qpos


def _has_body(model):  # noqa: D103
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm.BODY) >= 0


@pytest.fixture(scope="module", params=["exact", "constraint"])
def octo_model(request):
    """Both arm forms: the reduced arm and the radius joints."""
    return build_model(load_config(overrides=["arm.n_segments=6",
                                              f"volume.mode='{request.param}'"]))


def test_forward_kinematics_equals_mujoco(octo_model):
    """Eqs. 5, 6 and 28 from qpos alone reproduce MuJoCo's xpos/xmat to 1e-9."""
    model = octo_model
    data = mujoco.MjData(model)
    rng = np.random.default_rng(1)
    for _ in range(10):
        qpos = _random_state(model, rng)
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        for m in range(1, 9):
            T = kin.arm_world_transforms(model, qpos, m)
            idx = kin.ArmIndex.from_model(model, m)
            for j, b in enumerate(idx.segment_bodies):
                np.testing.assert_allclose(T[j + 1][:3, 3], data.xpos[b], atol=1e-9)
                np.testing.assert_allclose(T[j + 1][:3, :3], data.xmat[b].reshape(3, 3),
                                           atol=1e-9)


def test_single_arm_chain_matches_mujoco():
    model = build_model(load_config(overrides=["robot='arm'"]))
    data = mujoco.MjData(model)
    qpos = _random_state(model, np.random.default_rng(2))
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    idx = kin.ArmIndex.from_model(model, 1)
    state = kin.ArmState.from_qpos(idx, qpos)
    base = kin.base_world_transform(model, data, idx)
    tip = base @ state.tip_pose()
    np.testing.assert_allclose(tip[:3, 3], data.xpos[idx.segment_bodies[-1]], atol=1e-9)
    backbone = (base[:3, :3] @ state.backbone().T).T + base[:3, 3]
    np.testing.assert_allclose(backbone[1:], data.xpos[idx.segment_bodies], atol=1e-9)


def _tendon_lengths(model, data, m, n):
    return np.array([[data.ten_length[model.tendon(nm.longitudinal(m, j, i)).id]
                      for i in nm.LONGITUDINAL] for j in range(1, n + 1)])


def test_eq4_equals_spatial_tendons_where_geometries_coincide():
    """With radii at their nominal values the tendon sites are Eq. 4's a_i and b_i."""
    model = build_model(load_config(overrides=["robot='arm'", "arm.n_segments=8",
                                               "sim.tendon_model='spatial'",
                                               "volume.mode='constraint'"]))
    data = mujoco.MjData(model)
    qpos = _random_state(model, np.random.default_rng(3), radius_scale=(1.0, 1.0))
    data.qpos[:] = qpos
    mujoco.mj_fwdPosition(model, data)
    idx = kin.ArmIndex.from_model(model, 1)
    eq4 = kin.ArmState.from_qpos(idx, qpos).muscle_lengths()
    np.testing.assert_allclose(eq4, _tendon_lengths(model, data, 1, idx.n), atol=1e-9)


@pytest.mark.parametrize("bend", [0.1, 0.3, 0.5])
def test_tendon_models_against_eq4(bend):
    """Measured differences (written down in docs/model.md): spatial tendons are exact at
    nominal radius and off by the radius change otherwise; fixed tendons linearise Eq. 4."""
    spatial = kin.tendon_length_error(bend, "spatial")
    spatial_r = kin.tendon_length_error(bend, "spatial", radius_scale=0.8)
    fixed = kin.tendon_length_error(bend, "fixed")
    assert spatial < 1e-9
    assert 0.0 < spatial_r < 0.25 * (1 + bend)
    # the linearisation error grows with the bend: quadratic in the angle
    assert fixed < {0.1: 0.01, 0.3: 0.06, 0.5: 0.15}[bend]


def test_eq20_equals_trimesh_volume():
    """A polygonal frustum's volume is Eq. 20 scaled by the polygon/circle area ratio."""
    import trimesh

    for r_b, r_t, h in [(0.012, 0.0115, 0.0125), (0.004, 0.002, 0.01), (0.01, 0.01, 0.02)]:
        sections = 256
        profile = np.array([[0.0, -h], [r_b, -h], [r_t, 0.0], [0.0, 0.0]])
        mesh = trimesh.creation.revolve(profile, sections=sections)
        ratio = sections * math.sin(2 * math.pi / sections) / (2 * math.pi)
        assert mesh.volume == pytest.approx(kin.segment_volumes(h, r_t, r_b) * ratio, rel=1e-9)


def test_muscle_lengths_of_a_straight_segment():
    h, rb, rt = 0.01, 0.012, 0.011
    L = kin.muscle_lengths(h, 0.0, 0.0, rb, rt)
    np.testing.assert_allclose(L, math.hypot(h, rb - rt), rtol=1e-12)
    # bending about v (alpha > 0) shortens muscle 1 (+x side) and lengthens muscle 3
    L = kin.muscle_lengths(h, 0.2, 0.0, rb, rt)
    assert L[0] < L[1] < L[2]
    assert L[1] == pytest.approx(L[3])


def test_reduced_arm_radii_keep_every_volume_exactly():
    """The reduced arm's radii (R = R0 sqrt(h0/h)) from a model and a qpos hold each segment
    at its nominal volume (Eq. 20) to rounding, at random states and over a trajectory."""
    model = build_model(load_config(overrides=["arm.n_segments=5", "arms.count=3"]))
    rng = np.random.default_rng(7)
    states = np.array([_random_state(model, rng) for _ in range(20)])
    top, base = kin.segment_radii(model, states)
    assert top.shape == base.shape == (20, 3, 5)
    assert np.abs(kin.volume_error(model, states)).max() < 1e-12
    idx = kin.ArmIndex.from_model(model, 2)
    h = states[:, idx.strut]
    np.testing.assert_allclose(top[:, 1], idx.nominal_radii[1:] * np.sqrt(idx.nominal_struts / h),
                               rtol=1e-12)
    np.testing.assert_allclose(base[:, 1], idx.nominal_radii[:-1] * np.sqrt(idx.nominal_struts / h),
                               rtol=1e-12)
    single = kin.segment_radii(model, states[0])  # one state: (n_arms, n)
    np.testing.assert_array_equal(single[0], top[0])
