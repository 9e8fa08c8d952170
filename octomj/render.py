"""Headless rendering (Mesa EGL or OSMesa on a CPU): frames, PNGs and MP4 videos.

The renderer is a thin layer over :class:`mujoco.Renderer` that

* picks a headless OpenGL backend (``MUJOCO_GL=egl`` unless the user chose another);
* defaults to settings that are fast on a CPU (Mesa): no shadows, reflections,
  haze or multisampling, sites and tendons hidden, only geom groups 0 (scene)
  and 2 (robot visuals) shown; ``quality="pretty"`` turns the eye candy back on;
* draws the static truncated-cone meshes of the arm segments on the simulated arm:
  each runs from its parent platform's centre to its own, with the current mean
  radius, posed in the :class:`mujoco.MjvScene` after ``update_scene``, and spheres
  close the joints (see :class:`ShapeFollower`);
* frames the robot with a free camera (tracking ``body`` for the eight-arm robot), or
  uses a named model camera.

``render_frame``, ``save_png``, ``VideoWriter`` (atomic MP4 writing) and ``render_home``
(the first-look demo) build on it.
"""

from __future__ import annotations

import os

# Before mujoco's renderer is first created (mujoco reads this when it is imported; see
# _select_gl_backend for the case where it was imported before this line ran).
os.environ.setdefault("MUJOCO_GL", "egl")

import math  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any  # noqa: E402

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from . import naming as nm  # noqa: E402
from .kinematics import ArmIndex, count_arms  # noqa: E402

VISUAL_GROUP = 2  # mjcf_builder.VISUAL_GROUP: the robot's visual geoms
SCENE_GROUP = 0  # the floor and other scene geoms
QUALITIES = ("fast", "pretty")

_RND = mujoco.mjtRndFlag
# Off in "fast": each of these costs more than it shows on a CPU renderer (Mesa). The
# skybox stays on (about 25% of a fast frame, and without it the sky is black).
_FAST_OFF = (_RND.mjRND_SHADOW, _RND.mjRND_REFLECTION, _RND.mjRND_HAZE)


# ----------------------------------------------------------------------------- GL backend


def _select_gl_backend() -> None:
    """Make mujoco's renderer use the backend named by ``MUJOCO_GL``.

    mujoco chooses its OpenGL backend once, when ``import mujoco`` runs. If mujoco was
    imported before ``MUJOCO_GL`` was set (octomj imports mujoco before this module is
    loaded), it chose GLFW, which needs a display. In that case only, switch it to the
    backend the environment now names (``egl`` by default here, or ``osmesa``).
    """
    want = os.environ.get("MUJOCO_GL", "").lower().strip()
    try:
        from mujoco.rendering.classic import gl_context
    except ImportError:  # a mujoco without the classic renderer layout
        return
    chosen = getattr(gl_context, "_MUJOCO_GL", want)
    if chosen == want or chosen != "" or want not in ("egl", "osmesa"):
        return  # the user picked a backend before importing mujoco: respect it
    if want == "egl":
        from mujoco.egl import GLContext
    else:
        from mujoco.osmesa import GLContext
    gl_context.GLContext = GLContext
    gl_context._MUJOCO_GL = want


def gl_unavailable_reason() -> str | None:
    """None if an offscreen OpenGL context can be created here, else why not (one line)."""
    try:
        _select_gl_backend()
        from mujoco.rendering.classic import gl_context

        ctx = gl_context.GLContext(16, 16)
        ctx.make_current()
        ctx.free()
    except Exception as exc:  # noqa: BLE001 - any failure means "no GL here"
        backend = os.environ.get("MUJOCO_GL", "")
        return f"no OpenGL context (MUJOCO_GL={backend!r}): {type(exc).__name__}: {exc}"
    return None


# ----------------------------------------------------------------------------- shape


class ShapeFollower:
    """Poses the segments' visual meshes in a scene on the simulated arm.

    The mesh of segment j is a truncated cone at nominal geometry: base (radius R_b0) at
    body z = -h0, platform (R_t0) at z = 0, attached to platform body j. Physically the
    segment spans from its parent's origin p0 (the arm base for j = 1, else platform
    j - 1) to its own origin p1, while platform j's frame is turned by the universal
    joint at p1, so drawing the mesh in the platform frame would pivot every cone about
    its top and open wedge gaps when the arm bends. Instead, after ``update_scene``,
    every segment's scene geom is posed in a frame with origin p1, z axis
    u = (p1 - p0) / |p1 - p0| and x axis the platform's x projected normal to u (a stable
    roll), and scaled in that frame by ``diag(s_r, s_r, |p1 - p0| / h0)`` with
    s_r = (R_t + R_b) / (R_t0 + R_b0), the segment's current radii over their nominal ones
    (:meth:`ArmIndex.radii`, either arm form): the cone then runs
    exactly from p0 to p1. MuJoCo recentres a mesh geom on its centroid and turns it to
    its principal axes; the model's ``geom_pos`` / ``geom_quat`` (the mesh frame in the
    nominal segment frame) carry that offset, so with A = R diag(s_r, s_r, s_z) the scene
    geom gets ``mat = A geom_mat`` and ``pos = p1 + A geom_pos``. The renderer draws
    meshes with ``glMultMatrix(mat)`` and ``GL_NORMALIZE``, so a non-orthonormal ``mat``
    scales the mesh and keeps its shading right.

    Where two segments meet, their end faces are normal to different axes; a sphere at
    each inner platform centre (``joints=True``) fills the wedge between them so the arm
    reads as one continuous tube. Its radius is the smaller of the two drawn end radii
    there, times ``JOINT_RADIUS_FACTOR`` (just under the rims of the 24-sided cones, so
    the surfaces fight little in the depth buffer). A sphere costs about as much to draw as
    ten segment meshes on a CPU renderer, so joints bent by less than
    ``JOINT_MIN_ANGLE`` (where the gap is under a hundredth of the radius) get none. The
    spheres go into the scene's spare geom slots (as many as ``scene.maxgeom`` leaves).
    """

    JOINT_RADIUS_FACTOR = 0.997  # smaller leaves hairline notches at the rims, larger
    # pokes through the cone's facets (cos(pi / 24) = 0.991) and fights them in depth
    JOINT_MIN_ANGLE = 0.005  # rad

    def __init__(self, model: mujoco.MjModel, joints: bool = True):
        geom, top0, base0, inner, arms = ([] for _ in range(5))
        obj = mujoco.mjtObj
        for m in range(1, count_arms(model) + 1):
            index = ArmIndex.from_model(model, m)
            ids = [mujoco.mj_name2id(model, obj.mjOBJ_GEOM, nm.visual(m, j))
                   for j in range(1, index.n + 1)]
            if not ids or min(ids) < 0 or any(
                    model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH for g in ids):
                continue
            arms.append(index)
            geom.extend(ids)
            top0.extend(index.nominal_radii[1:])
            base0.extend(index.nominal_radii[:-1])
            inner.extend([True] * (index.n - 1) + [False])  # followed by another segment
        self._arms = arms
        self._h0 = np.concatenate([a.nominal_struts for a in arms]) if arms else np.zeros(0)
        self._top0 = np.asarray(top0, dtype=float)
        self._base0 = np.asarray(base0, dtype=float)
        self._r0_sum = self._top0 + self._base0
        self._inner = np.asarray(inner, dtype=bool)
        self.joints = bool(joints)
        self.geom_ids = np.asarray(geom, dtype=int)
        self.body_ids = np.asarray(model.geom_bodyid[self.geom_ids], dtype=int)
        self.parent_ids = np.asarray(model.body_parentid[self.body_ids], dtype=int)
        # the mesh frame in the nominal segment frame (origin: platform centre, z: axis)
        self._mesh_pos = np.asarray(model.geom_pos[self.geom_ids], dtype=float).reshape(-1, 3)
        mats = np.zeros((len(geom), 9))
        for k, gid in enumerate(self.geom_ids):
            mujoco.mju_quat2Mat(mats[k], model.geom_quat[gid])
        self._mesh_mat = mats.reshape(-1, 3, 3)
        # model geom id -> row in the arrays above (-1: not a segment visual)
        self._row = np.full(model.ngeom, -1, dtype=int)
        self._row[self.geom_ids] = np.arange(len(geom))

    def __len__(self) -> int:
        return len(self.geom_ids)

    def scales(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """(radial, axial) scale factors of every segment visual, from ``data``.

        Radial: current over nominal mean radius (R_t + R_b) / (R_t0 + R_b0); axial: the
        current segment length |p1 - p0| over h0.
        """
        radii = [a.radii(data.qpos) for a in self._arms]
        radial = (np.concatenate([t + b for t, b in radii]) if radii else np.zeros(0)) \
            / self._r0_sum
        length = np.linalg.norm(data.xpos[self.body_ids] - data.xpos[self.parent_ids], axis=1)
        return radial, length / self._h0

    def frames(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """(origin p1 (n, 3), rotation (n, 3, 3)) of every segment's drawing frame: z along
        p1 - p0, x the platform's x axis projected normal to it."""
        p1 = data.xpos[self.body_ids]
        axis = p1 - data.xpos[self.parent_ids]
        length = np.linalg.norm(axis, axis=1)
        rot = data.xmat[self.body_ids].reshape(-1, 3, 3)
        z = np.where(length[:, None] > 1e-12, axis / np.maximum(length, 1e-300)[:, None],
                     rot[:, :, 2])
        x = rot[:, :, 0]
        x = x - np.sum(x * z, axis=1)[:, None] * z
        xn = np.linalg.norm(x, axis=1)
        bad = xn < 1e-9  # platform x along the segment axis (a > 90 degree bend): use y
        if bad.any():
            y_alt = rot[bad, :, 1]
            x[bad] = np.cross(y_alt, z[bad])
            xn[bad] = np.linalg.norm(x[bad], axis=1)
        x /= xn[:, None]
        y = np.cross(z, x)
        return p1, np.stack([x, y, z], axis=2)

    def apply(self, scene: mujoco.MjvScene, data: mujoco.MjData) -> int:
        """Pose the segment geoms of ``scene`` (filled from ``data``) and add the joint
        spheres; returns how many segment geoms were posed."""
        if not len(self):
            return 0
        radial, axial = self.scales(data)
        p1, rot = self.frames(data)
        # A = R diag(s_r, s_r, s_z): the nominal segment frame -> world, scaled
        a = rot * np.stack([radial, radial, axial], axis=1)[:, None, :]
        mats = a @ self._mesh_mat
        pos = p1 + np.einsum("nij,nj->ni", a, self._mesh_pos)
        geom_obj = int(mujoco.mjtObj.mjOBJ_GEOM)
        rows = []
        ngeom = scene.ngeom
        geoms = scene.geoms
        for k in range(ngeom):
            g = geoms[k]
            if g.objtype != geom_obj:
                continue
            objid = g.objid
            row = self._row[objid] if 0 <= objid < len(self._row) else -1
            if row < 0:
                continue
            g.mat[:] = mats[row]
            g.pos[:] = pos[row]
            rows.append((row, k))
        if self.joints:
            self._add_joints(scene, rows, p1, rot[:, :, 2], radial)
        return len(rows)

    def _add_joints(self, scene, rows, p1, axis, radial) -> None:
        """A sphere at each inner platform centre where the arm bends (see the class doc)."""
        n = len(self)
        nxt = np.minimum(np.arange(n) + 1, n - 1)  # the next segment (same arm if inner)
        cos_bend = np.sum(axis * axis[nxt], axis=1)
        want = self._inner & (cos_bend < math.cos(self.JOINT_MIN_ANGLE))
        # drawn end radii: top of this cone, base of the next (both nominally R_t0 here)
        radius = self.JOINT_RADIUS_FACTOR * self._top0 * np.minimum(radial, radial[nxt])
        sphere = int(mujoco.mjtGeom.mjGEOM_SPHERE)
        eye = np.eye(3).ravel()
        size = np.zeros(3)
        for row, k in rows:
            if not want[row]:
                continue
            if scene.ngeom >= scene.maxgeom:
                break
            src = scene.geoms[k]
            g = scene.geoms[scene.ngeom]
            size[0] = radius[row]
            mujoco.mjv_initGeom(g, sphere, size, p1[row], eye, src.rgba)
            g.emission, g.specular, g.shininess = src.emission, src.specular, src.shininess
            g.reflectance, g.matid = src.reflectance, src.matid
            # mjv_initGeom leaves these to the caller: a decoration of no model object
            g.objtype, g.objid = int(mujoco.mjtObj.mjOBJ_UNKNOWN), -1
            g.category, g.segid = src.category, scene.ngeom
            scene.ngeom += 1


# ----------------------------------------------------------------------------- renderer


def _robot_root(model: mujoco.MjModel) -> int:
    """Body id of the free-floating robot body, or -1 for a fixed-base model."""
    bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm.BODY)
    if bid >= 0 and model.body_jntnum[bid] > 0 and \
            model.jnt_type[model.body_jntadr[bid]] == mujoco.mjtJoint.mjJNT_FREE:
        return bid
    return -1


class Renderer:
    """Offscreen renderer of octomj models; ``render(data)`` returns an (H, W, 3) uint8 array.

    ``camera``: None for the default free camera framing the robot (tracking ``body`` when
    the robot floats free), a model camera's name or id, or an :class:`mujoco.MjvCamera`.
    ``quality``: ``"fast"`` (the default, see the module docstring) or ``"pretty"``
    (model's multisampling, shadows from the lights, reflections, skybox, haze).
    ``follow_shape``: pose the segment meshes between the platform centres, at the
    current radii, with spheres at the joints (see :class:`ShapeFollower`).
    ``geomgroups``: the geom groups shown.
    """

    def __init__(self, model: mujoco.MjModel, width: int = 640, height: int = 480,
                 camera: Any = None, *, quality: str = "fast", follow_shape: bool = True,
                 geomgroups: tuple[int, ...] = (SCENE_GROUP, VISUAL_GROUP)):
        if quality not in QUALITIES:
            raise ValueError(f"quality = {quality!r}: expected one of {QUALITIES}")
        if width < 1 or height < 1:
            raise ValueError(f"image size {width}x{height}: expected positive integers")
        self.model, self.width, self.height, self.quality = model, int(width), int(height), quality
        _select_gl_backend()
        vis = model.vis
        saved = (vis.quality.offsamples, vis.global_.offwidth, vis.global_.offheight)
        # The multisample count and buffer size are read when the GL context is made;
        # set them for this renderer only and restore the model afterwards.
        if quality == "fast":
            vis.quality.offsamples = 0
        vis.global_.offwidth = max(vis.global_.offwidth, self.width)
        vis.global_.offheight = max(vis.global_.offheight, self.height)
        try:
            self._renderer = mujoco.Renderer(model, height=self.height, width=self.width)
        finally:
            vis.quality.offsamples, vis.global_.offwidth, vis.global_.offheight = saved

        scene = self._renderer.scene
        if quality == "fast":
            for flag in _FAST_OFF:
                scene.flags[flag] = 0
        else:
            for flag in _FAST_OFF:
                scene.flags[flag] = 1

        self.option = mujoco.MjvOption()
        self.option.geomgroup[:] = 0
        for grp in geomgroups:
            self.option.geomgroup[grp] = 1
        self.option.sitegroup[:] = 0
        self.option.tendongroup[:] = 0
        self.option.flexgroup[:] = 0
        self.option.skingroup[:] = 0

        self.shape = ShapeFollower(model) if follow_shape else None
        self._framed = False
        if camera is None:
            self.camera = mujoco.MjvCamera()
            mujoco.mjv_defaultFreeCamera(model, self.camera)
            root = _robot_root(model)
            if root >= 0:
                self.camera.type = mujoco.mjtCamera.mjCAMERA_TRACKING
                self.camera.trackbodyid = root
            self.camera.azimuth, self.camera.elevation = 135.0, -25.0
        elif isinstance(camera, mujoco.MjvCamera):
            self.camera, self._framed = camera, True
        else:
            cid = camera
            if isinstance(camera, str):
                cid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
                if cid < 0:
                    names = [model.camera(i).name for i in range(model.ncam)]
                    raise ValueError(f"camera {camera!r} not in the model (has {names})")
            if not 0 <= int(cid) < model.ncam:
                raise ValueError(f"camera id {cid}: expected 0..{model.ncam - 1}")
            self.camera = mujoco.MjvCamera()
            self.camera.type = mujoco.mjtCamera.mjCAMERA_FIXED
            self.camera.fixedcamid = int(cid)
            self._framed = True

    # -- camera

    def frame(self, data: mujoco.MjData, margin: float = 1.0) -> None:
        """Point the free camera at the robot in ``data`` and back off until all of it fits."""
        m = self.model
        ids = [i for i in range(m.ngeom)
               if m.geom_group[i] == VISUAL_GROUP and m.geom_bodyid[i] != 0]
        if not ids:
            ids = [i for i in range(m.ngeom) if m.geom_bodyid[i] != 0] or list(range(m.ngeom))
        pts = data.geom_xpos[ids]
        rb = m.geom_rbound[ids]
        lo = (pts - rb[:, None]).min(axis=0)
        hi = (pts + rb[:, None]).max(axis=0)
        center = 0.5 * (lo + hi)
        radius = max(float(np.max(np.linalg.norm(pts - center, axis=1) + rb)), 1e-3)
        fovy = math.radians(float(m.vis.global_.fovy))
        fovx = 2.0 * math.atan(math.tan(0.5 * fovy) * self.width / self.height)
        half = 0.5 * min(fovx, fovy)
        self.camera.lookat[:] = center
        self.camera.distance = margin * radius / math.sin(half)
        self._framed = True

    # -- rendering

    @property
    def scene(self) -> mujoco.MjvScene:
        return self._renderer.scene

    def update_scene(self, data: mujoco.MjData) -> None:
        """Fill the scene from ``data`` (and pose the segment meshes)."""
        if not self._framed:
            self.frame(data)
        self._renderer.update_scene(data, camera=self.camera, scene_option=self.option)
        if self.quality == "pretty":
            scene = self.scene
            for k in range(scene.nlight):
                scene.lights[k].castshadow = 1
        if self.shape is not None:
            self.shape.apply(self.scene, data)

    def render(self, data: mujoco.MjData | None = None) -> np.ndarray:
        """The current image (H, W, 3) uint8; with ``data``, update the scene from it first."""
        if data is not None:
            self.update_scene(data)
        return self._renderer.render()

    def close(self) -> None:
        if getattr(self, "_renderer", None) is not None:
            self._renderer.close()
            self._renderer = None

    def __enter__(self) -> Renderer:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


def render_frame(model: mujoco.MjModel, data: mujoco.MjData, width: int = 640,
                 height: int = 480, camera: Any = None, **kwargs) -> np.ndarray:
    """One image (H, W, 3) uint8 of ``data``; makes and frees a renderer (use
    :class:`Renderer` for many frames). ``kwargs`` go to :class:`Renderer`."""
    with Renderer(model, width, height, camera, **kwargs) as r:
        return r.render(data)


# ----------------------------------------------------------------------------- files


def save_png(path: str | os.PathLike, frame: np.ndarray) -> Path:
    """Write an (H, W, 3) uint8 image as PNG, atomically; returns the path."""
    import imageio.v3 as iio

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.png")
    try:
        iio.imwrite(tmp, np.ascontiguousarray(frame, dtype=np.uint8), extension=".png")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


class VideoWriter:
    """MP4 (H.264, yuv420p) writer via imageio-ffmpeg, written atomically.

    Frames go to a temporary file in the target folder, renamed to ``path`` when the
    writer closes normally; if the ``with`` block raises, the temporary file is removed
    and ``path`` is left as it was. The frame size is fixed by the first frame (even
    width and height are required by yuv420p; odd sizes are padded by one pixel).
    """

    def __init__(self, path: str | os.PathLike, fps: float = 30.0, quality: float = 7.0):
        if not (fps > 0 and math.isfinite(fps)):
            raise ValueError(f"fps = {fps!r}: expected a positive number")
        self.path = Path(path)
        self.fps = float(fps)
        self.quality = quality
        self.frames = 0
        self._tmp = self.path.with_name(f".{self.path.stem}.{os.getpid()}.tmp.mp4")
        self._gen = None
        self._size = None

    def __enter__(self) -> VideoWriter:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        return self

    def append(self, frame: np.ndarray) -> None:
        import imageio_ffmpeg

        frame = np.asarray(frame)
        if frame.ndim != 3 or frame.shape[2] != 3:
            raise ValueError(f"frame shape {frame.shape}: expected (H, W, 3)")
        h, w = frame.shape[:2]
        ph, pw = h + h % 2, w + w % 2
        if self._gen is None:
            self._size = (h, w)
            self._gen = imageio_ffmpeg.write_frames(
                str(self._tmp), (pw, ph), fps=self.fps, codec="libx264",
                pix_fmt_in="rgb24", pix_fmt_out="yuv420p", quality=self.quality,
                macro_block_size=1, output_params=["-movflags", "+faststart"])
            self._gen.send(None)
        elif (h, w) != self._size:
            raise ValueError(f"frame size {w}x{h} differs from the first {self._size[1]}x"
                             f"{self._size[0]}")
        if (ph, pw) != (h, w):
            frame = np.pad(frame, ((0, ph - h), (0, pw - w), (0, 0)), mode="edge")
        self._gen.send(np.ascontiguousarray(frame, dtype=np.uint8))
        self.frames += 1

    write = append

    def close(self) -> Path:
        """Finish the file and move it into place; returns the path."""
        if self._gen is None:
            raise ValueError(f"{self.path}: no frames were written")
        gen, self._gen = self._gen, None
        try:
            gen.close()
            os.replace(self._tmp, self.path)
        finally:
            self._tmp.unlink(missing_ok=True)
        return self.path

    def abort(self) -> None:
        """Stop writing and remove the temporary file."""
        gen, self._gen = self._gen, None
        try:
            if gen is not None:
                gen.close()
        finally:
            self._tmp.unlink(missing_ok=True)

    def __exit__(self, exc_type, exc, tb) -> None:
        if exc_type is not None:
            self.abort()
        else:
            self.close()


# ----------------------------------------------------------------------------- demo


def render_home(cfg=None, out_dir: str | os.PathLike = ".", seconds: float = 2.0,
                fps: float = 30, width: int = 640, height: int = 480,
                quality: str = "fast") -> dict:
    """The first look: the robot in its ``home`` keyframe, as ``home.png`` and a
    ``home.mp4`` in which the camera orbits once around it (no physics).

    Returns ``{"png": Path, "mp4": Path, "frames": int, "fps": frames rendered and
    encoded per wall second, "render_fps": frames rendered per wall second}``.
    """
    from . import mjcf_builder
    from .config import Config

    cfg = cfg or Config()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    model = mjcf_builder.build_model(cfg)
    data = mujoco.MjData(model)
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
    if key >= 0:
        mujoco.mj_resetDataKeyframe(model, data, key)
    mujoco.mj_forward(model, data)

    n_frames = max(1, int(round(seconds * fps)))
    render_time = 0.0
    with Renderer(model, width, height, quality=quality) as r:
        r.update_scene(data)
        png = save_png(out / "home.png", r.render())
        azimuth0 = float(r.camera.azimuth)
        start = time.perf_counter()
        with VideoWriter(out / "home.mp4", fps) as video:
            for k in range(n_frames):
                r.camera.azimuth = azimuth0 + 360.0 * k / n_frames
                t0 = time.perf_counter()
                frame = r.render(data)
                render_time += time.perf_counter() - t0
                video.append(frame)
        total = time.perf_counter() - start
    return {"png": png, "mp4": out / "home.mp4", "frames": n_frames,
            "fps": n_frames / total, "render_fps": n_frames / max(render_time, 1e-9)}
