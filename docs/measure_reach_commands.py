"""How close can one constant CNS command bring the reach task's tip to its target?

    .venv/bin/python docs/measure_reach_commands.py      # ~7 min: 12 targets x 96 episodes

For each of the first 12 held-out reach targets (seeds 1 000 000 on, as ``octomj evaluate``
draws them), CMA-ES (the cmaes package, 12 generations of 8) searches the CNS action box for
the one command that, held for the whole 5 s episode, leaves the tip nearest the target.
It bounds what the CNS action space allows without feedback; docs/learning.md compares the
learned policies with it.
"""

from __future__ import annotations

import time

import numpy as np
from cmaes import CMA

import octomj.env as octo_env

EVAL_SEED = 1_000_000


def main() -> None:
    env = octo_env.load("reach", seed=0, action_level="cns")
    spec = env.action_spec()
    lo, hi = spec.minimum, spec.maximum
    best_of = []
    t0 = time.time()
    for k in range(12):
        seed = EVAL_SEED + k

        def miss(action) -> float:
            env.reset(seed)
            while not env.step(action).last():
                pass
            tip = env.physics.tip_positions()[0]
            return float(np.linalg.norm(tip - env.task.objective.target))

        opt = CMA(mean=(lo + hi) / 2, sigma=0.3, bounds=np.stack([lo, hi], 1), seed=k,
                  population_size=8)
        best = np.inf
        for _ in range(12):
            tried = [(x, miss(x)) for x in (opt.ask() for _ in range(opt.population_size))]
            best = min(best, *(d for _, d in tried))
            opt.tell(tried)
        best_of.append(best)
        print(f"target {k}: {100 * best:.2f} cm ({time.time() - t0:.0f} s)", flush=True)
    best_of = np.array(best_of)
    print(f"median {100 * np.median(best_of):.2f} cm; within 2 cm: "
          f"{int((best_of < 0.02).sum())} of {len(best_of)}")


if __name__ == "__main__":
    main()
