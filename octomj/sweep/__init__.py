"""Parameter sweeps of a scenario: every combination of a grid of ``--set`` values, run in a
local process pool or as Ray tasks, gathered into one table and one plot; resumable.

Command line::

    octomj sweep SCENARIO --grid KEY=V1,V2,... [--grid ...] [--out DIR] [--workers N]
                 [--ray ADDRESS] [--duration S] [--seed N] [--metric NAME]
                 [--retry-failed] [--video] [--no-plots]

Python API (what the command line uses)::

    rows = run_sweep("reach", {"arm.n_segments": [8, 12], "sim.timestep_s": [0.002, 0.004]},
                     "runs/sweep_reach", workers=2)

Grid values parse like ``--set`` values (TOML literals): ``key=1,2,3``, ``key=true,false``,
``key="a","b"`` or bare words ``key=euler,rk4``; list values as ``key=[1,2],[3,4]`` or with
``;`` between values, ``key=[1,2];[3,4]`` (``;`` also lets a string hold a comma).

Files in DIR::

    sweep.json                   what the sweep is (scenario, its SHA-1, duration, seed, grid)
    run_NNNN_<hash>/             one run each, NNNN its index in the grid, <hash> the first 8
                                 hex digits of the SHA-1 of its overrides (canonical JSON), so a
                                 restarted sweep finds it even when the grid grew
        status.json              {"status": "running" | "ok" | "diverged" | "failed",
                                  "error", "overrides", "set", "seed", "duration_s",
                                  "started", "finished", "elapsed_s", "host", "pid"}
        metrics.json, model.xml, trajectory.npz, plots   as ``octomj run`` writes them
        log.txt                  what the run printed (MuJoCo warnings, divergence message)
    results.csv, results.json    one row per run of the grid: run, the grid keys, status,
                                 error, then every metric (lists and tables as JSON text)
    sweep_<metric>.png           the metric over the grid (default: the task's headline
                                 metric): a line for a 1-D grid, a heatmap for 2-D, small
                                 multiples of heatmaps (first two keys) for more

Resuming: runs whose status.json says ok or diverged are not run again, nor are failed ones
unless ``retry_failed``; a run left ``running`` (the sweep was interrupted) runs again. A
folder holding a sweep of another scenario file, duration or seed is refused.

Modules: :mod:`.grid` (the grid language), :mod:`.runs` (running, resuming, back-ends),
:mod:`.results` (statuses and the table); the plot is ``octomj.plots.plot_sweep`` and the
command ``octomj.cli``.
"""

from __future__ import annotations

from ..errors import SweepError
from .grid import check_grid, combinations, parse_grid, parse_grid_item, run_hash, set_args
from .results import WALL_TIME_KEYS, default_metric, write_results
from ..plots import plot_sweep
from .runs import run_one, run_sweep


__all__ = ["run_sweep", "run_one", "parse_grid", "parse_grid_item", "check_grid",
           "combinations", "run_hash", "set_args", "write_results", "plot_sweep",
           "default_metric", "SweepError", "WALL_TIME_KEYS"]
