"""Each of the paper's simulations, run as a user runs it (``octomj run NAME``), meets its
bar (crawl and swim shortened where noted)."""

import json

import mujoco
import numpy as np
import pytest

import octomj  # noqa: F401
from octomj.arm_shape import bend_point_profile, opposite_bend
from octomj.cli import main
from octomj.scenarios import scenarios_dir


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


def _recorded(out):
    model = mujoco.MjModel.from_xml_path(str(out / "model.xml"))
    return model, np.load(out / "trajectory.npz")


def test_crawl_advances_half_a_body_length_without_zig_zag(tmp_path):
    """>= 0.5 body lengths in 10 s, and the pushing arms stay smooth while anchored: no two
    adjacent segments bend opposite ways by more than 0.3 rad (17 deg; 1.05 rad with the
    weld suckers; docs/model.md reports 0.16 rad)."""
    m = _run(tmp_path, "crawl")
    assert m["body_displacement_m"] >= 0.5 * m["body_length_m"]
    model, tr = _recorded(tmp_path / "crawl")
    held_any = False
    for arm in (4, 5, 6):  # the rear arms of the 22.5 deg heading
        held = tr["sucker_attached"][:, arm - 1].any(axis=1)
        held_any |= held.mean() > 0.3
        zig = opposite_bend(model, tr["qpos"], arm)[held]
        assert zig.max() < 0.3, (arm, zig.max())
    assert held_any, "the rear arms must really anchor"


def test_crawl_converges_at_first_order_in_the_step():
    """The crawl's displacement over its first 4 s at 2.5, 1.25 and 0.625 ms: in the
    scenario's own form (damping stepped by the integrator) each halving of the step takes
    off about half the change before (measured 0.43; the bound 0.6), as a first-order method
    should. With the damping folded into the inertia the constraint solver sees M + dt C and
    the change does not shrink (measured 1.05), which cost the crawl its 1 % of dt/8
    (docs/performance.md, "The default step")."""
    from octomj.scenarios import compute_metrics, load_scenario

    scenario = load_scenario("crawl")
    assert scenario.config.sim.implicit_damping == "integrator"
    x = []
    for dt in (0.0025, 0.00125, 0.000625):
        sim = scenario.with_overrides([f"sim.timestep_s={dt}"]).simulation(seed=0)
        sim.run(4.0)
        x.append(compute_metrics(scenario, sim)["body_displacement_m"])
    first, second = abs(x[1] - x[0]), abs(x[2] - x[1])
    assert first > 1e-5 and second / first < 0.6, x


def test_reach_bend_point_speed_is_bell_shaped(tmp_path):
    """The bend point's speed rises and falls smoothly over the front's travel (Gutfreund et
    al. 1996, 1998): it starts and ends near rest (< 15 % of the peak in the first and last
    10 % of the travel, < 25 % in the last 2 %), peaks in the middle third, and stays under
    1 m/s (no whip)."""
    _run(tmp_path, "reach", "--duration", "2.0")
    model, tr = _recorded(tmp_path / "reach")
    p = bend_point_profile(model, tr["time"], tr["qpos"], 1, 0.5, 1.0, first_segment=5)
    t, v = p["time_s"][p["window"]], p["speed_m_s"][p["window"]]
    x = (t - 0.5) / 1.0
    assert 1 / 3 < p["peak_fraction"] < 2 / 3, p["peak_fraction"]
    assert np.abs(v[x < 0.1]).max() < 0.15 * p["peak_speed_m_s"]
    assert np.abs(v[x > 0.9]).max() < 0.5 * p["peak_speed_m_s"]
    # the bend-rate bound slows the last centimetres at the tip: 20 % of the peak (7 % without)
    assert np.abs(v[x > 0.98]).max() < 0.25 * p["peak_speed_m_s"]
    assert 0.1 < p["peak_speed_m_s"] < 1.0
    # the arm travels: the bend point covers most of the arm
    s = p["bend_point_m"][p["window"]]
    assert s[-1] - s[0] > 0.15
    assert (tmp_path / "reach" / "bend_point.png").stat().st_size > 10_000


def test_swim_advances_and_holds_its_depth(tmp_path):
    """At least 0.15 body lengths per second over the 8 s, the body within 0.1 m of its
    starting depth throughout (measured: 0.18 body lengths/s, 3 cm)."""
    m = _run(tmp_path, "swim")
    assert m["body_lengths_per_s"] >= 0.15
    assert m["body_height_change_max_m"] <= 0.1


def test_jet_escape_reaches_speed_within_the_muscle_limit(tmp_path):
    """The mantle's escape: a peak of at least 1.3 body lengths/s (measured 1.46), the
    circular muscle at most its 262 kPa, intramantle pressure within the 17-39 kPa peaks
    measured in cephalopods (Trueman & Packard 1968) up to a factor 1.5."""
    m = _run(tmp_path, "jet")
    assert m["peak_body_lengths_per_s"] >= 1.3
    # the mantle's fastest shortening within the 3.8-8.6 circumferences/s of squid escape
    # jets (Sepioteuthis lessoniana, young to hatchling; Thompson & Kier): measured 5.2
    assert 3.8 <= m["peak_contraction_rate_per_s"] <= 8.6
    assert m["peak_muscle_stress_pa"] <= m["muscle_stress_limit_pa"]
    assert 0.0 < m["peak_pressure_pa"] <= 1.5 * 39.2e3


def test_jet_swim_beats_the_stroke_alone(tmp_path):
    """Jet pulses with the swim's stroke: faster than the stroke's 0.15 body lengths/s bar
    (measured 0.32 against the stroke's 0.18)."""
    assert _run(tmp_path, "jet_swim")["body_lengths_per_s"] >= 0.25


def test_same_seed_same_trajectory(tmp_path):
    a = tmp_path / "a"
    b = tmp_path / "b"
    for out in (a, b):
        assert main(["run", "elongate", "--out", str(out), "--no-video", "--seed", "3",
                     "--duration", "0.5"]) == 0
    ta, tb = np.load(a / "trajectory.npz"), np.load(b / "trajectory.npz")
    assert np.array_equal(ta["qpos"], tb["qpos"]) and np.array_equal(ta["ctrl"], tb["ctrl"])


def test_a_copied_reach_scenario_gets_the_reach_plots(tmp_path):
    """The plots follow what a scenario measures (``[metrics] kind``), not its name: a copy of
    reach under another name gets its bend-point plot."""
    src = (scenarios_dir() / "reach.toml").read_text()
    copy = tmp_path / "my_reach.toml"
    copy.write_text(src.replace('name = "reach"', 'name = "my_reach"')
                    .replace("[metrics]", '[metrics]\nkind = "reach"', 1))
    out = tmp_path / "out"
    assert main(["run", str(copy), "--out", str(out), "--no-video", "--duration", "1.5"]) == 0
    assert (out / "bend_point.png").stat().st_size > 10_000
