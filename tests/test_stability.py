"""Physics that holds under the actions learning produces and with the water off: the
bend-rate bound, the water's added inertia, the hinges' segment inertia, held strut
limits, softer sucker welds, quiet environments, and the episodes and scenarios that used
to diverge at the default step."""

import logging
import math

import mujoco
import numpy as np
import pytest

import octomj.env as octo_env
from octomj import naming as nm
from octomj.config import Config, load_config
from octomj.sim.divergence import QUIET_WARNINGS, fastest_joint, no_step_runs
from octomj.mjcf_builder import build_model
from octomj.model.params import added_rotational_inertia, bend_damping_floor, segment_params
from octomj.scenarios import load_scenario
from octomj.bench.stability import bang_bang, format_stability, run_cell

# the hinges as the platforms' thin slices: the model before the hinges' segment inertia
SLICE = ["arm.hinge_inertia=platform"]
OLD_FORM = ["muscles.max_curvature_rate_rad_m_s=0", "suckers.min_timeconst_s=0",
            "hydrodynamics.added_inertia_coefficient=0",
            "suckers.release_time_s=0"] + SLICE


def test_bend_rate_bound_caps_one_muscles_terminal_bend_rate():
    """With the floor, one fully active muscle (moment F_max R) against the hinge's whole
    damping turns it at most at the bound (to 1e-12), and where the muscles' own damping
    already holds it below, nothing is added; 0 switches the bound off; a coarser arm's
    longer segments may turn as much faster as they are longer (the same curvature rate)."""
    cfg = Config()
    sp = segment_params(cfg)
    rate = cfg.muscles.max_curvature_rate_rad_m_s * sp.h0[0]
    assert rate == pytest.approx(30.0)  # rad/s for the default 12.5 mm segments
    floored = 0
    for j in range(1, sp.n + 1):
        k = j - 1
        r = sp.radii[j]
        own = 2.0 * r * r * sp.long_damping[k]
        extra = bend_damping_floor(sp, k, j, cfg.muscles.max_curvature_rate_rad_m_s)
        terminal = sp.long_max_force[k] * r / (own + extra)
        assert terminal <= rate * (1 + 1e-12)
        if extra > 0:
            floored += 1
            assert terminal == pytest.approx(rate, rel=1e-12)
        assert bend_damping_floor(sp, k, j, 0.0) == 0.0
    assert floored == sp.n  # at 30 rad/s every segment of the default arm is bounded
    coarse = segment_params(load_config(overrides=["arm.n_segments=4"]))
    c = 2 * coarse.radii[4] ** 2 * coarse.long_damping[3] + bend_damping_floor(
        coarse, 3, 4, cfg.muscles.max_curvature_rate_rad_m_s)
    assert coarse.long_max_force[3] * coarse.radii[4] / c <= 150.0 * (1 + 1e-12)


def test_the_compiled_hinges_carry_the_floor():
    """The model's bend hinge damping is the muscles' own plus the floor (fixed tendons)."""
    cfg = load_config(overrides=["robot=arm", "sim.implicit_damping=integrator"])
    model = build_model(cfg)
    sp = segment_params(cfg)
    for j in (1, 10, 20):
        k = j - 1
        dof = model.jnt_dofadr[model.joint(nm.bend_u(1, j)).id]
        want = 2 * sp.radii[j] ** 2 * sp.long_damping[k] + bend_damping_floor(
            sp, k, j, cfg.muscles.max_curvature_rate_rad_m_s)
        assert model.dof_damping[dof] == pytest.approx(want, rel=1e-5)  # MJCF's digits


def test_added_inertia_is_the_waters_and_absent_in_air():
    """A segment body's transverse inertia gains C_a rho_w pi R^2 L^3 / 12 in water (the
    cylinder's potential-flow value, C_a = 1) and nothing in air, with C_a = 0, or about
    the arm's own axis."""
    water = build_model(load_config(overrides=["robot=arm"]))
    air = build_model(load_config(overrides=["robot=arm", "hydrodynamics.enabled=false"]))
    off = build_model(load_config(overrides=["robot=arm",
                                             "hydrodynamics.added_inertia_coefficient=0", "suckers.release_time_s=0"]))
    cfg = Config()
    sp = segment_params(cfg)
    j = 10  # an inner platform: its body is a slice of one segment length
    r, length = sp.radii[j], sp.h0[j - 1]
    added = 1022.0 * math.pi * r**2 * length**3 / 12.0
    assert added_rotational_inertia(cfg, r, length) == pytest.approx(added, rel=1e-12)
    b = nm.segment(1, j)
    assert water.body(b).inertia[0] - air.body(b).inertia[0] == pytest.approx(added, rel=1e-4)
    assert 1.5 < water.body(b).inertia[0] / air.body(b).inertia[0] < 2.0  # about doubled
    np.testing.assert_array_equal(air.body(b).inertia, off.body(b).inertia)
    assert water.body(b).inertia[2] == air.body(b).inertia[2]


def test_strut_limits_are_held_as_the_bends():
    model = build_model(load_config(overrides=["robot=arm"]))
    strut = model.joint(nm.strut(1, 20)).id
    bend = model.joint(nm.bend_u(1, 20)).id
    np.testing.assert_array_equal(model.jnt_solref[strut], model.jnt_solref[bend])
    np.testing.assert_array_equal(model.jnt_solimp[strut], model.jnt_solimp[bend])


def _bang_bang_episode(task, level, seed, steps, overrides=()):
    env = octo_env.load(task, seed=seed, action_level=level, overrides=overrides)
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    env.reset()
    for _ in range(steps):
        env.step(bang_bang(rng, spec.minimum, spec.maximum))
        if env.diverged:
            break
    return env


@pytest.mark.parametrize("task, seed, steps", [("reach", 106, 25), ("fetch", 104, 45)])
def test_bang_bang_cns_episodes_that_diverged_now_run(task, seed, steps):
    """Bang-bang CNS episodes (seeds of `octomj bench --stability`) that diverged within
    their first second at the default step in the paper's form run on in today's."""
    old = _bang_bang_episode(task, "cns", seed, steps, OLD_FORM)
    assert old.diverged, "the case no longer diverges in the paper's form"
    new = _bang_bang_episode(task, "cns", seed, steps)
    assert not new.diverged, new.divergence_message


def test_swim_in_air_runs_where_it_diverged():
    """The paper's swim gait with the water off diverged at t = 0.78 s at the default step;
    with the bend-rate bound it runs on (checked to 1.2 s here, to its end in the bench)."""
    old = load_scenario("swim", overrides=["hydrodynamics.enabled=false"] + OLD_FORM[:1])
    sim = old.simulation(seed=0)
    with QUIET_WARNINGS:
        sim.run(1.2)
    assert sim.diverged and 0.7 < sim.divergence_time < 0.9
    new = load_scenario("swim", overrides=["hydrodynamics.enabled=false"])
    sim = new.simulation(seed=0)
    sim.run(1.2)
    assert not sim.diverged and sim.time == pytest.approx(1.2)


def test_a_diverging_environment_is_quiet_and_counts(caplog, capfd):
    """MuJoCo's warning reaches neither the log nor stdout/stderr: the episode's
    divergence_message says it, divergence_count counts it; the previous handler is back."""
    before = mujoco.get_mju_user_warning()
    env = octo_env.load("reach", seed=0, n_segments=4)
    env.reset()
    with caplog.at_level(logging.WARNING):
        for k in range(2):
            env.physics.data.qvel[:] = 1e30  # a runaway state
            ts = env.step(np.zeros(env.action_spec().shape))
            assert ts.last() and env.diverged
            assert env.divergence_count == k + 1
            env.reset()
    assert "Nan, Inf" not in caplog.text
    out, err = capfd.readouterr()
    assert "Nan, Inf" not in out + err
    assert mujoco.get_mju_user_warning() is before


def test_quiet_warnings_nest_and_restore():
    before = mujoco.get_mju_user_warning()
    with QUIET_WARNINGS:
        inner = mujoco.get_mju_user_warning()
        with QUIET_WARNINGS:
            assert mujoco.get_mju_user_warning() is inner
        assert mujoco.get_mju_user_warning() is inner and inner is not before
    assert mujoco.get_mju_user_warning() is before


def test_run_cell_counts_reproducibly():
    """Two runs of a cell take the same steps; the table names every cell."""
    a = run_cell("reach", "cns", "bang-bang", 2, seed=100, time_limit=0.1, n_segments=4)
    b = run_cell("reach", "cns", "bang-bang", 2, seed=100, time_limit=0.1, n_segments=4)
    assert a.episodes == b.episodes == 2 and a.steps == b.steps == 10
    assert a.diverged == b.diverged == 0
    with pytest.raises(ValueError, match="policy = 'gauss'"):
        run_cell("reach", "cns", "gauss", 1)
    table = format_stability({"cells": [a.as_dict()], "air": [
        {"scenario": "swim", "gravity": False, "sim_time_s": 8.0, "duration_s": 8.0,
         "diverged": False}]})
    assert "| reach | cns | bang-bang | 0 | 2 |" in table
    assert "| swim | off | 8 s | 8 s | no |" in table


def test_advice_when_no_step_runs_names_the_joint():
    model = build_model(load_config(overrides=["robot=arm", "arm.n_segments=3"]))
    qvel = np.zeros(model.nv)
    qvel[model.jnt_dofadr[model.joint(nm.bend_v(1, 3)).id]] = -500.0
    assert fastest_joint(model, qvel) == nm.bend_v(1, 3)
    assert fastest_joint(model, np.stack([np.zeros(model.nv), qvel])) == nm.bend_v(1, 3)
    assert fastest_joint(model, np.zeros((0, model.nv))) is None  # nothing recorded
    assert fastest_joint(model, np.full(model.nv, np.nan)) is None
    text = no_step_runs(0.0003125, nm.bend_v(1, 3))
    assert "0.0003125 s" in text and repr(nm.bend_v(1, 3)) in text
    assert "muscles.max_curvature_rate_rad_m_s" in text


def test_a_bang_bang_crawl_that_let_go_at_once_diverged_and_now_runs():
    """CNS crawl seed 108: 17 loaded suckers of one arm let go in one control step at
    t = 0.82 s and the step diverged; released over suckers.release_time_s (40 ms) they do
    not (the default model otherwise unchanged)."""
    at_once = _bang_bang_episode("crawl", "cns", 108, 45,
                                 ["suckers.release_time_s=0"] + SLICE)
    assert at_once.diverged, "the case no longer diverges with an instant release"
    gradual = _bang_bang_episode("crawl", "cns", 108, 45, SLICE)
    assert not gradual.diverged, gradual.divergence_message


@pytest.mark.parametrize("seed, steps", [(120, 40), (149, 25)])
def test_bang_bang_crawls_that_whipped_their_tips_now_run(seed, steps):
    """CNS crawl seeds 120 and 149 of the stability bench diverged at t = 0.62 and 0.32 s
    with the tip's hinges as thin slices (the tip's hinge spun up to thousands of rad/s
    against its sucker and the floor); with the segment's inertia on the hinges they run
    on."""
    old = _bang_bang_episode("crawl", "cns", seed, steps, SLICE)
    assert old.diverged, "the case no longer diverges in the earlier form"
    new = _bang_bang_episode("crawl", "cns", seed, steps)
    assert not new.diverged, new.divergence_message


def test_hinges_carry_the_segment_as_a_rod_about_the_platform():
    """arm.hinge_inertia = "segment": each bend hinge's inertia of its own (the platform's
    transverse inertia and what the hinge gains over the paper's "platform" form) is at
    least segment j's tissue m h^2 / 3 and its water C_a rho_w pi R^2 h^3 / 3 about the
    platform (to MJCF's digits), the slice where it is larger; in air the water's part is
    gone."""
    from octomj.mjcf_builder import physical_armature

    def model(*extra):
        return build_model(load_config(overrides=["robot=arm", *extra]))

    cfg = Config()
    sp = segment_params(cfg)
    pairs = ((model(), model("arm.hinge_inertia=platform"), True),
             (model("hydrodynamics.enabled=false"),
              model("hydrodynamics.enabled=false", "arm.hinge_inertia=platform"), False))
    gained = {}
    for seg, plat, wet in pairs:
        for j in (1, 10, 20):
            k = j - 1
            h, r = sp.h0[k], 0.5 * (sp.radii[k] + sp.radii[j])
            rod = sp.mass[k] * h**2 / 3.0
            if wet:
                rod += cfg.water.density_kg_m3 * math.pi * r**2 * h**3 / 3.0
            dof = seg.jnt_dofadr[seg.joint(nm.bend_u(1, j)).id]
            slice_ = seg.body(nm.segment(1, j)).inertia[0]
            extra = physical_armature(seg)[dof] - physical_armature(plat)[dof]
            assert slice_ + extra == pytest.approx(max(rod, slice_), rel=1e-4), (j, wet)
            gained[j, wet] = extra / slice_
    assert gained[20, True] > 20  # the tip's slice was ~1/30 of its segment's rod
    assert gained[1, True] < gained[10, True] < gained[20, True]  # most at the light tip
