"""``octomj optimize SCENARIO``: black-box optimisation of a scenario's controller and
configuration values over runs of the scenario, on optuna's CMA-ES sampler.

Why optuna with CMA-ES: CMA-ES is the standard derivative-free optimiser for a handful of
continuous gait parameters (it adapts the search's scale and correlations from the runs),
and optuna gives it the bookkeeping a long study needs: a study stored in a journal file in
the output folder (so an interrupted study resumes where it stopped), ask-and-tell in
batches (so the trials of a generation run in parallel through the sweep's executors, local
processes or Ray), failed trials kept apart from the search.

A parameter is ``KEY=LOW:HIGH``: ``controller.FIELD`` sets a field of the scenario's
``[controller]`` table (``controller.commands.0.level``: a field of its first
``[[controller.commands]]`` entry), any other key a configuration value as ``--set`` does. Both bounds
are checked against the model's limits before the first trial (a muscle level above 1, say,
is refused by name). Integer bounds (``3:9``) make an integer parameter.

The folder holds ``study.journal`` (optuna's), ``trials.csv`` (one row per finished trial),
``best.toml`` (the scenario with the best values, a file ``octomj run`` takes),
``optimization.png`` (the metric against trials, the best so far) and ``trials/`` (each
trial's run, as a sweep writes it).
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import sys
import tomllib
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ConfigError
from ..io import atomic_write_text, csv_cell
from ..overrides import parse_literal
from ..validation import check_number

STUDY_FILE, TRIALS_CSV, BEST_FILE, PLOT_FILE = ("study.journal", "trials.csv", "best.toml",
                                                "optimization.png")


@dataclass(frozen=True)
class Param:
    key: str
    low: float
    high: float
    integer: bool = False

    @property
    def controller(self) -> bool:
        return self.key.startswith("controller.")


def parse_param(text: str) -> Param:
    """``KEY=LOW:HIGH`` -> Param; ConfigError naming the part that is wrong."""
    key, eq, rest = str(text).partition("=")
    lo, colon, hi = rest.partition(":")
    key = key.strip()
    if not (eq and colon and key):
        raise ConfigError("--param", text, "expected KEY=LOW:HIGH")
    try:
        low, high = parse_literal(key, lo.strip()), parse_literal(key, hi.strip())
    except ConfigError:
        low = high = None
    numbers = all(isinstance(v, (int, float)) and not isinstance(v, bool)
                  and math.isfinite(v) for v in (low, high))
    if not numbers or not low < high:
        raise ConfigError("--param", text, "expected KEY=LOW:HIGH with numbers LOW < HIGH")
    integer = isinstance(low, int) and isinstance(high, int)
    return Param(key, float(low), float(high), integer)


def _set_dotted(table, dotted: str, value) -> None:
    """Set ``a.b.0.c`` in nested tables; a number indexes a list (``commands.0``: the
    first ``[[controller.commands]]`` entry)."""
    parts = dotted.split(".")
    for i, p in enumerate(parts):
        last = i == len(parts) - 1
        if isinstance(table, list):
            if not p.isdigit() or int(p) >= len(table):
                raise ConfigError("--param", dotted, f"expected an index below {len(table)} "
                                  f"at {p!r}")
            p = int(p)
            if last:
                table[p] = value
            else:
                table = table[p]
        elif last:
            table[p] = value
        else:
            table = table.setdefault(p, {})


def scenario_with(data: dict, values: dict[str, Any]) -> dict:
    """The scenario's TOML data with ``values`` ({key: value}) put in: controller keys in
    ``[controller]``, the others in ``[config]``."""
    out = copy.deepcopy(data)
    for key, value in values.items():
        if key.startswith("controller."):
            _set_dotted(out.setdefault("controller", {}), key[len("controller."):], value)
        else:
            _set_dotted(out.setdefault("config", {}), key, value)
    return out


def to_toml(data: dict) -> str:
    import tomli_w

    return tomli_w.dumps(data)


def _value(p: Param, x: float):
    return int(round(x)) if p.integer else float(x)


def _check_limits(path: Path, data: dict, params: list[Param], duration) -> None:
    """Build the scenario at every parameter's LOW and HIGH: the model's and the
    controller's own checks name a value beyond their limits."""
    from ..scenarios import parse_scenario

    for p in params:
        for x in (p.low, p.high):
            try:
                parse_scenario(scenario_with(data, {p.key: _value(p, x)}), path, (), duration)
            except ConfigError as exc:
                raise ConfigError("--param", f"{p.key}={_value(p, p.low)}:"
                                  f"{_value(p, p.high)}", f"a bound is outside the model's "
                                  f"limits: {exc}") from None


def _headline(path: Path, data: dict, duration) -> str:
    from ..scenarios import parse_scenario
    from ..tasks import headline_metric

    return headline_metric(parse_scenario(data, path, (), duration).kind)


def optimize(scenario: str | os.PathLike, params: list[str], out: str | os.PathLike, *,
             metric: str | None = None, maximize: bool | None = None, trials: int = 50,
             workers: int = 1, duration: float | None = None, seed: int = 0,
             ray: str | None = None, progress: bool = True, run_seed: int = 0) -> dict:
    """Run (or resume) the study in ``out``; returns ``{"best_value", "best_params",
    "trials", "best_file"}``. ``maximize`` None: minimise distances (``*_distance_m``),
    maximise anything else."""
    import optuna
    from optuna.storages import JournalStorage
    from optuna.storages.journal import JournalFileBackend
    from tqdm import tqdm

    from ..outputs import OutputLock, SignalCatcher
    from ..scenarios import resolve
    from ..sweep.runs import _known_metrics, _run_local, _run_ray

    plist = [parse_param(p) for p in params]
    if not plist:
        raise ConfigError("--param", None, "expected at least one KEY=LOW:HIGH")
    if len({p.key for p in plist}) != len(plist):
        raise ConfigError("--param", [p.key for p in plist], "expected each key once")
    for key, value in (("--trials", trials), ("--workers", workers)):
        check_number(key, value, ge=1, integer=True)
    path = resolve(scenario)
    text = path.read_text()
    data = tomllib.loads(text)
    if metric is None:
        metric = _headline(path, data, duration)
    else:  # before any trial runs, as a sweep checks it
        known = _known_metrics(text, str(path), duration, run_seed)
        if known is not None and metric not in known:
            raise ConfigError("--metric", metric, "expected one of " + ", ".join(sorted(known)))
    if maximize is None:
        maximize = not metric.endswith("distance_m")
    _check_limits(path, data, plist, duration)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    spec = {"scenario": str(path), "params": [p.__dict__ for p in plist], "metric": metric,
            "maximize": maximize, "duration": duration, "seed": seed, "run_seed": run_seed}
    spec_file = out / "study.json"
    if spec_file.exists():
        before = json.loads(spec_file.read_text())
        if before != json.loads(json.dumps(spec)):
            raise ConfigError("--out", str(out), "holds a study of other parameters, metric "
                              "or scenario: another folder, or the same arguments to resume")
    else:
        atomic_write_text(spec_file, json.dumps(spec, indent=1))
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    with SignalCatcher() as caught, OutputLock(out):
        storage = JournalStorage(JournalFileBackend(str(out / STUDY_FILE)))
        sampler = optuna.samplers.CmaEsSampler(seed=seed, warn_independent_sampling=False)
        study = optuna.create_study(study_name="octomj", storage=storage, sampler=sampler,
                                    direction="maximize" if maximize else "minimize",
                                    load_if_exists=True)
        # trials a previous interruption left running are done with: they run again
        for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
            study.tell(t.number, state=optuna.trial.TrialState.FAIL)
        done = lambda: len(study.get_trials(deepcopy=False, states=(  # noqa: E731
            optuna.trial.TrialState.COMPLETE,)))
        bar = tqdm(total=trials, initial=min(done(), trials), unit="trial", file=sys.stderr,
                   disable=not progress, delay=0.5)
        try:
            while done() < trials and caught.signum is None:
                batch = [study.ask() for _ in range(min(workers, trials - done()))]
                tasks = []
                for t in batch:
                    values = {p.key: (t.suggest_int(p.key, int(p.low), int(p.high))
                                      if p.integer else t.suggest_float(p.key, p.low, p.high))
                              for p in plist}
                    sc_text = to_toml(scenario_with(data, values))
                    h = hashlib.sha1(sc_text.encode()).hexdigest()[:8]
                    tasks.append({"index": t.number, "overrides": {},
                                  "run_dir": str(out / "trials" / f"trial_{t.number:04d}_{h}"),
                                  "seed": run_seed, "duration_s": duration or data.get(
                                      "duration_s"), "scenario_text": sc_text,
                                  "scenario_path": str(path), "video": False, "plots": False})
                results = {}

                def collect(result):
                    results[result["index"]] = result

                if ray:
                    _run_ray(tasks, ray, collect)
                else:
                    _run_local(tasks, workers, collect)
                for t in batch:
                    _tell(study, t, results.get(t.number), metric)
                bar.n = min(done(), trials)
                bar.refresh()
                _write_outputs(study, data, plist, metric, maximize, out)  # as it goes
        except KeyboardInterrupt:
            pass
        finally:
            bar.close()
            for t in study.get_trials(deepcopy=False, states=(optuna.trial.TrialState.RUNNING,)):
                study.tell(t.number, state=optuna.trial.TrialState.FAIL)
        summary = _write_outputs(study, data, plist, metric, maximize, out)
    if caught.signum is not None:
        raise KeyboardInterrupt(caught.signum)
    return summary


def _tell(study, trial, result: dict | None, metric: str) -> None:
    """The trial's metric to the study, or FAIL for a run that failed, diverged or reported
    no finite value."""
    import optuna

    metrics = (result or {}).get("metrics") or {}
    value = metrics.get(metric)
    if result is not None and result["status"]["status"] == "ok" and \
            isinstance(value, (int, float)) and math.isfinite(value):
        study.tell(trial, float(value))
    else:
        study.tell(trial, state=optuna.trial.TrialState.FAIL)


def _write_outputs(study, data: dict, plist: list[Param], metric: str, maximize: bool,
                   out: Path) -> dict:
    import optuna

    rows = [t for t in study.get_trials(deepcopy=False) if t.state in (
        optuna.trial.TrialState.COMPLETE, optuna.trial.TrialState.FAIL)]
    header = ["trial", "state"] + [p.key for p in plist] + [metric]
    lines = [",".join(header)]
    for t in rows:
        lines.append(",".join(csv_cell(v) for v in (
            [t.number, t.state.name.lower()] + [t.params.get(p.key) for p in plist]
            + [t.value if t.state == optuna.trial.TrialState.COMPLETE else None])))
    atomic_write_text(out / TRIALS_CSV, "\n".join(lines) + "\n")
    complete = [t for t in rows if t.state == optuna.trial.TrialState.COMPLETE]
    if not complete:
        return {"best_value": None, "best_params": None, "trials": len(rows), "best_file": None}
    best = study.best_trial
    best_data = scenario_with(data, {p.key: best.params[p.key] for p in plist})
    best_data["name"] = f"{data.get('name', 'scenario')}_optimized"
    spec = json.loads((out / "study.json").read_text())
    if spec.get("duration") is not None:  # the trials' own length
        best_data["duration_s"] = spec["duration"]
    best_data.setdefault("metrics", {})["kind"] = data.get("metrics", {}).get(
        "kind", data.get("name"))
    note = (f"# octomj optimize: trial {best.number} of {len(complete)}, {metric} = "
            f"{best.value:.6g} ({'max' if maximize else 'min'}imised)\n")
    atomic_write_text(out / BEST_FILE, note + to_toml(best_data))
    _plot(complete, metric, maximize, out / PLOT_FILE)
    return {"best_value": best.value, "best_params": dict(best.params), "trials": len(rows),
            "best_file": str(out / BEST_FILE)}


def _plot(trials, metric: str, maximize: bool, path: Path) -> None:
    from matplotlib.figure import Figure

    from ..plots import _save

    n = np.array([t.number for t in trials])
    v = np.array([t.value for t in trials])
    order = np.argsort(n)
    n, v = n[order], v[order]
    best = np.maximum.accumulate(v) if maximize else np.minimum.accumulate(v)
    fig = Figure(figsize=(6, 4))
    ax = fig.add_subplot()
    ax.plot(n, v, "o", ms=3, alpha=0.6, label="trial")
    ax.plot(n, best, "-", label="best so far")
    ax.set_xlabel("trial")
    ax.set_ylabel(metric)
    ax.legend()
    fig.tight_layout()
    _save(fig, path)
