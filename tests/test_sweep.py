"""Parameter sweeps: grid parsing, local pool vs Ray, resuming, failed runs, the CLI."""

import csv
import json
import sys

import pytest

from octomj.cli import main
from octomj.config import ConfigError
from octomj.sweep import (WALL_TIME_KEYS, SweepError, parse_grid, parse_grid_item, run_hash,
                          run_sweep, set_args)

TINY = """
name = "tiny"
duration_s = 0.1
[config]
robot = "arm"
arm.n_segments = 3
{extra}
[controller]
type = "schedule"
[[controller.commands]]
arm = 1
kind = "elongate"
start_s = 0.0
duration_s = 0.1
[metrics]
kind = "elongate"
"""

GRID = {"arm.n_segments": [3, 4], "sim.timestep_s": [0.002, 0.004]}


@pytest.fixture
def tiny(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY.format(extra=""))
    return path


def _physics(metrics: dict) -> dict:
    return {k: v for k, v in metrics.items() if k not in WALL_TIME_KEYS}


def _csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _status(run_dir):
    return json.loads((run_dir / "status.json").read_text())


# ----------------------------------------------------------------------------- grid


def test_grid_values_parse_like_set_values():
    assert parse_grid_item("arm.n_segments=4,8,12") == ("arm.n_segments", [4, 8, 12])
    assert parse_grid_item("a=true,false")[1] == [True, False]
    assert parse_grid_item("a=1e-3,0.5")[1] == [0.001, 0.5]
    assert parse_grid_item('a="x","y"')[1] == ["x", "y"]
    assert parse_grid_item("sim.integrator=euler,rk4")[1] == ["euler", "rk4"]
    assert parse_grid_item("a=[1,2],[3,4]")[1] == [[1, 2], [3, 4]]
    assert parse_grid_item("a=[1,2];[3,4]")[1] == [[1, 2], [3, 4]]
    assert parse_grid_item('a="p,q";"r"')[1] == ["p,q", "r"]
    assert parse_grid_item("a=7")[1] == [7]
    grid = parse_grid(["b=1,2", "a.c=x"])
    assert list(grid) == ["b", "a.c"]
    for bad in ("novalue", "a=", "a=1,,2", "a=[1", "=1,2", "a..b=1", "a=1;;2"):
        with pytest.raises(ConfigError):
            parse_grid_item(bad)
    with pytest.raises(ConfigError, match="repeated"):
        parse_grid(["a=1,1"])
    with pytest.raises(ConfigError, match="twice"):
        parse_grid(["a=1", "a=2"])
    with pytest.raises(ConfigError, match="parent"):
        parse_grid(["arm={n_segments = 3}", "arm.n_segments=4"])


def test_run_names_and_set_arguments_are_stable():
    a = {"arm.n_segments": 4, "sim.integrator": "euler", "x": [1, 2], "flag": True}
    assert run_hash(a) == run_hash(dict(reversed(list(a.items()))))
    assert run_hash(a) != run_hash({**a, "arm.n_segments": 5})
    assert len(run_hash(a)) == 8
    from octomj.config import parse_overrides

    assert parse_overrides(set_args(a)) == {"arm": {"n_segments": 4},
                                            "sim": {"integrator": "euler"},
                                            "x": [1, 2], "flag": True}


# ----------------------------------------------------------------------------- local vs Ray


def test_local_pool_and_ray_give_identical_metrics(tiny, tmp_path, monkeypatch):
    local = run_sweep(tiny, GRID, tmp_path / "local", workers=2, plots=False)
    assert [r["status"] for r in local] == ["ok"] * 4
    assert len({r["run"] for r in local}) == 4
    assert all(r["run"].startswith(f"run_{i:04d}_") for i, r in enumerate(local))
    rows = _csv(tmp_path / "local" / "results.csv")
    assert len(rows) == 4
    assert list(rows[0])[:5] == ["run", "arm.n_segments", "sim.timestep_s", "status", "error"]
    assert "arm_length_change" in rows[0] and "max_volume_error" in rows[0]
    assert [(r["arm.n_segments"], r["sim.timestep_s"]) for r in rows] == \
        [("3", "0.002"), ("3", "0.004"), ("4", "0.002"), ("4", "0.004")]
    assert (tmp_path / "local" / "sweep_arm_length_change.png").stat().st_size > 1000
    # the segment count matters, as it should
    assert local[0]["metrics"]["arm_length_change"] != local[2]["metrics"]["arm_length_change"]

    ray = pytest.importorskip("ray")
    monkeypatch.setenv("RAY_USAGE_STATS_ENABLED", "0")
    ray.init(num_cpus=2, include_dashboard=False, _node_ip_address="127.0.0.1",
             log_to_driver=False)
    try:
        remote = run_sweep(tiny, GRID, tmp_path / "ray", ray_address="auto", plots=False)
    finally:
        ray.shutdown()
    assert [r["run"] for r in remote] == [r["run"] for r in local]
    assert [r["status"] for r in remote] == ["ok"] * 4
    for a, b in zip(local, remote):
        assert _physics(a["metrics"]) == _physics(b["metrics"])
        assert json.loads((tmp_path / "ray" / b["run"] / "metrics.json").read_text())[
            "arm_length_change"] == a["metrics"]["arm_length_change"]


def test_missing_ray_is_one_line(tiny, tmp_path, monkeypatch, capsys):
    monkeypatch.setitem(sys.modules, "ray", None)  # import ray -> ImportError
    with pytest.raises(SweepError, match="pip install"):
        run_sweep(tiny, {"arm.n_segments": [3]}, tmp_path / "s", ray_address="auto")
    code = main(["sweep", str(tiny), "--grid", "arm.n_segments=3", "--ray", "auto",
                 "--out", str(tmp_path / "s2")])
    err = capsys.readouterr().err
    assert code == 2 and len(err.strip().splitlines()) == 1 and "Ray" in err


# ----------------------------------------------------------------------------- resuming


def test_resume_skips_finished_runs(tiny, tmp_path):
    out = tmp_path / "sweep"
    # a first, partial sweep: 2 of the 4 runs
    first = run_sweep(tiny, {"arm.n_segments": [3], "sim.timestep_s": [0.002, 0.004]}, out,
                      workers=1, plots=False)
    before = {r["run"]: (_status(out / r["run"]),
                         (out / r["run"] / "metrics.json").stat().st_mtime_ns) for r in first}

    executed = []
    rows = run_sweep(tiny, GRID, out, workers=1, plots=False,
                     on_result=lambda row, done, total: executed.append(row["run"]))
    assert len(executed) == 2 and not set(executed) & set(before)
    assert [r["status"] for r in rows] == ["ok"] * 4
    assert sum(r["resumed"] for r in rows) == 2
    for name, (status, mtime) in before.items():
        assert _status(out / name) == status  # same start/finish stamps, same pid
        assert (out / name / "metrics.json").stat().st_mtime_ns == mtime
    assert len(_csv(out / "results.csv")) == 4

    # an interruption: the sweep is stopped after its first finished run
    out2 = tmp_path / "interrupted"

    def stop(row, done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(tiny, GRID, out2, workers=1, plots=False, on_result=stop)
    finished = [p for p in out2.glob("run_*") if _status(p)["status"] == "ok"]
    assert len(finished) == 1
    assert len(_csv(out2 / "results.csv")) == 1  # what was done is in the table
    stamp = _status(finished[0])
    # a run killed midway leaves status "running": it runs again
    victim = next(r for r in local_names(GRID) if r not in {p.name for p in finished})
    (out2 / victim).mkdir()
    (out2 / victim / "status.json").write_text(json.dumps(
        {"status": "running", "overrides": {}, "started": 0.0}))
    executed.clear()
    rows = run_sweep(tiny, GRID, out2, workers=1, plots=False,
                     on_result=lambda row, done, total: executed.append(row["run"]))
    assert len(executed) == 3 and finished[0].name not in executed and victim in executed
    assert _status(finished[0]) == stamp
    assert [r["status"] for r in rows] == ["ok"] * 4

    # the folder belongs to this sweep: another seed or duration is refused
    with pytest.raises(SweepError, match="seed"):
        run_sweep(tiny, GRID, out2, workers=1, seed=1, plots=False)


def test_interrupted_process_pool_resumes_without_rerunning(tiny, tmp_path):
    out = tmp_path / "pool"
    grid = {"arm.n_segments": [3, 4, 5]}

    def stop(row, done, total):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run_sweep(tiny, grid, out, workers=2, plots=False, on_result=stop)
    states = {p.name: _status(p) for p in out.glob("run_*")}
    finished = {k: v for k, v in states.items() if v["status"] == "ok"}
    assert finished and len(states) <= 2  # the third run never started
    executed = []
    rows = run_sweep(tiny, grid, out, workers=2, plots=False,
                     on_result=lambda row, done, total: executed.append(row["run"]))
    assert [r["status"] for r in rows] == ["ok"] * 3
    assert sorted(executed + list(finished)) == sorted(r["run"] for r in rows)
    for name, status in finished.items():
        assert _status(out / name) == status


def local_names(grid):
    from octomj.sweep import combinations

    return [f"run_{i:04d}_{run_hash(c)}" for i, c in enumerate(combinations(grid))]


# ----------------------------------------------------------------------------- failures


def test_diverged_and_failed_runs_are_recorded_not_retried(tmp_path):
    path = tmp_path / "stiff.toml"
    path.write_text(TINY.format(extra='sim.integrator = "euler"\nvolume.mode = "penalty"'))
    out = tmp_path / "sweep"
    rows = run_sweep(path, {"sim.timestep_s": [0.001, 0.05]}, out, workers=1, plots=False,
                     duration=0.2)  # diverges at 0.15 s with the 50 ms step
    bad = rows[1]
    assert [r["status"] for r in rows] == ["ok", "diverged"]
    assert "diverged" in bad["error"] and bad["metrics"]["diverged"] is True
    st = _status(out / bad["run"])
    assert st["status"] == "diverged" and "diverged" in st["error"]
    assert st["set"] == ["sim.timestep_s=0.05"]
    table = _csv(out / "results.csv")
    assert [r["status"] for r in table] == ["ok", "diverged"]
    assert table[0]["error"] == "" and "diverged" in table[1]["error"]
    assert (out / "sweep_arm_length_change.png").is_file()

    executed = []
    count = lambda row, done, total: executed.append(row["run"])  # noqa: E731
    rows = run_sweep(path, {"sim.timestep_s": [0.001, 0.05]}, out, workers=1, plots=False,
                     duration=0.2, on_result=count)
    assert executed == [] and [r["status"] for r in rows] == ["ok", "diverged"]
    rows = run_sweep(path, {"sim.timestep_s": [0.001, 0.05]}, out, workers=1, plots=False,
                     duration=0.2, retry_failed=True, on_result=count)
    assert executed == [bad["run"]] and rows[1]["status"] == "diverged"

    # a combination that is not a valid configuration is a failed run; the others run
    out = tmp_path / "radii"
    grid = {"arm.tip_radius_m": [0.002, 0.015], "arm.base_radius_m": [0.012, 0.02]}
    rows = run_sweep(tmp_path / "stiff.toml", grid, out, workers=1, plots=False,
                     duration=0.02)
    assert [r["status"] for r in rows] == ["ok", "ok", "failed", "ok"]
    assert "arm.tip_radius_m" in rows[2]["error"]
    assert _status(out / rows[2]["run"])["status"] == "failed"
    assert [r["status"] for r in _csv(out / "results.csv")] == ["ok", "ok", "failed", "ok"]


# ----------------------------------------------------------------------------- CLI


def test_cli_sweep(tiny, tmp_path, capsys):
    out = tmp_path / "cli"
    code = main(["sweep", str(tiny), "--grid", "sim.timestep_s=0.002,0.004", "--out", str(out),
                 "--workers", "1", "--duration", "0.05", "--metric", "max_volume_error"])
    text = capsys.readouterr().out
    assert code == 0, text
    assert "2 ok" in text and "[2/2]" in text
    assert (out / "sweep_max_volume_error.png").is_file()
    assert (out / "sweep.json").is_file() and len(_csv(out / "results.csv")) == 2
    assert len(list(out.glob("run_*/arm_snapshots.png"))) == 2  # per-run plots as in run
    assert not list(out.glob("run_*/video.mp4"))  # no videos in sweeps by default


@pytest.mark.parametrize("argv, needle", [
    (["--grid", "foo.bar=1,2"], "unknown key"),
    (["--grid", "arm.n_segments"], "KEY=V1,V2"),
    (["--grid", "arm.n_segments=[3"], "arm.n_segments"),
    (["--grid", "arm.n_segments=0,-1"], "arm.n_segments"),
    (["--grid", "arm.n_segments=3", "--metric", "nope"], "--metric"),
    (["--grid", "arm.n_segments=3", "--workers", "0"], "--workers"),
    ([], "--grid"),
])
def test_cli_bad_input_is_one_line(tiny, tmp_path, capsys, argv, needle):
    code = main(["sweep", str(tiny), "--out", str(tmp_path / "bad"), *argv])
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and needle in err
    assert not list((tmp_path / "bad").glob("run_*"))


def test_cli_unknown_scenario(capsys, tmp_path):
    assert main(["sweep", "no_such_scenario", "--grid", "arm.n_segments=3",
                 "--out", str(tmp_path / "x")]) == 2
    assert "SCENARIO" in capsys.readouterr().err


def test_a_folder_of_another_grid_is_refused(tiny, tmp_path):
    """A grid that does not contain the folder's old one would leave its runs out of the
    new table: refused before anything runs; a grid that contains it resumes (above)."""
    out = tmp_path / "sweep"
    run_sweep(tiny, {"arm.n_segments": [3], "sim.timestep_s": [0.002]}, out, workers=1,
              plots=False)
    with pytest.raises(SweepError, match="holds a sweep of another grid"):
        run_sweep(tiny, {"arm.n_segments": [4], "sim.timestep_s": [0.002]}, out, workers=1,
                  plots=False)
    with pytest.raises(SweepError, match="another grid"):
        run_sweep(tiny, {"arm.n_segments": [3]}, out, workers=1, plots=False)
    assert len(_csv(out / "results.csv")) == 1  # the old table stands
