"""Choose the default time step by measurement: every scenario at a candidate step against
the same scenario at 1/8 of it.

    .venv/bin/python docs/measure_timestep.py                  # all candidates (~6 min)
    .venv/bin/python docs/measure_timestep.py 0.005 0.01       # some candidates
    .venv/bin/python docs/measure_timestep.py --form constraint 0.001

A step passes when every scenario's headline result is within 1 % of its value at 1/8 of the
step (distances to a target or to the mouth: within 1 mm) and nothing diverges; both runs
use the sucker welds of the coarse step (their stiffness is capped by the step); the bench's
tip deviation is measured by ``octomj bench``. Prints one Markdown table (pasted into
docs/performance.md). The candidates divide the scenarios' 10 ms control period.
"""

from __future__ import annotations

import json
import sys
import time

from octomj.config import Config
from octomj.scenarios import compute_metrics, load_scenario
from octomj.tasks import headline_metric

SCENARIOS = ("reach", "fetch", "elongate", "shorten", "pick_throw", "crawl", "swim")
CANDIDATES = (0.001, 0.002, 0.0025, 0.005, 0.01)
TO_TARGET = {"tip_target_distance_m", "object_mouth_distance_m"}  # absolute bound: 1 mm
REFINE = 8


def weld_timeconst(weld_dt: float) -> float:
    """The sucker welds' time constant at the step ``weld_dt``: at least 2 dt and the
    configured floor (10 ms by default; suckers.py), so that a refined run keeps the coarse
    step's welds and integrates the same equations."""
    return max(Config().suckers.min_timeconst_s, 2.0 * weld_dt)


def run(name: str, dt: float, form: str, weld_dt: float) -> dict:
    """``weld_dt``: the step whose sucker weld stiffness both runs use."""
    weld = weld_timeconst(weld_dt)
    overrides = [f"sim.timestep_s={dt!r}", f"volume.mode='{form}'",
                 f"suckers.min_timeconst_s={weld!r}"]
    scenario = load_scenario(name).with_overrides(overrides)
    sim = scenario.simulation(seed=0)
    t0 = time.perf_counter()
    sim.run(scenario.duration_s)
    wall = time.perf_counter() - t0
    metrics = compute_metrics(scenario, sim)
    metrics["wall_s"] = wall
    return metrics


def compare(name: str, coarse: dict, fine: dict) -> tuple[float, bool]:
    key = headline_metric(name)
    a, b = float(coarse[key]), float(fine[key])
    if key in TO_TARGET:
        return abs(a - b), abs(a - b) <= 1e-3
    rel = abs(a - b) / max(abs(b), 1e-12)
    return rel, rel <= 0.01


def main(argv: list[str]) -> int:
    form = "exact"
    if "--form" in argv:
        i = argv.index("--form")
        form = argv[i + 1]
        argv = argv[:i] + argv[i + 2:]
    steps = [float(x) for x in argv] or list(CANDIDATES)
    rows, record = [], {}
    for dt in steps:
        cells, ok_all = [], True
        for name in SCENARIOS:
            coarse = run(name, dt, form, dt)
            fine = run(name, dt / REFINE, form, dt)
            err, ok = compare(name, coarse, fine)
            ok = ok and not coarse["diverged"] and not fine["diverged"]
            ok_all &= ok
            key = headline_metric(name)
            unit = " mm" if key in TO_TARGET else " %"
            shown = err * (1e3 if key in TO_TARGET else 100.0)
            cells.append(f"{coarse[key]:.4g} / {fine[key]:.4g} ({shown:.2f}{unit})"
                         + ("" if ok else " ✗"))
            record[f"{name}@{dt}"] = {"coarse": coarse[key], "fine": fine[key],
                                      "wall_s": coarse["wall_s"], "error": err, "ok": ok}
            print(f"# {name} dt={dt}: {coarse[key]:.6g} vs {fine[key]:.6g} "
                  f"({coarse['wall_s']:.1f} s wall)", file=sys.stderr, flush=True)
        rows.append([f"{dt * 1e3:g} ms"] + cells + ["✓" if ok_all else "✗"])
    header = ["step"] + [f"{n} ({headline_metric(n)})" for n in SCENARIOS] + ["all within"]
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(r) + " |")
    print(json.dumps(record), file=sys.stderr)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
