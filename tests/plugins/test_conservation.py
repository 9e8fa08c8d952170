"""Conservation laws as oracles that do not trust the code under test (docs/model.md,
Eqs. 21-28: the external forces and the body)."""

import mujoco
import numpy as np

from octomj.config import load_config
from octomj.controllers import Bend, Elongate, Schedule, Shorten, SwimGait, Gait
from octomj.sim.simulation import Simulation

EXACT = ["sim.integrator='rk4'", "sim.timestep_s=0.0005", "arm.n_segments=6"]


def _com_path(cfg, controller, duration):
    sim = Simulation.from_config(cfg, controller=controller, control_dt=0.01, record_hz=50)
    sim.run(duration)
    assert not sim.diverged, sim.divergence_message
    data = mujoco.MjData(sim.model)
    out = []
    for q in sim.trajectory()["qpos"]:
        data.qpos[:] = q
        mujoco.mj_kinematics(sim.model, data)
        mujoco.mj_comPos(sim.model, data)
        out.append(data.subtree_com[sim.model.body("body").id].copy())
    return np.array(out)


def _random_patterns(rng, n_arms=8, n=6):
    """Random elongate/shorten/bend commands on every arm over 2 s."""
    plan = {}
    for arm in range(1, n_arms + 1):
        cmds = []
        for _ in range(3):
            start = float(rng.uniform(0.0, 1.5))
            kind = rng.integers(3)
            level = float(rng.uniform(0.1, 0.6))
            if kind == 0:
                cmds.append(Elongate(start_s=start, duration_s=0.3, level=level))
            elif kind == 1:
                cmds.append(Shorten(start_s=start, duration_s=0.3, level=level))
            else:
                lo = int(rng.integers(1, n))
                cmds.append(Bend(start_s=start, duration_s=0.3, level=level,
                                 segments=(lo, int(rng.integers(lo, n + 1))),
                                 direction_deg=float(rng.uniform(0, 360))))
        plan[arm] = cmds
    return Schedule(plan)


def test_muscles_alone_cannot_move_the_centre_of_mass():
    """Gravity and hydrodynamics off, no contacts: arbitrary muscle patterns on the eight-arm
    robot keep the centre of mass within 1e-6 m over 2 s (internal forces only)."""
    cfg = load_config(overrides=EXACT + ["gravity=0", "hydrodynamics.enabled=false"])
    for seed in (0, 1):
        com = _com_path(cfg, _random_patterns(np.random.default_rng(seed)), 2.0)
        assert np.abs(com - com[0]).max() < 1e-6


def test_with_water_a_swimming_stroke_moves_the_centre_of_mass():
    cfg = load_config(overrides=EXACT + ["gravity=0"])
    com = _com_path(cfg, Gait(SwimGait(direction_deg=0.0)), 2.0)
    assert com[-1, 0] - com[0, 0] > 0.005  # 5 mm: 5000x the dry bound
