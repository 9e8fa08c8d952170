"""Headless OpenGL: which backend mujoco's renderer uses, and whether one works here."""

from __future__ import annotations

import gc
import os
import re
import sys
import warnings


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
    backend = os.environ.get("MUJOCO_GL", "")
    hook = sys.unraisablehook
    # a backend whose context fails half-built (OSMesa without its library) complains again
    # from the context's __del__, and GLFW reports a missing display as Python warnings
    # before failing: the one line below says it all
    sys.unraisablehook = lambda unraisable: None
    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            failure = _probe()
        gc.collect()  # what the failure left half-built goes now, under the quiet hook
    finally:
        sys.unraisablehook = hook
    if failure is None:
        return None
    # GLFW's "(65550) b'X11: ...'" as its text alone
    said = [re.sub(r"^\(\d+\) b'(.*)'$", r"\1", str(w.message)) for w in caught]
    hint = "; MUJOCO_GL=egl renders without a display" if backend.lower() == "glfw" else ""
    return f"no OpenGL context (MUJOCO_GL={backend!r}): {said[0] if said else failure}{hint}"


def _probe() -> str | None:
    """Create, use and free a tiny offscreen context as the renderer would; None if that
    works, else the error."""
    try:
        _select_gl_backend()
        import mujoco
        from mujoco.rendering.classic import gl_context

        ctx = gl_context.GLContext(16, 16)
        try:
            ctx.make_current()
            # what the renderer does next: a backend may make a context "current" without
            # loading OpenGL (GLFW without a display only warns), and this then fails
            mujoco.MjrContext(mujoco.MjModel.from_xml_string("<mujoco/>"),
                              mujoco.mjtFontScale.mjFONTSCALE_50.value).free()
        finally:
            ctx.free()
    except Exception as exc:  # noqa: BLE001 - any failure means "no GL here"
        return f"{type(exc).__name__}: {exc}"
    return None
