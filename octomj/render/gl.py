"""Headless OpenGL: which backend mujoco's renderer uses, and whether one works here."""

from __future__ import annotations

import os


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
