"""``octomj bench --backend warp --worlds N --json`` on the CPU (4 segments, 4 steps)."""

from __future__ import annotations

import json

from octomj.cli import main


def test_bench_json_warp(capsys):
    assert main(["bench", "--backend", "warp", "--worlds", "2", "--steps", "4",
                 "--segments", "4", "--device", "cpu", "--json"]) == 0
    out = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    for key in ("backend", "worlds", "device", "steps_per_second",
                "realtime_factor_aggregate", "max_state_deviation_vs_cpu"):
        assert key in out
    assert out["backend"] == "warp" and out["worlds"] == 2 and out["device"] == "cpu"
    assert out["steps_per_second"] > 0 and out["finite"]
    assert out["max_state_deviation_vs_cpu"] < 1e-4
