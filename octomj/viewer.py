"""``octomj view SCENARIO`` (or ``TASK --policy DIR``): MuJoCo's interactive viewer with the
scenario's controller (or a trained policy) in the loop, paced to real time (or a multiple of
it), for people with a display.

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


class ScenarioStepper:
    """A scenario's simulation as the viewer steps it: one control step per call."""

    def __init__(self, scenario, seed: int = 0, duration: float | None = None):
        self.sim = scenario.simulation(seed=seed)
        self.model, self.data = self.sim.model, self.sim.data
        self.end = scenario.duration_s if duration is None else duration

    @property
    def time(self) -> float:
        return float(self.sim.time)

    @property
    def done(self) -> bool:
        return self.sim.time >= self.end - 0.5 * self.sim.dt or self.sim.diverged

    @property
    def divergence_message(self) -> str:
        return self.sim.divergence_message if self.sim.diverged else ""

    def advance(self) -> None:
        self.sim.run(min(self.sim.control_dt, self.end - self.sim.time))


def view(scenario, seed: int = 0, speed: float = 1.0, duration: float | None = None,
         launch=None, stepper=None) -> dict:
    """Run ``scenario`` (or any ``stepper``: ``model``, ``data``, ``time``, ``done``,
    ``divergence_message``, ``advance()``, e.g. a trained policy's episode) in the passive
    viewer; returns {"sim_time_s", "closed", "paused_s", "diverged", "divergence_message"}.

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
    run = stepper if stepper is not None else ScenarioStepper(scenario, seed, duration)
    state = {"paused": False}

    def key(keycode: int) -> None:
        if keycode == SPACE:
            state["paused"] = not state["paused"]

    pacer = Pacer(speed)
    paused_s, closed = 0.0, False
    viewer = launch(run.model, run.data, key_callback=key)
    try:
        pacer.restart(run.time)
        while not run.done:
            if not viewer.is_running():
                closed = True
                break
            if state["paused"]:
                t0 = time.perf_counter()
                viewer.sync()
                time.sleep(0.02)
                paused_s += time.perf_counter() - t0
                pacer.restart(run.time)
                continue
            with viewer.lock():
                run.advance()
            viewer.sync()
            pacer.wait(run.time)
    finally:
        # close, then let the viewer's render thread finish before the window goes (leaving
        # it to the interpreter's exit can swap buffers into a destroyed window)
        viewer.close()
        deadline = time.perf_counter() + 2.0
        while viewer.is_running() and time.perf_counter() < deadline:
            time.sleep(0.01)
        time.sleep(0.2)
    message = run.divergence_message
    return {"sim_time_s": float(run.time), "closed": closed, "paused_s": paused_s,
            "diverged": bool(message), "divergence_message": message}
