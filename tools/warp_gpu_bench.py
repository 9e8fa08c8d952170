"""One measurement of the GPU table as a JSON line (``tools/warp-gpu-bench.sh`` runs each in
its own process, under its own time limit). Imports neither dm-control nor gymnasium for the
model measurement, so it runs where only mujoco, mujoco-warp and warp-lang are installed.

    python tools/warp_gpu_bench.py model N [--solver newton|cg] [--iterations K] [--steps S]
    python tools/warp_gpu_bench.py env TASK N [--steps S]
    python tools/warp_gpu_bench.py train TASK N [--steps S] [--out DIR]
    python tools/warp_gpu_bench.py table OUT_DIR
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import sys
import time
from pathlib import Path

#: deviation against MuJoCo C only for batches up to this size (C replays every world)
DEVIATION_WORLDS = 64


def model(args) -> dict:
    from octomj.warp.bench import run_warp_bench

    return run_warp_bench(worlds=args.n, steps=args.steps, device=args.device,
                          deviation=args.n <= DEVIATION_WORLDS, solver=args.solver,
                          iterations=args.iterations)


def env(args) -> dict:
    import numpy as np

    from octomj.batched import make_vector_env

    vec = make_vector_env(args.task, args.n, backend="warp", device=args.device, seed=0)
    vec.reset(seed=0)
    acts = np.random.default_rng(0).uniform(0, 1, (args.steps + 1, args.n)
                                            + vec.single_action_space.shape)
    vec.step(acts[0])  # compiles (or loads) the kernels
    t0 = time.perf_counter()
    for a in acts[1:]:
        vec.step(a)
    wall = time.perf_counter() - t0
    vec.close()
    return {"task": args.task, "worlds": args.n, "steps": args.steps,
            "env_steps_per_second": args.steps * args.n / wall,
            "control_steps_per_second": args.steps / wall}


def train(args) -> dict:
    """PPO on N worlds of one batch (``octomj train TASK --backend warp``, the task's
    ``[ppo.warp]`` hyperparameters) for S steps: the wall time and the held-out success of
    its evaluations (20 episodes on MuJoCo C every quarter of the run)."""
    from octomj.learning.train import TrainConfig, read_evaluations
    from octomj.learning.train import train as run

    cfg = TrainConfig(task=args.task, algo="ppo", envs=args.n, steps=args.steps,
                      backend="warp", device=args.device, eval_steps=max(1, args.steps // 4),
                      checkpoint_steps=args.steps)
    t0 = time.perf_counter()
    meta = run(cfg, args.out)
    wall = time.perf_counter() - t0
    ev = read_evaluations(args.out)
    return {"task": args.task, "worlds": args.n, "steps": meta["steps"], "wall_s": wall,
            "env_steps_per_second": meta["steps"] / wall,
            "held_out_success": [float(x) for x in ev.get("success_rate", [])],
            "held_out_steps": [int(x) for x in ev.get("steps", [])]}


def table(out: Path) -> str:
    rows = ["| worlds | solver (iterations) | physics steps/s, summed | × real time, summed "
            "| device memory (MiB) | capacity overflows | deviation vs MuJoCo C |",
            "|---:|---|---:|---:|---:|---:|---:|"]
    device = ""
    for f in sorted(out.glob("model_*.json")):
        r = json.loads(f.read_text())
        if "error" in r:
            rows.append(f"| {int(f.stem.split('_')[1])} | {f.stem.split('_', 2)[2]} | failed: "
                        f"{r['error']} | | | | |")
            continue
        device = r["device"]
        mem = f"{r['memory_bytes'] / 2**20:.0f}" if r.get("memory_bytes") else "n/a"
        dev = r.get("max_state_deviation_vs_cpu")
        rows.append(f"| {r['worlds']} | {r['solver']} ({r['iterations']}) | "
                    f"{r['steps_per_second']:,.0f} | {r['realtime_factor_aggregate']:,.1f} | "
                    f"{mem} | {r['capacity_overflow_worlds']} | "
                    f"{'n/a' if dev is None else f'{dev:.1e}'} |")
    rows += ["", "| environment | worlds | environment steps/s, summed |", "|---|---:|---:|"]
    for f in sorted(out.glob("env_*.json")):
        r = json.loads(f.read_text())
        rate = f"failed: {r['error']}" if "error" in r else f"{r['env_steps_per_second']:,.0f}"
        name = r.get('part', f.stem).split('_')
        rows.append(f"| {r.get('task', name[1])} | {r.get('worlds', int(name[-1]))} | {rate} |")
    rows += ["", "| training (PPO) | worlds | steps | wall (s) | environment steps/s | "
             "held-out success along the way |", "|---|---:|---:|---:|---:|---|"]
    for f in sorted(out.glob("train_*.json")):
        r = json.loads(f.read_text())
        if "error" in r:
            rows.append(f"| {f.stem} | | | failed: {r['error']} | | |")
            continue
        path = ", ".join(f"{100 * x:.0f} % at {n}" for x, n in
                         zip(r["held_out_success"], r["held_out_steps"]))
        rows.append(f"| {r['task']} | {r['worlds']} | {r['steps']} | {r['wall_s']:.0f} | "
                    f"{r['env_steps_per_second']:,.0f} | {path} |")
    text = f"Device: {device or 'n/a'}\n\n" + "\n".join(rows) + "\n"
    (out / "table.md").write_text(text)
    return text


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="what", required=True)
    m = sub.add_parser("model")
    m.add_argument("n", type=int)
    m.add_argument("--solver", choices=("newton", "cg"))
    m.add_argument("--iterations", type=int)
    m.add_argument("--steps", type=int, default=100)
    e = sub.add_parser("env")
    e.add_argument("task")
    e.add_argument("n", type=int)
    e.add_argument("--steps", type=int, default=20)
    r = sub.add_parser("train")
    r.add_argument("task")
    r.add_argument("n", type=int)
    r.add_argument("--steps", type=int, default=1_000_000)
    r.add_argument("--out", type=Path, default=Path("runs/gpu_train"))
    t = sub.add_parser("table")
    t.add_argument("out", type=Path)
    for q in (m, e, r):
        q.add_argument("--device", default=os.environ.get("DEVICE", "cuda:0"))
    args = p.parse_args(argv)
    if args.what == "table":
        print(table(args.out))
        return 0
    with contextlib.redirect_stdout(sys.stderr):  # Warp's messages: stdout is the JSON alone
        result = {"model": model, "env": env, "train": train}[args.what](args)
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
