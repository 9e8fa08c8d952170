"""Headless rendering (Mesa EGL or OSMesa on a CPU): frames, PNGs and MP4 videos.

The renderer is a thin layer over :class:`mujoco.Renderer` that

* picks a headless OpenGL backend (``MUJOCO_GL=egl`` unless the user chose another);
* defaults to settings that are fast on a CPU (Mesa): no shadows, reflections,
  haze or multisampling, sites and tendons hidden, only geom groups 0 (scene)
  and 2 (robot visuals) shown; ``quality="pretty"`` turns the eye candy back on;
* draws each arm's skin (the model's continuous surface, which any MuJoCo renderer shows)
  at the arm's current radii (see :class:`SkinRadii`);
* frames the robot with a free camera (tracking ``body`` for the eight-arm robot), or
  uses a named model camera.

``render_frame``, ``save_png``, ``VideoWriter`` (atomic MP4 writing), ``VideoRecorder`` (frames
grabbed during a run), ``render_trajectory_video`` and ``render_home`` (the first-look demo)
build on it. Modules: ``gl`` (backend), ``shape``, ``renderer``, ``video``.
"""

from __future__ import annotations

import os

# Before mujoco's renderer is first created (mujoco reads this when it is imported; see
# gl._select_gl_backend for the case where it was imported before this line ran).
os.environ.setdefault("MUJOCO_GL", "egl")

from .annotate import Annotations  # noqa: E402
from .gl import gl_unavailable_reason  # noqa: E402
from .renderer import (QUALITIES, SCENE_GROUP, VISUAL_GROUP, Renderer,  # noqa: E402
                       render_frame, save_png)
from .shape import SkinRadii  # noqa: E402
from .video import (VIDEO_SIZE, VideoRecorder, VideoWriter, attach_video,  # noqa: E402
                    recorder_of, render_home, render_trajectory_video)

__all__ = ["Annotations", "QUALITIES", "SCENE_GROUP", "VISUAL_GROUP", "VIDEO_SIZE", "Renderer",
           "SkinRadii", "VideoRecorder", "VideoWriter", "attach_video",
           "gl_unavailable_reason", "recorder_of", "render_frame", "render_home",
           "render_trajectory_video", "save_png"]
