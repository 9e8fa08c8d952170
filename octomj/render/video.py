"""Videos: an atomic MP4 writer, a recorder that grabs frames during a run, a video of a
recorded trajectory, and the first-look orbit of the home pose."""

from __future__ import annotations

import math
import os
import sys
import time
from pathlib import Path
from typing import TYPE_CHECKING

import imageio_ffmpeg
import mujoco
import numpy as np

from .. import mjcf_builder
from .. import naming as nm
from ..config import Config
from ..errors import VideoUnavailable
from .gl import gl_unavailable_reason
from .annotate import Annotations
from .renderer import Renderer, save_png

if TYPE_CHECKING:  # annotations only
    from ..sim.simulation import Simulation

VIDEO_SIZE = (640, 480)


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



class VideoRecorder:
    """A hook that renders a frame at ``fps`` simulated frames per second into an MP4: the
    camera tracks the body (eight arms) or frames the arm's start, and every frame carries
    ``label`` and the time, the target, the mouth, the attached suckers and the body's
    trail (:class:`~octomj.render.annotate.Annotations`). :func:`render_trajectory_video`,
    which knows the whole run, can frame all of it from a camera fixed in the world."""

    def __init__(self, sim: Simulation, path, fps: float = 30.0, camera=None,
                 size=VIDEO_SIZE, label: str = "", target=None, mouth=None):
        reason = gl_unavailable_reason()
        if reason is not None:
            raise VideoUnavailable(reason)
        self.path = Path(path)
        self.renderer = Renderer(sim.model, size[0], size[1], camera=camera, quality="fast")
        self.annotations = Annotations(sim.model, label, target, mouth=mouth)
        self.writer = VideoWriter(self.path, fps)
        self.writer.__enter__()
        self.render_time = 0.0
        self._open = True

    def __call__(self, sim: Simulation) -> None:
        t0 = time.perf_counter()
        r = self.renderer
        r.update_scene(sim.data)
        self.annotations.add_to_scene(r.scene, sim.data, sim.suckers.active_mask())
        self.writer.append(self.annotations.draw_label(r.render(), sim.data.time))
        self.render_time += time.perf_counter() - t0

    def close(self) -> Path | None:
        if not self._open:
            return None
        self._open = False
        self.renderer.close()
        if self.writer.frames == 0:
            self.writer.abort()
            return None
        return self.writer.close()

    def abort(self) -> None:
        if self._open:
            self._open = False
            self.renderer.close()
            self.writer.abort()


def attach_video(sim: Simulation, path, fps: float = 30.0, camera=None, label: str = "",
                 target=None, mouth=None) -> VideoRecorder | None:
    """Grab frames at ``fps`` during the run (a hook); None with a warning if no GL."""
    try:
        rec = VideoRecorder(sim, path, fps, camera, label=label, target=target, mouth=mouth)
    except VideoUnavailable as exc:
        print(f"octomj: warning: no video: {exc}", file=sys.stderr)
        return None
    sim.add_hook(rec, hz=fps)
    return rec


def recorder_of(sim) -> "VideoRecorder | None":
    """The video recorder attached to ``sim`` by :func:`attach_video`, if any."""
    return next((h.fn for h in sim.hooks if isinstance(h.fn, VideoRecorder)), None)


FRAMING_STATES = 60  # recorded states sampled to frame a whole run


def _pose(model: mujoco.MjModel, data: mujoco.MjData) -> None:
    """Positions of bodies, geoms, sites, lights and cameras at ``data.qpos`` (no physics)."""
    mujoco.mj_kinematics(model, data)
    mujoco.mj_comPos(model, data)
    mujoco.mj_camlight(model, data)


def render_trajectory_video(sim: Simulation, path, fps: float = 30.0, camera=None,
                            label: str = "", target=None, mouth=None) -> Path:
    """Render an MP4 from the recorded states (nearest samples at ``fps``), without stepping.

    Without a named ``camera`` the view is fixed in the world and frames the whole run (the
    robot, objects and ``target`` at every state), so travel shows as travel; each frame
    carries ``label`` and the time, the target, the mouth, the suckers attached at that
    sample and the body's trail so far."""
    reason = gl_unavailable_reason()
    if reason is not None:
        raise VideoUnavailable(reason)
    traj = sim.trajectory()
    t = traj["time"]
    if len(t) == 0:
        raise VideoUnavailable("nothing was recorded")
    model = sim.model
    data = mujoco.MjData(model)
    frames = np.arange(t[0], t[-1] + 0.5 / fps, 1.0 / fps)
    attached = traj["sucker_body"].reshape(len(t), -1) >= 0
    with Renderer(model, *VIDEO_SIZE, camera=camera, quality="fast") as r, \
            VideoWriter(path, fps) as w:
        if camera is None:
            r.camera.type = mujoco.mjtCamera.mjCAMERA_FREE
            boxes = []
            for k in np.unique(np.linspace(0, len(t) - 1, FRAMING_STATES).astype(int)):
                data.qpos[:] = traj["qpos"][k]
                mujoco.mj_kinematics(model, data)
                boxes += list(r.robot_box(data))
            boxes += [np.asarray(p, float) for p in (target, mouth) if p is not None]
            boxes = np.array(boxes)
            r.frame_box(boxes.min(axis=0), boxes.max(axis=0))
        ann = Annotations(model, label, target, mouth=mouth)
        for tf in frames:
            k = int(np.clip(np.searchsorted(t, tf - 1e-9), 0, len(t) - 1))
            data.qpos[:] = traj["qpos"][k]
            _pose(model, data)
            r.update_scene(data)
            ann.add_to_scene(r.scene, data, attached[k])
            w.append(ann.draw_label(r.render(), float(t[k])))
    return Path(path)


def render_home(cfg=None, out_dir: str | os.PathLike = ".", seconds: float = 2.0,
                fps: float = 30, width: int = 640, height: int = 480,
                quality: str = "fast") -> dict:
    """The first look: the robot in its ``home`` keyframe, as ``home.png`` and a
    ``home.mp4`` in which the camera orbits once around it (no physics).

    Returns ``{"png": Path, "mp4": Path, "frames": int, "fps": frames rendered and
    encoded per wall second, "render_fps": frames rendered per wall second}``.
    """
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
