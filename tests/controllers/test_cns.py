"""Eight-arm gaits: swimming needs water, crawling follows the CNS's direction."""

import math

import mujoco
import numpy as np

from octomj.config import load_config
from octomj.controllers import CrawlGait, Gait, Phases, SwimGait
from octomj.sim.simulation import Simulation

FAST = ["sim.timestep_s=0.002"]


def _body_path(controller, duration, *extra):
    cfg = load_config(overrides=FAST + list(extra))  # later overrides win
    sim = Simulation.from_config(cfg, controller=controller, control_dt=0.01, record_hz=20)
    sim.run(duration)
    assert not sim.diverged, sim.divergence_message
    tr = sim.trajectory()
    return tr["time"], tr["qpos"][:, :3], _com(sim.model, tr["qpos"])


def _com(model, qpos):
    """Centre of mass of the whole robot at each recorded state."""
    data = mujoco.MjData(model)
    out = np.empty((len(qpos), 3))
    for k, q in enumerate(qpos):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        mujoco.mj_comPos(model, data)
        out[k] = data.subtree_com[model.body("body").id]
    return out


def _heading_deg(v):
    return math.degrees(math.atan2(v[1], v[0]))


def test_swimming_advances_through_water_and_not_without_it():
    """Gravity off isolates the stroke: with hydrodynamics the robot's centre of mass
    advances along the commanded direction (> 5 mm in 2 s with 6-segment arms, heading
    within 15 deg; the 20-segment swim scenario does 0.1 m/s); without
    water to push against, momentum conservation keeps it in place (< 2e-5 m: it starts at
    rest and no external force acts). RK4 at 0.5 ms (the paper's integrator) conserves
    momentum to ~1e-8 m/s where no bend limit engages; the flailing dry arms reach theirs,
    and RK4's error grows with the limits' stiffness: 1.4e-7 m with MuJoCo's default
    limits, 5.8e-6 m with octomj's 5 ms ones. The default implicit step drifts at O(dt),
    ~0.5 mm/s."""
    gait = SwimGait(direction_deg=22.5)
    exact = ("gravity=0", "sim.integrator='rk4'", "sim.timestep_s=0.0005", "arm.n_segments=6")
    _, _, wet = _body_path(Gait(gait), 2.0, *exact)
    _, _, dry = _body_path(Gait(gait), 2.0, *exact, "hydrodynamics.enabled=false")
    d_wet = wet[-1] - wet[0]
    assert np.hypot(*d_wet[:2]) > 0.005  # 5000x the dry bound
    assert abs(_heading_deg(d_wet) - 22.5) < 15.0
    assert np.abs(dry - dry[0]).max() < 2e-5


def test_crawl_follows_a_commanded_direction_change():
    """After the CNS turns the heading from 22.5 to 112.5 deg, the body's displacement over
    the next cycles points within 15 deg of the new heading."""
    period = 2.0
    first = Gait(CrawlGait(direction_deg=22.5, period_s=period))
    second = Gait(CrawlGait(direction_deg=112.5, period_s=period))
    t, path, _ = _body_path(Phases([(0.0, first), (2 * period, second)]), 4 * period,
                         "body.height_m=0.1")
    before = path[np.searchsorted(t, 2 * period)] - path[0]
    after = path[-1] - path[np.searchsorted(t, 2 * period)]
    assert abs(_heading_deg(before) - 22.5) < 15.0
    assert abs(_heading_deg(after) - 112.5) < 15.0
    assert np.hypot(*after[:2]) > 0.05
