"""Headless rendering: frames, the arms' skins at their current radii, PNG and MP4 output."""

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


def _skin_vertices(model, scene, m=1):
    sid = model.skin(nm.skin(m)).id
    adr, num = int(scene.skinvertadr[sid]), int(scene.skinvertnum[sid])
    return np.asarray(scene.skinvert[3 * adr:3 * (adr + num)], float).reshape(num, 3)


def _skin_rings(model, m=1):
    """[(body id, vertex ids)] of every bone of arm m's skin, base first."""
    sid = model.skin(nm.skin(m)).id
    out = []
    for b in range(model.skin_boneadr[sid], model.skin_boneadr[sid] + model.skin_bonenum[sid]):
        adr, num = model.skin_bonevertadr[b], model.skin_bonevertnum[b]
        out.append((int(model.skin_bonebodyid[b]), model.skin_bonevertid[adr:adr + num]))
    return out


@pytest.mark.parametrize("form", ["reduced", "radius_joints"])
@pytest.mark.parametrize("follow", [True, False])
def test_skin_rings_sit_on_the_platforms_at_the_current_radii(arm, arm_radius_joints, form,
                                                              follow):
    """In a bent, stretched pose ring j of the skin lies in platform j's plane, centred on
    its centre, at the mean of the adjacent segments' radii (following the shape) or at the
    nominal radius (as any MuJoCo renderer draws it); the tip is closed at its centre."""
    model, data = arm if form == "reduced" else arm_radius_joints
    d = _bent(model, data, bend=0.3, radius=1.0 if form == "reduced" else 0.8, strut=1.3)
    top, base = ArmIndex.from_model(model, 1).radii(d.qpos)
    nominal = ArmIndex.from_model(model, 1).nominal_radii
    want = np.concatenate([[base[0]], 0.5 * (top[:-1] + base[1:]), [top[-1]]])
    if form == "reduced":  # R = R0 sqrt(h0 / h): thinner by 1/sqrt(1.3) at every ring
        np.testing.assert_allclose(want, nominal / np.sqrt(1.3), rtol=1e-9)
    with render.Renderer(model, W, H, follow_shape=follow) as r:
        r.update_scene(d)
        verts = _skin_vertices(model, r.scene)
    rings = _skin_rings(model)
    assert len(rings) == 21
    for k, (body, ids) in enumerate(rings):
        rot = d.xmat[body].reshape(3, 3)
        local = (verts[ids] - d.xpos[body]) @ rot  # in the platform frame
        radial = np.linalg.norm(local[:, :2], axis=1)
        np.testing.assert_allclose(local[:, 2], 0.0, atol=1e-5)  # in the platform plane
        rim = radial > 1e-6
        np.testing.assert_allclose(local[rim, :2].mean(axis=0), 0.0, atol=1e-5)
        np.testing.assert_allclose(radial[rim], want[k] if follow else nominal[k], rtol=1e-4)
    assert (~rim).sum() == 1  # the tip's centre vertex closes the tube


def test_skin_is_a_closed_outward_surface_in_any_pose(arm):
    """The drawn surface is watertight with positive volume, straight and bent; straight, its
    volume is that of the frustums through its rings (each ring a 16-gon)."""
    trimesh = pytest.importorskip("trimesh")
    model, data = arm
    sid = model.skin(nm.skin(1)).id
    faces = model.skin_face[model.skin_faceadr[sid]:
                            model.skin_faceadr[sid] + model.skin_facenum[sid]]
    with render.Renderer(model, W, H) as r:
        for bend in (0.0, 0.4):
            r.update_scene(_bent(model, data, bend=bend))
            mesh = trimesh.Trimesh(_skin_vertices(model, r.scene), faces, process=False)
            assert mesh.is_watertight and mesh.volume > 0
            if bend == 0.0:
                idx = ArmIndex.from_model(model, 1)
                rad, h = idx.nominal_radii, np.asarray(idx.nominal_struts)
                poly = 0.5 * 16 * np.sin(2 * np.pi / 16)  # area of a unit-radius 16-gon / r^2
                a = poly * rad ** 2
                frustums = np.sum(h / 3 * (a[:-1] + a[1:] + np.sqrt(a[:-1] * a[1:])))
                assert mesh.volume == pytest.approx(frustums, rel=1e-4)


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


# ------------------------------------------------------------------- videos that explain


def _frames(path):
    import imageio.v2 as iio

    with iio.get_reader(path) as reader:
        return [reader.get_data(0), reader.get_data(reader.count_frames() - 1)]


def test_trajectory_video_labels_every_frame_and_keeps_the_robot_in_view(tmp_path):
    """The label box (black, white text) sits in the top-left corner of every frame; the
    camera fixed in the world frames the whole run: the arm is in view at the start and at
    the end of a reach that swings it up and over."""
    from octomj.scenarios import load_scenario

    scenario = load_scenario("reach", overrides={"arm.n_segments": 10}, duration=2.0)
    sim = scenario.simulation()
    sim.run(2.0)
    path = render.render_trajectory_video(sim, tmp_path / "v.mp4", fps=10, label="reach",
                                          target=scenario.metrics["target_m"])
    for frame in _frames(path):
        corner = frame[6:28, 6:120].astype(int)
        assert (corner.max(axis=-1) < 40).mean() > 0.4  # the black box
        assert (corner.min(axis=-1) > 200).mean() > 0.02  # its white text
        robot = (frame[..., 0].astype(int) - frame[..., 2].astype(int) > 80)  # the red skin
        assert robot.sum() > 200
        ys, xs = np.nonzero(robot)
        assert ys.min() > 30 and xs.min() > 0 and xs.max() < frame.shape[1] - 1


def test_annotations_mark_target_mouth_attached_suckers_and_trail(octopus):
    model, data = octopus
    ann = render.Annotations(model, "swim", target=[0.3, 0.0, 0.2], mouth=[0.0, 0.0, 0.1])
    attached = np.zeros(len(ann.sucker_sites), dtype=bool)
    attached[[3, 40, 41]] = True
    with render.Renderer(model, W, H) as r:
        r.update_scene(data)
        before = r.scene.ngeom
        ann.add_to_scene(r.scene, data, attached)
        added = [r.scene.geoms[i] for i in range(before, r.scene.ngeom)]
        spheres = [g for g in added if g.type == mujoco.mjtGeom.mjGEOM_SPHERE]
        assert len(spheres) == 2 + 3  # target, mouth, three suckers
        marks = np.array([g.pos for g in spheres[2:]])
        np.testing.assert_allclose(marks, data.site_xpos[ann.sucker_sites[[3, 40, 41]]],
                                   atol=1e-6)
        moved = mujoco.MjData(model)
        moved.qpos[:] = data.qpos
        moved.qpos[:2] += 0.2  # the body travels 0.28 m
        mujoco.mj_kinematics(model, moved)
        r.update_scene(moved)
        ann.add_to_scene(r.scene, moved)
        assert len(ann.trail) == 2  # the trail joins the two positions, on the floor
        lines = [r.scene.geoms[i] for i in range(r.scene.ngeom)
                 if r.scene.geoms[i].type == mujoco.mjtGeom.mjGEOM_LINE]
        assert len(lines) == 1


def test_a_backend_that_cannot_render_here_costs_the_video_only(tmp_path):
    """GLFW without a display makes a context 'current' without loading OpenGL (it only
    warns): the run still writes its outputs and says in one line why there is no video."""
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    env["MUJOCO_GL"] = "glfw"
    out = tmp_path / "run"
    proc = subprocess.run([sys.executable, "-m", "octomj", "run", "reach", "--duration", "0.1",
                           "--out", str(out)], env=env, capture_output=True, text=True,
                          timeout=300)
    assert proc.returncode == 0, proc.stderr
    assert "Traceback" not in proc.stderr
    lines = [ln for ln in proc.stderr.splitlines() if "no video" in ln]
    assert len(lines) == 1 and "MUJOCO_GL=egl" in lines[0], proc.stderr
    assert (out / "metrics.json").exists() and not (out / "video.mp4").exists()
