"""octomj train / evaluate / run --policy: a short training run, its files, a weights-only
replay equal to Stable-Baselines3's own, evaluation, interrupt and resume."""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from octomj.cli import main  # noqa: E402
from octomj.learning.policy import Policy, evaluate, policy_env, run_episode  # noqa: E402
from octomj.learning.train import TrainConfig, read_progress, train  # noqa: E402

SMALL = '''[env]
precision_margin_m = 0.03

[ppo]
n_steps = 64
batch_size = 32
n_epochs = 2
learning_rate = 3e-4
gamma = 0.99
net_arch = [16, 16]
log_std_init = -1.0
normalize_observations = true
normalize_rewards = true

[sac]
learning_starts = 32
batch_size = 32
buffer_size = 1000
net_arch = [16, 16]
normalize_observations = true
'''


@pytest.fixture(scope="module")
def small(tmp_path_factory):
    path = tmp_path_factory.mktemp("hp") / "small.toml"
    path.write_text(SMALL)
    return path


@pytest.fixture(scope="module")
def trained(tmp_path_factory, small):
    out = tmp_path_factory.mktemp("train") / "reach"
    cfg = TrainConfig(task="reach", steps=320, envs=1, seed=3, checkpoint_steps=160,
                      hyperparams=str(small), n_segments=3)
    meta = train(cfg, out)
    return out, meta


def test_a_training_run_writes_its_folder(trained):
    out, meta = trained
    for name in ("policy.zip", "policy.json", "obs_norm.npz", "progress.csv",
                 "learning_curve.png"):
        assert (out / name).exists(), name
    assert meta["steps"] == 320 and meta["action_scale"] == "native"
    assert meta["env_kwargs"] == {"precision_margin_m": 0.03}  # the file's [env] table
    assert sorted(p.name for p in (out / "checkpoints").glob("*.zip")) == \
        ["steps_160.zip", "steps_320.zip"]
    assert list(out.glob("events.out.tfevents.*"))  # TensorBoard
    p = read_progress(out)
    assert p["time/total_timesteps"][-1] == 320  # an episode (250 steps) ended on the way


def test_weights_only_replay_acts_as_stable_baselines3_does(trained):
    """The policy rebuilt from policy.json and the zip's tensors (no unpickling) gives
    Stable-Baselines3's own deterministic action for the same normalised observation."""
    from stable_baselines3 import PPO

    out, meta = trained
    ours = Policy(out)
    assert meta["action_scale"] == "native"  # the default: the environment's own box
    theirs = PPO.load(out / "policy.zip", device="cpu")  # the test trusts its own file
    space = theirs.action_space
    rng = np.random.default_rng(0)
    for _ in range(5):
        obs = rng.normal(0, 1, meta["obs_size"]).astype(np.float32)
        want, _ = theirs.predict(ours.normalize(obs), deterministic=True)  # clipped to it
        got = ours.act(obs, space.low.astype(np.float64), space.high.astype(np.float64))
        np.testing.assert_allclose(got, want, rtol=0, atol=1e-6)


def test_evaluate_and_replay(trained, tmp_path, capsys):
    out, _ = trained
    s = evaluate(out, episodes=2)
    assert s["episodes"] == 2 and 0.0 <= s["success_rate"] <= 1.0
    assert "tip_target_distance_m_median" in s and s["diverged"] == 0
    assert json.loads((out / "evaluation.json").read_text())["episodes"] == 2
    # the same seed, the same episode
    policy = Policy(out)
    env = policy_env(policy)
    a, _ = run_episode(policy, env, 1_000_000)
    env.close()
    ra = a["return"]
    assert ra == s["episodes_detail"][0]["return"]
    run = tmp_path / "run"
    assert main(["run", "reach", "--policy", str(out), "--out", str(run), "--no-video"]) == 0
    m = json.loads((run / "metrics.json").read_text())
    assert m["return"] == pytest.approx(ra) and m["task"] == "reach"
    for name in ("trajectory.npz", "reward.png"):
        assert (run / name).exists()
    capsys.readouterr()
    assert main(["run", "swim", "--policy", str(out), "--out", str(run)]) == 2
    assert "trained on 'reach'" in capsys.readouterr().err
    assert main(["evaluate", "reach", "--policy", str(tmp_path)]) == 2
    assert "--policy" in capsys.readouterr().err


def test_bad_training_arguments_are_named(tmp_path, capsys):
    for args, words in ((["--algo", "dqn"], "--algo = 'dqn'"),
                        (["--action-level", "joint"], "--action-level = 'joint'"),
                        (["--steps", "0"], "--steps = 0"),
                        (["--action-scale", "wide"], "--action-scale = 'wide'"),
                        (["--eval-steps", "-5"], "--eval-steps = -5"),
                        (["--eval-episodes", "0"], "--eval-episodes = 0"),
                        (["--action-level", "gait"], "--action-level = 'gait'")):
        assert main(["train", "reach", "--out", str(tmp_path / "t"), *args]) == 2
        assert words in capsys.readouterr().err
    assert main(["train", "walk", "--out", str(tmp_path / "t")]) == 2
    assert "task = 'walk'" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"  # an environment argument that two worker processes get
    bad.write_text("[env]\nobservation_keys = [\"tip\"]\n[ppo]\nn_steps = 8\n")
    assert main(["train", "swim", "--envs", "2", "--segments", "3", "--hyperparams",
                 str(bad), "--out", str(tmp_path / "t")]) == 2
    err = capsys.readouterr().err
    assert "observation_keys = 'tip'" in err and "Traceback" not in err


def test_a_signal_keeps_the_latest_state_and_resume_goes_on(tmp_path, small):
    out = tmp_path / "run"
    cmd = [sys.executable, "-m", "octomj.cli", "train", "reach", "--segments", "3",
           "--envs", "1", "--hyperparams", str(small), "--checkpoint-steps", "64",
           "--out", str(out)]
    proc = subprocess.Popen(cmd + ["--steps", "100000"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True,
                            env=dict(os.environ, PYTHONUNBUFFERED="1"))
    t0 = time.perf_counter()
    while not list((out / "checkpoints").glob("steps_*.zip")):  # training is under way
        assert proc.poll() is None, proc.communicate()
        assert time.perf_counter() - t0 < 180
        time.sleep(0.1)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    assert "interrupted by SIGINT" in err and "Traceback" not in err
    steps = json.loads((out / "policy.json").read_text())["steps"]
    assert 64 <= steps < 100000
    done = subprocess.run(cmd + ["--steps", str(steps + 128), "--resume"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    meta = json.loads((out / "policy.json").read_text())
    assert meta["steps"] >= steps + 128
    # the first session's rows moved aside (progress.1.csv), read back before the second's
    assert (out / "progress.1.csv").exists()
    assert read_progress(out)["time/total_timesteps"][-1] >= steps + 128
    # a second fresh run into the folder is refused; resuming with other settings too
    again = subprocess.run(cmd + ["--steps", "10"], capture_output=True, text=True,
                           timeout=120)
    assert again.returncode == 2 and "--resume" in again.stderr
    other = subprocess.run(cmd + ["--steps", "10", "--resume", "--seed", "9"],
                           capture_output=True, text=True, timeout=120)
    assert other.returncode == 2 and "--seed" in other.stderr


def test_a_symmetric_policy_acts_in_the_environments_units(tmp_path, small):
    """--action-scale symmetric: Stable-Baselines3 acts on [-1, 1], which the trainer's
    wrapper mapped onto the environment's box; the rebuilt policy maps its action the same
    way."""
    from stable_baselines3 import PPO

    out = tmp_path / "sym"
    meta = train(TrainConfig(task="reach", steps=128, envs=1, seed=2, checkpoint_steps=128,
                             action_scale="symmetric", hyperparams=str(small), n_segments=3),
                 out)
    assert meta["action_scale"] == "symmetric"
    ours, theirs = Policy(out), PPO.load(out / "policy.zip", device="cpu")
    env = policy_env(ours)
    low, high = (x.astype(np.float64) for x in (env.action_space.low, env.action_space.high))
    obs = np.random.default_rng(2).normal(0, 1, meta["obs_size"]).astype(np.float32)
    want, _ = theirs.predict(ours.normalize(obs), deterministic=True)  # on [-1, 1]
    np.testing.assert_allclose(ours.act(obs, low, high),
                               low + 0.5 * (np.clip(want, -1, 1) + 1.0) * (high - low),
                               rtol=0, atol=1e-6)
    env.close()
    # --resume keeps the run's own scale when none is given; another one is refused
    cmd = ["train", "reach", "--segments", "3", "--envs", "1", "--seed", "2",
           "--hyperparams", str(small), "--checkpoint-steps", "128", "--out", str(out)]
    assert main(cmd + ["--steps", "256", "--resume"]) == 0
    resumed = json.loads((out / "policy.json").read_text())
    assert resumed["action_scale"] == "symmetric" and resumed["steps"] >= 256
    # a resume with no steps left to take is refused by name, its progress left as it was
    parts = sorted(p.name for p in out.glob("progress*.csv"))
    assert main(cmd + ["--steps", str(resumed["steps"]), "--resume"]) == 2
    assert sorted(p.name for p in out.glob("progress*.csv")) == parts
    assert main(cmd + ["--steps", "384", "--resume", "--action-scale", "native"]) == 2


def test_sac_trains_and_replays_as_stable_baselines3_does(tmp_path, small):
    from stable_baselines3 import SAC

    out = tmp_path / "sac"
    train(TrainConfig(task="reach", algo="sac", steps=64, envs=1, seed=1, checkpoint_steps=64,
                      hyperparams=str(small), n_segments=3), out)
    ours, theirs = Policy(out), SAC.load(out / "policy.zip", device="cpu")
    obs = np.random.default_rng(1).normal(0, 1, ours.meta["obs_size"]).astype(np.float32)
    want, _ = theirs.predict(ours.normalize(obs), deterministic=True)  # in its box
    low, high = (x.astype(np.float64) for x in (theirs.action_space.low,
                                                theirs.action_space.high))
    np.testing.assert_allclose(ours.act(obs, low, high), want, rtol=0, atol=1e-6)


def test_without_the_rl_extra_the_commands_say_what_to_install(monkeypatch, tmp_path, capsys):
    monkeypatch.setitem(sys.modules, "stable_baselines3", None)  # import fails as if absent
    assert main(["train", "reach", "--out", str(tmp_path / "t")]) == 2
    assert main(["run", "reach", "--policy", str(tmp_path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 2 and all("pip install 'octomj[rl]'" in line for line in err)
    assert "invalid configuration" not in err[0]


def test_without_gymnasium_a_scripted_evaluation_says_what_to_install(monkeypatch, tmp_path,
                                                                      capsys):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import fails as if absent
    assert main(["evaluate", "reach", "--scripted", "--episodes", "1",
                 "--out", str(tmp_path / "s")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "pip install 'octomj[gym]'" in err[0]


def test_view_policy_steps_the_policys_episode_as_run_episode_does(trained):
    """``octomj view TASK --policy DIR`` steps the same held-out episode that evaluation
    runs: one frame per control step, to the episode's end, the same final state."""
    from octomj.learning.policy import PolicyStepper
    from octomj.viewer import view

    out, _ = trained
    frames = []

    class Viewer:
        def __init__(self):
            self.open = True

        def is_running(self):
            return self.open

        def lock(self):
            import contextlib
            return contextlib.nullcontext()

        def sync(self):
            frames.append(1)

        def close(self):
            self.open = False

    stepper = PolicyStepper(out, seed=7)
    result = view(None, speed=1e6, stepper=stepper, launch=lambda m, d, key_callback: Viewer())
    policy = Policy(out)
    env = policy_env(policy, 7)
    ref, _ = run_episode(policy, env, 7)
    assert result["sim_time_s"] == pytest.approx(ref["time_s"]) and not result["diverged"]
    assert len(frames) == round(ref["time_s"] / 0.02)
    np.testing.assert_array_equal(stepper.data.qpos, env.physics.data.qpos)


def test_a_resumed_sac_keeps_its_replay_buffer(tmp_path, small):
    """SAC's transitions survive a resume: the buffer saved with the latest checkpoint is
    the one the resumed run starts from (it holds the first run's steps)."""
    from stable_baselines3 import SAC
    out = tmp_path / "sac"
    cfg = TrainConfig(task="reach", algo="sac", steps=96, envs=1, seed=5, checkpoint_steps=48,
                      hyperparams=str(small), n_segments=3)
    train(cfg, out)
    assert (out / "replay_buffer.pkl").exists()
    model = SAC.load(out / "checkpoints" / "steps_96.zip", device="cpu")
    model.load_replay_buffer(out / "replay_buffer.pkl")
    assert model.replay_buffer.size() == 96
    train(dataclasses.replace(cfg, steps=144), out, resume=True)
    model = SAC.load(out / "checkpoints" / "steps_144.zip", device="cpu")
    model.load_replay_buffer(out / "replay_buffer.pkl")
    assert model.replay_buffer.size() == 144  # 96 kept + 48 new, not 48


def test_an_action_levels_table_replaces_values_last(tmp_path):
    """[sac.gait] replaces [sac]'s values at the gait level only, and its env table the
    environment's arguments after [env] and [sac.env]; the swim's file has one."""
    from octomj.learning.train import hyperparameters
    from octomj.errors import ConfigError

    f = tmp_path / "hp.toml"
    f.write_text("[env]\na = 1\n[sac]\nbatch_size = 8\ntau = 0.1\n[sac.env]\nb = 2\n"
                 "[sac.gait]\nbatch_size = 16\n[sac.gait.env]\nb = 3\nc = 4\n")
    gait = hyperparameters("swim", "sac", f, action_level="gait")
    assert gait["batch_size"] == 16 and gait["tau"] == 0.1
    assert gait["env"] == {"a": 1, "b": 3, "c": 4}
    cns = hyperparameters("swim", "sac", f)
    assert cns["batch_size"] == 8 and cns["env"] == {"a": 1, "b": 2} and "gait" not in cns
    swim = hyperparameters("swim", "sac", action_level="gait")
    assert swim["env"]["clock_period_s"] == "gait" and "observation_keys" in swim["env"]
    assert "observation_keys" not in hyperparameters("swim", "sac")["env"]
    f.write_text("[sac]\ngait = 3\n")
    with pytest.raises(ConfigError, match="sac.gait = 3"):
        hyperparameters("swim", "sac", f, action_level="gait")


def test_a_levels_own_env_table_reaches_every_algorithm(tmp_path):
    """[gait.env] (what the level's policies observe) comes after [env] and [algo.env],
    before [algo.gait.env], for PPO and SAC alike, at the gait level only; the swim's and
    the crawl's files give both algorithms their clock; hyperparameters under [gait] are
    refused by name."""
    from octomj.learning.train import hyperparameters
    from octomj.errors import ConfigError

    f = tmp_path / "hp.toml"
    f.write_text("[env]\na = 1\n[gait.env]\na = 2\nb = 2\nc = 2\n[sac]\ntau = 0.1\n"
                 "[sac.env]\nb = 1\n[sac.gait.env]\nc = 3\n[ppo]\nn_steps = 8\n")
    assert hyperparameters("swim", "sac", f, action_level="gait")["env"] == {
        "a": 2, "b": 2, "c": 3}
    assert hyperparameters("swim", "ppo", f, action_level="gait")["env"] == {
        "a": 2, "b": 2, "c": 2}
    assert hyperparameters("swim", "ppo", f)["env"] == {"a": 1}
    for task in ("swim", "crawl"):
        for algo in ("ppo", "sac"):
            env = hyperparameters(task, algo, action_level="gait")["env"]
            assert env["clock_period_s"] == "gait" and "clock" in env["observation_keys"]
            assert "clock_period_s" not in hyperparameters(task, algo)["env"]
    f.write_text("[gait]\nbatch_size = 16\n[sac]\ntau = 0.1\n")
    with pytest.raises(ConfigError, match=r"gait = .*batch_size.*\[sac\.gait\]"):
        hyperparameters("swim", "sac", f, action_level="gait")


def test_an_algorithms_env_table_joins_the_files(tmp_path):
    """[env] reaches every algorithm, [algo.env] that one (and wins); reach's SAC trains
    with the precision term, its PPO without; a non-table is refused by name."""
    from octomj.learning.train import hyperparameters
    from octomj.errors import ConfigError

    assert hyperparameters("reach", "sac")["env"] == {"precision_margin_m": 0.04}
    assert hyperparameters("reach", "ppo")["env"] == {}
    f = tmp_path / "hp.toml"
    f.write_text("[env]\na = 1\nb = 2\n[sac]\nlearning_rate = 1e-3\n[sac.env]\nb = 3\n"
                 "[ppo]\nn_steps = 8\n")
    sac = hyperparameters("reach", "sac", f)
    assert sac["env"] == {"a": 1, "b": 3} and sac["learning_rate"] == 1e-3
    assert hyperparameters("reach", "ppo", f)["env"] == {"a": 1, "b": 2}
    f.write_text("[sac]\nenv = 3\n")
    with pytest.raises(ConfigError, match="sac.env"):
        hyperparameters("reach", "sac", f)


def test_held_out_evaluations_leave_the_training_as_it_was(tmp_path, small):
    """Evaluating along the way steps a world of its own: the weights trained are the same
    bytes with and without it, and a row is written at every multiple of --eval-steps."""
    import zipfile
    from octomj.learning.train import read_evaluations

    cfg = TrainConfig(task="reach", algo="sac", steps=500, envs=1, seed=3,
                      checkpoint_steps=250, hyperparams=str(small), n_segments=3,
                      eval_steps=0)
    train(cfg, tmp_path / "plain")
    train(dataclasses.replace(cfg, eval_steps=250, eval_episodes=2), tmp_path / "eval")
    weights = [zipfile.ZipFile(tmp_path / d / "policy.zip").read("policy.pth")
               for d in ("plain", "eval")]
    assert weights[0] == weights[1]
    ev = read_evaluations(tmp_path / "eval")
    assert ev["steps"].tolist() == [250, 500] and ev["episodes"].tolist() == [2, 2]
    assert np.all(ev["tip_target_distance_m_median"] > 0) and np.all(ev["diverged"] == 0)
    assert not (tmp_path / "plain" / "evaluations.csv").exists()


def test_a_held_out_evaluation_is_what_evaluate_gives(tmp_path, small):
    """The row written during training equals `evaluate` on the policy saved at that step
    (no gradient step in between: learning starts after the run; the observation
    normalisation has moved with every step)."""
    from octomj.learning.train import read_evaluations

    hp = tmp_path / "late.toml"
    hp.write_text(small.read_text().replace("learning_starts = 32", "learning_starts = 10000"))
    out = tmp_path / "run"
    train(TrainConfig(task="reach", algo="sac", steps=250, envs=1, seed=4,
                      checkpoint_steps=250, hyperparams=str(hp), n_segments=3,
                      eval_steps=250, eval_episodes=2), out)
    row = {k: v[0] for k, v in read_evaluations(out).items()}
    s = evaluate(out, episodes=2)
    for key in ("success_rate", "return_mean", "return_sd", "tip_target_distance_m_median"):
        assert row[key] == pytest.approx(s[key], rel=1e-9, abs=1e-12), key


def test_a_resumed_run_drops_the_evaluations_past_its_checkpoint(tmp_path):
    """Rows written after the checkpoint a resume starts from are done again, not kept
    twice."""
    from octomj.learning.train import EVAL_FILE, HeldOutEvaluation, read_evaluations

    (tmp_path / EVAL_FILE).write_text("steps,success_rate\n250,0.1\n500,0.2\n750,0.3\n")
    ev = HeldOutEvaluation(tmp_path, None, None, None, {}, start=600)
    assert read_evaluations(tmp_path)["steps"].tolist() == [250, 500]
    assert ev.last_steps == 500  # the next evaluation: the first multiple past it


def test_a_signal_during_an_evaluation_stops_it_between_episodes(tmp_path, small):
    """Ctrl-C while the policy is being evaluated: the evaluation stops before its next
    episode and writes no row (the run then saves and exits); asked again it runs them all."""
    from octomj.learning.train import HeldOutEvaluation, read_evaluations

    cfg = TrainConfig(task="reach", algo="sac", steps=250, envs=1, seed=3, hyperparams=str(small),
                      n_segments=3, eval_steps=250, eval_episodes=3)
    calls = []

    def stop():
        calls.append(1)
        return len(calls) > 2  # true before the third episode

    class Model:
        num_timesteps = 250

        def predict(self, x, deterministic):
            return np.full((1, 6), 0.5), None

    ev = HeldOutEvaluation(tmp_path, Model(), None, cfg, {"n_segments": 3}, start=0)
    assert ev(stop) is None and not read_evaluations(tmp_path)
    row = ev()
    assert row["episodes"] == 3 and read_evaluations(tmp_path)["steps"].tolist() == [250]
    ev.close()


def test_the_gait_level_trains_and_evaluates(tmp_path):
    """SAC on the swim's gait level: a policy of 8 stroke corrections that evaluates on the
    environment it was trained on (the clock of its [env] table kept for the replay)."""
    hp = tmp_path / "swim.toml"
    hp.write_text(SMALL.split("[ppo]")[0].replace("precision_margin_m = 0.03",
                                                  "clock_period_s = 1.0")
                  + SMALL[SMALL.index("[sac]"):])
    out = tmp_path / "swim_gait"
    train(TrainConfig(task="swim", algo="sac", action_level="gait", steps=48, envs=1, seed=2,
                      checkpoint_steps=48, eval_steps=0, hyperparams=str(hp), n_segments=3),
          out)
    policy = Policy(out)
    assert policy.meta["action_level"] == "gait"
    assert policy.meta["env_kwargs"] == {"clock_period_s": 1.0}
    env = policy_env(policy)
    assert env.action_space.shape == (8,) and "clock" in env.obs_keys
    result, _ = run_episode(policy, env, seed=5)
    assert not result["diverged"] and np.isfinite(result["speed_along_m_s"])


def test_the_gait_level_learns_over_another_scenarios_gait(tmp_path):
    """--gait FILE: the policy corrects that file's gait, keeps its table (a replay needs no
    file) and a clock at its period; a resumed run keeps the gait, another one is refused."""
    from octomj.errors import ConfigError

    hp = tmp_path / "swim.toml"
    hp.write_text('[gait.env]\nclock_period_s = "gait"\n' + SMALL[SMALL.index("[sac]"):])
    fast = tmp_path / "fast.toml"
    fast.write_text('name = "fast"\nduration_s = 1.0\n[controller]\ntype = "swim"\n'
                    'direction_deg = 10.0\nperiod_s = 0.55\npower_fraction = 0.2\n')
    out = tmp_path / "swim_fast"
    cfg = TrainConfig(task="swim", algo="sac", action_level="gait", steps=48, envs=1, seed=2,
                      checkpoint_steps=48, eval_steps=0, hyperparams=str(hp), n_segments=3,
                      gait=str(fast))
    train(cfg, out)
    fast.unlink()  # the policy carries the table
    policy = Policy(out)
    table = {"type": "swim", "period_s": 0.55, "power_fraction": 0.2}
    assert policy.meta["env_kwargs"] == {"clock_period_s": "gait", "gait": table}
    env = policy_env(policy)
    assert env.dm_env.task.objective.clock_period_s == 0.55
    assert env.dm_env.task.actions.gait.gait.period_s == 0.55
    env.close()
    train(dataclasses.replace(cfg, steps=96, gait=None), out, resume=True)
    assert Policy(out).meta["env_kwargs"]["gait"] == table and Policy(out).meta["steps"] == 96
    with pytest.raises(ConfigError, match="--gait = 'swim'.*the table"):
        train(dataclasses.replace(cfg, steps=144, gait="swim"), out, resume=True)
    with pytest.raises(ConfigError, match="--gait.*--action-level gait"):
        TrainConfig(task="swim", action_level="cns", gait="swim").check()


def test_a_checkpoint_replays_with_its_own_normalisation(trained, capsys):
    """Each checkpoint keeps that step's observation normalisation: the policy of an
    earlier checkpoint acts as Stable-Baselines3's load of it does on observations scaled
    by the statistics of its step (not the latest), and evaluates into its own file."""
    from stable_baselines3 import PPO

    out, _ = trained
    ckpt = sorted(int(p.stem.split("_")[1]) for p in (out / "checkpoints").glob("steps_*.zip"))
    first = ckpt[0]
    assert first < ckpt[-1] and (out / "checkpoints" / f"obs_norm_{first}.npz").exists()
    early, latest = Policy(out, checkpoint=first), Policy(out)
    assert not np.array_equal(early.mean, latest.mean)
    with np.load(out / "checkpoints" / f"obs_norm_{first}.npz") as z:
        np.testing.assert_array_equal(early.mean, z["mean"])
    theirs = PPO.load(out / "checkpoints" / f"steps_{first}.zip", device="cpu")
    obs = np.random.default_rng(2).normal(0, 1, early.meta["obs_size"]).astype(np.float32)
    want, _ = theirs.predict(early.normalize(obs), deterministic=True)  # in its box
    low, high = (x.astype(np.float64) for x in (theirs.action_space.low,
                                                theirs.action_space.high))
    np.testing.assert_allclose(early.act(obs, low, high), want, rtol=0, atol=1e-6)
    assert main(["evaluate", "reach", "--policy", str(out), "--episodes", "1",
                 "--checkpoint", str(first)]) == 0
    assert json.loads((out / f"evaluation_{first}.json").read_text())["checkpoint_steps"] == first
    assert main(["evaluate", "reach", "--policy", str(out), "--checkpoint", "7"]) == 2
    err = capsys.readouterr().err
    assert "--checkpoint = 7" in err and str(first) in err


def test_a_resumed_run_keeps_its_own_environment(tmp_path, capsys):
    """The hyperparameter file's [gait.env] changed after a run began (a correction bound
    added): the resumed run keeps the environment it learned on, its box and clock, and
    says so."""
    hp = tmp_path / "swim.toml"
    hp.write_text('[gait.env]\nclock_period_s = 1.0\n' + SMALL[SMALL.index("[sac]"):])
    out = tmp_path / "swim_gait"
    cfg = TrainConfig(task="swim", algo="sac", action_level="gait", steps=48, envs=1, seed=2,
                      checkpoint_steps=48, eval_steps=0, hyperparams=str(hp), n_segments=3)
    train(cfg, out)
    hp.write_text('[gait.env]\nclock_period_s = 2.0\ncorrection_bound = 0.5\n'
                  + SMALL[SMALL.index("[sac]"):])
    capsys.readouterr()
    train(dataclasses.replace(cfg, steps=96), out, resume=True)
    assert "the run's own environment settings kept" in capsys.readouterr().err
    policy = Policy(out)
    assert policy.meta["steps"] == 96
    assert policy.meta["env_kwargs"] == {"clock_period_s": 1.0}
    env = policy_env(policy)
    np.testing.assert_array_equal(env.action_space.high, 1.0)
    env.close()
