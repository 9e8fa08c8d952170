"""octomj evaluate TASK --scripted: the tasks' scenario controllers on the environments'
held-out episodes, aimed at each episode's goal (the baseline beside a learned policy)."""

import json
from pathlib import Path

import numpy as np
import pytest

from octomj.cli import main
from octomj.learning.policy import Scripted, policy_env, run_episode


FLOOR_FETCH = (Path(__file__).parents[2] / "docs" / "results" / "scripted_fetch_floor"
               / "best.toml")


def _episode(task: str, seed: int, scenario=None, **env_kwargs) -> dict:
    scripted = Scripted(task, scenario)
    scripted.meta["env_kwargs"] = env_kwargs
    env = policy_env(scripted, seed)
    result, _ = run_episode(scripted, env, seed)
    env.close()
    return result


def test_the_scripted_swim_moves_along_each_episodes_direction():
    """The swim gait aimed along the episode's random direction, with the scenario's depth
    hold on the environment's neutrally trimmed robot: 0.088-0.089 m/s over 10 s episodes
    (the scenario 0.105); here over 3 s, from rest, at least 0.02 m/s along it in each of
    two episodes with different directions."""
    directions = []
    for seed in (1_000_000, 1_000_001):
        r = _episode("swim", seed, time_limit=3.0)
        assert not r["diverged"]
        assert r["speed_along_m_s"] > 0.02, r
        directions.append(r)
    assert directions[0]["return"] > 0.0 and directions[1]["return"] > 0.0


def test_the_scripted_reach_closes_on_each_episodes_target():
    """ReachTo aimed at the episode's random target: the tip ends within 6 cm in each of
    three episodes (median 2.5 cm over five; the targets reach from 0.4 to 0.9 arm lengths
    off the base, where the tip starts 0.6-1 arm lengths from them)."""
    for seed in (1_000_000, 1_000_001, 1_000_002):
        r = _episode("reach", seed)
        assert not r["diverged"]
        assert r["tip_target_distance_m"] < 0.06, r


def test_the_scripted_crawl_moves_along_each_episodes_direction():
    """The crawl gait aimed along the episode's random direction through the environment's
    one sucker value per arm: over 3 s from rest (one and a half strokes) at least
    0.005 m/s along it in each of two episodes (0.014 and 0.027 measured; 0.031 over a
    10 s episode, the scenario's gait 0.039)."""
    for seed in (1_000_000, 1_000_001):
        r = _episode("crawl", seed, time_limit=3.0)
        assert not r["diverged"]
        assert r["speed_along_m_s"] > 0.005, r


def test_scripted_sucker_values_follow_each_arms_largest_gain():
    """The environment's sucker value of an arm is the largest K_c the gait gives any of its
    suckers over the full gain (none armed: 0), after the muscle activations."""
    scripted = Scripted("crawl")
    env = policy_env(scripted, 1_000_000)
    env.reset(seed=1_000_000)
    scripted.begin(env, 1_000_000)
    physics = env.physics
    data = physics.data.ptr
    saw_armed = False
    for _ in range(60):  # 1.2 s: the rear arms' first bend and push
        obs = None
        action = scripted.controller(float(data.time),
                                     scripted.observer(data, physics.suckers))
        values = scripted.act(obs)
        nu = len(action.ctrl)
        np.testing.assert_array_equal(values[:nu], action.ctrl)
        want = np.asarray(action.sucker_gains).max(axis=-1) / physics.suckers.cfg.gain
        np.testing.assert_allclose(values[nu:], np.minimum(want, 1.0))
        saw_armed |= bool(np.any(want > 0))
        env.step(values)
    assert saw_armed
    env.close()


def test_evaluate_scripted_writes_its_folder(tmp_path, capsys):
    out = tmp_path / "scripted"
    assert main(["evaluate", "reach", "--scripted", "--episodes", "2", "--out", str(out)]) == 0
    s = json.loads((out / "evaluation.json").read_text())
    assert s["policy"] == "scripted" and s["episodes"] == 2
    assert np.isfinite(s["tip_target_distance_m_median"])
    assert "reach: success" in capsys.readouterr().out


def test_a_scenario_file_gives_the_scripted_controller():
    """``--scenario``: the fetch schedule optimised for the environment's floor-resting object
    (docs/learning.md) brings the second held-out episode's object to 4.1 cm of the mouth,
    where the fetch scenario's own schedule, written for food hanging in the water, leaves it
    18.4 cm off (the bound: half the default's distance)."""
    seed = 1_000_001
    own = _episode("fetch", seed)["object_mouth_distance_m"]
    floor = _episode("fetch", seed, FLOOR_FETCH)["object_mouth_distance_m"]
    assert floor < 0.5 * own, (floor, own)


def test_evaluate_names_the_scenario_it_ran(tmp_path):
    out = tmp_path / "floor"
    assert main(["evaluate", "fetch", "--scripted", "--scenario", str(FLOOR_FETCH),
                 "--episodes", "1", "--out", str(out)]) == 0
    s = json.loads((out / "evaluation.json").read_text())
    assert s["policy"] == f"scripted: {FLOOR_FETCH}"


@pytest.mark.parametrize("argv, words", [
    (["evaluate", "swimming", "--scripted"],
     "--scripted with task 'swimming': expected one of reach, fetch, swim, crawl"),
    (["evaluate", "reach", "--policy", "p", "--out", "o"], "--out goes with --scripted"),
    (["evaluate", "reach", "--policy", "p", "--scenario", "s"],
     "--scenario goes with --scripted"),
])
def test_bad_scripted_arguments_are_named(argv, words, capsys):
    assert main(argv) == 2
    assert words in capsys.readouterr().err
