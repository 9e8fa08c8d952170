"""Divergence counts under the policies learning produces, and the scenarios in air.

``octomj bench --stability`` runs, for every environment (reach, fetch, swim, crawl) and
action level (muscle, cns; gait for swim and crawl), episodes of the environment's own length under two policies:

- ``bang-bang``: every action entry at one of its bounds, each drawn with p = 0.5 at every
  control step (what a Gaussian policy clipped to the bounds commands);
- ``uniform``: every entry uniform within its bounds.

Episode ``i`` of a cell uses seed ``seed + i`` for the task and for the policy's generator,
so a count is reproducible bit for bit. An episode counts as diverged when the environment
ends it so (``env.diverged``); its message is kept. The scenarios are run in air
(``hydrodynamics.enabled=false``), with gravity on and off, to their ends.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ..sim.divergence import QUIET_WARNINGS
from ..validation import check_choice

POLICIES = ("bang-bang", "uniform")
LEVELS = ("muscle", "cns", "gait")  # gait: the tasks with a gait to correct only


def bang_bang(rng: np.random.Generator, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Each entry at its lower or upper bound with p = 0.5."""
    return np.where(rng.random(low.shape) < 0.5, low, high)


def uniform(rng: np.random.Generator, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """Each entry uniform within its bounds."""
    return rng.uniform(low, high)


_POLICY = {"bang-bang": bang_bang, "uniform": uniform}


@dataclass
class Cell:
    """Episodes of one environment x action level x policy."""

    task: str
    level: str
    policy: str
    episodes: int = 0
    diverged: int = 0
    steps: int = 0
    wall_s: float = 0.0
    failures: list = field(default_factory=list)  # (seed, message) of each diverged one

    def as_dict(self) -> dict:
        return {"task": self.task, "action_level": self.level, "policy": self.policy,
                "episodes": self.episodes, "diverged": self.diverged, "steps": self.steps,
                "wall_s": round(self.wall_s, 2),
                "failures": [{"seed": s, "message": m} for s, m in self.failures]}


def run_cell(task: str, level: str, policy: str, episodes: int, seed: int = 100,
             overrides=(), **env_kwargs) -> Cell:
    """``episodes`` episodes of ``task`` at ``level`` under ``policy`` (seeds from ``seed``)."""
    from ..env import load  # environments need dm_control; the module imports without it

    check_choice("policy", policy, POLICIES, argument=True)
    draw = _POLICY[policy]
    cell = Cell(task, level, policy)
    t0 = time.perf_counter()
    # one model for the cell: reset(seed) begins the episode a fresh load(seed=...) would
    env = load(task, seed=seed, action_level=level, overrides=overrides, **env_kwargs)
    spec = env.action_spec()
    for i in range(episodes):
        s = seed + i
        rng = np.random.default_rng(s)
        ts = env.reset(s)
        while not ts.last():
            ts = env.step(draw(rng, spec.minimum, spec.maximum))
            cell.steps += 1
        cell.episodes += 1
        if env.diverged:
            cell.diverged += 1
            cell.failures.append((s, env.divergence_message))
    cell.wall_s = time.perf_counter() - t0
    return cell


def run_scenarios_in_air(names=None, overrides=(), gravity=(True, False)) -> list[dict]:
    """Every scenario with the water switched off (gravity on and off), to its end."""
    from ..scenarios import available, load_scenario

    rows = []
    for name in names or available():
        for g in gravity:
            ov = ["hydrodynamics.enabled=false"] + ([] if g else ["gravity=0"]) + list(overrides)
            sc = load_scenario(name, overrides=ov)
            sim = sc.simulation(seed=0)
            t0 = time.perf_counter()
            with QUIET_WARNINGS:  # a divergence is the row's message
                sim.run(sc.duration_s)
            rows.append({"scenario": name, "gravity": g, "duration_s": sc.duration_s,
                         "sim_time_s": round(sim.time, 4), "diverged": bool(sim.diverged),
                         "message": sim.divergence_message,
                         "wall_s": round(time.perf_counter() - t0, 2)})
    return rows


def run_stability(episodes: dict | int = 100, tasks=None, levels=LEVELS, policies=POLICIES,
                  seed: int = 100, air: bool = True, overrides=(), progress=None,
                  time_limit: float | None = None) -> dict:
    """The whole table: ``episodes`` per cell (an int, or {task: int}) of the environments'
    own length (or ``time_limit`` s); ``progress(cell)`` is called after each cell."""
    from ..env import TASKS
    from ..env.environment import env_task

    cells = []
    for task in tasks or TASKS:
        n = episodes if isinstance(episodes, int) else episodes[task]
        for level in levels:
            if level == "gait" and env_task(task).env.gait is None:
                continue
            for policy in policies:
                cell = run_cell(task, level, policy, n, seed, overrides, time_limit=time_limit)
                cells.append(cell.as_dict())
                if progress:
                    progress(cell)
    return {"seed": seed, "time_limit_s": time_limit, "cells": cells,
            "air": run_scenarios_in_air(overrides=overrides) if air else []}


def _ran(row: dict) -> str:
    return (f"diverged at {row['sim_time_s']:g} s" if row["diverged"]
            else f"runs to {row['sim_time_s']:g} s")


def format_stability(result: dict, before: dict | None = None) -> str:
    """The tables as Markdown: divergences per environment x level x policy, then the
    scenarios in air; with ``before`` (an earlier result), its counts beside these."""
    if before is None:
        lines = ["| environment | action level | policy | diverged | episodes |",
                 "|---|---|---|---|---|"]
        for c in result["cells"]:
            lines.append(f"| {c['task']} | {c['action_level']} | {c['policy']} | "
                         f"{c['diverged']} | {c['episodes']} |")
        if result["air"]:
            lines += ["", "| scenario in air | gravity | ran to | of | diverged |",
                      "|---|---|---|---|---|"]
            for r in result["air"]:
                lines.append(f"| {r['scenario']} | {'on' if r['gravity'] else 'off'} | "
                             f"{r['sim_time_s']:g} s | {r['duration_s']:g} s | "
                             f"{'yes' if r['diverged'] else 'no'} |")
        return "\n".join(lines)
    old = {(c["task"], c["action_level"], c["policy"]): c for c in before["cells"]}
    lines = ["| environment | action level | actions | diverged before | diverged now |",
             "|---|---|---|---|---|"]
    for c in result["cells"]:
        b = old.get((c["task"], c["action_level"], c["policy"]))
        was = f"{b['diverged']} of {b['episodes']}" if b else "-"
        lines.append(f"| {c['task']} | {c['action_level']} | {c['policy']} | {was} | "
                     f"{c['diverged']} of {c['episodes']} |")
    old_air = {(a["scenario"], a["gravity"]): a for a in before["air"]}
    lines += ["", "| scenario in air | gravity | before | now |", "|---|---|---|---|"]
    for r in result["air"]:
        b = old_air.get((r["scenario"], r["gravity"]))
        lines.append(f"| {r['scenario']} | {'on' if r['gravity'] else 'off'} | "
                     f"{_ran(b) if b else '-'} | {_ran(r)} |")
    return "\n".join(lines)
