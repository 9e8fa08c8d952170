"""Table 1 commands on a single arm: sign and size of each stereotyped motion."""

import math

import numpy as np
import pytest

from octomj.config import load_config
from octomj.controllers import Bend, Elongate, Reach, Schedule, Shorten
from octomj.controllers.pns import direction_weights, minimum_jerk
from octomj.kinematics import ArmIndex, ArmState
from octomj.simulation import Simulation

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
    sim = _run([], 1.5, "gravity=0")
    idx = ArmIndex.from_model(sim.model, 1)
    return sim.data.qpos[idx.bend_u].copy(), sim.data.qpos[idx.bend_v].copy()


@pytest.mark.parametrize("direction", [0.0, 45.0, 90.0, 180.0, 270.0])
def test_bend_turns_the_tip_towards_the_commanded_direction(direction, idle_pose):
    """Tip axis within 10 deg of the commanded direction (about the arm, in the base frame);
    only the commanded region bends: outside it the bend (relative to the idle, sagging arm)
    averages < 15% of the mean inside (the largest, next to the region, < 35%)."""
    sim = _run([Bend(start_s=0.1, duration_s=0.5, direction_deg=direction, segments=(6, 14),
                     level=0.15)], 1.5, "gravity=0")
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


def bend_point_track(sim, times, qpos):
    """Bend point (segment of largest curvature, refined by a parabola) over time."""
    idx = ArmIndex.from_model(sim.model, 1)
    out = []
    for q in qpos:
        curv = np.hypot(q[idx.bend_u], q[idx.bend_v]) / q[idx.strut]
        k = int(np.argmax(curv))
        if 0 < k < len(curv) - 1:
            a, b, c = curv[k - 1], curv[k], curv[k + 1]
            denom = a - 2 * b + c
            k = k + (0.5 * (a - c) / denom if denom != 0 else 0.0)
        out.append(k + 1.0)
    return np.array(out)


def test_reach_bend_point_travels_base_to_tip_with_a_bell_shaped_speed(tmp_path):
    """The bend point moves monotonically outwards (allowing 0.5 segment of jitter) and its
    speed rises then falls: the peak lies in the middle half of the movement (bell shape,
    as in live octopus reaching, Gutfreund et al. 1996). The plot is saved."""
    reach = Reach(start_s=0.5, duration_s=1.0, direction_deg=90.0, aim_level=0.3,
                  curl_level=0.3, stiffen_level=0.6)
    sim = _run([reach], 1.6, hz=200)
    tr = sim.trajectory()
    # from when the front has left the aim region until the distal curl has unrolled (the
    # sharpest bend is then the aim bend at the base again)
    full = bend_point_track(sim, tr["time"], tr["qpos"])
    travelling = (tr["time"] >= reach.start_s + 0.25) & (full > reach.aim_segments + 1)
    first = int(np.argmax(travelling))
    last = first + int(np.argmin(travelling[first:])) if not travelling[first:].all() else len(full)
    t, bp = tr["time"][first:last], full[first:last]
    assert bp[-1] - bp[0] > 8.0  # travels most of the arm
    assert np.all(np.diff(np.maximum.accumulate(bp)) >= 0)
    assert np.all(np.maximum.accumulate(bp) - bp <= 1.5)
    # speed from a smoothed track: rises, peaks mid-movement, falls
    kernel = np.ones(9) / 9.0
    smooth = np.convolve(bp, kernel, mode="valid")
    speed = np.gradient(smooth, t[4:-4])
    peak = int(np.argmax(speed))
    assert 0.25 * len(speed) < peak < 0.75 * len(speed)
    assert speed[:peak].min() < 0.7 * speed[peak] and speed[peak:].min() < 0.7 * speed[peak]
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 1, figsize=(5, 5), sharex=True)
    ax[0].plot(t, bp)
    ax[0].set_ylabel("bend point (segment)")
    ax[1].plot(t[4:-4], speed)
    ax[1].set_ylabel("speed (segments/s)")
    ax[1].set_xlabel("time (s)")
    fig.tight_layout()
    fig.savefig(tmp_path / "reach_bend_point.png")
    assert (tmp_path / "reach_bend_point.png").stat().st_size > 1000


def test_command_maths():
    np.testing.assert_allclose(direction_weights(90.0), [0, 1, 0, 0], atol=1e-12)
    assert minimum_jerk(0.5) == pytest.approx(0.5) and minimum_jerk(2.0) == 1.0
    e = Elongate(start_s=1.0, duration_s=1.0, end_s=3.0, relax_s=0.5)
    assert e.envelope(0.5) == 0.0 and e.envelope(2.5) == 1.0 and e.envelope(4.0) == 0.0
    with pytest.raises(ValueError, match="segments"):
        Bend(segments=(5, 30)).activations(0.0, 20)
