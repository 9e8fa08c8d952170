"""``octomj view SCENARIO``: MuJoCo's interactive viewer with the scenario's controller in
the loop, paced to real time (or a multiple of it), for people with a display.

The viewer is MuJoCo's passive viewer (``mujoco.viewer.launch_passive``): the simulation
runs in this loop, one control step at a time, and the window shows every step. Space
pauses and resumes; closing the window or reaching the scenario's duration ends it. The
viewer draws MuJoCo's own geoms (the segment meshes at their nominal shape, not
octomj's shape-following video meshes).
"""

from __future__ import annotations

import os
import time


from .config import ConfigError
from .errors import UsageError

SPACE = 32  # GLFW key code


class Pacer:
    """Sleeps so that simulated time advances ``speed`` times as fast as the wall clock;
    a paused stretch does not count."""

    def __init__(self, speed: float, clock=time.perf_counter, sleep=time.sleep):
        self.speed, self.clock, self.sleep = speed, clock, sleep
        self.wall0 = clock()
        self.sim0 = 0.0

    def restart(self, sim_time: float) -> None:
        self.wall0, self.sim0 = self.clock(), sim_time

    def wait(self, sim_time: float) -> None:
        ahead = (sim_time - self.sim0) / self.speed - (self.clock() - self.wall0)
        if ahead > 0:
            self.sleep(ahead)


def view(scenario, seed: int = 0, speed: float = 1.0, duration: float | None = None,
         launch=None) -> dict:
    """Run ``scenario`` in the passive viewer; returns {"sim_time_s", "closed", "paused_s"}.

    ``launch`` replaces ``mujoco.viewer.launch_passive`` (for tests)."""
    if not (speed > 0 and speed < float("inf")):
        raise ConfigError("--speed", speed, "expected a positive number")
    if launch is None:
        if not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            raise UsageError("octomj view needs a display (DISPLAY is not set): run it under "
                             "one (e.g. xvfb-run -a octomj view ...), or use octomj run, "
                             "which writes a video")
        import mujoco.viewer  # here, not at the top: it needs GLFW and a display

        launch = mujoco.viewer.launch_passive
    sim = scenario.simulation(seed=seed)
    end = scenario.duration_s if duration is None else duration
    state = {"paused": False}

    def key(keycode: int) -> None:
        if keycode == SPACE:
            state["paused"] = not state["paused"]

    pacer = Pacer(speed)
    paused_s, closed = 0.0, False
    viewer = launch(sim.model, sim.data, key_callback=key)
    try:
        pacer.restart(sim.time)
        while sim.time < end - 0.5 * sim.dt and not sim.diverged:
            if not viewer.is_running():
                closed = True
                break
            if state["paused"]:
                t0 = time.perf_counter()
                viewer.sync()
                time.sleep(0.02)
                paused_s += time.perf_counter() - t0
                pacer.restart(sim.time)
                continue
            with viewer.lock():
                sim.run(min(sim.control_dt, end - sim.time))
            viewer.sync()
            pacer.wait(sim.time)
    finally:
        # close, then let the viewer's render thread finish before the window goes (leaving
        # it to the interpreter's exit can swap buffers into a destroyed window)
        viewer.close()
        deadline = time.perf_counter() + 2.0
        while viewer.is_running() and time.perf_counter() < deadline:
            time.sleep(0.01)
        time.sleep(0.2)
    return {"sim_time_s": float(sim.time), "closed": closed, "paused_s": paused_s,
            "diverged": bool(sim.diverged), "divergence_message": sim.divergence_message}
