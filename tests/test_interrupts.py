"""Runs that end any way keep their data: real signals to a real child process, two real
processes into one folder, bounded model sizes, Python overrides as a mapping."""

import json
import os
import signal
import subprocess
import sys
import time

import mujoco
import numpy as np
import pytest

import octomj  # noqa: F401  (registers the plugins for loading model.xml)
from octomj.cli import main
from octomj.config import load_config
from octomj.outputs import LOCK_NAME
from octomj.scenarios import load_scenario


def _start(out, scenario="crawl", *extra):
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    return subprocess.Popen([sys.executable, "-m", "octomj.cli", "run", scenario, "--out",
                             str(out), *extra], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env)


def _wait_for_progress(proc, out, timeout=60.0):
    """Until the run has begun simulating (its output folder and lock exist), then a bit."""
    t0 = time.perf_counter()
    while not (out / LOCK_NAME).exists():
        assert proc.poll() is None, proc.communicate()
        assert time.perf_counter() - t0 < timeout
        time.sleep(0.05)


class _Stderr:
    """Reads a child's stderr as it comes (tqdm redraws with carriage returns, no newline)."""

    def __init__(self, proc):
        import threading

        self.text = ""
        self._proc = proc
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self):
        while True:
            chunk = self._proc.stderr.read(1)
            if not chunk:
                return
            self.text += chunk

    def simulated(self) -> float:
        """The latest simulated time the run's progress bar shows (0 before it shows one)."""
        import re

        times = re.findall(r"t = ([0-9.]+)/", self.text)
        return float(times[-1]) if times else 0.0

    def rest(self) -> str:
        self._thread.join(timeout=60)
        return self.text


def _wait_for_stepping(proc, err: _Stderr, timeout=120.0):
    """Until the run's progress bar shows simulated time past 0 (the run is stepping): an
    event of the run, not a delay, so that a slow machine waits as long as it needs."""
    t0 = time.perf_counter()
    while err.simulated() <= 0.0:
        assert proc.poll() is None, (proc.stdout.read(), err.text)
        assert time.perf_counter() - t0 < timeout, err.text
        time.sleep(0.05)


def _complete(out) -> dict:
    """Every output present, loadable, no temporary file, no lock left."""
    metrics = json.loads((out / "metrics.json").read_text())
    with np.load(out / "trajectory.npz") as npz:
        qpos, t = npz["qpos"], npz["time"]
    model = mujoco.MjModel.from_xml_path(str(out / "model.xml"))
    assert qpos.shape[1] == model.nq and len(t) == metrics["n_samples"] >= 1
    pngs = ["arm_snapshots.png", "volume_error.png"]
    if mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "body") >= 0:
        pngs.append("body_path.png")  # eight-arm runs
    for png in pngs:
        assert (out / png).read_bytes()[:4] == b"\x89PNG"
    names = os.listdir(out)
    assert not [n for n in names if "tmp" in n] and LOCK_NAME not in names, names
    return metrics


@pytest.mark.parametrize("sig, status", [(signal.SIGINT, 130), (signal.SIGTERM, 143)])
def test_a_signal_stops_the_run_and_keeps_its_outputs(tmp_path, sig, status):
    out = tmp_path / "run"
    proc = _start(out, "crawl", "--no-video")
    err = _Stderr(proc)
    _wait_for_progress(proc, out)
    _wait_for_stepping(proc, err)
    proc.send_signal(sig)
    stdout = proc.stdout.read()  # communicate() would take stderr from the reader
    proc.wait(timeout=60)
    stderr = err.rest()
    assert proc.returncode == status, stderr
    assert "Traceback" not in stderr and "interrupted by" in stderr
    assert "INTERRUPTED" in stdout
    metrics = _complete(out)
    assert metrics["interrupted"] is True and 0.0 < metrics["sim_time_s"] < 10.0


def test_interrupts_at_random_times_always_leave_complete_outputs(tmp_path):
    """A fuzz of the signal's timing: during the build, the run, the saving, with video."""
    rng = np.random.default_rng(0)
    for k, delay in enumerate(rng.uniform(0.0, 3.0, 4)):
        out = tmp_path / f"run{k}"
        proc = _start(out, "reach", "--duration", "1.5")
        _wait_for_progress(proc, out)
        time.sleep(float(delay))
        if proc.poll() is None:
            proc.send_signal(signal.SIGINT)
        stdout, stderr = proc.communicate(timeout=90)
        # a signal in the last instant, after main() returned, ends the interpreter by the
        # signal itself: a shell reports that as 130 too
        assert proc.returncode in (0, 130, -signal.SIGINT), stderr
        assert "Traceback" not in stderr
        metrics = _complete(out)
        assert metrics["interrupted"] == (metrics["sim_time_s"] < 1.5 - 1e-9)


def test_a_second_run_into_a_folder_in_use_fails_at_once(tmp_path, capsys):
    out = tmp_path / "shared"
    first = _start(out, "crawl", "--no-video", "--duration", "4")
    _wait_for_progress(first, out)
    t0 = time.perf_counter()
    code = main(["run", "reach", "--out", str(out), "--no-video"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and time.perf_counter() - t0 < 5.0
    assert len(err) == 1 and "in use by another octomj run" in err[0]
    assert f"pid {first.pid}" in err[0]
    first.communicate(timeout=90)
    assert first.returncode == 0
    assert _complete(out)["scenario"] == "crawl"  # untouched by the second run


def test_a_lock_left_by_a_killed_run_is_taken_over(tmp_path):
    out = tmp_path / "stale"
    out.mkdir()
    (out / LOCK_NAME).write_text(json.dumps({"pid": 2**22 + 12345, "command": "gone"}))
    assert main(["run", "elongate", "--out", str(out), "--no-video", "--duration", "0.1"]) == 0
    assert not (out / LOCK_NAME).exists()


def test_models_too_large_to_compile_quickly_are_refused(capsys):
    assert main(["run", "swim", "--set", "arm.n_segments=200", "--no-video"]) == 2
    err = capsys.readouterr().err
    assert "arm.n_segments = 200" in err and "at most 60 with 8 arm(s)" in err
    load_config(overrides=["robot='arm'", "arm.n_segments=200"])  # one long arm is fine
    load_config(overrides=["arm.n_segments=60"])


def test_python_overrides_as_a_mapping():
    a = load_scenario("reach", overrides={"arm.n_segments": 10, "gravity": 0.0})
    b = load_scenario("reach", overrides={"arm": {"n_segments": 10}, "gravity": 0})
    c = load_scenario("reach", overrides=["arm.n_segments=10", "gravity=0"])
    assert a.config == b.config == c.config and a.config.arm.n_segments == 10


def test_realtime_factor_counts_physics_and_control_only(tmp_path):
    """Video frames are timed apart, whether rendered after the run (``octomj run``) or
    grabbed during it by a hook: the real-time factor stays that of the loop."""
    out = tmp_path / "v"
    assert main(["run", "reach", "--out", str(out), "--duration", "1"]) == 0
    m = json.loads((out / "metrics.json").read_text())
    assert m["hooks_wall_time_s"] == 0.0 and m["video_wall_time_s"] > 0.0
    assert m["realtime_factor"] == pytest.approx(m["sim_time_s"] / m["wall_time_s"])
    assert m["plots_wall_time_s"] > 0.0
    scenario = load_scenario("reach", duration=1.0)
    sim = scenario.simulation(video=tmp_path / "live.mp4")
    sim.run(1.0)
    m = scenario.save(sim, tmp_path / "live", plots=False)
    assert m["hooks_wall_time_s"] > 0.0 and m["video_wall_time_s"] >= m["hooks_wall_time_s"]
    assert m["realtime_factor"] == pytest.approx(m["sim_time_s"] / m["wall_time_s"])
    assert (tmp_path / "live" / "video.mp4").stat().st_size > 0


def test_an_interrupted_sweep_keeps_finished_runs_and_marks_the_running_one(tmp_path):
    scenario = tmp_path / "long.toml"
    scenario.write_text('name = "long"\nduration_s = 30.0\ncontrol_dt_s = 0.01\n[config]\n'
                        'robot = "arm"\narm.n_segments = 6\n[controller]\ntype = "schedule"\n'
                        '[[controller.commands]]\narm = 1\nkind = "elongate"\n')
    out = tmp_path / "sweep"
    proc = subprocess.Popen(
        [sys.executable, "-m", "octomj.cli", "sweep", str(scenario), "--grid",
         "sim.timestep_s=0.005,0.0025,0.00005", "--workers", "1", "--no-plots", "--out",
         str(out)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env=dict(os.environ, PYTHONUNBUFFERED="1"))
    t0 = time.perf_counter()
    def third_running():  # the two quick runs are done, the long one has begun
        st = [json.loads(p.read_text()) for p in out.glob("run_*/status.json")]
        return len(list(out.glob("run_*/metrics.json"))) >= 2 and len(st) == 3 \
            and any(x["status"] == "running" for x in st)

    while not third_running():
        assert proc.poll() is None and time.perf_counter() - t0 < 180, proc.communicate()
        time.sleep(0.1)
    proc.send_signal(signal.SIGTERM)
    stdout, stderr = proc.communicate(timeout=60)
    assert proc.returncode == 143 and "sweep interrupted by SIGTERM" in stderr, stderr
    statuses = sorted(json.loads(p.read_text())["status"] for p in out.glob("run_*/status.json"))
    assert statuses == ["interrupted", "ok", "ok"]
    rows = (out / "results.csv").read_text().strip().splitlines()
    assert len(rows) == 3  # header + the two finished runs


def test_a_sweep_into_a_folder_in_use_is_refused(tmp_path):
    from octomj.config import ConfigError
    from octomj.sweep import run_sweep

    out = tmp_path / "busy"
    first = _start(out, "crawl", "--no-video", "--duration", "3")
    _wait_for_progress(first, out)
    with pytest.raises(ConfigError, match="in use by another octomj run"):
        run_sweep("elongate", {"arm.n_segments": [3]}, out, workers=1, plots=False)
    first.communicate(timeout=90)
    assert first.returncode == 0
