"""Running a sweep: one run (:func:`run_one`, the worker), the local process pool and Ray
back-ends, resuming and the checks of the output folder, and :func:`run_sweep`."""

from __future__ import annotations

import contextlib
import hashlib
import logging
import multiprocessing as mp
import os
import socket
import sys
import time
import tomllib
import traceback
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any, Callable, Mapping

from .. import plots as plotting
from ..errors import ConfigError, ControllerError, SweepError
from ..io import json_safe, read_json, write_json
from ..outputs import OutputLock
from ..scenarios import compute_metrics, load_scenario, parse_scenario, resolve
from ..tasks import headline_metric
from ..validation import check_integer
from .grid import canonical, check_grid, combinations, grid_contains, grid_text, run_hash, \
    set_args
from .results import (DONE, STATUS_DIVERGED, STATUS_FAILED, STATUS_INTERRUPTED, STATUS_OK,
                      STATUS_RUNNING, write_results)

# ----------------------------------------------------------------------------- one run


def _scenario(text: str, path: str, overrides: Mapping[str, Any], duration):
    """The scenario of ``text`` with the overrides (``{dotted key: value}``) on its [config]
    table, as ``octomj run --set`` puts them."""
    return parse_scenario(tomllib.loads(text), Path(path), overrides, duration)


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


def run_one(task: Mapping[str, Any]) -> dict:
    """Run one combination into ``task["run_dir"]``; never raises for a run's own failure.

    Writes status.json (``running`` at the start, the outcome at the end), the ``octomj run``
    outputs and log.txt. Returns ``{"index", "run_dir", "status": <status.json>, "metrics"}``.
    """
    run_dir = Path(task["run_dir"])
    run_dir.mkdir(parents=True, exist_ok=True)
    overrides = dict(task["overrides"])
    base = {"run": run_dir.name, "overrides": overrides, "set": set_args(overrides),
            "seed": task["seed"], "duration_s": task["duration_s"],
            "host": socket.gethostname(), "pid": os.getpid(), "started": time.time()}
    write_json(run_dir / "status.json", {**base, "status": STATUS_RUNNING, "error": None})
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
                    plotting.save_all(sim, run_dir, scenario=scenario)
                except Exception as exc:  # a plot is not worth losing the run for
                    print(f"octomj: warning: plots failed: {exc!r}", file=log)
        except ConfigError as exc:
            error = str(exc)
        except KeyboardInterrupt:
            print("octomj: interrupted", file=log)
            write_json(run_dir / "status.json",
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
    write_json(run_dir / "status.json", doc)
    return {"index": task["index"], "run_dir": str(run_dir), "status": json_safe(doc),
            "metrics": json_safe(metrics) if metrics is not None else None}


def _failed(task: Mapping, message: str) -> dict:
    """The result of a run whose worker died (what :func:`run_one` would have returned)."""
    now = time.time()
    doc = {"run": Path(task["run_dir"]).name, "overrides": task["overrides"],
           "set": set_args(task["overrides"]), "seed": task["seed"],
           "duration_s": task["duration_s"], "status": STATUS_FAILED, "error": message,
           "started": now, "finished": now, "elapsed_s": 0.0}
    return {"index": task["index"], "run_dir": task["run_dir"], "status": doc, "metrics": None}


# ----------------------------------------------------------------------------- back-ends


def _run_local(tasks: list[dict], workers: int, collect) -> None:
    if workers <= 1:
        for task in tasks:
            collect(run_one(task))
        return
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
        import ray  # here, not at the top: Ray is optional (octomj[ray])
    except ImportError:
        raise SweepError("--ray needs Ray, which is not installed: pip install 'octomj[ray]' "
                         "(or pip install 'ray[default]>=2.9,<3')") from None
    return ray


def _run_ray(tasks: list[dict], address: str, collect) -> None:
    ray = _import_ray()
    started_here = False
    if not ray.is_initialized():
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


# ----------------------------------------------------------------------------- the folder


def _find_run_dir(out: Path, index: int, h: str) -> Path:
    """The folder of the run of hash ``h``: the one there already, whatever its index."""
    found = sorted(out.glob(f"run_*_{h}"))
    found = [p for p in found if p.is_dir()]
    return found[0] if found else out / f"run_{index:04d}_{h}"


def _check_sweep_file(out: Path, info: dict) -> None:
    """SweepError if ``out`` holds a sweep of another scenario file, duration, seed or grid."""
    old = read_json(out / "sweep.json")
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
    if isinstance(old_grid, dict) and not grid_contains(info["grid"], old_grid):
        raise SweepError(
            f"{out} holds a sweep of another grid ({grid_text(old_grid)}; now "
            f"{grid_text(info['grid'])}): its runs would be left out of the new results.csv; "
            "use another --out, or a grid that contains the old one")


def _resumed(run_dir: Path, combo: Mapping[str, Any], retry_failed: bool) -> dict | None:
    """``{"status", "error", "metrics"}`` of a finished run of ``combo`` in ``run_dir`` that
    is not to run again, else None."""
    st = read_json(run_dir / "status.json")
    if isinstance(st, dict) and st.get("status") in DONE and \
            canonical(st.get("overrides")) == canonical(combo):
        metrics = read_json(run_dir / "metrics.json")
        done = st["status"] == STATUS_FAILED or isinstance(metrics, dict)
        if done and not (retry_failed and st["status"] != STATUS_OK):
            return {"status": st["status"], "error": st.get("error"),
                    "metrics": metrics if isinstance(metrics, dict) else {}}
    return None


# ----------------------------------------------------------------------------- checks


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
                first.setdefault((k, canonical(v)), exc)
        else:
            ok_values.update((k, canonical(v)) for k, v in combo.items())
    for key, values in grid.items():
        for v in values:
            if (key, canonical(v)) not in ok_values:
                raise first[(key, canonical(v))]
    return errors


def _known_metrics(text: str, path: str, duration, seed: int) -> set[str] | None:
    """Names of the numeric metrics a zero-length run of the unmodified scenario reports."""
    try:
        scenario = _scenario(text, path, {}, duration)
        sim = scenario.simulation(seed=seed)
        sim.run(0.0)
        metrics = compute_metrics(scenario, sim)
    except Exception:
        return None
    return {k for k, v in metrics.items() if isinstance(v, (int, float)) or v is None}


# ----------------------------------------------------------------------------- the sweep


def run_sweep(scenario: str | os.PathLike, grid: Mapping[str, list],
              out_dir: str | os.PathLike | None = None, *, workers: int | None = None,
              ray_address: str | None = None, duration: float | None = None, seed: int = 0,
              metric: str | None = None, video: bool = False, plots: bool = True,
              retry_failed: bool = False,
              on_result: Callable[[dict, int, int], None] | None = None) -> list[dict]:
    """Run every combination of ``grid`` (``{dotted key: [values]}``) of ``scenario`` (a name
    or a TOML path) into ``out_dir`` (default ``runs/sweep_<name>``), write results.csv,
    results.json and the plot of ``metric`` (default: the task's headline metric), and
    return one row per combination, in grid order: ``{"run", "index", "run_dir",
    "overrides", "status", "error", "metrics", "resumed"}``.

    ``workers``: size of the local process pool (default ``os.cpu_count()``; 1 runs in this
    process). ``ray_address``: run as Ray tasks instead (``"auto"``, ``"ray://host:10001"``,
    ``"local"`` for a fresh local instance; an already initialised Ray is used as is).
    ``plots``: the plots of each run (the sweep's own plot is always written). ``on_result(row,
    done, total)`` is called after each run finishes. Bad input raises ConfigError or
    SweepError before any run starts. Prints nothing.
    """
    path = resolve(scenario)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError("SCENARIO", str(path), f"cannot read file ({exc})") from None
    base = load_scenario(path, (), duration)  # validates the file and the duration
    grid = check_grid(grid)
    seed = check_integer("--seed", seed, ge=0)
    if workers is not None:
        workers = check_integer("--workers", workers, ge=1)
    combos = combinations(grid)
    pre_errors = _prevalidate(text, str(path), grid, combos, duration)
    if metric is None:
        metric = headline_metric(base.kind)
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
        write_json(out / "sweep.json", {**info, "updated": time.time()})

        rows: list[dict | None] = [None] * len(combos)
        tasks = []
        for i, combo in enumerate(combos):
            h = run_hash(combo)
            run_dir = _find_run_dir(out, i, h)
            row = {"run": run_dir.name, "index": i, "run_dir": str(run_dir), "overrides": combo,
                   "status": None, "error": None, "metrics": {}, "resumed": False}
            previous = _resumed(run_dir, combo, retry_failed)
            if previous is not None:
                row.update(previous, resumed=True)
                rows[i] = row
                continue
            if i in pre_errors:  # this combination is not a valid configuration
                now = time.time()
                doc = {"run": run_dir.name, "overrides": combo, "set": set_args(combo),
                       "seed": seed, "duration_s": base.duration_s, "status": STATUS_FAILED,
                       "error": pre_errors[i], "started": now, "finished": now, "elapsed_s": 0.0}
                write_json(run_dir / "status.json", doc)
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
                write_json(run_dir / "metrics.json", metrics)
            write_json(run_dir / "status.json", doc)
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
            plotting.plot_sweep(out, rows, grid, metric)
        return rows
    finally:
        lock.__exit__(None, None, None)


__all__ = ["run_sweep", "run_one"]
