"""``octomj bench --backend warp --worlds N``: batched throughput on MuJoCo Warp.

The default model (or ``n_segments`` per arm) swims (``Gait(SwimGait())``, evaluated on the
MuJoCo C state, the controls the same in every world) for ``steps`` physics steps:

* warm-up: one step (Warp compiles its kernels on first use, cached on disk afterwards),
  and on a CUDA device the step is captured once as a CUDA graph and replayed;
* ``steps_per_second``: physics steps summed over worlds per wall second (N x steps /
  wall time, ``wp.synchronize`` before the clock stops);
* ``realtime_factor_aggregate``: simulated seconds summed over worlds per wall second;
* ``max_state_deviation_vs_cpu``: body positions of Warp against MuJoCo C (with its engine
  plugins) on the same controls over the same horizon, max over bodies, times and worlds,
  over the arm length (:func:`octomj.warp.compare.trajectory_deviation`);
* ``memory_bytes``: device memory in use after set-up on CUDA (``None`` on the CPU).
"""

from __future__ import annotations

import time
from dataclasses import replace

import mujoco
import mujoco_warp as mjw  # optional dependency: the `warp` extra
import numpy as np
import warp as wp  # optional dependency: the `warp` extra

from ..config import Config
from ..validation import check_choice, check_integer
from .batch import BatchSim, quiet_warp
from .compare import trajectory_deviation
from .model import build


def _memory(device) -> int | None:
    if not device.is_cuda:
        return None
    try:
        return int(wp.get_mempool_used_mem_current(device))
    except Exception:  # older Warp: no mempool query
        return None


SOLVERS = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "cg": mujoco.mjtSolver.mjSOL_CG}


def run_warp_bench(worlds: int = 4, steps: int = 20, n_segments: int | None = None,
                   device=None, deviation: bool = True, solver: str | None = None,
                   iterations: int | None = None) -> dict:
    """One JSON-ready dict (module docstring); ``solver`` ("newton" or "cg") and
    ``iterations`` replace the model's for the batch (the reference keeps its own)."""
    quiet_warp()
    wp.init()
    cfg = Config()
    if n_segments is not None:
        cfg = replace(cfg, arm=replace(cfg.arm, n_segments=int(n_segments)))
    models = build(cfg, with_c=deviation)
    if solver is not None:
        models.bare.opt.solver = SOLVERS[check_choice("solver", solver, SOLVERS, argument=True)]
    if iterations is not None:
        models.bare.opt.iterations = check_integer("iterations", iterations, ge=1)
    dev = wp.get_device(device)
    t0 = time.perf_counter()
    sim = BatchSim(models=models, nworld=worlds, device=dev)
    rng = np.random.default_rng(0)
    sim.set_ctrl(rng.uniform(0.0, 0.3, size=sim.mjm.nu))
    sim.step(1)  # compiles (or loads) the kernels
    wp.synchronize_device(dev)
    setup_s = time.perf_counter() - t0
    graph = None
    if dev.is_cuda:
        with wp.ScopedCapture(device=dev) as cap:
            mjw.step(sim.m, sim.d)
        graph = cap.graph
    t0 = time.perf_counter()
    for _ in range(steps):
        if graph is not None:
            wp.capture_launch(graph)
        else:
            mjw.step(sim.m, sim.d)
    wp.synchronize_device(dev)
    wall = time.perf_counter() - t0
    finite = bool(not sim.diverged().any())
    sps = worlds * steps / wall
    out = {
        "backend": "warp",
        "worlds": int(worlds),
        "device": dev.alias if not dev.is_cuda else f"{dev.alias} ({dev.name})",
        "n_segments": int(cfg.arm.n_segments),
        "nq": int(sim.mjm.nq), "nv": int(sim.mjm.nv),
        "timestep_s": sim.dt,
        "steps": int(steps),
        "steps_per_second": sps,
        "realtime_factor_aggregate": sps * sim.dt,
        "wall_s": wall,
        "setup_s": setup_s,
        "finite": finite,
        "solver": {int(v): k for k, v in SOLVERS.items()}.get(int(sim.mjm.opt.solver), "other"),
        "iterations": int(sim.mjm.opt.iterations),
        "capacity_overflow_worlds": int(np.count_nonzero(sim.overflowed())),
        "memory_bytes": _memory(dev),
        "max_state_deviation_vs_cpu": None,
        "warp": wp.config.version,
        "mujoco_warp": mjw.__version__,
    }
    if deviation:
        d = trajectory_deviation(cfg, steps * sim.dt, sim=sim,
                                 nworld=worlds) if steps else None
        if d is not None:
            out["max_state_deviation_vs_cpu"] = d.max_relative
            out["deviation_steps"] = d.steps
    return out
