"""The command line as people expect it: a listing, --version, forgiving scenario names."""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

import octomj
from octomj.cli import main


def test_no_command_lists_the_commands(capsys):
    assert main([]) == 0
    out = capsys.readouterr().out
    for command in ("build", "run", "demo", "assets", "plugins", "bench", "sweep"):
        assert command in out


def test_version(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["--version"])
    assert exc.value.code == 0
    assert capsys.readouterr().out.strip() == f"octomj {octomj.__version__}"


def test_plugins_prints_the_library_path(capsys):
    assert main(["plugins"]) == 0
    path = Path(capsys.readouterr().out.strip())
    assert path.is_absolute() and path.is_file()


def test_scenario_names_ignore_case(tmp_path):
    assert main(["run", "ReAcH", "--out", str(tmp_path / "r"), "--no-video",
                 "--duration", "0.02"]) == 0
    assert (tmp_path / "r" / "metrics.json").is_file()


@pytest.mark.parametrize("typo, meant", [("rech", "reach"), ("swimm", "swim"),
                                         ("pick-throw", None), ("crwal", "crawl")])
def test_a_near_miss_names_the_closest_scenario(tmp_path, capsys, typo, meant):
    code = main(["run", typo, "--out", str(tmp_path / "x"), "--no-video", "--duration", "0.02"])
    err = capsys.readouterr().err
    if meant is None:  # "pick-throw" is read as pick_throw
        assert code == 0
        return
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert f"did you mean '{meant}'?" in err


def test_view_without_a_display_says_so_in_one_line(capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    assert main(["view", "reach", "--duration", "0.1"]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and "needs a display" in err and "xvfb-run" in err


def test_warp_only_bench_options_are_refused_without_the_warp_backend(capsys):
    assert main(["bench", "--worlds", "2", "--quick"]) == 2
    assert "--worlds: only with --backend warp" in capsys.readouterr().err


def test_a_scenario_that_names_no_task_is_warned_about(tmp_path, capsys):
    scn = tmp_path / "mine.toml"
    scn.write_text('name = "mine"\nduration_s = 0.02\n[config]\nrobot = "arm"\n'
                   'arm.n_segments = 3\n')
    assert main(["run", str(scn), "--out", str(tmp_path / "o"), "--no-video"]) == 0
    captured = capsys.readouterr()
    assert "is not a task" in captured.err and "[metrics] kind" in captured.err
    assert "0.02 s simulated" in captured.out


def test_a_folder_holds_one_runs_outputs(tmp_path):
    """A run into a folder an earlier run used removes what that run wrote and it does not
    (reach's bend_point.png, its video.mp4 under --no-video); a user's own file stays."""
    out = tmp_path / "shared"
    assert main(["run", "reach", "--out", str(out), "--duration", "1.6"]) == 0
    assert (out / "video.mp4").exists() and (out / "bend_point.png").exists()
    (out / "notes.txt").write_text("mine")
    assert main(["run", "elongate", "--out", str(out), "--no-video", "--duration", "0.2"]) == 0
    assert not (out / "video.mp4").exists() and not (out / "bend_point.png").exists()
    assert json.loads((out / "metrics.json").read_text())["scenario"] == "elongate"
    assert (out / "notes.txt").read_text() == "mine"


def test_an_unknown_gl_backend_is_one_line(tmp_path):
    """MUJOCO_GL=glx (no such backend) ended in dm_control's import traceback."""
    env = dict(os.environ, MUJOCO_GL="glx")
    for args in (["run", "elongate", "--out", str(tmp_path / "r"), "--duration", "0.1"],
                 ["bench", "--quick"]):
        proc = subprocess.run([sys.executable, "-m", "octomj.cli", *args], env=env,
                              capture_output=True, text=True, timeout=120)
        lines = proc.stderr.strip().splitlines()
        assert proc.returncode == 2 and len(lines) == 1, proc.stderr
        assert "MUJOCO_GL = 'glx'" in lines[0] and "egl" in lines[0]
