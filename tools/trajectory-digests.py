"""Print a SHA-256 digest of every scenario's recorded trajectory (seed 0, full duration).

Two checkouts that print the same digests simulate bit-identical trajectories: the check
that a change which should not alter the physics did not. Usage::

    .venv/bin/python tools/trajectory-digests.py > before.json   # on one checkout
    .venv/bin/python tools/trajectory-digests.py --compare before.json   # on the other

``--set KEY=VALUE`` (repeatable) applies a configuration value to every scenario and
environment: a new default with ``--set`` naming its earlier form should digest as the
checkout before it did.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys

import numpy as np


#: metrics that depend on the machine, not on the physics
WALL_TIME = ("wall_time_s", "realtime_factor", "hooks_wall_time_s")


def digest(name: str, seed: int = 0, overrides=()) -> str:
    """Digest of the trajectory and the (machine-independent) metrics of one scenario."""
    from octomj.scenarios import compute_metrics, load_scenario

    scenario = load_scenario(name, overrides=list(overrides))
    sim = scenario.simulation(seed=seed)
    sim.run(scenario.duration_s)
    h = hashlib.sha256()
    for key, value in sorted(sim.trajectory().items()):
        h.update(key.encode())
        h.update(np.ascontiguousarray(value).tobytes())
    metrics = {k: v for k, v in compute_metrics(scenario, sim).items() if k not in WALL_TIME}
    h.update(json.dumps(metrics, sort_keys=True, default=str).encode())
    return h.hexdigest()


def env_digest(task: str, seed: int = 0, n_steps: int = 50, action_level: str = "muscle",
               overrides=()) -> str:
    """Digest of ``n_steps`` environment steps under seeded uniform random actions."""
    from octomj.env import load

    env = load(task, seed=seed, action_level=action_level, overrides=list(overrides))
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    h = hashlib.sha256()
    ts = env.reset()
    for _ in range(n_steps):
        for key, value in sorted(ts.observation.items()):
            h.update(key.encode())
            h.update(np.ascontiguousarray(value, dtype=np.float64).tobytes())
        h.update(np.float64(ts.reward or 0.0).tobytes())
        ts = env.step(rng.uniform(spec.minimum, spec.maximum, size=spec.shape))
    h.update(np.ascontiguousarray(env.physics.data.qpos).tobytes())
    return h.hexdigest()


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--compare", help="a JSON file of digests printed before")
    p.add_argument("names", nargs="*", help="scenarios (default: all)")
    p.add_argument("--env", action="store_true",
                   help="also digest 50 steps of every environment task at both action "
                        "levels")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="a configuration value for every scenario and environment")
    args = p.parse_args(argv)
    from octomj.scenarios import available

    names = args.names or available()
    sets = args.set
    out = {name: digest(name, overrides=sets) for name in names}
    if args.env:
        from octomj.env import TASKS

        out.update({f"env:{task}": env_digest(task, overrides=sets) for task in TASKS})
        out.update({f"env:{task}:cns": env_digest(task, action_level="cns", overrides=sets)
                    for task in TASKS})
    print(json.dumps(out, indent=1))
    if args.compare:
        with open(args.compare) as f:
            before = json.load(f)
        diff = [n for n in out if before.get(n) != out[n]]
        print("identical" if not diff else "DIFFERENT: " + ", ".join(diff), file=sys.stderr)
        return 1 if diff else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
