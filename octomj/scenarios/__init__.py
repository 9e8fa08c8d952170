"""Scenario files -> simulations, metrics and the ``octomj run`` / ``octomj demo`` commands.

A scenario is a TOML file (``scenarios/{name}.toml`` in the repository, or any path)::

    name = "reach"                 # also selects the scenario metrics (see [metrics].kind)
    description = "..."
    duration_s = 4.0
    record_hz = 100                # trajectory sampling rate (default 100)
    camera = "side"                # optional: a model camera for the video
    video_fps = 30                 # default 30
    control_dt_s = 0.005           # optional: control period, a multiple of sim.timestep_s

    [config]                       # any Config keys (see octomj.config), e.g.
    robot = "arm"
    arm.n_segments = 20
    [[config.objects]]
    name = "food"

    [controller]                   # given to octomj.controllers.from_spec (type = "idle" built in)
    type = "idle"

    [metrics]                      # scenario-specific metric parameters
    target_m = [0.2, 0.0, 0.1]     # reach
    object = "food"                # fetch, pick_throw (default: the first object)
    mouth_m = [0.0, 0.0, 0.3]      # fetch with a single arm (an octopus has a mouth site)
    direction_deg = 0.0            # crawl, swim: commanded direction in the xy plane
    arm = 1                        # reach, elongate, shorten: the arm measured
    kind = "reach"                 # which metric set (default: name)

Python API (what the command line uses)::

    scenario = load_scenario("reach", overrides=["arm.n_segments=10"], duration=2.0)
    sim = scenario.simulation(seed=0)          # or controller=MyController()
    sim.run(scenario.duration_s)
    obs = sim.observe()                         # named arrays, see octomj.sim.observation.Observer
    metrics = scenario.save(sim, "runs/reach", video=True)
"""

from __future__ import annotations

import difflib
import importlib.resources

import os
import sys
import time
import tomllib
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping

import mujoco

from ..config import Config, ConfigError, deep_update, from_dict, parse_overrides
from .. import plots as plotting
from .. import tasks
from . import format as scenario_format
from ..controllers import from_spec
from ..errors import VideoUnavailable
from ..outputs import OutputLock, SignalCatcher, clear_run_outputs
from ..render.video import attach_video, recorder_of, render_trajectory_video
from ..tasks.base import Recorded, body_length_m
from ..sim.divergence import QUIET_WARNINGS, fastest_joint, no_step_runs, suggest
from ..mjcf_builder import to_xml
from ..sim.simulation import ControllerError, Simulation
from ..validation import check_integer, check_number, check_substeps

KINDS = tasks.NAMES
EXIT_DIVERGED = 3
EXIT_CONTROLLER = 1


def scenarios_dir() -> Path:
    """The folder of the paper's scenarios: package data (``octomj/scenarios/files``; the
    repository's ``scenarios/`` points there), so an installed octomj has them too."""
    return Path(str(importlib.resources.files("octomj.scenarios") / "files"))


def available() -> list[str]:
    d = scenarios_dir()
    return sorted(p.stem for p in d.glob("*.toml")) if d.is_dir() else []


# ----------------------------------------------------------------------------- the file


@dataclass(frozen=True)
class Scenario:
    """A validated scenario: its settings, its configuration (overrides applied) and the raw
    tables it came from."""

    name: str
    description: str
    duration_s: float
    config: Config
    record_hz: float = 100.0
    camera: str | None = None
    video_fps: float = 30.0
    control_dt_s: float | None = None
    controller: Mapping[str, Any] = field(default_factory=lambda: {"type": "idle"})
    metrics: Mapping[str, Any] = field(default_factory=dict)
    config_data: Mapping[str, Any] = field(default_factory=dict)
    source: Path | None = None

    @property
    def kind(self) -> str:
        """Which metric set applies: ``metrics.kind`` or the name."""
        return self.metrics.get("kind", self.name)

    def configure(self, overrides=()) -> Config:
        """The configuration with further ``KEY=VALUE`` overrides on the [config] table."""
        if not overrides:
            return self.config
        data = deep_update(dict(self.config_data), parse_overrides(overrides))
        cfg = from_dict(data)
        _check_metrics(self.metrics, self.kind, cfg)
        return cfg

    def with_overrides(self, overrides=(), duration: float | None = None) -> "Scenario":
        cfg = self.configure(overrides)
        data = deep_update(dict(self.config_data), parse_overrides(overrides))
        dur = self.duration_s if duration is None else _duration(duration)
        return replace(self, config=cfg, config_data=data, duration_s=dur)

    def make_controller(self, model: mujoco.MjModel, cfg: Config | None = None):
        return make_controller(self.controller, model, cfg or self.config)

    def simulation(self, seed: int = 0, overrides=(), controller=None,
                   video: str | os.PathLike | None = None) -> Simulation:
        """A fresh :class:`Simulation` of this scenario. ``controller`` None builds the
        scenario's own; ``video`` a path records an MP4 at ``video_fps`` during the run."""
        seed = check_integer("--seed", seed, ge=0)
        cfg = self.configure(overrides)
        xml = to_xml(cfg)
        model = mujoco.MjModel.from_xml_string(xml)
        if self.camera is not None and \
                mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, self.camera) < 0:
            names = ", ".join(model.camera(i).name for i in range(model.ncam))
            raise ConfigError("camera", self.camera, f"expected a model camera: {names}")
        if controller is None:  # its table checked against the model as well
            controller = make_controller(self.controller, model, cfg)
        control_dt = self.control_dt_s
        if control_dt is None:  # a controller may ask for its own control period
            control_dt = getattr(controller, "control_dt_s", None)
        sim = Simulation(model, cfg, controller, seed=int(seed), control_dt=control_dt,
                         record_hz=self.record_hz, xml=xml)
        if video is not None:
            attach_video(sim, video, fps=self.video_fps, camera=self.camera, label=self.name,
                         target=self.metrics.get("target_m"), mouth=self.metrics.get("mouth_m"))
        return sim

    def save(self, sim: Simulation, out_dir: str | os.PathLike, video: bool = True,
             plots: bool = True) -> dict:
        """Write what ``octomj run`` writes: model.xml, trajectory.npz, metrics.json, the
        plots and (``video``) video.mp4, which comes from the frames grabbed during the run
        when :meth:`simulation` was given ``video``, else is rendered from the recorded
        trajectory. Returns the metrics."""
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        metrics = compute_metrics(self, sim)
        recorder = recorder_of(sim)
        if video:
            t0 = time.perf_counter()
            try:
                if recorder is not None:
                    path = recorder.close()
                    if path is not None and Path(path).resolve() != (out / "video.mp4").resolve():
                        os.replace(path, out / "video.mp4")
                else:
                    render_trajectory_video(sim, out / "video.mp4", fps=self.video_fps,
                                            label=self.name, target=self.metrics.get("target_m"),
                                            mouth=self.metrics.get("mouth_m"),
                                            camera=self.camera)
            except VideoUnavailable as exc:
                print(f"octomj: warning: no video: {exc}", file=sys.stderr)
            metrics["video_wall_time_s"] = time.perf_counter() - t0 + (
                recorder.render_time if recorder is not None else 0.0)
        elif recorder is not None:
            recorder.abort()
        if plots:
            t0 = time.perf_counter()
            plotting.save_all(sim, out, scenario=self)
            metrics["plots_wall_time_s"] = time.perf_counter() - t0
        sim.save(out, metrics)
        return metrics


def _duration(value) -> float:
    return check_number("--duration", value, gt=0.0, le=1e6)


def _check_metrics(metrics: Mapping, kind: str, cfg: Config) -> None:
    names = [o.name for o in cfg.objects]
    if "object" in metrics and metrics["object"] not in names:
        raise ConfigError("metrics.object", metrics["object"],
                          f"expected the name of an object in [[config.objects]]: {names}")
    if "arm" in metrics and not 1 <= metrics["arm"] <= cfg.n_arms:
        raise ConfigError("metrics.arm", metrics["arm"], f"expected 1..{cfg.n_arms}")
    task = tasks.TASKS.get(kind)
    if task is not None:
        task.check(metrics, cfg)


def parse_scenario(data: dict, source: Path | None = None, overrides=(),
                   duration: float | None = None) -> Scenario:
    """A validated :class:`Scenario` from the tables of a scenario file."""
    if duration is not None:  # replaces the file's duration_s, which is not read then
        duration = _duration(duration)
        data = {key: value for key, value in data.items() if key != "duration_s"}
    file = scenario_format.read(data)
    name = file.name if file.name is not None else \
        source.stem if source is not None else "scenario"
    dur = duration if duration is not None else file.duration_s
    if dur is None:
        raise ConfigError("duration_s", None, "required: simulated seconds > 0")
    control_dt = file.control_dt_s
    controller = dict(file.controller)
    controller.setdefault("type", "idle")
    from_spec(controller)  # its kinds, keys and values; against the robot once it is built
    # only the keys the file gives, in its order
    metrics = {key: getattr(file.metrics, key) for key in data.get("metrics", {})}
    config_data = deep_update(dict(file.config), parse_overrides(overrides))
    cfg = from_dict(config_data)
    kind = metrics.get("kind", name)
    _check_metrics(metrics, kind, cfg)
    if control_dt is not None:
        check_substeps("control_dt_s", control_dt, cfg.sim.timestep_s)
    return Scenario(name=name, description=file.description, duration_s=dur, config=cfg,
                    record_hz=file.record_hz, camera=file.camera, video_fps=file.video_fps,
                    control_dt_s=control_dt, controller=controller, metrics=metrics,
                    config_data=config_data, source=source)


def resolve(name_or_path: str | os.PathLike) -> Path:
    """The file of a scenario name (``scenarios/{name}.toml``) or path."""
    text = str(name_or_path)
    p = Path(text).expanduser()
    looks_like_path = text.endswith(".toml") or os.sep in text or "/" in text
    if looks_like_path:
        if not p.is_file():
            raise ConfigError("SCENARIO", text, "no such file")
        return p
    known = available()
    by_lower = {name.lower(): name for name in known}
    name = by_lower.get(text.lower().replace("-", "_"))
    if name is not None:
        return scenarios_dir() / f"{name}.toml"
    known = known or list(KINDS)
    close = difflib.get_close_matches(text.lower(), known, n=1, cutoff=0.6)
    hint = f"did you mean {close[0]!r}? " if close else ""
    raise ConfigError("SCENARIO", text,
                      f"{hint}expected one of {', '.join(known)} or a path to a .toml file")


def load_scenario(name_or_path: str | os.PathLike, overrides=(),
                  duration: float | None = None) -> Scenario:
    """Read, validate and configure a scenario; ``overrides`` (``KEY=VALUE``) apply to its
    [config] table, ``duration`` replaces ``duration_s``. Bad input raises ConfigError."""
    path = resolve(name_or_path)
    try:
        text = path.read_text()
    except (OSError, UnicodeDecodeError) as exc:
        raise ConfigError("SCENARIO", str(path), f"cannot read file ({exc})") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ConfigError("SCENARIO", str(path), f"malformed TOML: {exc}") from None
    return parse_scenario(data, path, overrides, duration)


def make_controller(spec: Mapping[str, Any], model: mujoco.MjModel, cfg: Config):
    """The controller of a ``[controller]`` table (no ``type``: idle), checked against the
    model; see :func:`octomj.controllers.from_spec`."""
    return from_spec({"type": "idle", **spec}, model, cfg)


# ----------------------------------------------------------------------------- metrics


def compute_metrics(scenario: Scenario, sim: Simulation) -> dict:
    """The metrics of metrics.json: the common ones (:meth:`Simulation.metrics`) plus those of
    the scenario's task (:mod:`octomj.tasks`)."""
    out = {"scenario": scenario.name, "kind": scenario.kind}
    out.update(sim.metrics())
    out["body_length_m"] = body_length_m(sim.cfg)
    traj = sim.trajectory()
    task = tasks.TASKS.get(scenario.kind)
    if len(traj["time"]) == 0 or task is None:
        return out
    out.update(task.metrics(Recorded(sim.model, sim.cfg, traj, scenario.metrics)))
    return out


@dataclass
class RunResult:
    """What :func:`run_scenario` did: the simulation (its state, ``diverged`` and its
    message), the metrics written, and how the run ended."""

    scenario: Scenario
    sim: Simulation
    metrics: dict
    out: Path
    controller_error: str | None = None  # the controller's failure, if it failed
    signum: int | None = None            # the signal that stopped the run, if one did

    @property
    def exit_status(self) -> int:
        """The command line's exit status: 3 diverged, 128 + signal, 1 controller error."""
        if self.sim.diverged:
            return EXIT_DIVERGED
        if self.signum is not None:
            return 128 + int(self.signum)
        return EXIT_CONTROLLER if self.controller_error else 0


def run_scenario(scenario: Scenario, out: str | os.PathLike, *, seed: int = 0,
                 video: bool = True, progress: bool = True) -> RunResult:
    """Run ``scenario`` and write its outputs into ``out`` (what ``octomj run`` does).

    SIGINT / SIGTERM stop the run at its next control step (also when they come during the
    build) and it is saved as a finished one would be; a folder has one writer at a time
    (:class:`octomj.outputs.OutputLock`) and holds one run's outputs (an earlier run's are
    removed first: :func:`octomj.outputs.clear_run_outputs`). A diverged run is saved with
    what it recorded and,
    where a smaller step is found to run past the failure, that step is advised."""
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise ConfigError("--out", str(out), "expected a directory (a file is in the way)")
    with SignalCatcher() as caught:
        with OutputLock(out):
            clear_run_outputs(out)  # one run's outputs per folder: none of an earlier one's
            # the video is rendered from the recorded states once the run is over, so that
            # its camera, fixed in the world, frames the whole run
            sim = scenario.simulation(seed=seed)
            caught.callback = sim.request_stop
            if caught.signum is not None:
                sim.request_stop()
            error = None
            # MuJoCo's own warning print (and MUJOCO_LOG.TXT in the working directory) would
            # only repeat what the divergence message says, with less context
            try:
                with QUIET_WARNINGS:
                    sim.run(scenario.duration_s, progress=scenario.name if progress else False)
            except ControllerError as exc:
                error = str(exc)
            if sim.diverged and caught.signum is None:
                step = probe_stable_step(scenario, seed, sim.dt)
                if step is not None:
                    sim.advise(suggest(step[0], sim.cfg,
                                        f" (probed: runs to its end, t = {step[1]:.2f} s)"))
                else:
                    sim.advise(no_step_runs(sim.dt / PROBE_FINEST,
                                            fastest_joint(sim.model, sim.trajectory()["qvel"])))
            metrics = scenario.save(sim, out, video=video and error is None)
    return RunResult(scenario, sim, metrics, out, error, caught.signum)


PROBE_WALL_S = 120.0  # at most this long spent looking for a step that runs
PROBE_FINEST = 8      # the finest step tried: dt / PROBE_FINEST


def probe_stable_step(scenario: Scenario, seed: int, dt: float) -> tuple[float, float] | None:
    """The largest of dt/2, dt/4, dt/8 with which ``scenario`` runs to its end without
    diverging, as (step, time reached); None if none does (or the trials take more than
    :data:`PROBE_WALL_S` of wall time). Every candidate divides the control period, as dt
    does. Each trial runs the whole scenario: a step that only gets past where the run at
    dt diverged may diverge later."""
    t0 = time.perf_counter()
    step = dt / 2
    with QUIET_WARNINGS:  # the trials' own warnings are noise
        while time.perf_counter() - t0 < PROBE_WALL_S and step >= dt / PROBE_FINEST:
            trial = scenario.with_overrides({"sim.timestep_s": step})
            sim = trial.simulation(seed=seed)
            sim.run(scenario.duration_s)
            if not sim.diverged:
                return step, sim.time
            step /= 2
    return None


__all__ = ["Scenario", "RunResult", "load_scenario", "parse_scenario", "compute_metrics",
           "run_scenario", "probe_stable_step", "make_controller", "available", "KINDS",
           "EXIT_DIVERGED", "EXIT_CONTROLLER"]
