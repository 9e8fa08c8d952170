"""Headless rendering: frames, the shape-following segment meshes, PNG and MP4 output."""

import os

import mujoco
import numpy as np
import pytest

from octomj import mjcf_builder, render
from octomj import naming as nm
from octomj.config import Config, load_config
from octomj.kinematics import ArmIndex

_NO_GL = render.gl_unavailable_reason()
pytestmark = pytest.mark.skipif(_NO_GL is not None, reason=f"rendering tests need GL: {_NO_GL}")

W, H = 320, 240


def _home(model):
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(nm.HOME_KEY).id)
    mujoco.mj_forward(model, data)
    return data


@pytest.fixture(scope="module")
def octopus():
    model = mjcf_builder.build_model(Config())
    return model, _home(model)


@pytest.fixture(scope="module")
def arm():
    model = mjcf_builder.build_model(load_config(overrides=["robot='arm'"]))
    return model, _home(model)


@pytest.fixture(scope="module")
def arm_radius_joints():
    """The paper's form, whose radii can be set apart from the struts."""
    model = mjcf_builder.build_model(load_config(overrides=["robot='arm'",
                                                            "volume.mode='constraint'"]))
    return model, _home(model)


def _side_camera(model, data):
    """A fixed free camera looking at the single arm from its side."""
    cam = mujoco.MjvCamera()
    ids = [model.body(nm.segment(1, j)).id for j in (1, 20)]
    cam.lookat[:] = data.xpos[ids].mean(axis=0)
    cam.distance, cam.azimuth, cam.elevation = 0.45, 90.0, -10.0
    return cam


def _robot_pixels(img, background):
    return int((np.abs(img.astype(int) - background.astype(int)).sum(axis=-1) > 30).sum())


def test_frame_has_shape_and_shows_the_robot(octopus):
    model, data = octopus
    with render.Renderer(model, W, H) as r:
        img = r.render(data)
    assert img.shape == (H, W, 3) and img.dtype == np.uint8
    assert img.std() > 5.0  # not one flat colour
    with render.Renderer(model, W, H, geomgroups=(render.SCENE_GROUP,)) as r:
        background = r.render(data)
    # default camera frames the whole robot: many robot pixels, and none cut at the border
    mask = np.abs(img.astype(int) - background.astype(int)).sum(axis=-1) > 30
    assert mask.sum() > 0.02 * W * H
    assert not (mask[0].any() or mask[-1].any() or mask[:, 0].any() or mask[:, -1].any())


def test_render_frame_named_camera_and_bad_input(arm):
    model, data = arm
    img = render.render_frame(model, data, W, H, camera="overview")
    assert img.shape == (H, W, 3) and img.std() > 5.0
    with pytest.raises(ValueError, match="nope"):
        render.Renderer(model, W, H, camera="nope")
    with pytest.raises(ValueError, match="quality"):
        render.Renderer(model, W, H, quality="ugly")


def test_pretty_quality_renders(arm):
    model, data = arm
    with render.Renderer(model, W, H, quality="pretty") as r:
        img = r.render(data)
    assert img.shape == (H, W, 3) and img.std() > 5.0
    assert model.vis.quality.offsamples == 4  # the renderer does not change the model


def _scaled(model, data, radius=1.0, strut=1.0):
    idx = ArmIndex.from_model(model, 1)
    d = mujoco.MjData(model)
    d.qpos[:] = data.qpos
    if radius != 1.0:
        d.qpos[idx.radius] *= radius
    d.qpos[idx.strut] *= strut
    mujoco.mj_forward(model, d)
    return d


def test_segment_meshes_follow_strut_and_radius(arm_radius_joints):
    model, data = arm_radius_joints
    cam = _side_camera(model, data)
    with render.Renderer(model, W, H, camera=cam, geomgroups=(0,)) as r:
        background = r.render(data)
    with render.Renderer(model, W, H, camera=cam) as r:
        nominal = _robot_pixels(r.render(data), background)
        thin = _robot_pixels(r.render(_scaled(model, data, radius=0.7)), background)
        long = _robot_pixels(r.render(_scaled(model, data, strut=1.4)), background)
    with render.Renderer(model, W, H, camera=cam, follow_shape=False) as r:
        static_thin = _robot_pixels(r.render(_scaled(model, data, radius=0.7)), background)
    assert nominal > 1000
    assert thin < 0.85 * nominal  # thinner arm: fewer robot pixels
    assert long > 1.15 * nominal  # longer arm: more
    assert abs(static_thin - nominal) < 0.05 * nominal  # without following, the mesh is static


def _bent(model, data, bend=0.3, radius=1.0, strut=1.0):
    """``data`` with every bend_u at ``bend`` (and radii, struts scaled), forwarded."""
    d = _scaled(model, data, radius=radius, strut=strut)
    for j in range(1, 100):
        jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, nm.bend_u(1, j))
        if jid < 0:
            break
        d.qpos[model.jnt_qposadr[jid]] = bend
    mujoco.mj_forward(model, d)
    return d


@pytest.mark.parametrize("form", ["reduced", "radius_joints"])
def test_segment_mesh_runs_from_parent_to_platform_centre(arm, arm_radius_joints, form):
    """In a bent pose the cone of segment j spans exactly p0 (parent origin) -> p1 (its
    platform centre), axis along p1 - p0, radius scaled by the mean radius ratio (in the
    reduced arm: sqrt(h0/h), the strut's own volume-keeping radius)."""
    model, data = arm if form == "reduced" else arm_radius_joints
    d = _bent(model, data, bend=0.3, radius=1.0 if form == "reduced" else 0.8, strut=1.3)
    r_top, r_base = ArmIndex.from_model(model, 1).radii(d.qpos)
    nominal = ArmIndex.from_model(model, 1).nominal_radii
    with render.Renderer(model, W, H) as r:
        r.update_scene(d)
        scene = r.scene
        seen = 0
        for g in scene.geoms[: scene.ngeom]:
            if g.objtype != mujoco.mjtObj.mjOBJ_GEOM or g.objid not in r.shape.geom_ids:
                continue
            gid = int(g.objid)
            mesh = model.geom_dataid[gid]
            adr, n = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
            verts = model.mesh_vert[adr:adr + n].astype(float)
            world = np.asarray(g.pos, float) + verts @ np.asarray(g.mat, float).reshape(3, 3).T
            bid = model.geom_bodyid[gid]
            p0, p1 = d.xpos[model.body_parentid[bid]], d.xpos[bid]
            length = np.linalg.norm(p1 - p0)
            u = (p1 - p0) / length
            t = (world - p1) @ u  # along the axis, 0 at p1
            off = world - p1 - t[:, None] * u
            radial = np.linalg.norm(off, axis=1)
            base, top = np.isclose(t, -length, atol=1e-6), np.isclose(t, 0.0, atol=1e-6)
            assert t.min() > -length - 1e-6 and t.max() < 1e-6
            assert base.sum() >= 3 and top.sum() >= 3  # the two end faces lie at p0 and p1
            # the end faces are centred on the axis: their centres are p0 and p1
            rim_b, rim_t = base & (radial > 1e-4), top & (radial > 1e-4)
            np.testing.assert_allclose(world[rim_b].mean(axis=0), p0, atol=1e-6)
            np.testing.assert_allclose(world[rim_t].mean(axis=0), p1, atol=1e-6)
            # nothing off the axis direction: every vertex is within the scaled radius
            j = int(model.geom(gid).name[len("arm1_seg"):len("arm1_seg") + 2])
            s = (r_top[j - 1] + r_base[j - 1]) / (nominal[j] + nominal[j - 1])
            if form == "reduced":  # each segment scales as a whole, its volume kept
                assert s == pytest.approx(1.0 / np.sqrt(1.3), rel=1e-6)
            np.testing.assert_allclose(radial[rim_t].max(), s * nominal[j], rtol=1e-4)
            np.testing.assert_allclose(radial[rim_b].max(), s * nominal[j - 1], rtol=1e-4)
            seen += 1
    assert seen == 20


def _joint_spheres(scene):
    return [g for g in scene.geoms[: scene.ngeom]
            if g.type == mujoco.mjtGeom.mjGEOM_SPHERE and g.objtype == mujoco.mjtObj.mjOBJ_UNKNOWN]


def test_joint_spheres_close_bent_joints_within_maxgeom(arm):
    model, data = arm
    d = _bent(model, data, bend=0.3)
    with render.Renderer(model, W, H) as r:
        r.update_scene(d)
        spheres = _joint_spheres(r.scene)
        assert len(spheres) == 19  # one per inner joint, none at the tip
        ids = [model.body(nm.segment(1, j)).id for j in range(1, 20)]
        centres = np.array([np.asarray(g.pos, float) for g in spheres])
        np.testing.assert_allclose(centres, d.xpos[ids], atol=1e-6)
        r_t = ArmIndex.from_model(model, 1).radii(d.qpos)[0][:19]
        np.testing.assert_allclose([g.size[0] for g in spheres], r_t, rtol=0.01)
        r.update_scene(_bent(model, data, bend=0.0))  # straight: no gaps, no spheres
        assert _joint_spheres(r.scene) == []
        img = r.render(d)
        assert img.std() > 5.0
    # a full scene keeps its size: the spheres only use the spare slots
    scene = mujoco.MjvScene(model, maxgeom=30)
    mujoco.mjv_updateScene(model, d, r.option, None, mujoco.MjvCamera(),
                           mujoco.mjtCatBit.mjCAT_ALL, scene)
    before = scene.ngeom
    render.ShapeFollower(model).apply(scene, d)
    assert scene.ngeom == 30 and len(_joint_spheres(scene)) == 30 - before


def test_video_writer_round_trip_and_atomic(tmp_path, arm):
    import imageio.v2 as iio

    model, data = arm
    path = tmp_path / "clip.mp4"
    with render.Renderer(model, W, H) as r, render.VideoWriter(path, fps=10) as video:
        for k in range(7):
            r.camera.azimuth += 10.0
            video.append(r.render(data))
    assert path.stat().st_size > 1000
    reader = iio.get_reader(path)
    frames = [f for f in reader]
    reader.close()
    assert len(frames) == 7 and frames[0].shape == (H, W, 3)
    assert os.listdir(tmp_path) == ["clip.mp4"]  # no temporary file left

    with pytest.raises(RuntimeError, match="boom"):
        with render.VideoWriter(tmp_path / "broken.mp4", fps=10) as video:
            video.append(np.zeros((H, W, 3), np.uint8))
            raise RuntimeError("boom")
    assert os.listdir(tmp_path) == ["clip.mp4"]


def test_save_png(tmp_path):
    import imageio.v3 as iio

    img = np.zeros((8, 10, 3), np.uint8)
    img[2:5, 3:7] = (200, 40, 10)
    path = render.save_png(tmp_path / "sub" / "x.png", img)
    np.testing.assert_array_equal(iio.imread(path), img)
    assert os.listdir(path.parent) == ["x.png"]


def test_render_home_writes_png_and_orbit(tmp_path):
    import imageio.v2 as iio

    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=6"])
    res = render.render_home(cfg, tmp_path, seconds=0.4, fps=10, width=W, height=H)
    assert res["png"].exists() and res["mp4"].exists() and res["frames"] == 4
    assert res["fps"] > 0 and res["render_fps"] >= res["fps"]
    frames = [f for f in iio.get_reader(res["mp4"])]
    assert len(frames) == 4
    assert np.abs(frames[0].astype(int) - frames[2].astype(int)).mean() > 1.0  # camera moved
