"""octomj train on the MuJoCo Warp batch (Warp's CPU device here): Stable-Baselines3's view
of the batch steps the worlds MuJoCo C's DummyVecEnv steps, episode ends and resets
included, and a short training run on it writes a policy that evaluate replays."""

import json

import numpy as np
import pytest

pytest.importorskip("stable_baselines3")

from octomj.cli import main  # noqa: E402
from octomj.learning.train import vector_env  # noqa: E402

KW = dict(n_segments=3, time_limit=0.06)  # 3 control steps an episode


@pytest.mark.parametrize("scale", ["native", "symmetric"])
def test_the_batch_steps_as_dummy_vec_env_does(scale):
    """Same seeds, same actions: observations and rewards to float32 rounding (5e-6), the
    same dones and time-limit flags, the same terminal observations, and the episodes that
    follow the resets drawing the same targets (the observations after them agree)."""
    warp = vector_env("reach", 2, "cns", 5, scale, backend="warp", device="cpu", **KW)
    ref = vector_env("reach", 2, "cns", 5, scale, processes=False, **KW)
    warp.seed(5)
    ref.seed(5)
    assert np.abs(warp.reset() - ref.reset()).max() < 5e-6
    rng = np.random.default_rng(0)
    low, high = warp.action_space.low, warp.action_space.high
    ends = 0
    for _ in range(8):
        a = rng.uniform(low, high, (2,) + low.shape)
        ow, rw, dw, iw = warp.step(a)
        oc, rc, dc, ic = ref.step(a)
        assert np.abs(ow - oc).max() < 5e-6
        np.testing.assert_allclose(rw, rc, rtol=0, atol=5e-6)
        assert dw.tolist() == dc.tolist()
        for x, y in zip(iw, ic):
            assert x["TimeLimit.truncated"] == y["TimeLimit.truncated"]
            assert ("terminal_observation" in x) == ("terminal_observation" in y)
            if "terminal_observation" in x:
                ends += 1
                assert np.abs(x["terminal_observation"] - y["terminal_observation"]).max() < 5e-6
    assert ends == 4  # two episodes ended in each world
    warp.close()
    ref.close()


def test_train_on_the_batch_and_evaluate(tmp_path, capsys):
    """PPO on 4 worlds of one batch: the run records its backend, its hyperparameters take
    the file's [ppo.warp] table, and its policy replays on MuJoCo C."""
    hp = tmp_path / "hp.toml"
    hp.write_text("[ppo]\nn_steps = 64\nbatch_size = 32\nn_epochs = 1\nnet_arch = [16, 16]\n"
                  "normalize_observations = true\n[ppo.warp]\nn_steps = 16\n")
    out = tmp_path / "run"
    assert main(["train", "reach", "--backend", "warp", "--device", "cpu", "--envs", "4",
                 "--steps", "128", "--segments", "3", "--hyperparams", str(hp),
                 "--eval-steps", "0", "--out", str(out)]) == 0
    meta = json.loads((out / "policy.json").read_text())
    assert meta["backend"] == "warp" and meta["envs"] == 4 and meta["steps"] == 128
    assert meta["hyperparameters"]["n_steps"] == 16  # [ppo.warp] over [ppo]
    capsys.readouterr()
    assert main(["evaluate", "reach", "--policy", str(out), "--episodes", "2"]) == 0
    assert "held-out episodes" in capsys.readouterr().out
    # a Warp device without the Warp backend is refused by name
    assert main(["train", "reach", "--device", "cpu", "--out", str(tmp_path / "x")]) == 2
    assert "--device = 'cpu'" in capsys.readouterr().err
