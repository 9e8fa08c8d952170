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
