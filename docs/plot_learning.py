"""The held-out success (or the task's median measure) of several training runs against
their steps, in one figure.

    .venv/bin/python docs/plot_learning.py OUT.png RUN_DIR [RUN_DIR ...] [--target 0.9]
    .venv/bin/python docs/plot_learning.py OUT.png RUN_DIR --measure \
        --line "0.089=the scripted gait"

Each RUN_DIR holds an ``evaluations.csv`` (what ``octomj train`` writes along the way, or
rows of ``octomj evaluate`` on the policy at those steps) and a ``policy.json``; one line
per run, labelled with its seed. ``--measure`` draws the median of the task's measure (the
reach's miss, the fetch's distance, the locomotion's speed) instead of the success rate;
``--line VALUE=LABEL`` a reference level (a scripted controller's), in the plotted units.
docs/learning.md draws the reach's seeds and the learned swim with it.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from matplotlib.figure import Figure

from octomj.learning.policy import MEASURES, median_key
from octomj.learning.train import read_evaluations


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--target", type=float, help="a success rate to draw, e.g. 0.9")
    ap.add_argument("--measure", action="store_true",
                    help="the task's median measure instead of the success rate")
    ap.add_argument("--line", action="append", default=[], metavar="VALUE=LABEL",
                    help="a reference level to draw (repeatable)")
    args = ap.parse_args()
    measure = None
    fig = Figure(figsize=(6.4, 4.2))
    ax = fig.add_subplot()
    title = None
    for run in map(Path, args.runs):
        ev = read_evaluations(run)
        if not ev:
            raise SystemExit(f"{run}: no evaluations.csv")
        meta = json.loads((run / "policy.json").read_text())
        title = title or f"{meta['task']} ({meta['action_level']}), {meta['algo'].upper()}"
        n = sorted({int(e) for e in ev["episodes"]})
        if args.measure:
            measure = median_key(ev)
            if measure is None:
                raise SystemExit(f"{run}: its evaluations carry no measure")
            y = ev[measure]
        else:
            y = 100 * ev["success_rate"]
        env = meta.get("env_kwargs", {})
        bound = env.get("correction_bound")
        box = "" if bound is None else f", corrections within ±{bound:g}"
        box += ", over its --gait" if "gait" in env else ""
        ax.plot(ev["steps"] / 1e3, y, "-o", ms=4, lw=1.2,
                label=f"seed {meta['seed']}{box} ({'/'.join(map(str, n))} episodes)")
    if args.target is not None:
        ax.axhline(100 * args.target, color="0.5", ls="--", lw=1,
                   label=f"target {100 * args.target:.0f} %")
    for k, spec in enumerate(args.line):
        value, _, label = spec.partition("=")
        ax.axhline(float(value), color=f"C{k + max(3, len(args.runs))}", ls=":", lw=1.2,
                   label=label or value)
    ax.set_xlabel("environment steps (thousands)")
    if measure is None:
        ax.set_ylabel("held-out episodes within the success bound, %")
        ax.set_ylim(0, 100)
    else:
        ax.set_ylabel(MEASURES[measure.removesuffix("_median")])
    ax.set_title(title)
    entries = len(args.runs) + len(args.line) + (args.target is not None)
    if entries > 4:  # below the axes, where it hides no curve
        fig.set_size_inches(6.4, 4.2 + 0.22 * ((entries + 1) // 2))
        ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=2, fontsize=8)
    else:
        ax.legend(loc="lower right" if measure is None else "best")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(args.out)


if __name__ == "__main__":
    main()
