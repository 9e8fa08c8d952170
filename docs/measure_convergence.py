"""How a scenario's headline converges as the step is halved, in each form of the joints'
damping, and how much a tiny change of its start moves it.

    .venv/bin/python docs/measure_convergence.py                 # crawl, 2.5 ms down to /8
    .venv/bin/python docs/measure_convergence.py swim --halvings 4

For each form (``sim.implicit_damping`` "inertia" and "integrator") the headline at dt,
dt/2, ... and the changes between neighbours: a first-order method halves the change with
each halving. Then the headline at dt with 1e-9 m/s of random velocity added to every dof
(three draws): the scenario's own sensitivity to its start, which bounds how closely any
two steps can agree. Both forms run with the sucker welds of the coarsest step, as
``measure_timestep.py`` does. Prints a Markdown table.
"""

from __future__ import annotations

import argparse

import mujoco
import numpy as np

from measure_timestep import weld_timeconst  # docs/, beside this script
from octomj.config import Config
from octomj.scenarios import compute_metrics, load_scenario
from octomj.tasks import headline_metric

FORMS = ("inertia", "integrator")


def headline(name: str, dt: float, form: str, weld_s: float, kick: int = 0) -> float:
    """The scenario's headline at step ``dt`` in ``form``; ``kick`` > 0: with 1e-9 m/s of
    random velocity (that seed) on every dof at the start."""
    overrides = [f"sim.timestep_s={dt!r}", f"sim.implicit_damping='{form}'",
                 f"suckers.min_timeconst_s={weld_s!r}"]
    scenario = load_scenario(name).with_overrides(overrides)
    sim = scenario.simulation(seed=0)
    if kick:
        sim.data.qvel[:] += 1e-9 * np.random.default_rng(kick).standard_normal(sim.model.nv)
        mujoco.mj_forward(sim.model, sim.data)
    sim.run(scenario.duration_s)
    return float(compute_metrics(scenario, sim)[headline_metric(name)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", nargs="?", default="crawl")
    ap.add_argument("--dt", type=float, default=Config().sim.timestep_s)
    ap.add_argument("--halvings", type=int, default=3)
    args = ap.parse_args()
    weld = weld_timeconst(args.dt)
    steps = [args.dt / 2 ** k for k in range(args.halvings + 1)]
    cols = " | ".join(f"{1e3 * dt:g} ms" for dt in steps)
    print(f"| form | {cols} | changes between neighbours (x 1e-3) |")
    print("|---|" + "---|" * len(steps) + "---|")
    for form in FORMS:
        x = [headline(args.scenario, dt, form, weld) for dt in steps]
        changes = np.abs(np.diff(x)) * 1e3
        print(f"| {form} | {' | '.join(f'{v:.5f}' for v in x)} | "
              f"{', '.join(f'{c:.2f}' for c in changes)} |", flush=True)
    base = headline(args.scenario, args.dt, "inertia", weld)
    kicked = [headline(args.scenario, args.dt, "inertia", weld, k) for k in (1, 2, 3)]
    moved = max(abs(k - base) for k in kicked)
    print(f"\n1e-9 m/s at the start (inertia, {1e3 * args.dt:g} ms): the headline moves by "
          f"at most {moved:.2g}")


if __name__ == "__main__":
    main()
