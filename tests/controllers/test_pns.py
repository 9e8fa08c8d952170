"""Table 1 commands on a single arm: sign and size of each stereotyped motion."""

import math

import numpy as np
import pytest

from octomj.arm_shape import bend_point_profile
from octomj.config import load_config
from octomj.controllers import Bend, Elongate, Reach, Schedule, Shorten
from octomj.controllers.pns import direction_weights, minimum_jerk
from octomj.kinematics import ArmIndex, ArmState
from octomj.sim.simulation import Simulation

ARM = ["robot='arm'", "sim.timestep_s=0.002"]


def _run(commands, duration, *extra, hz=100):
    cfg = load_config(overrides=ARM + list(extra))
    sim = Simulation.from_config(cfg, controller=Schedule({1: list(commands)}),
                                 control_dt=0.01, record_hz=hz)
    sim.run(duration)
    assert not sim.diverged, sim.divergence_message
    return sim


def _state(sim, qpos):
    return ArmState.from_qpos(ArmIndex.from_model(sim.model, 1), qpos)


def test_elongate_lengthens_and_thins_shorten_the_reverse():
    """Bars: >= 25% length change each way; the radius moves the other way (isovolumetric)."""
    for cmd, sign in ((Elongate(start_s=0.1, duration_s=0.8), 1), (Shorten(start_s=0.1, duration_s=0.8, level=0.7), -1)):
        sim = _run([cmd], 1.5)
        s0, s1 = _state(sim, sim.model.qpos0), _state(sim, sim.data.qpos)
        change = s1.length() / s0.length() - 1.0
        thinning = s1.radius.mean() / s0.radius.mean() - 1.0
        assert sign * change >= 0.25, change
        assert -sign * thinning > 0.05, thinning


@pytest.fixture(scope="module")
def idle_pose():
    """Where the arm rests with no command (straight without gravity)."""
    sim = _run([], 3.0, "gravity=0")
    idx = ArmIndex.from_model(sim.model, 1)
    return sim.data.qpos[idx.bend_u].copy(), sim.data.qpos[idx.bend_v].copy()


@pytest.mark.parametrize("direction", [0.0, 45.0, 90.0, 180.0, 270.0])
def test_bend_turns_the_tip_towards_the_commanded_direction(direction, idle_pose):
    """Tip axis within 10 deg of the commanded direction (about the arm, in the base frame);
    only the commanded region bends: outside it the bend (relative to the idle, sagging arm)
    averages < 15% of the mean inside (the largest, next to the region, < 35%), once the
    distal segments, slowed by the bend-rate bound's damping, have relaxed (2.4 s after the
    command; at 0.9 s they still lag by a third of the bend)."""
    sim = _run([Bend(start_s=0.1, duration_s=0.5, direction_deg=direction, segments=(6, 14),
                     level=0.15)], 3.0, "gravity=0")
    m, d = sim.model, sim.data
    idx = ArmIndex.from_model(m, 1)
    base = d.xmat[idx.base_body].reshape(3, 3)
    axis = base.T @ d.xmat[idx.segment_bodies[-1]].reshape(3, 3)[:, 2]
    got = math.degrees(math.atan2(axis[1], axis[0]))
    err = (got - direction + 180.0) % 360.0 - 180.0
    assert abs(err) < 10.0, (got, direction)
    assert math.degrees(math.acos(np.clip(axis[2], -1, 1))) > 45.0  # a real bend
    bend = np.hypot(d.qpos[idx.bend_u] - idle_pose[0], d.qpos[idx.bend_v] - idle_pose[1])
    inside = bend[5:14].mean()
    outside = np.concatenate([bend[:5], bend[14:]])
    assert outside.mean() < 0.15 * inside and outside.max() < 0.35 * inside, (outside, inside)


def test_reach_bend_point_travels_base_to_tip_with_a_bell_shaped_speed(tmp_path):
    """The open-loop reach: the bend point moves outwards over most of the arm and its speed
    rises and falls, peaking in the middle half of the front's travel and near rest at its
    end (bell shape, as in live octopus reaching, Gutfreund et al. 1996)."""
    reach = Reach(start_s=0.5, duration_s=1.0, direction_deg=90.0, aim_level=0.3,
                  curl_level=0.3, curl_decay_segments=2.0, stiffen_level=0.6)
    sim = _run([reach], 1.6, hz=200)
    tr = sim.trajectory()
    p = bend_point_profile(sim.model, tr["time"], tr["qpos"], 1, reach.start_s,
                           reach.duration_s, first_segment=reach.aim_segments + 1)
    s, v = p["bend_point_m"][p["window"]], p["speed_m_s"][p["window"]]
    x = (p["time_s"][p["window"]] - reach.start_s) / reach.duration_s
    assert s[-1] - s[0] > 0.12  # travels most of the 0.25 m arm
    assert 0.25 < p["peak_fraction"] < 0.75, p["peak_fraction"]
    assert np.abs(v[x < 0.1]).max() < 0.2 * p["peak_speed_m_s"]
    assert np.abs(v[x > 0.95]).max() < 0.3 * p["peak_speed_m_s"]


def test_command_maths():
    np.testing.assert_allclose(direction_weights(90.0), [0, 1, 0, 0], atol=1e-12)
    assert minimum_jerk(0.5) == pytest.approx(0.5) and minimum_jerk(2.0) == 1.0
    e = Elongate(start_s=1.0, duration_s=1.0, end_s=3.0, relax_s=0.5)
    assert e.envelope(0.5) == 0.0 and e.envelope(2.5) == 1.0 and e.envelope(4.0) == 0.0
    with pytest.raises(ValueError, match="segments"):
        Bend(segments=(5, 30)).activations(0.0, 20)
