"""The ``octomj`` command line (docs/contract.md, "Command line"): argument parsing and
printing only; every command calls a plain library function.

Every user error ends as one line on stderr naming the key, the value and what is allowed,
with a non-zero exit status; tracebacks are kept for genuine bugs.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import os
import signal
import sys
from pathlib import Path

import mujoco

from ..version import __version__
from ..assets import write_assets
from ..config import Config, load_config
from .learning import (LEARNING_COMMANDS, add_learning_parsers, bench_stability, fmt,
                           policy_stepper, run_policy)
from ..errors import ConfigError, SweepError, UsageError
from ..io import json_safe
from ..mjcf_builder import to_xml
from ..plugins import library_path
from ..render import render_home
from ..scenarios import (EXIT_DIVERGED, Scenario, available, load_scenario, run_scenario,
                        scenarios_dir)
from ..sweep import parse_grid, run_sweep, set_args
from ..sweep.results import DONE, STATUS_FAILED
from ..tasks import TASKS, headline_metric
from ..viewer import view

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT
EXIT_FAILED_RUNS = 1  # octomj sweep: a run failed (an error, not a divergence)


def _fail(message: str) -> int:
    print(f"octomj: error: {message}", file=sys.stderr)
    return EXIT_USAGE


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not the usage dump
        raise UsageError(message)


def _parser() -> argparse.ArgumentParser:
    p = _Parser(prog="octomj", description="Octopus-inspired multi-arm robot on MuJoCo.")
    p.add_argument("--version", action="version", version=f"octomj {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    b = sub.add_parser("build", help="write the MJCF model of a configuration")
    b.add_argument("--config", help="TOML file with configuration values")
    b.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a configuration value by its dotted key")
    b.add_argument("-o", "--output", required=True, help="output MJCF path")

    names = ", ".join(available()) or "none found"
    r = sub.add_parser("run", help="run a scenario and write its outputs")
    r.add_argument("scenario", help=f"scenario name ({names}) or TOML path")
    r.add_argument("--out", help="output directory (default runs/SCENARIO)")
    r.add_argument("--duration", type=float, help="simulated seconds")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    r.add_argument("--no-video", action="store_true")
    r.add_argument("--policy", metavar="DIR",
                   help="run a trained policy (octomj train's folder) on its task's "
                   "environment instead of a scenario; SCENARIO is then the task")

    v = sub.add_parser("view", help="watch a scenario in MuJoCo's interactive viewer",
                       description="MuJoCo's interactive viewer with the scenario's "
                       "controller in the loop, paced to real time; space pauses. Needs a "
                       "display.")
    v.add_argument("scenario", help=f"scenario name ({names}) or TOML path")
    v.add_argument("--speed", type=float, default=1.0,
                   help="simulated seconds per wall second (default 1: real time)")
    v.add_argument("--duration", type=float, help="simulated seconds")
    v.add_argument("--seed", type=int, default=0)
    v.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    v.add_argument("--policy", metavar="DIR",
                   help="watch a trained policy (octomj train's folder) on its task's "
                   "environment instead of a scenario; SCENARIO is then the task")

    d = sub.add_parser("demo", help="the default scenario, for a first look")
    d.add_argument("--out", default="runs/demo")

    a = sub.add_parser("assets", help="write the default robots as ready MJCF (robot + scene)",
                       description="Write DIR/octopus/ and DIR/arm/, each with the robot, a "
                       "scene.xml that includes it and a README, from the default "
                       "configuration.")
    a.add_argument("--out", default="assets", help="output folder (default assets)")

    sub.add_parser("plugins", help="print the path of octomj's MuJoCo plugin library",
                   description="Print the absolute path of the engine plugin library that "
                   "every model octomj writes needs: load it in any MuJoCo host with "
                   "mujoco.mj_loadPluginLibrary(PATH) (or copy it into the plugin folder "
                   "of MuJoCo's simulate program) before loading the model.")

    be = sub.add_parser("bench", help="throughput table")
    be.add_argument("--json", action="store_true", help="one JSON object instead of the table")
    be.add_argument("--quick", action="store_true",
                    help="tiny runs (seconds): checks that everything runs, numbers not "
                    "representative")
    be.add_argument("--stability", action="store_true",
                    help="instead of speed: divergences of every environment and action level "
                    "under bang-bang and uniform random actions, and the scenarios in air "
                    "(octomj.bench.stability); --episodes per cell")
    be.add_argument("--episodes", metavar="N|TASK=N,...",
                    help="episodes per cell for --stability: one number, or one per task "
                    "(reach=100,fetch=100,swim=20,crawl=10); default 100 (2 with --quick, "
                    "of 0.2 s each and no scenarios)")
    be.add_argument("--backend", choices=("mujoco", "warp"), default="mujoco",
                    help="mujoco: MuJoCo C, one world (default); warp: N worlds batched on "
                    "MuJoCo Warp (needs the warp extra)")
    be.add_argument("--worlds", type=int, help="worlds for --backend warp (default 4)")
    be.add_argument("--steps", type=int, help="timed physics steps for --backend warp "
                    "(default 20, 4 with --quick)")
    be.add_argument("--segments", type=int, help="segments per arm for --backend warp "
                    "(default: the configuration's)")
    be.add_argument("--device", help="Warp device for --backend warp (cpu, cuda:0; "
                    "default: Warp's)")

    add_learning_parsers(sub)

    sw = sub.add_parser(
        "sweep", help="run a scenario over a grid of --set values",
        description="Run SCENARIO for every combination of the --grid values, each like "
        "'octomj run --set KEY=VALUE' into DIR/run_NNNN_<hash>/, then write DIR/results.csv "
        "and the plot DIR/sweep_<metric>.png. A restarted sweep skips finished runs. "
        "Videos are off in sweeps unless --video. Exit status 1 if a run failed (an "
        "error); a run that diverges is a result, recorded with diverged = true.")
    sw.add_argument("scenario", help="scenario name or TOML path")
    sw.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2,...",
                    help="values of one configuration key, as --set values (TOML literals): "
                    "key=1,2,3; lists as key=[1,2],[3,4] or key=[1,2];[3,4]")
    sw.add_argument("--out", help="output directory (default runs/sweep_SCENARIO)")
    sw.add_argument("--workers", type=int, help="local worker processes (default: CPU count)")
    sw.add_argument("--ray", metavar="ADDRESS",
                    help="run as Ray tasks on a cluster: auto, an address, or local")
    sw.add_argument("--duration", type=float, help="simulated seconds")
    sw.add_argument("--seed", type=int, default=0)
    sw.add_argument("--metric", help="metric to plot (default: the scenario's main metric)")
    sw.add_argument("--retry-failed", action="store_true",
                    help="run failed and diverged runs again")
    sw.add_argument("--video", action="store_true", help="write video.mp4 for each run")
    sw.add_argument("--no-video", action="store_false", dest="video",
                    help="no videos (the default)")
    sw.add_argument("--no-plots", action="store_true", help="no per-run plots")
    return p


def cmd_build(args) -> int:
    cfg = load_config(args.config, args.set)
    xml = to_xml(cfg)
    out = Path(args.output)
    if out.is_dir():
        raise ConfigError("-o", str(out), "expected a file path (a directory is in the way)")
    if out.parent and not out.parent.exists():
        out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(xml)
    os.replace(tmp, out)
    print(f"wrote {out} ({cfg.n_arms} arm(s) x {cfg.arm.n_segments} segments)")
    return 0




def _seconds(x: float) -> str:
    """Seconds to one decimal, or three significant digits below a second."""
    return f"{x:.1f}" if x >= 1.0 else f"{x:.3g}"


def summary_line(scenario: Scenario, metrics: dict, out_dir) -> str:
    """One line: simulated and wall time, the task's headline metric, the volume error."""
    rtf = metrics.get("realtime_factor")
    extra = "".join(f", {what} {metrics[key]:.1f} s" for what, key in
                    (("video", "video_wall_time_s"), ("plots", "plots_wall_time_s"))
                    if metrics.get(key) is not None)
    parts = [f"{scenario.name}: {_seconds(metrics['sim_time_s'])} s simulated in "
             f"{_seconds(metrics['wall_time_s'])} s of physics and control ({fmt(rtf)}x real "
             f"time{extra})"]
    if metrics.get("interrupted"):
        parts.append("INTERRUPTED")
    task = TASKS.get(scenario.kind)
    keys = [*task.summary, task.headline] if task is not None else []
    keys.append("max_volume_error")
    parts += [f"{k}={fmt(metrics.get(k))}" for k in keys]
    if metrics.get("diverged"):
        parts.append("DIVERGED")
    return ", ".join(parts) + f" -> {out_dir}"


def _run(scenario: Scenario, out: Path, seed: int, video: bool) -> int:
    result = run_scenario(scenario, out, seed=seed, video=video)
    if scenario.kind not in TASKS:
        print(f"octomj: warning: {scenario.name!r} is not a task and its [metrics] table sets "
              "no kind: only the common metrics were computed (set [metrics] kind = one of "
              f"{', '.join(TASKS)})", file=sys.stderr)
    if result.controller_error:
        print(f"octomj: error: {result.controller_error}", file=sys.stderr)
    print(summary_line(scenario, result.metrics, out))
    sim = result.sim
    if sim.diverged:
        print(f"octomj: {sim.divergence_message}", file=sys.stderr)
    elif result.signum is not None:
        name = signal.Signals(result.signum).name
        when = (f"at t = {sim.time:.3f} s" if sim.interrupted else
                f"after the simulation had finished (t = {sim.time:.3f} s)")
        print(f"octomj: interrupted by {name} {when}; outputs written", file=sys.stderr)
    return result.exit_status


def cmd_run(args) -> int:
    """``octomj run SCENARIO [--out DIR] [--duration S] [--seed N] [--set K=V] [--no-video]``."""
    if args.policy is not None:
        return run_policy(args)
    scenario = load_scenario(args.scenario, args.set, args.duration)
    out = Path(args.out) if args.out else Path("runs") / scenario.name
    return _run(scenario, out, args.seed, not args.no_video)


def cmd_demo(args) -> int:
    """The swim scenario with video and plots into ``--out``; the rendered home pose if
    there is no swim scenario."""
    if (scenarios_dir() / "swim.toml").is_file():
        return _run(load_scenario("swim"), Path(args.out), 0, True)
    result = render_home(Config(), Path(args.out))
    print(f"wrote {result['png']} and {result['mp4']} ({result['fps']:.1f} frames/s)")
    return 0


def cmd_view(args) -> int:
    """``octomj view SCENARIO [--speed X] [--duration S] [--seed N] [--set K=V]`` or
    ``octomj view TASK --policy DIR``."""
    scenario, stepper, name = None, None, args.scenario
    if args.policy is not None:
        stepper = policy_stepper(args)
    else:
        scenario = load_scenario(args.scenario, args.set)
        name = scenario.name
    previous = mujoco.get_mju_user_warning()
    mujoco.set_mju_user_warning(lambda message: None)
    try:
        result = view(scenario, seed=args.seed, speed=args.speed, duration=args.duration,
                      stepper=stepper)
    finally:
        mujoco.set_mju_user_warning(previous)
    how = "window closed" if result["closed"] else "done"
    print(f"{name}: viewed {result['sim_time_s']:.2f} s simulated ({how})")
    if result["diverged"]:
        print(f"octomj: {result['divergence_message']}", file=sys.stderr)
        return EXIT_DIVERGED
    return 0


def cmd_assets(args) -> int:
    for path in write_assets(args.out):
        print(f"wrote {path}")
    return 0


def cmd_plugins(args) -> int:
    print(library_path())
    return 0


def format_warp_table(r: dict) -> str:
    """The result of ``octomj bench --backend warp`` as a short table."""
    rows = [("backend, device", f"warp, {r['device']}"),
            ("worlds x segments per arm", f"{r['worlds']} x {r['n_segments']}"),
            ("physics steps/s (all worlds)", f"{r['steps_per_second']:.4g}"),
            ("x real time (all worlds)", f"{r['realtime_factor_aggregate']:.4g}"),
            ("max deviation vs MuJoCo C", "-" if r.get("max_state_deviation_vs_cpu") is None
             else f"{r['max_state_deviation_vs_cpu']:.2g} of the arm length"),
            ("set-up, timed run", f"{r['setup_s']:.1f} s, {r['wall_s']:.1f} s"),
            ("state finite", "yes" if r["finite"] else "NO")]
    return "\n".join(f"{k:<30}{v}" for k, v in rows)


def cmd_bench(args) -> int:
    # the bench's environments import dm_control, which refuses an unknown MUJOCO_GL with a
    # traceback at import: imported here, after _main has checked it
    from ..bench import format_table, run_backend_bench, run_bench

    if args.stability:
        return bench_stability(args)
    if args.episodes is not None:
        raise UsageError("--episodes: only with --stability")
    if args.backend == "warp":
        worlds = 4 if args.worlds is None else args.worlds
        if worlds < 1:
            raise UsageError(f"--worlds {worlds}: expected an integer >= 1")
        # Warp reports its kernel loads on stdout: keep stdout for the result alone
        with contextlib.redirect_stdout(sys.stderr):
            result = run_backend_bench("warp", worlds=worlds, steps=args.steps,
                                       quick=args.quick, n_segments=args.segments,
                                       device=args.device)
        print(json.dumps(json_safe(result), allow_nan=False) if args.json
              else format_warp_table(result))
        sys.stdout.flush()
        return 0
    given = [f"--{k}" for k in ("worlds", "steps", "segments", "device")
             if getattr(args, k) is not None]
    if given:
        raise UsageError(f"{', '.join(given)}: only with --backend warp")
    result = run_bench(quick=args.quick)
    if args.json:
        print(json.dumps(json_safe(result), allow_nan=False))
    else:
        print(format_table(result))
    sys.stdout.flush()
    return 0


def cmd_sweep(args) -> int:
    """``octomj sweep``: run the grid, print one line per run and a summary."""
    grid = parse_grid(args.grid or [])
    if not grid:
        raise UsageError("sweep needs at least one --grid KEY=V1,V2,...")
    metric = args.metric
    if metric is None:  # what run_sweep plots by default, for the progress lines
        metric = headline_metric(load_scenario(args.scenario, (), args.duration).kind)

    def report(row, done, total):
        extra = f": {row['error']}" if row.get("error") else ""
        sets = " ".join(set_args(row["overrides"]))
        value = (row.get("metrics") or {}).get(metric)
        shown = f" {metric}={value:.4g}" if isinstance(value, float) else ""
        print(f"[{done}/{total}] {row['run']} {sets}: {row['status']}{shown}{extra[:200]}",
              flush=True)

    caught = [signal.SIGINT]

    def on_term(signum, frame):  # SIGTERM ends a sweep as Ctrl-C does
        caught[0] = signal.SIGTERM
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, on_term)
    try:
        rows = run_sweep(args.scenario, grid, args.out, workers=args.workers,
                         ray_address=args.ray, duration=args.duration, seed=args.seed,
                         metric=args.metric, video=bool(args.video), plots=not args.no_plots,
                         retry_failed=args.retry_failed, on_result=report)
    except SweepError as exc:
        raise UsageError(str(exc)) from None
    except KeyboardInterrupt:
        print(f"octomj: sweep interrupted by {caught[0].name}: finished runs are kept and "
              "listed in results.csv, the interrupted one is marked and runs again when the "
              "sweep is restarted", file=sys.stderr)
        return 128 + int(caught[0])
    finally:
        signal.signal(signal.SIGTERM, previous)
    counts = {s: sum(r["status"] == s for r in rows) for s in DONE}
    resumed = sum(r["resumed"] for r in rows)
    out = Path(rows[0]["run_dir"]).parent if rows else Path(args.out or ".")
    print(f"sweep: {len(rows)} runs ({counts['ok']} ok, {counts['diverged']} diverged, "
          f"{counts['failed']} failed; {resumed} done before) -> {out / 'results.csv'}, "
          f"{out / ('sweep_' + metric + '.png')}")
    return EXIT_FAILED_RUNS if counts[STATUS_FAILED] else 0


class _Terminated(KeyboardInterrupt):
    """SIGTERM outside a run's own handling: ends the command as Ctrl-C does."""


def _on_sigterm(signum, frame):
    raise _Terminated


def main(argv: list[str] | None = None) -> int:
    try:
        previous_term = signal.signal(signal.SIGTERM, _on_sigterm)
    except ValueError:  # not the main thread
        previous_term = None
    try:
        return _main(argv)
    finally:
        if previous_term is not None:
            signal.signal(signal.SIGTERM, previous_term)


#: the MUJOCO_GL values mujoco and dm_control take (dm_control refuses any other at import)
GL_BACKENDS = ("egl", "osmesa", "glfw")
_GL_OFF = ("", "0", "1", "disable", "disabled", "enable", "enabled", "false", "off", "on",
           "true")


def check_gl_backend() -> None:
    """UsageError naming MUJOCO_GL unless it is a backend mujoco and dm_control know."""
    value = os.environ.get("MUJOCO_GL", "")
    if value.lower() not in GL_BACKENDS + _GL_OFF:
        raise UsageError(f"invalid environment: MUJOCO_GL = {value!r}: expected one of "
                         f"{', '.join(GL_BACKENDS)} (egl renders without a display)")


def _main(argv: list[str] | None) -> int:
    try:
        check_gl_backend()
        parser = _parser()
        args = parser.parse_args(argv)
        if args.command is None:  # `octomj` alone: what it can do
            parser.print_help()
            return 0
        return {"build": cmd_build, "run": cmd_run, "demo": cmd_demo, "plugins": cmd_plugins,
                "assets": cmd_assets, "view": cmd_view, "bench": cmd_bench,
                "sweep": cmd_sweep, **LEARNING_COMMANDS}[args.command](args)
    except ConfigError as exc:
        return _fail(str(exc))
    except UsageError as exc:
        return _fail(str(exc))
    except OSError as exc:  # an output or input path the system refuses
        where = f" {exc.filename}" if getattr(exc, "filename", None) else ""
        return _fail(f"cannot access{where}: {exc.strerror or exc}")
    except KeyboardInterrupt as exc:  # outside a run: the shell's status for the signal
        print("octomj: interrupted", file=sys.stderr)
        return 128 + int(signal.SIGTERM) if isinstance(exc, _Terminated) else EXIT_INTERRUPTED


if __name__ == "__main__":
    sys.exit(main())
