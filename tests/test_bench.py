"""The bench runs end to end and reports every key as a finite number (no timing checks:
speed lives in ``octomj bench``, never in timed tests)."""

import json
import math
from types import SimpleNamespace

import pytest

from octomj import bench, cli

NUMERIC = ("full_realtime_factor", "bare_realtime_factor", "single_arm_realtime_factor",
           "full_over_bare_cost", "full_over_bare_physics_cost", "accuracy_tip_deviation_frac",
           "rollout_speedup", "timestep_s")


@pytest.fixture(scope="module")
def quick():
    """`octomj bench --quick --json`, through the command line, parsed."""
    import contextlib
    import io

    from octomj.cli import main

    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        assert main(["bench", "--quick", "--json"]) == 0
    return json.loads(out.getvalue())


def test_quick_bench_has_all_keys_finite(quick):
    for key in NUMERIC:
        assert isinstance(quick[key], float), key
        assert math.isfinite(quick[key]) and quick[key] >= 0.0, (key, quick[key])
    assert quick["integrator"] in ("euler", "implicit", "implicitfast", "rk4")
    assert quick["tendon_model"] in ("fixed", "spatial")
    m = quick["machine"]
    assert m["cores"] >= 1 and m["mujoco"] and m["python"] and m["cpu"]
    assert quick["full_stable"] and quick["single_arm_stable"]
    env = quick["env_steps_per_second"]
    assert env is None or isinstance(env, dict)
    batch = quick["env_batch_world_steps_per_second"]
    assert set(batch) == set(bench.BATCH_TASKS) and quick["env_batch_threads"] >= 1
    assert all(v is None or v > 0.0 for v in batch.values())


def test_table_mentions_every_model(quick):
    text = bench.format_table(quick)
    for word in ("full eight-arm", "bare tree", "single arm", "rollout", "tip deviation",
                 "world-steps/s"):
        assert word in text
    assert "not measurements" in text  # a --quick table says what its figures are
    assert "not measurements" not in bench.format_table(dict(quick, quick=False))


def test_bare_tree_keeps_joints_only():
    cfg = bench.default_config()
    full, bare = bench.build_model(cfg), bench.bare_model(cfg)
    assert bare.nv == full.nv and bare.njnt == full.njnt
    assert bare.nu == bare.ntendon == bare.neq == bare.nplugin == 0


def _bench_args(**kw):
    """The namespace ``octomj bench`` parses, MuJoCo backend."""
    return SimpleNamespace(**{"json": False, "quick": False, "stability": False, "episodes": None,
                              "backend": "mujoco", "worlds": None,
                              "steps": None, "segments": None, "device": None, **kw})


def test_json_cli_prints_one_valid_object(capsys, monkeypatch, quick):
    result = dict(quick, accuracy_tip_deviation_frac=float("inf"))
    monkeypatch.setattr("octomj.bench.run_bench", lambda **kw: result)  # cmd_bench imports it
    assert cli.cmd_bench(_bench_args(json=True)) == 0
    out = capsys.readouterr().out.strip()
    obj = json.loads(out)
    assert obj["accuracy_tip_deviation_frac"] is None  # non-finite -> null, still valid JSON
    for key in NUMERIC[:-2]:
        assert key in obj
    assert cli.cmd_bench(_bench_args(json=False)) == 0
    assert "x real time" in capsys.readouterr().out


def test_cli_entry_point_json(capsys, monkeypatch, quick):
    result = dict(quick)
    monkeypatch.setattr("octomj.bench.run_bench", lambda **kw: result)  # cmd_bench imports it
    assert cli.main(["bench", "--json"]) == 0
    obj = json.loads(capsys.readouterr().out)
    assert set(NUMERIC) <= set(obj) and "machine" in obj


def test_bare_tree_same_by_delete_and_by_sections(small_cfg):
    import numpy as np

    a = bench.bare_model(small_cfg, "delete")
    b = bench.bare_model(small_cfg, "sections")
    assert a.nu == a.ntendon == a.neq == a.nplugin == 0
    for attr in ("nq", "nv", "nbody", "njnt", "ngeom"):
        assert getattr(a, attr) == getattr(b, attr), attr
    for attr in ("body_mass", "dof_armature", "jnt_stiffness", "dof_damping", "jnt_range",
                 "qpos0", "qpos_spring"):
        assert np.allclose(getattr(a, attr), getattr(b, attr), rtol=1e-5), attr


def test_the_loop_counts_the_time_inside_mj_step_apart(small_cfg):
    """The physics share of a run with a control step is positive and below its wall time."""
    import time

    model = bench.model_for(small_cfg)
    data = bench.fresh_data(model)
    calls = []

    def control(d):  # a control step that takes a known, noticeable time
        calls.append(d.time)
        time.sleep(0.002)

    timing = {}
    t0 = time.perf_counter()
    assert bench.run_loop(model, data, 10, 2, control, timing=timing)
    wall = time.perf_counter() - t0
    assert len(calls) == 10
    assert 0.0 < timing["physics_s"] <= wall - 10 * 0.002


def test_markdown_table_carries_every_figure_and_the_machine(quick):
    """The docs' bench table: the machine, each figure as the JSON has it, and each
    target judged from the figure (a quick run is marked as no measurement)."""
    from octomj.bench.table import markdown_table

    text = markdown_table(quick)
    assert quick["machine"]["cpu"] in text and "several-fold" in text
    assert f"{quick['full_realtime_factor']:.2f}" in text
    assert f"{quick['rollout_speedup']:.2f}" in text
    assert "a smoke test" in text
    fast = dict(quick, full_realtime_factor=9.0, quick=False)
    slow = dict(quick, full_realtime_factor=1.0, quick=False)
    row = next(line for line in markdown_table(fast).splitlines() if "full eight-arm" in line)
    assert row.endswith("**yes** |")
    row = next(line for line in markdown_table(slow).splitlines() if "full eight-arm" in line)
    assert row.endswith("| no |")
