"""Trained policies replayed and evaluated: ``octomj run TASK --policy DIR``, ``octomj
evaluate TASK --policy DIR``; the tasks' scripted controllers evaluated the same way
(``octomj evaluate TASK --scripted``), the baseline beside a learned policy.

A policy is loaded from its folder without unpickling anything: the network is rebuilt
from ``policy.json`` (algorithm, network, spaces) and its weights are read from
``policy.zip`` by Stable-Baselines3's ``load_from_zip_file(load_data=False)``, which reads
tensors with ``torch.load(weights_only=True)``; the observation normalisation comes from
``obs_norm.npz`` (plain arrays). Stable-Baselines3's own ``PPO.load`` would unpickle the
file's data, which can carry code: octomj does not call it on a policy given to ``run`` or
``evaluate`` (training's ``--resume`` does, on the checkpoints it wrote itself).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np

from ..env.actions import arm_sucker_values
from ..errors import ConfigError
from ..io import write_json
from ..validation import check_number
from .train import META_FILE, NORM_FILE, POLICY_FILE, _need_sb3, checkpoint_norm, make_env

#: the held-out episodes of ``evaluate``: seeds from here on (training uses seed + world)
EVAL_SEED = 1_000_000
REACH_SUCCESS_M = 0.02   # the tip within 2 cm of the target at the episode's end
FETCH_SUCCESS_M = 0.03   # the object within 3 cm of the mouth at the episode's end


def from_symmetric(a: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
    """An action in [-1, 1] mapped onto the box [low, high] (Gymnasium's RescaleAction
    inverted)."""
    return low + 0.5 * (a + 1.0) * (high - low)


def checkpoint_files(folder: Path, steps: int, meta: dict) -> tuple[Path, Path]:
    """(weights, observation normalisation) of the checkpoint at ``steps`` in a run's
    folder; a ConfigError names a checkpoint that is not there (and those that are) or one
    saved without its normalisation."""
    steps = check_number("--checkpoint", steps, ge=0, integer=True, argument=True)
    ckpt = folder / "checkpoints"
    weights = ckpt / f"steps_{steps}.zip"
    if not weights.exists():
        have = sorted(int(p.stem.split("_")[1]) for p in ckpt.glob("steps_*.zip"))
        raise ConfigError("--checkpoint", steps, "expected the steps of one of the run's "
                          "checkpoints: " + (", ".join(map(str, have)) or "none"),
                          argument=True)
    norm = ckpt / checkpoint_norm(steps)
    if meta.get("obs_norm") and not norm.exists():
        raise ConfigError("--checkpoint", steps, f"its observation normalisation ({norm.name}) "
                          "is missing: checkpoints written before the runs kept it cannot "
                          "be replayed exactly", argument=True)
    return weights, norm


class Policy:
    """A trained policy: ``act(observation) -> action`` in the environment's own units."""

    def __init__(self, folder: str | os.PathLike, checkpoint: int | None = None):
        """``checkpoint``: the policy of the run's checkpoint at that many steps (its
        weights and that step's observation normalisation) instead of the latest."""
        _need_sb3()
        import gymnasium
        import torch
        from stable_baselines3.common.save_util import load_from_zip_file

        folder = Path(folder)
        meta_path = folder / META_FILE
        if not meta_path.exists() or not (folder / POLICY_FILE).exists():
            raise ConfigError("--policy", str(folder),
                              f"expected a folder with {POLICY_FILE} and {META_FILE} "
                              "(what octomj train writes)")
        self.meta = meta = json.loads(meta_path.read_text())
        weights, norm_file = folder / POLICY_FILE, folder / NORM_FILE
        if checkpoint is not None:
            weights, norm_file = checkpoint_files(folder, checkpoint, meta)
        obs_space = gymnasium.spaces.Box(-np.inf, np.inf, (meta["obs_size"],), np.float32)
        act_space = gymnasium.spaces.Box(-1.0, 1.0, (meta["action_size"],), np.float32)
        kwargs = dict(meta["policy_kwargs"])
        if meta["algo"] == "ppo":
            from stable_baselines3.common.policies import ActorCriticPolicy as cls
        else:
            from stable_baselines3.sac.policies import SACPolicy as cls
        self.net = cls(obs_space, act_space, lambda _: 0.0, **kwargs)
        _, params, _ = load_from_zip_file(weights, load_data=False, device="cpu")
        self.net.load_state_dict(params["policy"])
        self.net.set_training_mode(False)
        self._torch = torch
        self.mean = self.var = None
        if meta.get("obs_norm") and norm_file.exists():
            with np.load(norm_file) as z:
                self.mean, self.var = z["mean"].copy(), z["var"].copy()
        self.clip_obs = meta.get("clip_obs") or 10.0

    @property
    def task(self) -> str:
        return self.meta["task"]

    def normalize(self, obs: np.ndarray) -> np.ndarray:
        if self.mean is None:
            return obs
        return np.clip((obs - self.mean) / np.sqrt(self.var + 1e-8), -self.clip_obs,
                       self.clip_obs)

    def act(self, obs: np.ndarray, low: np.ndarray | None = None,
            high: np.ndarray | None = None) -> np.ndarray:
        """The deterministic action for a flat observation; with the environment's bounds
        (``low``, ``high``) mapped back from [-1, 1] when the policy was trained so, and
        clipped to them, as Stable-Baselines3's ``predict`` gives it."""
        x = self._torch.as_tensor(self.normalize(np.asarray(obs, np.float32))[None])
        with self._torch.no_grad():
            a = self.net._predict(x, deterministic=True).cpu().numpy()[0]
        # in [-1, 1]: a policy trained on the symmetric box, or SAC's squashed output (which
        # Stable-Baselines3 maps onto the box it trained on, [-1, 1] or the environment's);
        # PPO on the native box acts in the environment's units already
        if self.meta["action_scale"] == "symmetric" or self.meta["algo"] == "sac":
            a = np.clip(a, -1.0, 1.0)
            if low is not None:
                a = from_symmetric(a, low, high)
        elif low is not None:
            a = np.clip(a, low, high)
        return a.astype(np.float64)


#: tasks whose scenario controller drives the environment's muscle-level actions
SCRIPTED_TASKS = ("reach", "fetch", "swim", "crawl")


class Scripted:
    """A task's scripted controller (its scenario's ``[controller]`` table) as a policy: in
    each episode aimed at that episode's goal (reach: the target; swim and crawl: the
    commanded direction, the swim with the scenario's depth hold; fetch: the scenario's
    schedule as it is, open loop) and run at the environment's control period on
    the muscle-level actions. The environment takes one sucker value per arm (K_c / gain,
    below its threshold none), so an arm's suckers follow the largest K_c the controller
    gives any of them: the crawl's gait arms segments 17-19 alone and fades them out,
    the environment arms the whole arm and lets go at the threshold. ``scenario`` (a name
    or TOML path): whose ``[controller]`` table to run instead of the task's own scenario's
    (its ``[config]`` is not applied: the robot is the environment's); a controller of the
    task's own kind is aimed at each episode's goal, any other runs as written."""

    def __init__(self, task: str, scenario: str | os.PathLike | None = None):
        from ..scenarios import load_scenario
        from ..validation import check_choice

        check_choice("task", task, SCRIPTED_TASKS, argument=True)
        self.meta = {"task": task, "action_level": "muscle", "env_kwargs": {}}
        own = load_scenario(task)
        self.scenario = own if scenario is None else load_scenario(scenario)
        # a controller of the task's own kind takes each episode's goal
        self.aimed = self.scenario.controller.get("type") == own.controller.get("type")
        self.label = "scripted" if scenario is None else f"scripted: {scenario}"
        self.controller = self.observer = self.env = None

    @property
    def task(self) -> str:
        return self.meta["task"]

    def begin(self, env, seed: int) -> None:
        """The controller of the episode ``env`` has just been reset to."""
        from ..scenarios import make_controller
        from ..sim.observation import Observer

        scenario = self.scenario
        physics = env.physics
        objective = env.dm_env.task.objective
        spec = dict(scenario.controller)
        if not self.aimed:
            pass  # another kind of controller (a schedule, say): it runs as written
        elif self.task == "reach":
            spec["target_m"] = [float(x) for x in objective.target]
        elif self.task in ("swim", "crawl"):
            d = objective.direction
            spec["direction_deg"] = float(np.degrees(np.arctan2(d[1], d[0])))
        model = physics.model.ptr
        self.controller = make_controller(spec, model, physics.cfg)
        self.controller.reset(model, np.random.default_rng(seed))
        self.observer = Observer(model)
        self.env = env
        mapping = env.dm_env.task.actions
        self.n_suckers = mapping.n_arms if mapping.suckers else 0
        self.full_gain = physics.suckers.cfg.gain
        self.arm_gain = np.zeros(self.n_suckers)  # K_c the controller last gave each arm

    def act(self, obs, low: np.ndarray | None = None, high: np.ndarray | None = None):
        physics = self.env.physics
        data = physics.data.ptr
        action = self.controller(float(data.time), self.observer(data, physics.suckers))
        out = np.asarray(action.ctrl, dtype=np.float64)
        if self.n_suckers:
            if action.sucker_gains is not None:
                self.arm_gain = np.asarray(action.sucker_gains, dtype=float).max(axis=-1)
            for c in action.suckers:
                self.arm_gain[c.arm - 1] = c.gain
            out = np.concatenate([out, arm_sucker_values(self.arm_gain, self.full_gain)])
        return out if low is None else np.clip(out, low, high)


def episode_result(env) -> dict:
    """The task's measure of an episode that has ended (``env``: the OctoGymEnv)."""
    dm = env.dm_env
    obs = dm.task.get_observation(dm.physics)
    task = env.task_name
    out = {"time_s": float(dm.physics.data.time), "diverged": bool(dm.diverged)}
    if task == "reach":
        d = float(np.linalg.norm(obs["tip_to_target"]))
        out.update(tip_target_distance_m=d, success=d < REACH_SUCCESS_M)
    elif task == "fetch":
        d = float(np.linalg.norm(obs["object_to_mouth"]))
        out.update(object_mouth_distance_m=d, success=d < FETCH_SUCCESS_M)
    return out


def policy_env(policy: Policy, seed: int = EVAL_SEED):
    """The policy's task environment (its action level and arm) in the environment's own
    action units; one serves every episode (``run_episode`` reseeds it)."""
    meta = policy.meta
    kwargs = dict(meta.get("env_kwargs", {}))
    if meta.get("n_segments") is not None:
        kwargs["n_segments"] = meta["n_segments"]
    return make_env(meta["task"], meta["action_level"], seed, "native", **kwargs)


def run_episode(policy: Policy, env, seed: int, record: bool = False):
    """One episode of the policy in ``env`` (:func:`policy_env`) from ``seed``: the task's
    measure of it with its return, and (``record``) the states of every control step."""
    low, high = env.action_space.low.astype(np.float64), env.action_space.high.astype(np.float64)
    obs, _ = env.reset(seed=seed)
    if hasattr(policy, "begin"):  # a scripted controller aims at the episode's goal
        policy.begin(env, seed)
    physics = env.physics
    locomotion = policy.task in ("swim", "crawl")
    start = physics.body_position().copy() if locomotion else None
    total, rec = 0.0, {"time": [], "qpos": [], "sucker_body": [], "reward": []}
    done = False
    while not done:
        if record:
            rec["time"].append(float(physics.data.time))
            rec["qpos"].append(physics.data.qpos.copy())
            rec["sucker_body"].append(physics.suckers.attached_to.ravel().copy())
        obs, reward, terminated, truncated, _ = env.step(policy.act(obs, low, high))
        total += reward
        if record:
            rec["reward"].append(reward)
        done = terminated or truncated
    result = episode_result(env)
    if locomotion:
        direction = env.dm_env.task.objective.direction
        moved = physics.body_position()[:2] - start[:2]
        speed = float(moved @ direction) / max(result["time_s"], 1e-9)
        result.update(speed_along_m_s=speed, success=speed > 0.0)
    result["return"] = total
    return result, {k: np.asarray(v) for k, v in rec.items()}


def evaluate(policy_dir: str | os.PathLike, episodes: int = 100, seed: int = EVAL_SEED,
             progress=None, scripted: str | None = None,
             scenario: str | os.PathLike | None = None,
             checkpoint: int | None = None) -> dict:
    """The policy over ``episodes`` held-out episodes (seeds ``seed`` on): success rate,
    return (mean, sd), the task's measure, divergences. Written to evaluation.json in
    ``policy_dir`` (``evaluation_STEPS.json`` for the ``checkpoint`` at STEPS steps).
    ``scripted`` a task name: its scripted controller (:class:`Scripted`, from ``scenario``
    if given) instead of a trained policy, the results written to ``policy_dir``."""
    if scripted is not None:
        policy = Scripted(scripted, scenario)
        Path(policy_dir).mkdir(parents=True, exist_ok=True)
    else:
        policy = Policy(policy_dir, checkpoint)
    env = policy_env(policy, seed)
    rows = []
    t0 = time.perf_counter()
    for i in range(episodes):
        result, _ = run_episode(policy, env, seed + i)
        rows.append(result)
        if progress:
            progress(i + 1, result)
    env.close()
    summary = {"task": policy.task,
               "policy": policy.label if scripted is not None else str(policy_dir),
               "episodes": episodes, "seeds": [seed, seed + episodes - 1],
               **summarize(rows), "wall_s": round(time.perf_counter() - t0, 1),
               "episodes_detail": rows}
    if checkpoint is not None:
        summary["checkpoint_steps"] = int(checkpoint)
    write_json(Path(policy_dir) / evaluation_file(checkpoint), summary)
    return summary


def evaluation_file(checkpoint: int | None = None) -> str:
    """Where ``evaluate`` writes in the policy's folder."""
    return "evaluation.json" if checkpoint is None else f"evaluation_{int(checkpoint)}.json"


#: the task's measure of an episode (:func:`episode_result`, :func:`run_episode`) and how
#: a plot labels its median over held-out episodes
MEASURES = {"tip_target_distance_m": "median final miss, m",
            "object_mouth_distance_m": "median object-mouth distance, m",
            "speed_along_m_s": "median speed along the direction, m/s"}


def median_key(summary) -> str | None:
    """The ``<measure>_median`` key that an evaluation's summary (:func:`summarize`) or its
    columns carry, None where they carry no measure."""
    return next((f"{m}_median" for m in MEASURES if f"{m}_median" in summary), None)


def summarize(rows: list[dict]) -> dict:
    """Episodes' results (:func:`run_episode`) summed up: success rate, return (mean, sd),
    divergences and the median of the task's measure (``<measure>_median``)."""
    returns = np.array([r["return"] for r in rows])
    out = {"success_rate": float(np.mean([bool(r.get("success")) for r in rows])),
           "return_mean": float(returns.mean()), "return_sd": float(returns.std()),
           "diverged": int(sum(r["diverged"] for r in rows))}
    for key in MEASURES:
        values = [r[key] for r in rows if key in r]
        if values:
            out[key + "_median"] = float(np.median(values))
    return out


class TrainingPolicy:
    """The policy a training run is learning, acting as its saved form would (:class:`Policy`:
    deterministic, on the run's current observation normalisation, in the environment's
    units), for the held-out evaluations during training. Acting changes nothing in the
    run: no random draw, no update of the normalisation."""

    def __init__(self, model, norm, task: str, action_scale: str):
        self.model, self.norm, self.task = model, norm, task
        self.symmetric = action_scale == "symmetric"

    def act(self, obs: np.ndarray, low: np.ndarray, high: np.ndarray) -> np.ndarray:
        x = np.asarray(obs, np.float32)[None]
        if self.norm is not None and self.norm.norm_obs:
            x = self.norm.normalize_obs(x)
        a = self.model.predict(x, deterministic=True)[0][0]  # in the training box
        if self.symmetric:
            a = from_symmetric(np.clip(a, -1.0, 1.0), low, high)
        return np.asarray(a, np.float64)


class PolicyStepper:
    """One held-out episode of a trained policy, a control step per :meth:`advance`: what
    ``octomj view TASK --policy DIR`` shows (:func:`octomj.viewer.view`)."""

    def __init__(self, policy_dir: str | os.PathLike, seed: int = EVAL_SEED):
        self.policy = Policy(policy_dir)
        self.env = policy_env(self.policy, seed)
        self.low = self.env.action_space.low.astype(np.float64)
        self.high = self.env.action_space.high.astype(np.float64)
        self.obs, _ = self.env.reset(seed=seed)
        physics = self.env.physics
        self.model, self.data = physics.model.ptr, physics.data.ptr
        self.done, self.divergence_message = False, ""

    @property
    def time(self) -> float:
        return float(self.data.time)

    def advance(self) -> None:
        self.obs, _, terminated, truncated, info = self.env.step(
            self.policy.act(self.obs, self.low, self.high))
        self.done = bool(terminated or truncated)
        self.divergence_message = info.get("divergence_message") or ""


class _Recording:
    """What the video renderer reads from a simulation: the model and its recorded states."""

    def __init__(self, model, records):
        self.model, self._rec = model, records

    def trajectory(self):
        return self._rec


def replay(policy_dir: str | os.PathLike, out: str | os.PathLike, seed: int = EVAL_SEED,
           video: bool = True) -> dict:
    """One episode of the policy into ``out``: metrics.json, trajectory.npz, reward.png and
    (``video``) video.mp4, as ``octomj run`` writes for a scenario."""
    from matplotlib.figure import Figure

    from ..errors import VideoUnavailable
    from ..plots import _save
    from ..render.video import render_trajectory_video

    policy = Policy(policy_dir)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    env = policy_env(policy, seed)
    t0 = time.perf_counter()
    result, rec = run_episode(policy, env, seed, record=True)
    wall = time.perf_counter() - t0
    metrics = {"task": policy.task, "policy": str(policy_dir), "seed": seed, **result,
               "wall_time_s": wall, "realtime_factor": result["time_s"] / max(wall, 1e-9)}
    np.savez(out / "trajectory.npz", **rec)
    fig = Figure(figsize=(6, 3.5))
    ax = fig.add_subplot()
    ax.plot(rec["time"], rec["reward"])
    ax.set_xlabel("time (s)")
    ax.set_ylabel("reward per control step")
    ax.set_title(f"{policy.task}: learned policy, return {result['return']:.1f}")
    fig.tight_layout()
    _save(fig, out / "reward.png")
    if video:
        objective = env.dm_env.task.objective
        target = getattr(objective, "target", None) if policy.task == "reach" else None
        mouth = env.physics.mouth_position() if policy.task == "fetch" else None
        model, data = env.physics.model.ptr, env.physics.data.ptr
        for b in range(model.nbody):  # the markers (mocap bodies) where the episode put them:
            if model.body_mocapid[b] >= 0:  # the video's states carry qpos only
                model.body_pos[b] = data.mocap_pos[model.body_mocapid[b]]
        try:
            render_trajectory_video(_Recording(model, rec), out / "video.mp4",
                                    label=f"{policy.task} (learned)", target=target,
                                    mouth=mouth)
        except VideoUnavailable as exc:
            print(f"octomj: warning: no video: {exc}")
    env.close()
    write_json(out / "metrics.json", metrics)
    return metrics
