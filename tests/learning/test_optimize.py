"""octomj optimize: a study that finds a known optimum, resumes, refuses bad parameters."""

import csv
import json
import tomllib

import pytest

from octomj.cli import main
from octomj.errors import ConfigError
from octomj.learning.optimize import parse_param, scenario_with

# A straight idle arm in empty space: its tip lies at base + L (cos pitch, 0, sin pitch),
# so the distance to a target at the tip of the default arm (L = 0.25 m, pitch 0) is zero
# there and |L - 0.25| along the arm, 2 L sin(pitch / 2) across it.
KNOWN = '''name = "known"
duration_s = 0.05
control_dt_s = 0.01

[config]
robot = "arm"
gravity = 0.0
arm.n_segments = 3
hydrodynamics.enabled = false
buoyancy.enabled = false

[controller]
type = "idle"

[metrics]
kind = "reach"
target_m = [0.25, 0.0, 0.3]
'''


@pytest.fixture
def known(tmp_path):
    path = tmp_path / "known.toml"
    path.write_text(KNOWN)
    return path


def test_two_parameters_find_the_known_optimum_and_resume(known, tmp_path, capsys):
    out = tmp_path / "study"
    args = ["optimize", str(known), "--param", "arm.length_m=0.15:0.35",
            "--param", "single_arm.pitch_deg=-30:30", "--out", str(out), "--seed", "1"]
    assert main(args + ["--trials", "12"]) == 0
    first = list(csv.DictReader(open(out / "trials.csv")))
    assert len(first) == 12
    assert main(args + ["--trials", "30"]) == 0  # resumed: 18 more, the first 12 kept
    rows = list(csv.DictReader(open(out / "trials.csv")))
    assert len(rows) == 30 and rows[:12] == first
    best = min(rows, key=lambda r: float(r["tip_target_distance_m"]))
    # 30 trials of CMA-ES within 5 mm of the optimum (a random search of 30 draws lies
    # ~2 cm off on average over this box)
    assert float(best["tip_target_distance_m"]) < 0.005
    assert abs(float(best["arm.length_m"]) - 0.25) < 0.005
    assert abs(float(best["single_arm.pitch_deg"])) < 1.0
    # best.toml is a scenario octomj run takes, with the best values in its [config]
    data = tomllib.loads((out / "best.toml").read_text())
    assert data["config"]["arm"]["length_m"] == pytest.approx(float(best["arm.length_m"]))
    assert main(["run", str(out / "best.toml"), "--no-video", "--out", str(tmp_path / "r")]) == 0
    m = json.loads((tmp_path / "r" / "metrics.json").read_text())
    assert m["tip_target_distance_m"] == pytest.approx(float(best["tip_target_distance_m"]),
                                                       abs=1e-9)
    assert (out / "optimization.png").read_bytes()[:4] == b"\x89PNG"
    # the same folder with other parameters is refused
    capsys.readouterr()
    assert main(["optimize", str(known), "--param", "arm.length_m=0.1:0.2", "--out",
                 str(out)]) == 2
    assert "holds a study of other parameters" in capsys.readouterr().err


@pytest.mark.parametrize("text, words", [
    ("arm.length_m", "expected KEY=LOW:HIGH"),
    ("arm.length_m=0.3:0.2", "LOW < HIGH"),
    ("arm.length_m=a:b", "numbers"),
])
def test_bad_parameters_are_named(text, words):
    with pytest.raises(ConfigError, match=words):
        parse_param(text)


def test_values_beyond_the_models_limits_are_refused(known, tmp_path, capsys):
    code = main(["optimize", "elongate", "--param", "controller.commands.0.level=0.5:1.5",
                 "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1
    assert "controller.commands[0].level = 1.5" in err[0] and "<= 1" in err[0]
    code = main(["optimize", str(known), "--param", "arm.length_m=-1:0.3",
                 "--out", str(tmp_path / "o2")])
    assert code == 2 and "arm.length_m" in capsys.readouterr().err


def test_controller_values_go_into_the_controller_table():
    data = {"controller": {"type": "schedule", "commands": [{"kind": "elongate"}]},
            "config": {"robot": "arm"}}
    out = scenario_with(data, {"controller.commands.0.level": 0.5, "gravity": 0.0,
                               "arm.n_segments": 4})
    assert out["controller"]["commands"][0] == {"kind": "elongate", "level": 0.5}
    assert out["config"] == {"robot": "arm", "gravity": 0.0, "arm": {"n_segments": 4}}
    assert data["controller"]["commands"][0] == {"kind": "elongate"}  # a copy
    with pytest.raises(ConfigError, match="index below 1"):
        scenario_with(data, {"controller.commands.3.level": 0.5})
