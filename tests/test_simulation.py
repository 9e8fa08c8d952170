"""Simulation loop: determinism, recording, divergence, controller errors, observation."""

import json
from dataclasses import replace

import mujoco
import numpy as np
import pytest

from octomj import kinematics
from octomj.config import load_config
from octomj.controllers import Action, Elongate, Idle, Schedule, Shorten
from octomj.kinematics import segment_radii
from octomj.sim.observation import observe
from octomj.sim.simulation import ControllerError, Simulation

SMALL_ARM = ["robot='arm'", "arm.n_segments=5"]
# Explicit Euler with the volume penalty at 20 ms: blows up at t ~ 0.14 s.
UNSTABLE = SMALL_ARM + ["sim.timestep_s=0.02", "volume.mode='penalty'", "sim.integrator='euler'"]


@pytest.fixture(scope="module")
def arm_cfg5():
    return load_config(overrides=SMALL_ARM)


class Wiggle:
    """Random activations drawn from the reset rng: exercises seeding and ctrl clipping."""

    def reset(self, model, rng):
        self.nu, self.rng = model.nu, rng

    def __call__(self, t, obs):
        return Action(self.rng.uniform(-0.5, 1.5, self.nu))


def test_same_seed_gives_bitwise_identical_trajectory(arm_cfg5):
    runs = []
    for _ in range(2):
        sim = Simulation.from_config(arm_cfg5, Wiggle(), seed=7, control_dt=0.005)
        sim.run(0.3)
        runs.append(sim.trajectory())
    a, b = runs
    assert np.array_equal(a["qpos"], b["qpos"]) and np.array_equal(a["qvel"], b["qvel"])
    assert np.array_equal(a["ctrl"], b["ctrl"])
    # clipped to ctrlrange [0, 1]
    assert a["ctrl"].min() >= 0.0 and a["ctrl"].max() <= 1.0
    other = Simulation.from_config(arm_cfg5, Wiggle(), seed=8, control_dt=0.005).run(0.3)
    assert not np.array_equal(a["qpos"], other.trajectory()["qpos"])


def test_recording_rate_shapes_and_pairing(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5, record_hz=50)
    sim.run(0.2)
    tr = sim.trajectory()
    m = sim.model
    assert tr["time"].shape == (11,)
    np.testing.assert_allclose(tr["time"], np.arange(11) * 0.02, atol=1e-9)
    assert tr["qpos"].shape == (11, m.nq) and tr["qvel"].shape == (11, m.nv)
    assert tr["ctrl"].shape == (11, m.nu) and tr["eq_active"].shape == (11, m.neq)
    assert tr["sucker_attached"].shape == (11, 1, 5)
    np.testing.assert_array_equal(tr["qpos"][-1], sim.data.qpos)  # last sample = final state
    assert sim.n_steps == round(0.2 / sim.dt) and not sim.diverged
    # a second run continues the same recording
    sim.run(0.1)
    assert len(sim.trajectory()["time"]) == 16
    assert sim.named("arm1_seg01_strut").shape == (16,)


def test_hooks_run_at_their_own_rate(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5)
    times = []
    sim.add_hook(lambda s: times.append(s.data.time), hz=30)
    sim.run(1.0)
    assert len(times) == 31
    np.testing.assert_allclose(np.diff(times), 1 / 30, atol=1.1 * sim.dt)  # on the step grid


def test_volume_error_series_matches_kinematics(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5).run(0.2)
    q = sim.trajectory()["qpos"]
    series = kinematics.volume_error(sim.model, q)  # the whole trajectory at once
    np.testing.assert_allclose(series[-1], kinematics.volume_error(sim.model, q[-1]), rtol=1e-12)
    assert sim.metrics()["max_volume_error"] == pytest.approx(np.abs(series).max())


def test_unstable_time_step_diverges_and_keeps_partial_trajectory(tmp_path):
    cfg = load_config(overrides=UNSTABLE)
    sim = Simulation.from_config(cfg)
    sim.run(1.0)
    assert sim.diverged
    msg = sim.divergence_message
    assert "diverged at t = " in msg and " s:" in msg and "sim.timestep_s" in msg
    t_div = float(msg.split("t = ")[1].split(" s")[0])
    assert 0.0 < t_div < 1.0
    tr = sim.trajectory()
    assert 0 < len(tr["time"]) < 100 and tr["time"][-1] <= t_div + 1e-9
    assert np.isfinite(tr["qpos"]).all()
    sim.save(tmp_path)
    npz = np.load(tmp_path / "trajectory.npz")
    assert npz["qpos"].shape == tr["qpos"].shape
    metrics = json.loads((tmp_path / "metrics.json").read_text())
    assert metrics["diverged"] is True and metrics["divergence_message"] == msg


def test_energy_bound_flags_runaway(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5)
    sim.ke_bound = -1.0  # any motion at all counts as runaway
    sim.run(0.05)
    assert sim.diverged and "kinetic energy" in sim.divergence_message


class BadShape(Idle):
    def __call__(self, t, obs):
        return Action(np.zeros(self._nu + 1))


class BadValue(Idle):
    def __call__(self, t, obs):
        ctrl = np.zeros(self._nu)
        if t > 0.01:
            ctrl[3] = np.nan
        return Action(ctrl)


def test_controller_wrong_shape_is_a_clear_error(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5, BadShape())
    with pytest.raises(ControllerError, match=r"shape \(26,\).*expected \(25,\)"):
        sim.run(0.01)


def test_controller_nan_is_a_clear_error(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5, BadValue())
    with pytest.raises(ControllerError, match=r"non-finite.*ctrl\[3\].*t = 0\.01"):
        sim.run(0.1)


def test_controller_returning_garbage_is_a_clear_error(arm_cfg5):
    class Garbage(Idle):
        def __call__(self, t, obs):
            return {"ctrl": 1}

    with pytest.raises(ControllerError, match="expected an octomj.controllers.Action"):
        Simulation.from_config(arm_cfg5, Garbage()).run(0.01)


def test_observation_keys_and_values():
    cfg = load_config(overrides=["arms.count=2", "arm.n_segments=3",
                                 "objects=[{name='food', pos_m=[0.3, 0.0, 0.1]}]"])
    seen = {}

    class Spy(Idle):
        def __call__(self, t, obs):
            seen.update(obs)
            return super().__call__(t, obs)

    sim = Simulation.from_config(cfg, Spy())
    sim.run(0.01)
    for key in ("h", "alpha", "beta", "radius", "h_dot", "alpha_dot", "beta_dot",
                "radius_dot", "sucker_attached"):
        assert seen[key].shape == (2, 3), key
    assert seen["sucker_attached"].dtype == bool
    assert seen["tip_pos"].shape == (2, 3)
    assert seen["body_pos"].shape == (3,) and seen["body_quat"].shape == (4,)
    assert seen["body_vel"].shape == (6,) and seen["mouth_pos"].shape == (3,)
    assert seen["object_pos:food"].shape == (3,)
    # fresh values agree with MuJoCo's own kinematics of the current state
    obs = sim.observe()
    m, d = sim.model, mujoco.MjData(sim.model)
    d.qpos[:] = sim.data.qpos
    mujoco.mj_kinematics(m, d)
    tip = m.body("arm2_seg03").id
    np.testing.assert_allclose(obs["tip_pos"][1], d.xpos[tip])
    np.testing.assert_allclose(obs["h"][0, 1], sim.data.qpos[m.jnt_qposadr[m.joint("arm1_seg02_strut").id]])
    np.testing.assert_allclose(obs["alpha"][1, 2], sim.data.qpos[m.jnt_qposadr[m.joint("arm2_seg03_bend_v").id]])
    np.testing.assert_allclose(obs["beta_dot"][1, 0], sim.data.qvel[m.jnt_dofadr[m.joint("arm2_seg01_bend_u").id]])
    assert set(observe(m, sim.data, sim.suckers)) == set(obs)


def test_save_writes_the_compiled_text(tmp_path, arm_cfg5):
    import octomj  # noqa: F401  (registers the plugins for from_xml_path)

    sim = Simulation.from_config(arm_cfg5).run(0.05)
    sim.save(tmp_path)
    assert (tmp_path / "model.xml").read_text() == sim.xml
    m2 = mujoco.MjModel.from_xml_path(str(tmp_path / "model.xml"))
    assert (m2.nq, m2.nv, m2.nu) == (sim.model.nq, sim.model.nv, sim.model.nu)
    assert not list(tmp_path.glob(".*tmp"))


def test_nonfinite_state_is_caught_at_recording(arm_cfg5):
    sim = Simulation.from_config(arm_cfg5)
    sim.run(0.05)
    sim.data.qvel[2] = np.inf  # as if a force had produced it outside MuJoCo's checks
    sim.run(0.05)
    assert sim.diverged and "NaN/Inf" in sim.divergence_message
    assert np.isfinite(sim.trajectory()["qvel"]).all()


@pytest.mark.parametrize("mode", ["exact", "constraint"])
def test_observed_radii_in_both_arm_forms(mode):
    """``radius`` and ``radius_dot``: the radius joints' qpos and qvel, or (reduced arm)
    R_t0 sqrt(h0/h) and its time derivative, checked by differencing along qvel."""
    cfg = load_config(overrides=["arm.n_segments=4", "arms.count=2", f"volume.mode='{mode}'"])
    sim = Simulation.from_config(cfg, Schedule({1: [Elongate(duration_s=0.2)],
                                                2: [Shorten(duration_s=0.2)]}))
    sim.run(0.1)
    obs = sim.observe()
    m, d = sim.model, sim.data
    top, _ = segment_radii(m, d.qpos)
    np.testing.assert_allclose(obs["radius"], top, rtol=1e-12)
    eps = 1e-7
    ahead, back = d.qpos.copy(), d.qpos.copy()
    mujoco.mj_integratePos(m, ahead, d.qvel, eps)
    mujoco.mj_integratePos(m, back, d.qvel, -eps)
    rate = (segment_radii(m, ahead)[0] - segment_radii(m, back)[0]) / (2 * eps)
    np.testing.assert_allclose(obs["radius_dot"], rate, rtol=1e-5, atol=1e-9)
    assert np.abs(obs["radius_dot"]).max() > 1e-5  # the radii do move


def test_metrics_name_the_integrator_the_model_steps_with(arm_cfg5):
    """The configured implicitfast with the damping in the inertia is MuJoCo's Euler in the
    model (model.xml has no integrator attribute); the metrics say both."""
    m = Simulation.from_config(arm_cfg5).run(0.01).metrics()
    assert (m["integrator"], m["implicit_damping"], m["mujoco_integrator"]) == \
        ("implicitfast", "inertia", "euler")
    cfg = replace(arm_cfg5, sim=replace(arm_cfg5.sim, implicit_damping="integrator"))
    assert Simulation.from_config(cfg).run(0.01).metrics()["mujoco_integrator"] == "implicitfast"
