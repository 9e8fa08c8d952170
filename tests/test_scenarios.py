"""Each of the paper's simulations, run as a user runs it (``octomj run NAME``), meets its
bar (crawl and swim shortened where noted)."""

import json

import mujoco
import numpy as np
import pytest

import octomj  # noqa: F401
from octomj.cli import main


def _run(tmp_path, name, *args):
    out = tmp_path / name
    assert main(["run", name, "--out", str(out), "--no-video", *args]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert not metrics["diverged"]
    for f in ("model.xml", "trajectory.npz", "metrics.json", "arm_snapshots.png",
              "volume_error.png"):
        assert (out / f).stat().st_size > 0, f
    mujoco.MjModel.from_xml_path(str(out / "model.xml"))
    # the reduced arm: every segment's volume exact at every recorded state, to rounding
    assert metrics["max_volume_error"] <= 1e-9, metrics["max_volume_error"]
    return metrics


def test_reach_tip_within_2cm_of_target(tmp_path):
    assert _run(tmp_path, "reach")["tip_target_distance_m"] < 0.02


def test_fetch_brings_object_within_3cm_of_the_mouth(tmp_path):
    assert _run(tmp_path, "fetch")["object_mouth_distance_m"] < 0.03


@pytest.mark.parametrize("name, sign", [("elongate", 1), ("shorten", -1)])
def test_elongate_and_shorten_change_length_at_constant_volume(tmp_path, name, sign):
    m = _run(tmp_path, name)
    assert sign * m["arm_length_change"] >= 0.25


def test_pick_throw_attaches_then_throws(tmp_path):
    water = _run(tmp_path, "pick_throw")
    assert water["object_attached"] is True
    # thrown, not dropped: it lands more than two of its radii (22 mm) from the release point
    assert water["throw_distance_m"] >= 0.05
    # the object's own water drag is what keeps the throw short: without it the same throw
    # carries more than twice as far (measured 0.375 m against 0.087 m)
    no_drag = "objects=[{name='food', pos_m=[0.19, 0.0, 0.022], drag_coefficient=0.0}]"
    dry = _run(tmp_path / "no_drag", "pick_throw", "--set", no_drag)
    assert dry["object_attached"] is True
    assert dry["throw_distance_m"] > 2.0 * water["throw_distance_m"]


def test_crawl_advances_half_a_body_length(tmp_path):
    m = _run(tmp_path, "crawl")
    assert m["body_displacement_m"] >= 0.5 * m["body_length_m"]


def test_swim_advances_and_holds_its_depth(tmp_path):
    """At least 0.15 body lengths per second over the 8 s, the body within 0.1 m of its
    starting depth throughout (measured: 0.18 body lengths/s, 3 cm)."""
    m = _run(tmp_path, "swim")
    assert m["body_lengths_per_s"] >= 0.15
    assert m["body_height_change_max_m"] <= 0.1


def test_same_seed_same_trajectory(tmp_path):
    a = tmp_path / "a"
    b = tmp_path / "b"
    for out in (a, b):
        assert main(["run", "elongate", "--out", str(out), "--no-video", "--seed", "3",
                     "--duration", "0.5"]) == 0
    ta, tb = np.load(a / "trajectory.npz"), np.load(b / "trajectory.npz")
    assert np.array_equal(ta["qpos"], tb["qpos"]) and np.array_equal(ta["ctrl"], tb["ctrl"])
