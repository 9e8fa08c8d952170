"""How the gait level's scripted gait fares under random corrections: what a learner's
exploration does to the gait it starts from.

    .venv/bin/python docs/measure_gait_corrections.py crawl OUT.json --episodes 10 \
        --range 0:0.1 --range -0.1:0 --range -1:1

Each ``--range LO:HI`` draws every arm's correction uniformly in [LO, HI] at every control
step (clipped to the action box; a generator seeded with 0 per range) on the first
``--episodes`` of ``octomj evaluate``'s held-out episodes, and records the median and mean
speed along the commanded direction and the return; ``--gait SCENARIO`` corrects that
scenario's gait instead (an optimised gait's best.toml). docs/learning.md reads them.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

from octomj.learning.policy import EVAL_SEED, run_episode
from octomj.learning.train import make_env


class RandomCorrections:
    """A policy of uniform random corrections in [lo, hi] (the gait level's actions)."""

    def __init__(self, task: str, lo: float, hi: float, rng: np.random.Generator):
        self.task, self.lo, self.hi, self.rng = task, lo, hi, rng

    def act(self, obs, low, high):
        return np.clip(self.rng.uniform(self.lo, self.hi, low.shape), low, high)


def span(text: str) -> tuple[float, float]:
    lo, hi = (float(x) for x in text.split(":"))
    if not -1.0 <= lo <= hi <= 1.0:
        raise argparse.ArgumentTypeError(f"--range {text}: expected LO:HI with "
                                          "-1 <= LO <= HI <= 1")
    return lo, hi


def _attach_ranges(argv: list[str]) -> list[str]:
    """``--range -0.1:0`` as ``--range=-0.1:0``: argparse takes a value that starts with a
    minus sign for an option."""
    out = []
    for arg in argv:
        if out and out[-1] == "--range":
            out[-1] = f"--range={arg}"
        else:
            out.append(arg)
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("task", choices=("swim", "crawl"))
    ap.add_argument("out")
    ap.add_argument("--episodes", type=int, default=10)
    ap.add_argument("--gait", metavar="SCENARIO", default=None,
                    help="correct this scenario's gait (as octomj train --gait)")
    ap.add_argument("--range", dest="ranges", type=span, action="append",
                    default=None, help="LO:HI (repeatable; default 0:0)")
    args = ap.parse_args(_attach_ranges(sys.argv[1:]))
    env = make_env(args.task, "gait", EVAL_SEED, "native", gait=args.gait)
    rows = []
    for lo, hi in args.ranges or [(0.0, 0.0)]:
        policy = RandomCorrections(args.task, lo, hi, np.random.default_rng(0))
        t0 = time.perf_counter()
        results = [run_episode(policy, env, EVAL_SEED + i)[0] for i in range(args.episodes)]
        speed = np.array([r["speed_along_m_s"] for r in results])
        ret = np.array([r["return"] for r in results])
        row = {"range": [lo, hi], "gait": args.gait, "episodes": args.episodes,
               "speed_along_m_s_median": float(np.median(speed)),
               "speed_along_m_s_mean": float(speed.mean()),
               "return_mean": float(ret.mean()), "return_sd": float(ret.std()),
               "diverged": int(sum(r["diverged"] for r in results)),
               "wall_s": round(time.perf_counter() - t0, 1)}
        rows.append(row)
        print(json.dumps(row), flush=True)
    env.close()
    Path(args.out).write_text(json.dumps({"task": args.task, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
