"""The renderer: a thin layer over :class:`mujoco.Renderer` with CPU-friendly defaults, the
arm's shape followed, and a camera that frames the robot; frames and PNG files."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Any

import imageio.v3 as iio
import mujoco
import numpy as np

from .. import naming as nm
from .gl import _select_gl_backend
from .shape import SkinRadii

VISUAL_GROUP = 2  # mjcf_builder.VISUAL_GROUP: the robot's visual geoms
SCENE_GROUP = 0  # the floor and other scene geoms
QUALITIES = ("fast", "pretty")

_RND = mujoco.mjtRndFlag
# Off in "fast": each of these costs more than it shows on a CPU renderer (Mesa). The
# skybox stays on (about 25% of a fast frame, and without it the sky is black).
_FAST_OFF = (_RND.mjRND_SHADOW, _RND.mjRND_REFLECTION, _RND.mjRND_HAZE)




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
    ``follow_shape``: draw the arms' skins at their current radii (:class:`SkinRadii`);
    False shows them at the nominal radii, as any other MuJoCo renderer does.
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
        for grp in geomgroups:  # the arms' skins are drawn with the visual geoms
            self.option.skingroup[grp] = 1

        self.shape = SkinRadii(model) if follow_shape else None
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

    def robot_box(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) corners of a box around every non-world geom (robot and objects):
        the segments' capsules outline the arms' skins."""
        m = self.model
        ids = [i for i in range(m.ngeom) if m.geom_bodyid[i] != 0] or list(range(m.ngeom))
        pts = data.geom_xpos[ids]
        rb = m.geom_rbound[ids][:, None]
        return (pts - rb).min(axis=0), (pts + rb).max(axis=0)

    def frame_box(self, lo, hi, margin: float = 1.0) -> None:
        """Point the free camera at a box and back off until all of it fits."""
        lo, hi = np.asarray(lo, float), np.asarray(hi, float)
        radius = max(0.5 * float(np.linalg.norm(hi - lo)), 1e-3)
        fovy = math.radians(float(self.model.vis.global_.fovy))
        fovx = 2.0 * math.atan(math.tan(0.5 * fovy) * self.width / self.height)
        half = 0.5 * min(fovx, fovy)
        self.camera.lookat[:] = 0.5 * (lo + hi)
        self.camera.distance = margin * radius / math.sin(half)
        self._framed = True

    def frame(self, data: mujoco.MjData, margin: float = 1.0) -> None:
        """Point the free camera at the robot in ``data`` and back off until all of it fits."""
        self.frame_box(*self.robot_box(data), margin)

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


def save_png(path: str | os.PathLike, frame: np.ndarray) -> Path:
    """Write an (H, W, 3) uint8 image as PNG, atomically; returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.stem}.{os.getpid()}.tmp.png")
    try:
        iio.imwrite(tmp, np.ascontiguousarray(frame, dtype=np.uint8), extension=".png")
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path
