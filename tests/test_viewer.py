"""``octomj view``: the passive viewer loop (paced, pausable, closable) and a real window on a
virtual display."""

import os
import shutil
import subprocess
import sys
import time
from contextlib import contextmanager

import numpy as np
import pytest

from octomj.scenarios import load_scenario
from octomj.viewer import SPACE, Pacer, view

from xwd import read_xwd  # tests/xwd.py


class FakeClock:
    def __init__(self):
        self.t = 0.0

    def __call__(self):
        return self.t

    def sleep(self, dt):
        self.t += dt


def test_pacer_holds_simulated_time_to_the_wall_clock():
    clock = FakeClock()
    pacer = Pacer(2.0, clock=clock, sleep=clock.sleep)
    pacer.wait(1.0)  # 1 s simulated at 2x: half a second of wall time
    assert clock.t == pytest.approx(0.5)
    clock.t += 3.0  # a pause of 3 s ...
    pacer.restart(1.0)  # ... does not count
    pacer.wait(1.5)
    assert clock.t == pytest.approx(3.75)
    pacer.wait(1.2)  # behind already: no sleep
    assert clock.t == pytest.approx(3.75)


class FakeViewer:
    """Stands in for mujoco.viewer's handle: counts syncs, closes after ``close_after``."""

    def __init__(self, key_callback, close_after=None, pause_at=None):
        self.key, self.close_after, self.pause_at = key_callback, close_after, pause_at
        self.syncs, self.closed = 0, False

    def is_running(self):
        return not self.closed and (self.close_after is None or self.syncs < self.close_after)

    @contextmanager
    def lock(self):
        yield

    def sync(self):
        self.syncs += 1
        if self.pause_at is not None and self.syncs in self.pause_at:
            self.key(SPACE)

    def close(self):
        self.closed = True


def _launcher(**kwargs):
    made = []

    def launch(model, data, key_callback):
        made.append(FakeViewer(key_callback, **kwargs))
        return made[-1]
    return launch, made


def test_view_runs_the_controller_to_the_end_and_closes():
    launch, made = _launcher()
    scenario = load_scenario("elongate")
    result = view(scenario, speed=1e6, duration=0.3, launch=launch)
    assert result["sim_time_s"] == pytest.approx(0.3) and not result["closed"]
    assert made[0].syncs == 30 and made[0].closed  # one frame per 10 ms control step


def test_space_pauses_and_closing_the_window_stops():
    launch, made = _launcher(close_after=12, pause_at={3, 6})
    result = view(load_scenario("elongate"), speed=1e6, duration=1.0, launch=launch)
    assert result["closed"] and result["paused_s"] > 0.0
    # 12 frames, two of them paused (frames 4..6 were shown without stepping)
    assert result["sim_time_s"] == pytest.approx(0.09)


@pytest.mark.skipif(shutil.which("Xvfb") is None or shutil.which("xwd") is None,
                    reason="needs Xvfb and xwd (the project's set-up installs them)")
def test_a_real_window_on_a_virtual_display(tmp_path):
    """`octomj view reach` opens MuJoCo's viewer on Xvfb, draws the arm (a screenshot of the
    screen is not blank), runs its 3 s at real time and exits cleanly."""
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", "1", "-screen", "0", "800x600x24"],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
    try:
        display = ":" + xvfb.stdout.readline().decode().strip()
        env = dict(os.environ, DISPLAY=display)
        env.pop("MUJOCO_GL", None)  # the viewer opens a GLFW window, not an EGL surface
        t0 = time.perf_counter()
        run = subprocess.Popen([sys.executable, "-m", "octomj.cli", "view", "reach",
                                "--duration", "3"], env=env, stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True)
        best = 0.0
        while run.poll() is None and time.perf_counter() - t0 < 60:
            time.sleep(0.5)
            shot = tmp_path / "shot.xwd"
            if subprocess.run(["xwd", "-root", "-silent", "-display", display, "-out",
                               str(shot)], capture_output=True).returncode == 0:
                img = read_xwd(shot)
                best = max(best, float(img.std()))
                if best > 20.0:
                    np.save(tmp_path / "shot.npy", img)
        out, err = run.communicate(timeout=60)
        wall = time.perf_counter() - t0
    finally:
        xvfb.kill()
        xvfb.wait()
    assert run.returncode == 0, err
    assert "reach: viewed 3.00 s simulated (done)" in out
    assert best > 20.0  # the viewer's panels and the scene, not a blank screen
    assert wall > 3.0  # paced: 3 s simulated take at least 3 s
