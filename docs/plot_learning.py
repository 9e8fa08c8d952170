"""The held-out success of several training runs against their steps, in one figure.

    .venv/bin/python docs/plot_learning.py OUT.png RUN_DIR [RUN_DIR ...] [--target 0.9]

Each RUN_DIR holds an ``evaluations.csv`` (what ``octomj train`` writes along the way, or
rows of ``octomj evaluate`` on the policy at those steps) and a ``policy.json``; one line
per run, labelled with its seed. docs/learning.md draws the reach's seeds with it.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from matplotlib.figure import Figure

from octomj.learning.train import read_evaluations


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("out")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--target", type=float, help="a success rate to draw, e.g. 0.9")
    args = ap.parse_args()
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
        ax.plot(ev["steps"] / 1e3, 100 * ev["success_rate"], "-o", ms=4, lw=1.2,
                label=f"seed {meta['seed']} ({'/'.join(map(str, n))} episodes)")
    if args.target is not None:
        ax.axhline(100 * args.target, color="0.5", ls="--", lw=1,
                   label=f"target {100 * args.target:.0f} %")
    ax.set_xlabel("environment steps (thousands)")
    ax.set_ylabel("held-out episodes within the success bound, %")
    ax.set_ylim(0, 100)
    ax.set_title(title)
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(args.out)


if __name__ == "__main__":
    main()
