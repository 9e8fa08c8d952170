"""The text table of one ``octomj bench`` result (:func:`octomj.bench.run_bench`)."""

from __future__ import annotations

import math


def format_table(r: dict) -> str:
    def f(x, spec):
        return "n/a" if x is None or (isinstance(x, float) and not math.isfinite(x)) \
            else format(x, spec)

    m = r["machine"]
    damping = (" (its update: MuJoCo's Euler with the damping in the inertia)"
               if r.get("implicit_damping") == "inertia" else "")
    rows = [
        f"octomj bench  (dt = {r['timestep_s'] * 1e3:g} ms, {r['integrator']}{damping}, "
        f"{r['tendon_model']} tendons, volume {r['volume_mode']}, "
        f"control every {r['control_period_s'] * 1e3:g} ms; median of {r['repeats']})",
        f"machine: {m['cpu']}, {m['cores']} cores, python {m['python']}, "
        f"mujoco {m['mujoco']}",
        "",
        f"{'model':<28}{'x real time':>12}{'us / step':>12}",
        f"{'full eight-arm, swimming':<28}{f(r['full_realtime_factor'], '12.2f')}"
        f"{f(r['full_step_us'], '12.0f')}",
        f"{'bare tree':<28}{f(r['bare_realtime_factor'], '12.2f')}"
        f"{f(r['bare_step_us'], '12.0f')}",
        f"{'single arm, bending':<28}{f(r['single_arm_realtime_factor'], '12.2f')}"
        f"{f(r['single_arm_step_us'], '12.0f')}",
        "",
        f"full / bare cost at the same step   {f(r['full_over_bare_cost'], '.2f')}"
        f"  (inside mj_step alone {f(r.get('full_over_bare_physics_cost'), '.2f')})",
        f"{'tip deviation vs dt/8 (%g s swim)' % r.get('accuracy_duration_s', 2.0):<36}"
        f"{f(100 * r['accuracy_tip_deviation_frac'], '.3f')}"
        " % of arm length",
        f"rollout {r['rollout_threads']} threads / 1 thread       "
        f"{f(r['rollout_speedup'], '.2f')}  ({f(r['rollout_steps_per_s_1_thread'], '.0f')} "
        f"-> {f(r['rollout_steps_per_s_all_threads'], '.0f')} steps/s)",
    ]
    env = r.get("env_steps_per_second")
    if env:
        rows.append("")
        rows += [f"env {task:<24}{f(v, '10.0f')} steps/s" for task, v in env.items()]
        rows += [f"env {task}, {r['env_batch_threads']} worlds on {r['env_batch_threads']} "
                 f"threads{f(v, '8.0f')} world-steps/s"
                 for task, v in r.get("env_batch_world_steps_per_second", {}).items()]
    else:
        rows.append("RL env steps/s                      n/a (octomj.env not available)")
    rows.append(f"bench wall time {r['bench_wall_s']:.0f} s")
    if r.get("quick"):
        rows.append("--quick: a smoke test of every measurement over tiny runs; its figures "
                    "are not measurements (run without --quick)")
    return "\n".join(rows)


#: (key, label, target text, met?) of the Markdown table's rows
_TARGETS = {
    "full": ("≥ 5 (10 stretch)", lambda r: r["full_realtime_factor"] >= 5),
    "single": ("≥ 50", lambda r: r["single_arm_realtime_factor"] >= 50),
    "cost": ("≤ 1.5", lambda r: r["full_over_bare_cost"] <= 1.5),
    "accuracy": ("≤ 2 %", lambda r: r["accuracy_tip_deviation_frac"] <= 0.02),
    "rollout": ("≥ 1.7", lambda r: r["rollout_speedup"] >= 1.7),
}


def markdown_table(r: dict) -> str:
    """The Markdown table of one ``octomj bench --json`` result, with the machine it came
    from: what docs/performance.md shows (``tools/bench-docs.py`` writes it there)."""
    def met(key):
        target, test = _TARGETS[key]
        try:
            ok = bool(test(r))
        except (KeyError, TypeError):
            ok = False
        return f"{target} | {'**yes**' if ok else 'no'}"

    m = r["machine"]
    env = r.get("env_steps_per_second") or {}
    batch = r.get("env_batch_world_steps_per_second") or {}
    rows = [
        f"`octomj bench --json`, one run of {r['bench_wall_s']:.0f} s on {m['cpu']}, "
        f"{m['cores']} cores (Python {m['python']}, MuJoCo {m['mujoco']}). Speeds vary "
        "several-fold between machines and by several per cent between runs on one: compare "
        "ratios within one table.",
        "",
        "| quantity | value | target | met? |",
        "|---|---|---|---|",
        f"| full eight-arm, × real time | {r['full_realtime_factor']:.2f} "
        f"({r['full_step_us']:.0f} µs per {r['timestep_s'] * 1e3:g} ms step) | {met('full')} |",
        f"| bare tree, × real time | {r['bare_realtime_factor']:.2f} "
        f"({r['bare_step_us']:.0f} µs per step) | – | – |",
        f"| single arm, × real time | {r['single_arm_realtime_factor']:.1f} "
        f"({r['single_arm_step_us']:.0f} µs per step) | {met('single')} |",
        f"| full / bare cost (median of alternating pairs) | {r['full_over_bare_cost']:.2f} "
        f"(inside `mj_step` alone {r['full_over_bare_physics_cost']:.2f}) | {met('cost')} |",
        f"| tip deviation vs dt/8 ({r['accuracy_duration_s']:g} s swim) | "
        f"{100 * r['accuracy_tip_deviation_frac']:.2f} % of arm length | {met('accuracy')} |",
        f"| rollout {r['rollout_threads']} threads / 1 thread | {r['rollout_speedup']:.2f} "
        f"({r['rollout_steps_per_s_1_thread']:.0f} → {r['rollout_steps_per_s_all_threads']:.0f}"
        f" steps/s) | {met('rollout')} |",
    ]
    if env:
        swim, crawl = env.get("swim", 0.0), env.get("crawl", 0.0)
        rows.append("| env steps/s (20 segments) | " + ", ".join(
            f"{k} {v:.0f}" for k, v in env.items()) + " | swim ≥ 200, crawl ≥ 150 | "
            f"swim {'yes' if swim >= 200 else 'no'}, crawl {'yes' if crawl >= 150 else 'no'} |")
    if batch:
        rows.append(f"| env world-steps/s, {r['env_batch_threads']} worlds on "
                    f"{r['env_batch_threads']} threads | "
                    + ", ".join(f"{k} {v:.0f}" for k, v in batch.items()) + " | – | – |")
    if r.get("quick"):
        rows += ["", "(`--quick`: a smoke test, not a measurement.)"]
    return "\n".join(rows) + "\n"
