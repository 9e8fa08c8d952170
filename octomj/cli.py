"""The ``octomj`` command line (the contract in README.md).

Every user error ends as one line on stderr naming the key, the value and what is allowed,
with a non-zero exit status; tracebacks are kept for genuine bugs.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
from pathlib import Path

from .config import ConfigError, load_config

EXIT_USAGE = 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT


class UsageError(Exception):
    """A user-facing error that is not about a configuration key."""


def _fail(message: str) -> int:
    print(f"octomj: error: {message}", file=sys.stderr)
    return EXIT_USAGE


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, not the usage dump
        raise UsageError(message)


def _parser() -> argparse.ArgumentParser:
    from . import __version__

    p = _Parser(prog="octomj", description="Octopus-inspired multi-arm robot on MuJoCo.")
    p.add_argument("--version", action="version", version=f"octomj {__version__}")
    sub = p.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    b = sub.add_parser("build", help="write the MJCF model of a configuration")
    b.add_argument("--config", help="TOML file with configuration values")
    b.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                   help="override a configuration value by its dotted key")
    b.add_argument("-o", "--output", required=True, help="output MJCF path")

    from .scenarios import available

    names = ", ".join(available()) or "none found"
    r = sub.add_parser("run", help="run a scenario and write its outputs")
    r.add_argument("scenario", help=f"scenario name ({names}) or TOML path")
    r.add_argument("--out", help="output directory (default runs/SCENARIO)")
    r.add_argument("--duration", type=float, help="simulated seconds")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    r.add_argument("--no-video", action="store_true")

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
    from .mjcf_builder import to_xml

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


def cmd_run(args) -> int:
    try:
        from .scenarios import run_cli
    except ImportError:
        raise UsageError("scenarios are not available in this version") from None
    return run_cli(args)


def cmd_demo(args) -> int:
    try:
        from .scenarios import demo_cli
    except ImportError:
        demo_cli = None
    if demo_cli is not None:
        return demo_cli(args)
    from .config import Config
    from .render import render_home

    result = render_home(Config(), Path(args.out))
    print(f"wrote {result['png']} and {result['mp4']} ({result['fps']:.1f} frames/s)")
    return 0


def cmd_view(args) -> int:
    from .viewer import view_cli

    return view_cli(args)


def cmd_assets(args) -> int:
    from .assets import write_assets

    for path in write_assets(args.out):
        print(f"wrote {path}")
    return 0


def cmd_plugins(args) -> int:
    from .plugins import library_path

    print(library_path())
    return 0


def cmd_bench(args) -> int:
    try:
        from .bench import bench_cli
    except ImportError:
        raise UsageError("bench is not available in this version") from None
    return bench_cli(args)


def cmd_sweep(args) -> int:
    from .sweep import sweep_cli

    return sweep_cli(args)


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


def _main(argv: list[str] | None) -> int:
    try:
        parser = _parser()
        args = parser.parse_args(argv)
        if args.command is None:  # `octomj` alone: what it can do
            parser.print_help()
            return 0
        return {"build": cmd_build, "run": cmd_run, "demo": cmd_demo, "plugins": cmd_plugins,
                "assets": cmd_assets, "view": cmd_view,
                "bench": cmd_bench, "sweep": cmd_sweep}[args.command](args)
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
