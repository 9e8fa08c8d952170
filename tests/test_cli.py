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
