"""``octomj train TASK``: reinforcement learning on Stable-Baselines3 over the Gymnasium ids.

A run writes into its folder:

- ``policy.zip`` (Stable-Baselines3's file), ``policy.json`` (what the policy is: algorithm,
  task, action level, action scaling, network, hyperparameters, steps) and, with observation
  normalisation, ``obs_norm.npz`` (running mean and variance): together what replay needs,
  read without unpickling anything (:mod:`octomj.learning.policy`);
- ``progress.csv`` and TensorBoard events (``events.out.tfevents.*``), ``checkpoints/`` (every
  ``--checkpoint-steps``; the latest one is what ``--resume`` continues from) and
  ``learning_curve.png``;
- for SAC, ``replay_buffer.pkl``: the replay buffer as of the latest checkpoint, so that
  ``--resume`` goes on learning from the transitions it had (Stable-Baselines3 keeps the
  buffer out of the model's file; a resumed SAC without it starts from an empty one). Its
  size is that of the filled buffer (observations twice per transition).

Actions are the environment's own by default (``action_scale = "native"``: activations in
[0, 1], where a zero-mean Gaussian policy starts with half of its commands clipped to 0);
``"symmetric"`` rescales them to [-1, 1], the box Stable-Baselines3's checker recommends,
which puts that policy's mean at the half-activation. Measured on the CNS reach with PPO
(two seeds, 150 k steps each, docs/learning.md) the native box learned better; for SAC,
which squashes its actions into the box it is given, the two are the same map.

SIGINT or SIGTERM stops training after the current step: the latest state is saved as a
checkpoint and as the policy, and the command exits 130 (143), as runs do.
"""

from __future__ import annotations

import csv
import json
import math
import os
import signal
import sys
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

from ..errors import ConfigError, UsageError
from ..io import read_toml, write_json
from ..validation import check_choice, check_number

ALGOS = ("ppo", "sac")
ACTION_SCALES = ("symmetric", "native")
HYPERPARAMS_DIR = Path(__file__).parent / "hyperparams"
POLICY_FILE, META_FILE, NORM_FILE = "policy.zip", "policy.json", "obs_norm.npz"
REPLAY_FILE, EVAL_FILE = "replay_buffer.pkl", "evaluations.csv"
_NOT_ALGO = ("net_arch", "log_std_init", "normalize_observations", "normalize_rewards", "env")


def hyperparameters(task: str, algo: str, path: str | os.PathLike | None = None,
                    backend: str = "mujoco", action_level: str = "cns") -> dict:
    """The ``[algo]`` table of the task's hyperparameter file (or of ``path``), with the
    environment's keyword arguments (e.g. a reward term's margin) under the key ``env``:
    the file's ``[env]`` table for every algorithm, then ``[algo.env]`` for this one, then
    the action level's ``[LEVEL.env]`` (``[gait.env]``: what the level's policies observe,
    for every algorithm). On the Warp batch (``backend = "warp"``) an ``[algo.warp]`` table
    replaces the values it names (thousands of worlds want other batch sizes than a few);
    at an action level, an ``[algo.LEVEL]`` table (``[sac.gait]``) replaces them after it,
    its ``env`` table (``[sac.gait.env]``) the environment's arguments last."""
    from ..env import ACTION_LEVELS

    file = Path(path) if path else HYPERPARAMS_DIR / f"{task}.toml"
    data = read_toml(file, "--hyperparams")
    if algo not in data:
        raise ConfigError("--algo", algo, f"expected a table [{algo}] in {file}")
    out = dict(data[algo])
    subtables = {name: out.pop(name, {}) for name in ("warp", *ACTION_LEVELS)}
    for name, table in subtables.items():
        if not isinstance(table, dict):
            raise ConfigError(f"{algo}.{name}", table, f"expected a table [{algo}.{name}] "
                              f"of hyperparameters in {file}")
    if backend == "warp":
        out.update(subtables["warp"])
    level = dict(subtables[action_level])
    level_wide = data.get(action_level, {})
    if not isinstance(level_wide, dict) or set(level_wide) - {"env"}:
        raise ConfigError(action_level, level_wide, f"expected only a table "
                          f"[{action_level}.env] of environment arguments in {file} (the "
                          f"level's hyperparameters go in [{algo}.{action_level}])")
    tables = [("env", data.get("env", {})), (f"{algo}.env", out.pop("env", {})),
              (f"{action_level}.env", level_wide.get("env", {})),
              (f"{algo}.{action_level}.env", level.pop("env", {}))]
    out.update(level)
    env = {}
    for key, table in tables:
        if not isinstance(table, dict):
            raise ConfigError(key, table, f"expected a table [{key}] of environment "
                              f"arguments in {file}")
        env.update(table)
    out["env"] = env
    return out


def _need_sb3():
    try:
        import stable_baselines3  # noqa: F401
    except ImportError:
        raise UsageError("training and replaying policies need Stable-Baselines3 and torch, "
                         "which are not installed: pip install 'octomj[rl]'") from None


def make_env(task: str, action_level: str, seed: int, action_scale: str, **kwargs):
    """One Gymnasium environment as training sees it (actions rescaled if asked), not yet
    reset."""
    try:
        import gymnasium
    except ImportError:  # scripted evaluations need it without Stable-Baselines3
        raise UsageError("the Gymnasium environments need gymnasium, which is not "
                         "installed: pip install 'octomj[gym]' (or 'octomj[rl]' to train "
                         "and replay policies too)") from None

    from ..env.gym import OctoGymEnv

    env = OctoGymEnv(task, action_level=action_level, seed=seed, **kwargs)
    if action_scale == "symmetric":
        shape = env.action_space.shape
        env = gymnasium.wrappers.RescaleAction(env, np.full(shape, -1.0, np.float32),
                                               np.full(shape, 1.0, np.float32))
    env.action_space.seed(seed)
    return env


def _factory(task, action_level, seed, action_scale, kwargs, worker: bool):
    def build():
        if worker:  # Ctrl-C is the trainer's to handle: a worker that died of it loses data
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            signal.signal(signal.SIGTERM, signal.SIG_IGN)
        env = make_env(task, action_level, seed, action_scale, **kwargs)
        env.reset(seed=seed)  # the world's random state from its seed, then the vector's
        return env
    return build


def vector_env(task: str, n: int, action_level: str, seed: int, action_scale: str,
               processes: bool | None = None, backend: str = "mujoco", device=None,
               **kwargs):
    """``n`` worlds as a Stable-Baselines3 vector environment, episode statistics recorded
    (VecMonitor): on MuJoCo C one per process (SubprocVecEnv) for n > 1 unless
    ``processes`` is False, in this process otherwise; on the Warp batch (``backend =
    "warp"``, on ``device``) all of them in one batch (:class:`~.batch.BatchVecEnv`), world
    i drawing the episodes of the MuJoCo world i."""
    from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv, VecMonitor

    if backend == "warp":
        from ..warp.vector_env import WarpVectorEnv
        from .batch import BatchVecEnv

        return VecMonitor(BatchVecEnv(WarpVectorEnv(task, n, device=device,
                                                    action_level=action_level, **kwargs),
                                      action_scale))
    use_processes = n > 1 if processes is None else processes
    if use_processes:  # a bad argument named here: in a worker it only breaks the pipe
        make_env(task, action_level, seed, action_scale, **kwargs).close()
    fns = [_factory(task, action_level, seed + i, action_scale, kwargs, use_processes)
           for i in range(n)]
    venv = SubprocVecEnv(fns, start_method="spawn") if use_processes else DummyVecEnv(fns)
    return VecMonitor(venv)


@dataclass(frozen=True)
class TrainConfig:
    task: str
    algo: str = "ppo"
    action_level: str = "cns"
    steps: int = 100_000
    envs: int = 2
    seed: int = 0
    action_scale: str | None = None  # None: "native", or with resume the run's own
    checkpoint_steps: int = 50_000
    hyperparams: str | None = None  # a TOML file instead of the task's own
    n_segments: int | None = None  # segments per arm (smaller for smoke tests)
    eval_steps: int = 50_000  # held-out evaluation every so many steps (0: none)
    eval_episodes: int = 20  # episodes of each (the first of evaluate's held-out seeds)
    backend: str = "mujoco"  # or "warp": every world in one MuJoCo Warp batch
    device: str | None = None  # Warp's device for backend "warp" (None: Warp's default)
    gait: str | None = None  # the gait level: another scenario's gait to correct (a file)

    def check(self) -> "TrainConfig":
        from ..env import ACTION_LEVELS, TASKS

        from ..batched import BACKENDS

        for key, value, allowed in (("task", self.task, TASKS), ("--algo", self.algo, ALGOS),
                                    ("--action-level", self.action_level, ACTION_LEVELS),
                                    ("--backend", self.backend, BACKENDS)):
            check_choice(key, value, allowed)
        if self.action_level == "gait":  # named here, not in a worker process
            from ..env.environment import gait_tasks

            have = gait_tasks()
            if self.task not in have:
                raise ConfigError("--action-level", "gait", f"a scripted gait to correct: "
                                  f"task {self.task!r} has none (expected one of "
                                  f"{', '.join(have)})")
        if self.action_scale is not None:  # None: resolved by train()
            check_choice("--action-scale", self.action_scale, ACTION_SCALES)
        for key, value in (("--steps", self.steps), ("--envs", self.envs),
                           ("--checkpoint-steps", self.checkpoint_steps)):
            check_number(key, value, ge=1, integer=True)
        check_number("--seed", self.seed, ge=0, integer=True)
        check_number("--eval-steps", self.eval_steps, ge=0, integer=True)
        check_number("--eval-episodes", self.eval_episodes, ge=1, integer=True)
        if self.gait is not None and self.action_level != "gait":
            raise ConfigError("--gait", self.gait, "a gait to correct: goes with "
                              "--action-level gait")
        if self.device is not None and self.backend != "warp":
            raise ConfigError("--device", self.device, "a Warp device: goes with --backend "
                              "warp (MuJoCo C steps on the CPU)")
        return self


def one_torch_thread() -> None:
    """Torch on one thread in this process. The networks are small: one thread learns and
    acts as fast as many and leaves the other cores to the worlds (torch's default of one
    per core made every training step wait on them, and halved an evaluation's speed beside
    a training run: 2 reach episodes 1.61 s against 0.75 s). Without torch, nothing to do
    (the command that needs it says what to install)."""
    try:
        import torch
    except ImportError:
        return
    torch.set_num_threads(1)


def _torch_device(cfg: TrainConfig) -> str:
    """The learner's device: the CPU beside MuJoCo C's worlds (small networks, one thread);
    beside the Warp batch, a GPU where torch sees one (its batches are thousands wide)."""
    return "auto" if cfg.backend == "warp" else "cpu"


def _model(cfg: TrainConfig, venv, hp: dict):
    from stable_baselines3 import PPO, SAC

    algo_kwargs = {k: v for k, v in hp.items() if k not in _NOT_ALGO}
    policy_kwargs = {"net_arch": list(hp.get("net_arch", [256, 256]))}
    if cfg.algo == "ppo":
        policy_kwargs["log_std_init"] = float(hp.get("log_std_init", 0.0))
        cls = PPO
    else:
        cls = SAC
    return cls("MlpPolicy", venv, seed=cfg.seed, policy_kwargs=policy_kwargs, verbose=0,
               device=_torch_device(cfg), **algo_kwargs), policy_kwargs


def _progress(total: int, start: int, every: int, save, stop, evaluate=None,
              eval_every: int = 0):
    """A Stable-Baselines3 callback: a tqdm bar, a checkpoint every ``every`` steps, a
    held-out evaluation (``evaluate()``) at every multiple of ``eval_every`` steps, and a
    stop when ``stop()`` says so (a signal came)."""
    from stable_baselines3.common.callbacks import BaseCallback
    from tqdm import tqdm

    from .policy import median_key

    class Progress(BaseCallback):
        def _on_training_start(self):
            self.next_save = start + every
            # the first multiple past the last row (one a signal cut short is done on resume)
            last = evaluate.last_steps if evaluate is not None else start
            self.next_eval = (last // eval_every + 1) * eval_every if eval_every else None
            self.bar = tqdm(total=total, initial=start, unit="step", file=sys.stderr,
                            delay=1.0, dynamic_ncols=True,
                            mininterval=0.5 if sys.stderr.isatty() else 10.0)

        def _on_step(self):
            n = self.model.num_timesteps
            self.bar.update(n - self.bar.n)
            if n >= self.next_save:
                save(checkpoint=True)
                self.next_save += every
            if self.next_eval is not None and n >= self.next_eval and not stop():
                row = evaluate(stop)
                self.next_eval += eval_every
                if row is None:  # a signal came during it: no row, the run stops
                    return False
                measure = median_key(row)
                self.bar.set_postfix_str(
                    f"held-out success {100 * row['success_rate']:.0f} %"
                    + (f", {measure} {row[measure]:.4g}" if measure else ""), refresh=False)
            return not stop()

        def _on_training_end(self):
            self.bar.close()

    return Progress()


def checkpoint_norm(steps: int) -> str:
    """The name of a checkpoint's observation normalisation in ``checkpoints/``."""
    return f"obs_norm_{int(steps)}.npz"


def _latest_checkpoint(out: Path) -> Path | None:
    found = sorted((out / "checkpoints").glob("steps_*.zip"),
                   key=lambda p: int(p.stem.split("_")[1]))
    return found[-1] if found else None


def train(cfg: TrainConfig, out: str | os.PathLike, resume: bool = False) -> dict:
    """Train (or, with ``resume``, continue from the latest checkpoint) into ``out``;
    returns the policy's metadata. KeyboardInterrupt after saving if a signal stopped it."""
    _need_sb3()
    cfg.check()
    from stable_baselines3 import PPO, SAC
    from stable_baselines3.common.logger import configure
    from stable_baselines3.common.vec_env import VecNormalize

    from ..outputs import OutputLock, SignalCatcher

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    hp = hyperparameters(cfg.task, cfg.algo, cfg.hyperparams, cfg.backend, cfg.action_level)
    if cfg.gait is not None:
        hp["env"]["gait"] = cfg.gait
    if "gait" in hp["env"]:  # the table itself, so that a replay needs no file
        from ..env.environment import gait_table

        hp["env"]["gait"] = gait_table(cfg.task, hp["env"]["gait"])
    meta_path = out / META_FILE
    if resume:
        if not meta_path.exists():
            raise ConfigError("--resume", str(out), f"expected a training folder ({META_FILE})")
        previous = json.loads(meta_path.read_text())
        # the environment the run learned on, whatever the file now says: its action box,
        # observation and gait are the policy's (a note where the file has changed since);
        # a gait asked for (or one where the run had none) must be the run's own
        own = dict(previous.get("env_kwargs", {}))
        before = own.get("gait")
        if (cfg.gait is not None or before is None) and hp["env"].get("gait") != before:
            what = "the task's own" if before is None else f"the table {before}"
            raise ConfigError("--gait", cfg.gait, f"the gait the run corrects ({what}), as "
                              "the run resumed was")
        now = {k: v for k, v in hp["env"].items() if k != "gait"}
        if now != {k: v for k, v in own.items() if k != "gait"}:
            print(f"octomj train: the run's own environment settings kept ({own}), not the "
                  f"hyperparameter file's ({now})", file=sys.stderr)
        hp["env"] = own
        if cfg.action_scale is None:  # a resumed run keeps its own unless told otherwise
            cfg = replace(cfg, action_scale=previous.get("action_scale", "native"))
        previous.setdefault("backend", "mujoco")  # runs from before the Warp backend
        for key in ("task", "algo", "action_level", "action_scale", "seed", "backend"):
            if previous[key] != getattr(cfg, key):
                raise ConfigError(f"--{key.replace('_', '-')}", getattr(cfg, key),
                                  f"expected {previous[key]!r}, as the run resumed was")
        taken = int(previous.get("steps", 0))
        if taken >= cfg.steps:
            raise ConfigError("--steps", cfg.steps, f"expected more than the {taken} steps "
                              f"the run in {out} has taken (--resume continues it up to "
                              "--steps)")
    elif meta_path.exists():
        raise ConfigError("--out", str(out), "holds a training run: --resume to continue it, "
                          "or another folder")
    if cfg.action_scale is None:
        cfg = replace(cfg, action_scale="native")
    env_kwargs = dict(hp.get("env", {}))
    if cfg.n_segments is not None:
        env_kwargs["n_segments"] = cfg.n_segments
    if cfg.backend == "mujoco":
        one_torch_thread()
    with SignalCatcher() as caught, OutputLock(out):
        venv = vector_env(cfg.task, cfg.envs, cfg.action_level, cfg.seed, cfg.action_scale,
                          backend=cfg.backend, device=cfg.device, **env_kwargs)
        norm = None
        if hp.get("normalize_observations") or hp.get("normalize_rewards"):
            norm = VecNormalize(venv, norm_obs=bool(hp.get("normalize_observations")),
                                norm_reward=bool(hp.get("normalize_rewards")),
                                gamma=float(hp.get("gamma", 0.99)))
            venv = norm
        checkpoint = _latest_checkpoint(out) if resume else None
        if checkpoint is None:
            model, policy_kwargs = _model(cfg, venv, hp)
        else:
            cls = PPO if cfg.algo == "ppo" else SAC
            model = cls.load(checkpoint, env=venv, device=_torch_device(cfg))  # our own file
            policy_kwargs = previous["policy_kwargs"]
            if hasattr(model, "load_replay_buffer") and (out / REPLAY_FILE).exists():
                model.load_replay_buffer(out / REPLAY_FILE)  # our own file, as above
            if norm is not None and (out / NORM_FILE).exists():
                _load_norm(norm, out / NORM_FILE)
        start = model.num_timesteps
        if resume and (out / "progress.csv").exists():
            # Stable-Baselines3 writes progress.csv anew: the rows before move aside
            k = len(list(out.glob("progress.*.csv"))) + 1
            os.replace(out / "progress.csv", out / f"progress.{k}.csv")
        model.set_logger(configure(str(out), ["csv", "tensorboard"]))
        t0 = time.perf_counter()

        def save(checkpoint: bool = False):
            (out / "checkpoints").mkdir(exist_ok=True)
            if checkpoint:
                model.save(out / "checkpoints" / f"steps_{model.num_timesteps}.zip")
                if norm is not None:  # that step's normalisation: the checkpoint replays
                    _save_norm(norm, out / "checkpoints" / checkpoint_norm(model.num_timesteps))
                if hasattr(model, "save_replay_buffer"):  # off-policy: SAC
                    model.save_replay_buffer(out / REPLAY_FILE)
            model.save(out / POLICY_FILE)
            if norm is not None:
                _save_norm(norm, out / NORM_FILE)
            write_json(meta_path, _metadata(cfg, hp, policy_kwargs, model.num_timesteps,
                                            norm, time.perf_counter() - t0, venv))

        evals = HeldOutEvaluation(out, model, norm, cfg, env_kwargs, start)
        callback = _progress(cfg.steps, start, cfg.checkpoint_steps, save,
                             lambda: caught.signum is not None, evals, cfg.eval_steps)
        remaining = max(0, cfg.steps - start)
        if remaining:
            model.learn(total_timesteps=remaining, callback=callback,
                        reset_num_timesteps=not resume or start == 0)
        save(checkpoint=True)
        venv.close()
        evals.close()
    plot_learning_curve(out)
    if caught.signum is not None:
        raise KeyboardInterrupt(caught.signum)
    return json.loads(meta_path.read_text())


class HeldOutEvaluation:
    """The policy being trained on ``cfg.eval_episodes`` held-out episodes (the first of
    ``octomj evaluate``'s seeds, never trained on), a row of ``evaluations.csv`` per call:
    the success and the task's measure over training, beside the training return. Its world
    is its own, so training goes on exactly as without it."""

    def __init__(self, out: Path, model, norm, cfg: TrainConfig, env_kwargs: dict,
                 start: int):
        self.path = out / EVAL_FILE
        self.model, self.norm, self.cfg, self.env_kwargs = model, norm, cfg, env_kwargs
        self.env = None
        # a resumed run: rows past its checkpoint are dropped and done again
        rows = _read_csv(self.path) if self.path.exists() else []
        self.rows = [r for r in rows if int(float(r["steps"])) <= start]
        if len(self.rows) < len(rows):
            _write_csv(self.path, self.rows)
        self.last_steps = max((int(float(r["steps"])) for r in self.rows), default=0)

    def __call__(self, stop=lambda: False) -> dict | None:
        """The row written; None if ``stop()`` turned true between two episodes (a signal:
        the run stops without waiting for the rest of the evaluation)."""
        from .policy import EVAL_SEED, TrainingPolicy, run_episode, summarize

        cfg = self.cfg
        if self.env is None:
            self.env = make_env(cfg.task, cfg.action_level, EVAL_SEED, "native",
                                **self.env_kwargs)
        policy = TrainingPolicy(self.model, self.norm, cfg.task, cfg.action_scale)
        t0 = time.perf_counter()
        rows = []
        for i in range(cfg.eval_episodes):
            if stop():
                return None
            rows.append(run_episode(policy, self.env, EVAL_SEED + i)[0])
        row = {"steps": int(self.model.num_timesteps), "episodes": cfg.eval_episodes,
               **summarize(rows), "wall_s": round(time.perf_counter() - t0, 1)}
        self.rows.append({k: str(v) for k, v in row.items()})
        _write_csv(self.path, self.rows)
        return row

    def close(self) -> None:
        if self.env is not None:
            self.env.close()


def _read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def _write_csv(path: Path, rows: list[dict]) -> None:
    keys = list(dict.fromkeys(k for r in rows for k in r))
    tmp = path.with_suffix(".tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, keys)
        w.writeheader()
        w.writerows(rows)
    os.replace(tmp, path)


def read_evaluations(out: str | os.PathLike) -> dict[str, np.ndarray]:
    """evaluations.csv's columns as arrays (empty cells as NaN); empty without the file."""
    path = Path(out) / EVAL_FILE
    return _columns(_read_csv(path) if path.exists() else [])


def _columns(rows: list[dict]) -> dict[str, np.ndarray]:
    """CSV rows as float columns, empty or missing cells as NaN."""
    keys = list(dict.fromkeys(k for r in rows for k in r))
    return {k: np.array([float(r[k]) if r.get(k) not in ("", None) else math.nan
                         for r in rows]) for k in keys}


def _metadata(cfg, hp, policy_kwargs, steps, norm, wall_s, venv) -> dict:
    from ..env import CONTROL_DT

    return {"task": cfg.task, "algo": cfg.algo, "action_level": cfg.action_level,
            "action_scale": cfg.action_scale, "seed": cfg.seed, "envs": cfg.envs,
            "backend": cfg.backend, "device": cfg.device,
            "n_segments": cfg.n_segments, "env_kwargs": dict(hp.get("env", {})),
            "eval_steps": cfg.eval_steps, "eval_episodes": cfg.eval_episodes,
            "steps": int(steps), "policy_kwargs": policy_kwargs,
            "hyperparameters": hp, "obs_size": int(venv.observation_space.shape[0]),
            "action_size": int(venv.action_space.shape[0]), "control_dt_s": CONTROL_DT,
            "obs_norm": norm is not None and bool(norm.norm_obs),
            "clip_obs": float(norm.clip_obs) if norm is not None else None,
            "wall_s_this_session": round(wall_s, 1)}


def _save_norm(norm, path: Path) -> None:
    rms = norm.obs_rms
    np.savez(path, mean=rms.mean, var=rms.var, count=np.array(rms.count),
             ret_var=norm.ret_rms.var, ret_count=np.array(norm.ret_rms.count))


def _load_norm(norm, path: Path) -> None:
    with np.load(path) as z:
        norm.obs_rms.mean, norm.obs_rms.var = z["mean"].copy(), z["var"].copy()
        norm.obs_rms.count = float(z["count"])
        norm.ret_rms.var, norm.ret_rms.count = z["ret_var"].copy(), float(z["ret_count"])


def read_progress(out: str | os.PathLike) -> dict[str, np.ndarray]:
    """progress.csv's columns as arrays (empty cells as NaN), the sessions before a resume
    (progress.1.csv, ...) first."""
    out = Path(out)
    parts = sorted(out.glob("progress.*.csv"), key=lambda p: int(p.suffixes[0][1:]))
    rows = []
    for path in parts + [out / "progress.csv"]:
        if path.exists():
            rows += _read_csv(path)
    return _columns(rows)


def plot_learning_curve(out: str | os.PathLike) -> Path | None:
    """learning_curve.png: the mean episode return against environment steps and, where
    the run evaluated itself (evaluations.csv), the held-out success and the task's
    measure below it."""
    p = read_progress(out)
    steps, ret = p.get("time/total_timesteps"), p.get("rollout/ep_rew_mean")
    if steps is None or ret is None or not np.isfinite(ret).any():
        return None
    from matplotlib.figure import Figure

    from ..plots import _save
    from .policy import MEASURES, median_key

    ev = read_evaluations(out)
    fig = Figure(figsize=(6, 6.5 if ev else 4))
    ax = fig.add_subplot(2, 1, 1) if ev else fig.add_subplot()
    ok = np.isfinite(ret)
    ax.plot(steps[ok], ret[ok], "-o" if ok.sum() < 50 else "-", ms=3, lw=1)
    if not ev:
        ax.set_xlabel("environment steps")
    ax.set_ylabel("mean episode return")
    meta = json.loads((Path(out) / META_FILE).read_text())
    ax.set_title(f"{meta['task']} ({meta['action_level']}), {meta['algo'].upper()}, "
                 f"seed {meta['seed']}")
    if ev:
        ax2 = fig.add_subplot(2, 1, 2, sharex=ax)
        n = int(ev["episodes"][-1])
        ax2.plot(ev["steps"], 100 * ev["success_rate"], "-o", ms=3, lw=1, color="C2")
        ax2.set_ylabel(f"held-out success, % of {n}", color="C2")
        ax2.set_ylim(-3, 103)
        ax2.set_xlabel("environment steps")
        measure = median_key(ev)
        if measure is not None:
            ax3 = ax2.twinx()
            ax3.plot(ev["steps"], ev[measure], "-s", ms=3, lw=1, color="C3")
            ax3.set_ylabel(MEASURES.get(measure.removesuffix("_median"), measure),
                           color="C3")
    from matplotlib.ticker import EngFormatter

    ax.xaxis.set_major_formatter(EngFormatter())  # 100k, 1M: step counts stay legible
    fig.tight_layout()
    return _save(fig, Path(out) / "learning_curve.png")
