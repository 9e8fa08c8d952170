"""The batched simulator: trajectories against MuJoCo C, per-world independence.

Trajectory tolerance: float32 rounding (6e-8 relative) grows along a 0.5 s trajectory (200
steps of an implicit integrator with a damped, stable arm); we require body positions within
1e-4 of the arm length of MuJoCo C (measured on the task configurations,
`warp_task_config`: 5.0e-7 reach, 5.5e-6 swim).
"""

from __future__ import annotations

import numpy as np

from octomj.warp.compare import trajectory_deviation
from octomj.warp.world import warp_task_config

TOL = 1e-4


def test_reach_trajectory_matches_c():
    dev = trajectory_deviation(warp_task_config("reach", 4), 0.5, nworld=2, device="cpu")
    assert dev.steps == 200 and dev.worlds_identical
    assert dev.max_relative < TOL, dev


def test_swim_trajectory_matches_c(swim_sim):
    dev = trajectory_deviation(swim_sim.cfg, 0.5, sim=swim_sim)
    assert dev.steps == 200 and dev.worlds_identical
    assert dev.max_relative < TOL, dev


def test_worlds_independent_under_divergence_and_reset(swim_sim):
    sim = swim_sim
    rng = np.random.default_rng(1)
    ctrl = rng.uniform(0, 1, size=(sim.nworld, sim.mjm.nu))
    sim.reset()
    sim.set_ctrl(ctrl)
    sim.step(3)
    ref = sim.get("qpos").copy()
    # the same again, with world 1 blown up
    sim.reset()
    sim.set_ctrl(ctrl)
    v = sim.get("qvel")
    v[1] = np.nan
    sim.d.qvel.assign(v)
    sim.step(3)
    q = sim.get("qpos")
    assert sim.diverged().tolist() == [False, True, False]
    assert np.array_equal(q[[0, 2]], ref[[0, 2]])
    # resetting world 1 alone leaves the others bit for bit
    sim.reset([1])
    after = sim.get("qpos")
    assert np.array_equal(after[[0, 2]], q[[0, 2]])
    assert np.array_equal(after[1], sim.get("qpos")[1]) and np.isfinite(after[1]).all()
    assert not sim.diverged().any()
    sim.step(2)
    assert not sim.diverged().any()


def test_per_world_controls_and_welds(swim_sim):
    sim = swim_sim
    sim.reset()
    ctrl = np.zeros((sim.nworld, sim.mjm.nu))
    ctrl[2] = 1.0
    sim.set_ctrl(ctrl)
    if sim.mjm.neq:
        sim.set_weld([0], 0, True)
        assert sim.get("eq_active")[:, 0].tolist() == [True, False, False]
    sim.step(4)
    q = sim.get("qpos")
    assert not np.array_equal(q[0], q[1]) and not np.array_equal(q[1], q[2])
    sim.reset()
    assert not sim.get("eq_active")[:, 0].any()
