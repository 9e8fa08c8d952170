"""``octomj run``: scenario files, output files, metrics, bad input and divergence exits."""

import json
import textwrap

import mujoco
import numpy as np
import pytest

import octomj  # noqa: F401  (registers the plugins for from_xml_path)
from octomj import cli
from octomj.config import ConfigError
from octomj.scenarios import EXIT_DIVERGED, compute_metrics, load_scenario, parse_scenario

IDLE_ARM = """
name = "idle_arm"
description = "a relaxed single arm"
duration_s = 0.2
camera = "side"
video_fps = 20
[config]
robot = "arm"
arm.n_segments = 5
[controller]
type = "idle"
"""


def write(tmp_path, text, name="scn.toml"):
    p = tmp_path / name
    p.write_text(textwrap.dedent(text))
    return p


REQUIRED_TRAJ = ("time", "qpos", "qvel", "ctrl", "eq_active")
REQUIRED_METRICS = ("sim_time_s", "wall_time_s", "realtime_factor", "max_volume_error",
                    "diverged")


@pytest.mark.parametrize("video", [True, False])
def test_run_writes_every_file(tmp_path, capsys, video):
    scn = write(tmp_path, IDLE_ARM)
    out = tmp_path / "out"
    argv = ["run", str(scn), "--out", str(out), "--seed", "3"] + ([] if video else ["--no-video"])
    assert cli.main(argv) == 0
    captured = capsys.readouterr()
    lines = captured.out.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("idle_arm: 0.2 s simulated")
    assert "max_volume_error=" in lines[0] and str(out) in lines[0]

    model = mujoco.MjModel.from_xml_path(str(out / "model.xml"))
    npz = np.load(out / "trajectory.npz")
    T = 21
    assert npz["time"].shape == (T,)
    assert npz["qpos"].shape == (T, model.nq) and npz["qvel"].shape == (T, model.nv)
    assert npz["ctrl"].shape == (T, model.nu) and npz["eq_active"].shape == (T, model.neq)
    metrics = json.loads((out / "metrics.json").read_text())
    for key in REQUIRED_METRICS:
        assert key in metrics, key
    assert metrics["diverged"] is False
    assert metrics["sim_time_s"] == pytest.approx(0.2)
    assert metrics["seed"] == 3 and metrics["body_length_m"] == pytest.approx(0.25)
    for png in ("arm_snapshots.png", "volume_error.png"):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert not (out / "body_path.png").exists()  # no free body on a single arm
    assert (out / "video.mp4").exists() == video
    if video:
        import imageio.v3 as iio

        frames = iio.imread(out / "video.mp4")
        assert frames.shape[1:] == (480, 640, 3) and 4 <= len(frames) <= 5
    # the written model is the simulated one: replaying 0.01 s from sample 0 gives sample 1
    data = mujoco.MjData(model)
    data.qpos[:], data.qvel[:], data.ctrl[:] = npz["qpos"][0], npz["qvel"][0], npz["ctrl"][0]
    for _ in range(round(0.01 / model.opt.timestep)):
        mujoco.mj_step(model, data)
    np.testing.assert_array_equal(data.qpos, npz["qpos"][1])
    assert not list(out.glob(".*tmp*"))


def test_python_api_matches_cli_files(tmp_path):
    scn = load_scenario(write(tmp_path, IDLE_ARM), overrides=["arm.n_segments=4"],
                        duration=0.1)
    assert scn.config.arm.n_segments == 4 and scn.duration_s == 0.1
    sim = scn.simulation(seed=0)
    sim.run(scn.duration_s)
    metrics = scn.save(sim, tmp_path / "api", video=False)
    assert (tmp_path / "api" / "trajectory.npz").exists()
    assert metrics["scenario"] == "idle_arm" and not metrics["diverged"]


def test_octopus_swim_metrics_and_body_path(tmp_path):
    text = """
    name = "swim"
    duration_s = 0.1
    [config]
    arms.count = 2
    arm.n_segments = 3
    [metrics]
    direction_deg = 90
    """
    scn = load_scenario(write(tmp_path, text))
    sim = scn.simulation()
    sim.run(scn.duration_s)
    m = scn.save(sim, tmp_path / "o", video=False)
    assert (tmp_path / "o" / "body_path.png").exists()
    q = sim.trajectory()["qpos"]
    assert m["body_displacement_m"] == pytest.approx(q[-1, 1] - q[0, 1])
    assert m["mean_speed_m_s"] == pytest.approx(m["body_displacement_m"] / 0.1)
    assert m["body_length_m"] == pytest.approx(2 * 0.04 + 2 * 0.25)


def test_scenario_metrics_per_kind(tmp_path):
    base = """
    duration_s = 0.05
    [config]
    robot = "arm"
    arm.n_segments = 4
    [[config.objects]]
    name = "food"
    pos_m = [0.1, 0.0, 0.1]
    """
    cases = {
        "reach": ("[metrics]\ntarget_m = [0.25, 0.0, 0.3]", "tip_target_distance_m"),
        "fetch": ("[metrics]\nmouth_m = [0.0, 0.0, 0.3]", "object_mouth_distance_m"),
        "elongate": ("", "arm_length_change"),
        "pick_throw": ("[metrics]\nobject = \"food\"", "throw_distance_m"),
    }
    for kind, (extra, key) in cases.items():
        text = f'name = "{kind}"\n' + textwrap.dedent(base) + extra + "\n"
        scn = parse_scenario(__import__("tomllib").loads(text))
        sim = scn.simulation()
        sim.run(scn.duration_s)
        m = compute_metrics(scn, sim)
        assert key in m and m[key] is not None, kind
        if kind == "reach":
            assert m[key] == pytest.approx(0.0, abs=0.02)  # the straight arm's tip is at the target
        if kind == "pick_throw":
            assert m["object_attached"] is False and m[key] == 0.0
        if kind == "elongate":
            assert abs(m[key]) < 0.01  # idle: no length change


BAD = {
    "unknown top-level key": ('name = "x"\nduration_s = 1\ncolour = "red"\n', "colour"),
    "malformed TOML": ('name = "x\nduration_s = 1\n', "malformed TOML"),
    "bad config key": ('duration_s = 1\n[config]\narm.n_segmentz = 3\n', "arm.n_segmentz"),
    "bad duration type": ('duration_s = "long"\n', "duration_s"),
    "bad metrics key": ('duration_s = 1\n[metrics]\ntargit = 1\n', "metrics.targit"),
    "reach without target": ('name = "reach"\nduration_s = 1\n', "metrics.target_m"),
}


def _one_line_error(capsys, code):
    captured = capsys.readouterr()
    assert code == 2
    err = captured.err.strip()
    assert len(err.splitlines()) == 1 and "Traceback" not in captured.err
    assert err.startswith("octomj: error:")
    return err


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_scenario_files_exit_2_one_line(tmp_path, capsys, case):
    text, needle = BAD[case]
    scn = write(tmp_path, text)
    err = _one_line_error(capsys, cli.main(["run", str(scn), "--out", str(tmp_path / "o")]))
    assert needle in err


def test_unknown_scenario_name(capsys, tmp_path):
    err = _one_line_error(capsys, cli.main(["run", "no_such_scenario", "--out", str(tmp_path)]))
    assert "no_such_scenario" in err and "path to a .toml file" in err
    with pytest.raises(ConfigError):
        load_scenario("no_such_scenario")


@pytest.mark.parametrize("argv, needle", [
    (["--set", "arm.n_segments=-3"], "arm.n_segments"),
    (["--set", "nonsense"], "KEY=VALUE"),
    (["--set", "arm.colour=1"], "arm.colour"),
    (["--duration", "-1"], "--duration"),
    (["--duration", "nan"], "--duration"),
    (["--seed", "-1"], "--seed"),
])
def test_bad_command_line_exit_2_one_line(tmp_path, capsys, argv, needle):
    scn = write(tmp_path, IDLE_ARM)
    err = _one_line_error(capsys, cli.main(["run", str(scn), "--out", str(tmp_path / "o"),
                                            "--no-video"] + argv))
    assert needle in err


def test_diverging_run_exits_nonzero_and_still_writes(tmp_path, capsys):
    scn = write(tmp_path, IDLE_ARM)
    out = tmp_path / "div"
    code = cli.main(["run", str(scn), "--out", str(out), "--duration", "1.0", "--no-video",
                     "--set", "sim.timestep_s=0.02", "--set", "volume.mode='penalty'",
                     "--set", "sim.integrator='euler'"])
    captured = capsys.readouterr()
    assert code == EXIT_DIVERGED
    assert "diverged at t = " in captured.err and "Traceback" not in captured.err
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["diverged"] is True and metrics["sim_time_s"] < 1.0
    npz = np.load(out / "trajectory.npz")
    assert 0 < len(npz["time"]) < 51 and np.isfinite(npz["qpos"]).all()
