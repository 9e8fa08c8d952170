"""The default model against the forms it replaced, timed in one process with the bench's
own functions (``octomj.bench``), so that the ratios share the machine's state:

* radius joints, 1 ms, implicitfast: the paper's form at its stable step (the first default);
* reduced arm, 2.5 ms, implicitfast (damping left to the integrator: two factorisations of
  the mass matrix per step);
* reduced arm, 2.5 ms, damping in the inertia, the robot's contacts found by MuJoCo's broad
  phase (``sim.contacts = "dynamic"``);
* reduced arm, 2.5 ms, damping in the inertia, the robot's contacts as explicit pairs (the
  default: one factorisation per step, no broad phase over the robot).

    .venv/bin/python docs/measure_forms_speed.py        # ~3 min; prints a Markdown table
"""

from __future__ import annotations

from dataclasses import replace

from octomj import bench
from octomj.env import steps_per_second

FORMS = {
    "radius joints, 1 ms": {"volume.mode": "constraint", "sim.timestep_s": 0.001,
                            "sim.implicit_damping": "integrator"},
    "reduced, 2.5 ms, implicitfast": {"sim.implicit_damping": "integrator"},
    "reduced, 2.5 ms, damping in inertia, broad phase": {"sim.contacts": "dynamic"},
    "reduced, 2.5 ms, damping in inertia, contact pairs (default)": {},
}


def config(robot: str, changes: dict):
    cfg = bench.default_config(robot)
    sim = replace(cfg.sim, **{k.split(".")[1]: v for k, v in changes.items()
                              if k.startswith("sim.")})
    vol = replace(cfg.volume, **{k.split(".")[1]: v for k, v in changes.items()
                                 if k.startswith("volume.")})
    return replace(cfg, sim=sim, volume=vol)


def measure(changes: dict) -> dict:
    cfg, arm = config("octopus", changes), config("arm", changes)
    full, bare, ratio = bench.time_pair(bench.full_maker(cfg), bench.bare_maker(cfg), 1.0)
    single = bench.time_run(bench.arm_maker(arm), 1.0)
    overrides = [f"{k}={v!r}" for k, v in changes.items()]
    envs = {t: steps_per_second(t, overrides=overrides) for t in bench.ENV_TASKS}
    return {"full": full, "bare": bare, "ratio": ratio, "arm": single, "env": envs}


def main() -> None:
    results = {name: measure(ch) for name, ch in FORMS.items()}
    names = list(results)
    print("| | " + " | ".join(names) + " |")
    print("|---|" + "---|" * len(names))

    def row(label, get, fmt):
        print(f"| {label} | " + " | ".join(format(get(results[n]), fmt) for n in names) + " |")
    row("full eight-arm, × real time", lambda r: r["full"]["realtime_factor"], ".2f")
    row("full, µs per step", lambda r: r["full"]["step_us"], ".0f")
    row("bare tree, × real time", lambda r: r["bare"]["realtime_factor"], ".2f")
    row("full / bare (paired)", lambda r: r["ratio"], ".2f")
    row("single arm, × real time", lambda r: r["arm"]["realtime_factor"], ".1f")
    for task in bench.ENV_TASKS:
        row(f"{task} environment, steps/s", lambda r, t=task: r["env"][t], ".0f")


if __name__ == "__main__":
    main()
