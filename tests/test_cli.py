"""The command line as people expect it: a listing, --version, forgiving scenario names."""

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
