"""Parameter sweeps of a scenario: every combination of a grid of ``--set`` values, run in a
local process pool or as Ray tasks, gathered into one table and one plot; resumable.

Command line::

    octomj sweep SCENARIO --grid KEY=V1,V2,... [--grid ...] [--out DIR] [--workers N]
                 [--ray ADDRESS] [--duration S] [--seed N] [--metric NAME]
                 [--retry-failed] [--video] [--no-plots]

Python API (what the command line uses)::

    rows = run_sweep("reach", {"arm.n_segments": [8, 12], "sim.timestep_s": [0.002, 0.004]},
                     "runs/sweep_reach", workers=2)

Grid values parse like ``--set`` values (TOML literals): ``key=1,2,3``, ``key=true,false``,
``key="a","b"`` or bare words ``key=euler,rk4``; list values as ``key=[1,2],[3,4]`` or with
``;`` between values, ``key=[1,2];[3,4]`` (``;`` also lets a string hold a comma).

Files in DIR::

    sweep.json                   what the sweep is (scenario, its SHA-1, duration, seed, grid)
    run_NNNN_<hash>/             one run each, NNNN its index in the grid, <hash> the first 8
                                 hex digits of the SHA-1 of its overrides (canonical JSON), so a
                                 restarted sweep finds it even when the grid grew
        status.json              {"status": "running" | "ok" | "diverged" | "failed",
                                  "error", "overrides", "set", "seed", "duration_s",
                                  "started", "finished", "elapsed_s", "host", "pid"}
        metrics.json, model.xml, trajectory.npz, plots   as ``octomj run`` writes them
        log.txt                  what the run printed (MuJoCo warnings, divergence message)
    results.csv, results.json    one row per run of the grid: run, the grid keys, status,
                                 error, then every metric (lists and tables as JSON text)
    sweep_<metric>.png           the metric over the grid: a line for a 1-D grid, a heatmap
                                 for 2-D, small multiples of heatmaps (first two keys) for more

Resuming: runs whose status.json says ok or diverged are not run again, nor are failed ones
unless ``retry_failed``; a run left ``running`` (the sweep was interrupted) runs again. A
folder holding a sweep of another scenario file, duration or seed is refused.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import itertools
import json
import signal
import math
import os
import socket
import sys
import time
import tomllib
import traceback
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping

from .outputs import OutputLock
from .config import ConfigError, _parse_literal, deep_update
from .simulation import atomic_write_text, json_safe

STATUS_OK, STATUS_DIVERGED, STATUS_FAILED, STATUS_RUNNING = "ok", "diverged", "failed", "running"
STATUS_INTERRUPTED = "interrupted"  # stopped by SIGINT / SIGTERM: runs again on resume
DONE = (STATUS_OK, STATUS_DIVERGED, STATUS_FAILED)
EXIT_FAILED_RUNS = 1

#: the metric plotted when none is chosen, by scenario kind
MAIN_METRIC = {"reach": "tip_target_distance_m", "fetch": "object_mouth_distance_m",
               "elongate": "arm_length_change", "shorten": "arm_length_change",
               "pick_throw": "throw_distance_m", "crawl": "mean_speed_m_s",
               "swim": "mean_speed_m_s"}
FALLBACK_METRIC = "max_volume_error"
#: metrics that depend on the machine, not on the physics
WALL_TIME_KEYS = ("wall_time_s", "realtime_factor", "video_wall_time_s", "hooks_wall_time_s",
                  "plots_wall_time_s")
MAX_PANELS = 16


class SweepError(Exception):
    """A user-facing error about the sweep itself (the CLI prints it as one line)."""


# ----------------------------------------------------------------------------- the grid


def parse_grid_item(item: str) -> tuple[str, list]:
    """``"key=1,2,3"`` -> ``("key", [1, 2, 3])`` (see the module docstring for the forms)."""
    if "=" not in item:
        raise ConfigError("--grid", item, "expected KEY=V1,V2,..., e.g. arm.n_segments=8,12")
    key, text = item.split("=", 1)
    key = key.strip()
    if not key or any(not part.strip() or part != part.strip() for part in key.split(".")):
        raise ConfigError("--grid", item, "expected a dotted key, e.g. sim.timestep_s=0.002,0.004")
    if not text.strip():
        raise ConfigError(key, text, "expected one or more values, e.g. 1,2,3")
    if ";" in text:
        parts = text.split(";")
        if any(not p.strip() for p in parts):
            raise ConfigError(key, text, "expected values separated by ';' with none empty")
        return key, [_parse_literal(key, p.strip()) for p in parts]
    try:
        values = tomllib.loads(f"v = [{text}]")["v"]
    except tomllib.TOMLDecodeError:
        parts = text.split(",")
        if any(not p.strip() for p in parts):
            raise ConfigError(key, text, "expected values separated by ',' with none empty") \
                from None
        values = [_parse_literal(key, p.strip()) for p in parts]
    if not values:
        raise ConfigError(key, text, "expected one or more values, e.g. 1,2,3")
    return key, values


def parse_grid(items: Iterable[str]) -> dict[str, list]:
    """``--grid`` arguments -> ``{key: [values]}`` in the order given."""
    grid: dict[str, list] = {}
    for item in items:
        key, values = parse_grid_item(item)
        if key in grid:
            raise ConfigError("--grid", item, f"{key} is given twice; list all its values once")
        grid[key] = values
    return check_grid(grid)


def check_grid(grid: Mapping[str, Any]) -> dict[str, list]:
    """Validate the shape of a grid (keys, non-empty value lists without repeats)."""
    if not isinstance(grid, Mapping):
        raise ConfigError("grid", grid, "expected a table {key: [values]}")
    out: dict[str, list] = {}
    for key, values in grid.items():
        if not isinstance(key, str) or not key or any(not p for p in key.split(".")):
            raise ConfigError("grid", key, "expected dotted configuration keys")
        if isinstance(values, (str, bytes)) or not isinstance(values, (list, tuple)) or \
                not values:
            raise ConfigError(key, values, "expected a non-empty list of values")
        values = [list(v) if isinstance(v, tuple) else v for v in values]
        seen = set()
        for v in values:
            c = _canonical(v)
            if c in seen:
                raise ConfigError(key, v, "value repeated in the grid")
            seen.add(c)
        out[key] = values
    keys = list(out)
    for a in keys:
        for b in keys:
            if a != b and b.startswith(a + "."):
                raise ConfigError(b, out[b], f"conflicts with the grid of its parent {a}")
    return out


def combinations(grid: Mapping[str, list]) -> list[dict]:
    """Every combination, the last key varying fastest: ``[{key: value, ...}, ...]``."""
    keys = list(grid)
    return [dict(zip(keys, vals)) for vals in itertools.product(*(grid[k] for k in keys))]


def _canonical(value) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"), allow_nan=True)


def run_hash(overrides: Mapping[str, Any]) -> str:
    """8 hex digits naming a run by its overrides (independent of its place in the grid)."""
    return hashlib.sha1(_canonical(dict(overrides)).encode()).hexdigest()[:8]


def toml_literal(value) -> str:
    """A ``--set`` value text that parses back to ``value``."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(toml_literal(v) for v in value) + "]"
    if isinstance(value, Mapping):
        return "{" + ", ".join(f"{k} = {toml_literal(v)}" for k, v in value.items()) + "}"
    raise ConfigError("grid", value, "expected numbers, true/false, strings or lists")


def set_args(overrides: Mapping[str, Any]) -> list[str]:
    """``{"a.b": 1}`` -> ``["a.b=1"]``, the ``octomj run --set`` arguments of a run."""
    return [f"{k}={toml_literal(v)}" for k, v in overrides.items()]


def _nested(overrides: Mapping[str, Any]) -> dict:
    out: dict = {}
    for key, value in overrides.items():
        node = out
        parts = key.split(".")
        for part in parts[:-1]:
            node = node.setdefault(part, {})
        node[parts[-1]] = value
    return out


# ----------------------------------------------------------------------------- one run


def _scenario(text: str, path: str, overrides: Mapping[str, Any], duration):
    """The scenario of ``text`` with the overrides on its [config] table (as ``--set``)."""
    from .scenarios import parse_scenario

    data = tomllib.loads(text)
    if overrides:
        config = data.get("config", {})
        if not isinstance(config, dict):
            raise ConfigError("config", config, "expected a table")
        data["config"] = deep_update(config, _nested(overrides))
    return parse_scenario(data, Path(path), (), duration)


@contextlib.contextmanager
def _captured(path: Path):
    """Send this process's stdout and stderr (Python and C level) into ``path``."""
    sys.stdout.flush()
    sys.stderr.flush()
    with open(path, "a", buffering=1) as log:
        saved = []
        try:
            for fd in (1, 2):
                try:
                    saved.append((fd, os.dup(fd)))
                    os.dup2(log.fileno(), fd)
                except OSError:
                    pass
            with contextlib.redirect_stdout(log), contextlib.redirect_stderr(log):
                yield log
        finally:
            sys.stdout.flush()
            sys.stderr.flush()
            for fd, copy in saved:
                os.dup2(copy, fd)
                os.close(copy)


def _write_json(path: Path, doc: Mapping) -> None:
    atomic_write_text(path, json.dumps(json_safe(dict(doc)), indent=2, allow_nan=False) + "\n")


def run_one(task: Mapping[str, Any]) -> dict:
    """Run one combination into ``task["run_dir"]``; never raises for a run's own failure.

    Writes status.json (``running`` at the start, the outcome at the end), the ``octomj run``
    outputs and log.txt. Returns ``{"index", "run_dir", "status": <status.json>, "metrics"}``.
    """
    from .simulation import ControllerError

    run_dir = Path(task["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    overrides = dict(task["overrides"])
    base = {"run": run_dir.name, "overrides": overrides, "set": set_args(overrides),
            "seed": task["seed"], "duration_s": task["duration_s"],
            "host": socket.gethostname(), "pid": os.getpid(), "started": time.time()}
    _write_json(run_dir / "status.json", {**base, "status": STATUS_RUNNING, "error": None})
    status, error, metrics = STATUS_FAILED, None, None
    with _captured(run_dir / "log.txt") as log:
        print(f"octomj run {task['scenario_path']} --seed {task['seed']} "
              f"--duration {task['duration_s']:g} "
              + " ".join(f"--set '{s}'" for s in base["set"]), file=log)
        try:
            scenario = _scenario(task["scenario_text"], task["scenario_path"], overrides,
                                 task["duration_s"])
            sim = scenario.simulation(seed=task["seed"])
            try:
                sim.run(scenario.duration_s)
            except ControllerError as exc:
                error = f"controller error: {exc}"
            metrics = scenario.save(sim, run_dir, video=bool(task.get("video")) and not error,
                                    plots=False)
            if error:
                status = STATUS_FAILED
            elif sim.diverged:
                status, error = STATUS_DIVERGED, sim.divergence_message
            else:
                status = STATUS_OK
            if task.get("plots", True):
                try:
                    from . import plots as _plots

                    _plots.save_all(sim, run_dir, scenario=scenario)
                except Exception as exc:  # a plot is not worth losing the run for
                    print(f"octomj: warning: plots failed: {exc!r}", file=log)
        except ConfigError as exc:
            error = str(exc)
        except KeyboardInterrupt:
            print("octomj: interrupted", file=log)
            _write_json(run_dir / "status.json",
                        {**base, "status": STATUS_INTERRUPTED, "error": "interrupted",
                         "finished": time.time()})
            raise
        except Exception as exc:
            error = f"{type(exc).__name__}: {exc}"
            traceback.print_exc(file=log)
        if error:
            print(f"octomj: {status}: {error}", file=log)
    finished = time.time()
    doc = {**base, "status": status, "error": error, "finished": finished,
           "elapsed_s": finished - base["started"]}
    _write_json(run_dir / "status.json", doc)
    return {"index": task["index"], "run_dir": str(run_dir), "status": json_safe(doc),
            "metrics": json_safe(metrics) if metrics is not None else None}


# ----------------------------------------------------------------------------- the sweep


def default_metric(kind: str) -> str:
    return MAIN_METRIC.get(kind, FALLBACK_METRIC)


def _read_json(path: Path):
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        return None


def _find_run_dir(out: Path, index: int, h: str) -> Path:
    found = sorted(out.glob(f"run_*_{h}"))
    found = [p for p in found if p.is_dir()]
    return found[0] if found else out / f"run_{index:04d}_{h}"


def _check_sweep_file(out: Path, info: dict) -> None:
    old = _read_json(out / "sweep.json")
    if not isinstance(old, dict):
        return
    for key, what in (("scenario_sha1", "scenario file"), ("duration_s", "duration"),
                      ("seed", "seed")):
        if key in old and old[key] != info[key]:
            shown = (old.get("scenario_path"), info["scenario_path"]) if key == "scenario_sha1" \
                else (old[key], info[key])
            raise SweepError(
                f"{out} holds a sweep of another {what} ({shown[0]!r}, now {shown[1]!r}); "
                f"use another --out or remove the folder")
    old_grid = old.get("grid")
    if isinstance(old_grid, dict) and not _grid_contains(info["grid"], old_grid):
        raise SweepError(
            f"{out} holds a sweep of another grid ({_grid_text(old_grid)}; now "
            f"{_grid_text(info['grid'])}): its runs would be left out of the new results.csv; "
            "use another --out, or a grid that contains the old one")


def _grid_contains(new: dict, old: dict) -> bool:
    """Whether every combination of ``old`` is one of ``new`` (same keys, more values)."""
    if set(new) != set(old):
        return False
    return all({_canonical(v) for v in old[k]} <= {_canonical(v) for v in new[k]} for k in old)


def _grid_text(grid: dict) -> str:
    return " ".join(f"{k}={','.join(json.dumps(v) for v in vals)}" for k, vals in grid.items())


def _prevalidate(text: str, path: str, grid: dict, combos: list[dict], duration) -> dict:
    """Configure every combination (cheap: no model is built). A value that fails in every
    combination it appears in is bad input (ConfigError); other failing combinations are
    returned ``{index: error}`` and recorded as failed runs."""
    errors: dict[int, str] = {}
    first: dict[tuple, ConfigError] = {}
    ok_values: set[tuple] = set()
    for i, combo in enumerate(combos):
        try:
            _scenario(text, path, combo, duration)
        except ConfigError as exc:
            errors[i] = str(exc)
            for k, v in combo.items():
                first.setdefault((k, _canonical(v)), exc)
        else:
            ok_values.update((k, _canonical(v)) for k, v in combo.items())
    for key, values in grid.items():
        for v in values:
            if (key, _canonical(v)) not in ok_values:
                raise first[(key, _canonical(v))]
    return errors


def _known_metrics(text: str, path: str, duration, seed: int) -> set[str] | None:
    """Names of the numeric metrics a zero-length run of the unmodified scenario reports."""
    from .scenarios import compute_metrics

    try:
        scenario = _scenario(text, path, {}, duration)
        sim = scenario.simulation(seed=seed)
        sim.run(0.0)
        metrics = compute_metrics(scenario, sim)
    except Exception:
        return None
    return {k for k, v in metrics.items() if isinstance(v, (int, float)) or v is None}


def run_sweep(scenario: str | os.PathLike, grid: Mapping[str, list],
              out_dir: str | os.PathLike | None = None, *, workers: int | None = None,
              ray_address: str | None = None, duration: float | None = None, seed: int = 0,
              metric: str | None = None, video: bool = False, plots: bool = True,
              retry_failed: bool = False,
              on_result: Callable[[dict, int, int], None] | None = None) -> list[dict]:
    """Run every combination of ``grid`` (``{dotted key: [values]}``) of ``scenario`` (a name
    or a TOML path) into ``out_dir`` (default ``runs/sweep_<name>``), write results.csv,
    results.json and the plot of ``metric``, and return one row per combination, in grid
    order: ``{"run", "index", "run_dir", "overrides", "status", "error", "metrics",
    "resumed"}``.

    ``workers``: size of the local process pool (default ``os.cpu_count()``; 1 runs in this
    process). ``ray_address``: run as Ray tasks instead (``"auto"``, ``"ray://host:10001"``,
    ``"local"`` for a fresh local instance; an already initialised Ray is used as is).
    ``on_result(row, done, total)`` is called after each run finishes. Bad input raises
    ConfigError or SweepError before any run starts.
    """
    from .scenarios import load_scenario, resolve

    path = resolve(scenario)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError("SCENARIO", str(path), f"cannot read file ({exc})") from None
    base = load_scenario(path, (), duration)  # validates the file and the duration
    grid = check_grid(grid)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ConfigError("--seed", seed, "expected an integer >= 0")
    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int)
                                or workers < 1):
        raise ConfigError("--workers", workers, "expected an integer >= 1")
    combos = combinations(grid)
    pre_errors = _prevalidate(text, str(path), grid, combos, duration)
    if metric is None:
        metric = default_metric(base.kind)
    else:
        known = _known_metrics(text, str(path), duration, seed)
        if known is not None and metric not in known:
            allowed = sorted(known)
            raise ConfigError("--metric", metric, "expected one of " + ", ".join(allowed))

    out = Path(out_dir) if out_dir is not None else Path("runs") / f"sweep_{base.name}"
    if out.exists() and not out.is_dir():
        raise ConfigError("--out", str(out), "expected a directory (a file is in the way)")
    info = {"scenario": base.name, "scenario_path": str(path),
            "scenario_sha1": hashlib.sha1(text.encode()).hexdigest(),
            "duration_s": base.duration_s, "seed": seed, "grid": grid, "metric": metric,
            "video": bool(video)}
    _check_sweep_file(out, info)
    # one writer: a second sweep (or run) into this folder fails at once
    lock = OutputLock(out).__enter__()
    try:
        out.mkdir(parents=True, exist_ok=True)
        _write_json(out / "sweep.json", {**info, "updated": time.time()})

        rows: list[dict | None] = [None] * len(combos)
        tasks = []
        for i, combo in enumerate(combos):
            h = run_hash(combo)
            run_dir = _find_run_dir(out, i, h)
            row = {"run": run_dir.name, "index": i, "run_dir": str(run_dir), "overrides": combo,
                   "status": None, "error": None, "metrics": {}, "resumed": False}
            st = _read_json(run_dir / "status.json")
            if isinstance(st, dict) and st.get("status") in DONE and \
                    _canonical(st.get("overrides")) == _canonical(combo):
                metrics = _read_json(run_dir / "metrics.json")
                done = st["status"] == STATUS_FAILED or isinstance(metrics, dict)
                if done and not (retry_failed and st["status"] != STATUS_OK):
                    row.update(status=st["status"], error=st.get("error"),
                               metrics=metrics if isinstance(metrics, dict) else {}, resumed=True)
                    rows[i] = row
                    continue
            if i in pre_errors:  # this combination is not a valid configuration
                now = time.time()
                doc = {"run": run_dir.name, "overrides": combo, "set": set_args(combo),
                       "seed": seed, "duration_s": base.duration_s, "status": STATUS_FAILED,
                       "error": pre_errors[i], "started": now, "finished": now, "elapsed_s": 0.0}
                _write_json(run_dir / "status.json", doc)
                row.update(status=STATUS_FAILED, error=pre_errors[i])
                rows[i] = row
                continue
            rows[i] = row
            tasks.append({"index": i, "run_dir": str(run_dir), "overrides": combo,
                          "scenario_text": text, "scenario_path": str(path),
                          "duration_s": base.duration_s, "seed": seed, "video": bool(video),
                          "plots": bool(plots)})

        total = len(combos)
        counter = [total - len(tasks)]

        def collect(result: dict) -> None:
            i = result["index"]
            row = rows[i]
            doc, metrics = result["status"], result["metrics"]
            run_dir = Path(row["run_dir"])
            # a Ray worker on another node wrote its files there: keep status and metrics here
            if metrics is not None and not (run_dir / "metrics.json").is_file():
                _write_json(run_dir / "metrics.json", metrics)
            _write_json(run_dir / "status.json", doc)
            row.update(status=doc["status"], error=doc.get("error"), metrics=metrics or {})
            counter[0] += 1
            if on_result is not None:
                on_result(row, counter[0], total)

        try:
            if tasks:
                if ray_address is not None:
                    _run_ray(tasks, ray_address, collect)
                else:
                    n = min(workers or os.cpu_count() or 1, len(tasks))
                    _run_local(tasks, n, collect)
        finally:
            done_rows = [r for r in rows if r is not None and r["status"] is not None]
            write_results(out, done_rows, list(grid))
        if grid:
            plot_sweep(out, rows, grid, metric)
        return rows
    finally:
        lock.__exit__(None, None, None)


def _failed(task: Mapping, message: str) -> dict:
    now = time.time()
    doc = {"run": Path(task["run_dir"]).name, "overrides": task["overrides"],
           "set": set_args(task["overrides"]), "seed": task["seed"],
           "duration_s": task["duration_s"], "status": STATUS_FAILED, "error": message,
           "started": now, "finished": now, "elapsed_s": 0.0}
    return {"index": task["index"], "run_dir": task["run_dir"], "status": doc, "metrics": None}


def _run_local(tasks: list[dict], workers: int, collect) -> None:
    if workers <= 1:
        for task in tasks:
            collect(run_one(task))
        return
    import multiprocessing as mp
    from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
    from concurrent.futures.process import BrokenProcessPool

    # spawn: a fresh interpreter per worker, nothing inherited from MuJoCo/EGL state here
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=mp.get_context("spawn"))
    queue = iter(tasks)
    futures: dict = {}

    def submit() -> None:  # no more in flight than workers: an interruption starts nothing
        task = next(queue, None)
        if task is not None:
            futures[pool.submit(run_one, task)] = task

    try:
        for _ in range(workers):
            submit()
        while futures:
            done, _ = wait(list(futures), return_when=FIRST_COMPLETED)
            for f in done:
                task = futures.pop(f)
                try:
                    result = f.result()
                except BrokenProcessPool as exc:
                    result = _failed(task, f"worker process died: {exc}")
                collect(result)
                submit()
    except BaseException:
        # stop now: the runs in flight keep status "running" and run again on resume
        for f in futures:
            f.cancel()
        _terminate_workers(pool)
        pool.shutdown(wait=False, cancel_futures=True)
        raise
    pool.shutdown(wait=True)


def _terminate_workers(pool) -> None:
    terminate = getattr(pool, "terminate_workers", None)  # Python >= 3.14
    if terminate is not None:
        with contextlib.suppress(Exception):
            terminate()
        return
    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        with contextlib.suppress(Exception):
            proc.terminate()
    for proc in list((getattr(pool, "_processes", None) or {}).values()):
        with contextlib.suppress(Exception):
            proc.join(timeout=5)


def _import_ray():
    try:
        import ray
    except ImportError:
        raise SweepError("--ray needs Ray, which is not installed: pip install 'octomj[ray]' "
                         "(or pip install 'ray[default]>=2.9,<3')") from None
    return ray


def _run_ray(tasks: list[dict], address: str, collect) -> None:
    ray = _import_ray()
    started_here = False
    if not ray.is_initialized():
        import logging

        kwargs: dict[str, Any] = {"log_to_driver": False, "logging_level": logging.WARNING}
        if address in ("local", ""):  # a fresh instance on this machine, on loopback
            kwargs.update(address=None, include_dashboard=False, _node_ip_address="127.0.0.1")
        else:
            kwargs["address"] = address
        try:
            ray.init(**kwargs)
        except Exception as exc:
            msg = " ".join(str(exc).split()) or type(exc).__name__
            # Ray's own text speaks of its `ray start --address` flag; say what ours takes
            raise SweepError(f"cannot connect to a Ray cluster at --ray {address!r}: {msg} "
                             "(octomj: --ray takes a cluster address such as auto or "
                             "ray://host:10001, or local for a fresh Ray on this machine)") \
                from None
        started_here = True
    try:
        remote = ray.remote(num_cpus=1, max_retries=0)(run_one)
        refs = {remote.remote(t): t for t in tasks}
        pending = list(refs)
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    try:
                        result = ray.get(ref)
                    except Exception as exc:  # the worker died, not the run
                        msg = " ".join(str(exc).split())[:500]
                        result = _failed(refs[ref], f"ray task failed: {type(exc).__name__}: {msg}")
                    collect(result)
        except BaseException:
            for ref in pending:
                with contextlib.suppress(Exception):
                    ray.cancel(ref, force=True)
            raise
    finally:
        if started_here:
            ray.shutdown()


# ----------------------------------------------------------------------------- outputs


def _cell(value) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, tuple, dict)):
        return json.dumps(json_safe(value), separators=(",", ":"))
    return str(value)


def write_results(out: Path, rows: list[dict], keys: list[str]) -> Path:
    """results.csv (run, the grid keys, status, error, every metric) and results.json."""
    metric_keys: list[str] = []
    for row in rows:
        for k in row.get("metrics") or {}:
            if k not in metric_keys:
                metric_keys.append(k)
    header = ["run", *keys, "status", "error", *metric_keys]
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(header)
    for row in sorted(rows, key=lambda r: r["index"]):
        m = row.get("metrics") or {}
        w.writerow([row["run"], *(_cell(row["overrides"].get(k)) for k in keys),
                    row["status"], _cell(row.get("error")),
                    *(_cell(m.get(k)) for k in metric_keys)])
    atomic_write_text(out / "results.csv", buf.getvalue())
    doc = [{k: row[k] for k in ("run", "index", "overrides", "status", "error", "metrics")}
           for row in sorted(rows, key=lambda r: r["index"])]
    atomic_write_text(out / "results.json",
                      json.dumps(json_safe(doc), indent=1, allow_nan=False) + "\n")
    return out / "results.csv"


def _number(value) -> float:
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)) and value is not None:
        return float(value)
    return float("nan")


def _label(value) -> str:
    if isinstance(value, float):
        return f"{value:g}"
    return _cell(value)


def plot_sweep(out: Path, rows: list[dict], grid: Mapping[str, list], metric: str) -> Path | None:
    """``sweep_<metric>.png``: the metric over the grid (failed/diverged runs marked)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    full_shape = tuple(len(v) for v in grid.values())
    # the plot's axes: the keys with more than one value (the first key if none has)
    keys = [k for k in grid if len(grid[k]) > 1] or list(grid)[:1]
    axes_of = [i for i, k in enumerate(grid) if k in keys]
    shape = tuple(len(grid[k]) for k in keys)
    values = np.full(shape, np.nan)
    status = np.full(shape, "", dtype=object)
    for row in rows:
        if row is None or row["status"] is None:
            continue
        full = np.unravel_index(row["index"], full_shape)
        idx = tuple(int(full[i]) for i in axes_of)
        status[idx] = row["status"]
        if row["status"] == STATUS_OK:  # a diverged run's metrics are not worth a scale
            values[idx] = _number((row.get("metrics") or {}).get(metric))
    path = out / f"sweep_{metric}.png"
    fixed = [f"{k}={_label(v[0])}" for k, v in grid.items() if k not in keys]
    title = f"{metric} over the grid" + (f" ({', '.join(fixed)})" if fixed else "")

    def numeric(vals):
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals)

    if len(keys) == 1:
        fig, ax = plt.subplots(figsize=(6.4, 4.2), layout="constrained")
        xs = grid[keys[0]]
        x = np.asarray(xs, float) if numeric(xs) else np.arange(len(xs))
        ax.plot(x, values, "o-", color="C0", label=metric)
        finite = np.isfinite(values)
        y_bad = float(np.nanmin(values)) if finite.any() else 0.0
        for j in range(len(xs)):
            if status[j] in (STATUS_FAILED, STATUS_DIVERGED):
                ax.plot(x[j], y_bad, "x", color="C3", ms=10, mew=2)
                ax.annotate(status[j], (x[j], y_bad), textcoords="offset points",
                            xytext=(4, 4), color="C3", fontsize=8)
        if not numeric(xs):
            ax.set_xticks(x, [_label(v) for v in xs])
        elif len(xs) > 2 and min(x) > 0 and max(x) / min(x) >= 20:
            ax.set_xscale("log")
        ax.set_xlabel(keys[0])
        ax.set_ylabel(metric)
        ax.ticklabel_format(axis="y", useOffset=False)
        ax.grid(alpha=0.3)
        ax.set_title(title, fontsize=10, wrap=True)
    else:
        rest = keys[2:]
        rest_shape = shape[2:]
        n_panels = int(np.prod(rest_shape)) if rest else 1
        averaged = n_panels > MAX_PANELS
        if averaged:
            with np.errstate(all="ignore"), _quiet_nanmean():
                panels = [np.nanmean(values.reshape(shape[0], shape[1], -1), axis=2)]
            labels = [f"mean over {', '.join(rest)}"]
            stats = [np.full(shape[:2], "", dtype=object)]
        else:
            panels, labels, stats = [], [], []
            for sub in itertools.product(*(range(n) for n in rest_shape)):
                panels.append(values[(slice(None), slice(None), *sub)])
                stats.append(status[(slice(None), slice(None), *sub)])
                labels.append(", ".join(f"{k}={_label(grid[k][s])}" for k, s in zip(rest, sub)))
        ncol = min(len(panels), 4)
        nrow = math.ceil(len(panels) / ncol)
        fig, axes = plt.subplots(nrow, ncol, figsize=(1.0 + 4.2 * ncol, 0.6 + 3.6 * nrow),
                                 squeeze=False, layout="constrained")
        finite = np.isfinite(values)
        vmin = float(np.nanmin(values)) if finite.any() else 0.0
        vmax = float(np.nanmax(values)) if finite.any() else 1.0
        im = None
        for p, ax in enumerate(axes.flat):
            if p >= len(panels):
                ax.axis("off")
                continue
            z = np.ma.masked_invalid(panels[p])
            cmap = plt.get_cmap("viridis").with_extremes(bad="0.85")
            im = ax.imshow(z.T, origin="lower", aspect="auto", cmap=cmap, vmin=vmin, vmax=vmax)
            for a in range(shape[0]):
                for b in range(shape[1]):
                    st = stats[p][a, b]
                    txt = f"{panels[p][a, b]:.3g}" if np.isfinite(panels[p][a, b]) else ""
                    if st in (STATUS_FAILED, STATUS_DIVERGED):
                        txt = (txt + "\n" if txt else "") + st
                    bright = np.isfinite(panels[p][a, b]) and vmax > vmin and \
                        (panels[p][a, b] - vmin) / (vmax - vmin) > 0.6
                    color = "C3" if st in (STATUS_FAILED, STATUS_DIVERGED) else \
                        ("k" if bright else "w")
                    ax.text(a, b, txt, ha="center", va="center", fontsize=7, color=color)
            ax.set_xticks(range(shape[0]), [_label(v) for v in grid[keys[0]]])
            ax.set_yticks(range(shape[1]), [_label(v) for v in grid[keys[1]]])
            ax.set_xlabel(keys[0])
            ax.set_ylabel(keys[1])
            if labels[p]:
                ax.set_title(labels[p], fontsize=9)
        if im is not None:
            fig.colorbar(im, ax=axes.ravel().tolist(), label=metric, shrink=0.9)
        fig.suptitle(title, fontsize=10, wrap=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


@contextlib.contextmanager
def _quiet_nanmean():
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        yield


# ----------------------------------------------------------------------------- command


def sweep_cli(args) -> int:
    """``octomj sweep``: run the grid, print one line per run and a summary."""
    from .cli import UsageError

    grid = parse_grid(args.grid or [])
    if not grid:
        raise UsageError("sweep needs at least one --grid KEY=V1,V2,...")

    def report(row, done, total):
        extra = f": {row['error']}" if row.get("error") else ""
        sets = " ".join(set_args(row["overrides"]))
        value = (row.get("metrics") or {}).get(metric_name[0])
        shown = f" {metric_name[0]}={value:.4g}" if isinstance(value, float) else ""
        print(f"[{done}/{total}] {row['run']} {sets}: {row['status']}{shown}{extra[:200]}",
              flush=True)

    metric_name = [getattr(args, "metric", None)]
    if metric_name[0] is None:
        from .scenarios import load_scenario

        metric_name[0] = default_metric(load_scenario(args.scenario, (), args.duration).kind)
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
          f"{out / ('sweep_' + metric_name[0] + '.png')}")
    return EXIT_FAILED_RUNS if counts[STATUS_FAILED] else 0


__all__ = ["run_sweep", "run_one", "parse_grid", "parse_grid_item", "check_grid",
           "combinations", "run_hash", "set_args", "write_results", "plot_sweep",
           "default_metric", "sweep_cli", "SweepError", "MAIN_METRIC", "WALL_TIME_KEYS"]
