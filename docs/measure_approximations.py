"""Measure the size of each approximation of the MuJoCo model against the paper's equations.

    .venv/bin/python docs/measure_approximations.py            # all sections (~30 s)
    .venv/bin/python docs/measure_approximations.py tendons    # one or more sections

Sections: tendons, volume, mass, hydro, suckers, radius, forms. Prints Markdown tables (pasted into
docs/model.md). Every number comes from the model octomj builds, at the defaults unless a
row says otherwise.
"""

from __future__ import annotations

import math
import sys
import time

import mujoco
import numpy as np

from octomj import kinematics as kin
from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import add_dof_damping, build_model
from octomj.model.params import segment_params


def table(header, rows):
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for r in rows:
        print("| " + " | ".join(str(x) for x in r) + " |")
    print()


# ------------------------------------------------------------------------------ (1) tendons


def tendon_error(bend, tendon_model, radius_scale=1.0, n=8):
    """Max relative tendon-length error against Eq. 4 (see kinematics.tendon_length_error)."""
    return kin.tendon_length_error(bend, tendon_model, radius_scale, n)


def section_tendons():
    print("### (1) Longitudinal muscle length vs Eq. 4\n")
    rows = []
    for bend in (0.0, 0.1, 0.3, 0.5):
        rows.append([f"{bend:.1f}",
                     f"{100 * tendon_error(bend, 'fixed'):.2f} %",
                     f"{100 * tendon_error(bend, 'spatial'):.1e} %",
                     f"{100 * tendon_error(bend, 'spatial', 0.8):.2f} %",
                     f"{100 * tendon_error(bend, 'spatial', 1.2):.2f} %",
                     f"{100 * tendon_error(bend, 'fixed', 0.8):.2f} %",
                     f"{100 * tendon_error(bend, 'fixed', 1.2):.2f} %"])
    table(["bend (rad/segment, u; v = half)", "fixed, R0", "spatial, R0", "spatial, 0.8 R0",
           "spatial, 1.2 R0", "fixed, 0.8 R0", "fixed, 1.2 R0"], rows)


# ------------------------------------------------------------------------------- (2) volume


def fit_error(cfg, j):
    """Max relative volume error of the quartic h(R_t) of _add_volume_constraints along the
    radius range (own-radius form; R_b fixed for j = 1, in nominal ratio otherwise)."""
    sp = segment_params(cfg)
    lo, hi = cfg.muscles.radius_range
    k = j - 1
    r0, rb0, v0 = sp.radii[j], sp.radii[k], sp.volume0[k]
    rho = rb0 / r0

    def h_of(r):
        if j == 1:
            return 3 * v0 / (math.pi * (r * r + r * rb0 + rb0 * rb0))
        return 3 * v0 / (math.pi * r * r * (1 + rho + rho * rho))

    x = np.linspace((lo - 1.0) * r0, (hi - 1.0) * r0, 400)
    y = h_of(r0 + x) - h_of(r0)
    basis = np.column_stack([x**p for p in range(1, 5)])
    w = 1.0 / h_of(r0 + x)
    coef, *_ = np.linalg.lstsq(basis * w[:, None], y * w, rcond=None)
    hfit = h_of(r0) + basis @ coef
    rel = np.abs(hfit / h_of(r0 + x) - 1.0)  # V ∝ h at fixed radii
    s = (r0 + x) / r0
    inner = (s >= 0.8) & (s <= 1.25)
    return float(rel[inner].max()), float(rel.max())


def run_scenario(name, overrides=(), controller=None, duration=None):
    from octomj.scenarios import load_scenario

    sc = load_scenario(name, overrides=list(overrides))
    sim = sc.simulation(seed=0, controller=controller)
    t0 = time.perf_counter()
    sim.run(duration or sc.duration_s)
    wall = time.perf_counter() - t0
    met = sim.metrics()
    qpos = sim.trajectory()["qpos"]
    idx = kin.ArmIndex.from_model(sim.model, 1)
    l0 = kin.ArmState.from_qpos(idx, qpos[0]).length()
    l1 = kin.ArmState.from_qpos(idx, qpos[-1]).length()
    final = kin.volume_error(sim.model, sim.data.qpos)
    from octomj.scenarios import compute_metrics

    return dict(max_err=met["max_volume_error"], final_err=float(np.abs(final).max()),
                dl=(l1 - l0) / l0, diverged=met["diverged"], wall=wall,
                dt=float(sim.model.opt.timestep),
                displacement=compute_metrics(sc, sim).get("body_displacement_m"))


def section_volume():
    from octomj.controllers.cns import Schedule
    from octomj.controllers.pns import Shorten

    cfg = load_config(overrides=["volume.mode='constraint'"])
    print("### (2a) Quartic fit of the volume equality (h as a function of R_t)\n")
    rows = []
    for j in (1, 2, 10, 20):
        inner, full = fit_error(cfg, j)
        rows.append([j, f"{100 * inner:.3f} %", f"{100 * full:.3f} %"])
    table(["segment", "max |dV/V0|, R_t in [0.8, 1.25] R0", "over [0.7, 1.5] R0 (radius range)"],
          rows)

    print("### (2b) Volume error |V - V0|/V0 in the scenarios (single arm, 2.5 s)\n")
    rows = []
    joints = ("volume.mode='constraint'", "sim.timestep_s=0.001")
    cases = [
        ("elongate", "reduced arm (default)", (), None),
        ("shorten", "reduced arm (default)", (), None),
        ("elongate", "radius joints, solver (level 1)", joints, None),
        ("shorten", "radius joints, solver (level 0.7)", joints, None),
        ("shorten", "radius joints, solver, level 1.0", joints,
         {1: [Shorten(start_s=0.2, duration_s=1.0, level=1.0)]}),
        ("elongate", "own_radius form", joints + ("volume.constraint_form='own_radius'",), None),
        ("shorten", "own_radius form", joints + ("volume.constraint_form='own_radius'",), None),
        ("elongate", "penalty form, dt 1 ms",
         ("volume.mode='penalty'", "sim.timestep_s=0.001"), None),
        ("shorten", "penalty form, dt 1 ms",
         ("volume.mode='penalty'", "sim.timestep_s=0.001"), None),
        ("elongate", "penalty form, dt 0.5 ms",
         ("volume.mode='penalty'", "sim.timestep_s=0.0005"), None),
        ("shorten", "penalty form, dt 0.5 ms",
         ("volume.mode='penalty'", "sim.timestep_s=0.0005"), None),
    ]
    for name, what, ov, plan in cases:
        ctrl = Schedule(plan) if plan else None
        r = run_scenario(name, ov, ctrl)
        rows.append([name, what, f"{1000 * r['dt']:g} ms", f"{100 * r['max_err']:.2f} %",
                     f"{100 * r['final_err']:.2f} %", f"{100 * r['dl']:+.1f} %",
                     "yes" if r["diverged"] else "no"])
    table(["scenario", "variant", "dt", "max_volume_error", "at 2.5 s", "arm length change",
           "diverged"], rows)


# ------------------------------------------------------------------------------ (3) masses


def static_sag(n, buoyancy=True, duration=6.0, bend_damping=0.003):
    """Tip drop below the base of a horizontal single arm after settling, idle muscles.

    The default arm's bending mode is lightly damped (period ~2 s in water), so extra joint
    damping on the bend hinges (statics unchanged) and no drag are used to settle it."""
    from octomj.sim.simulation import Simulation

    ov = ["robot='arm'", f"arm.n_segments={n}", "hydrodynamics.enabled=false"]
    if not buoyancy:
        ov += ["buoyancy.enabled=false"]
    cfg = load_config(overrides=ov)
    model = build_model(cfg)
    for j in range(1, n + 1):
        for name in (nm.bend_u(1, j), nm.bend_v(1, j)):
            add_dof_damping(model, model.jnt_dofadr[model.joint(name).id], bend_damping)
    sim = Simulation(model, cfg)
    tip = model.body(nm.segment(1, n)).id
    base = model.body(nm.arm_base(1)).id
    sim.run(duration - 0.5)
    z1 = sim.data.xpos[base, 2] - sim.data.xpos[tip, 2]
    sim.run(0.5)
    z2 = sim.data.xpos[base, 2] - sim.data.xpos[tip, 2]
    return z2, abs(z2 - z1), cfg.arm.length_m


def section_mass():
    print("### (3) Lumped masses: static tip sag of a horizontal arm (idle, 6 s)\n")
    rows = []
    for buoy in (True,):
        sags = {}
        for n in (10, 20, 40):
            sag, drift, L = static_sag(n, buoy)
            sags[n] = sag
            rows.append(["water (g_e, Eq. 23)" if buoy else "no buoyancy (full g)", n,
                         f"{1000 * sag:.2f} mm", f"{100 * sag / L:.2f} %",
                         f"{1000 * drift:.3f} mm"])
        rows.append(["", "20 vs 40", f"{1000 * (sags[20] - sags[40]):+.3f} mm",
                     f"{100 * (sags[20] - sags[40]) / sags[40]:+.1f} % of the sag", ""])
    table(["gravity", "segments", "tip sag", "of arm length", "change over last 0.5 s"], rows)


# ------------------------------------------------------------------------------- (4) hydro


def section_hydro():
    cfg = load_config()
    h = cfg.hydrodynamics
    print("### (4a) Cross-flow coefficients (reference area 2 R̄ l)\n")
    rows = []
    for th in (0, 15, 30, 45, 60, 75, 90):
        s, c = math.sin(math.radians(th)), math.cos(math.radians(th))
        cd, cl = h.cf + h.cd90 * s**3, h.cd90 * s * s * c
        # paper: A_r = projected area normal to the flow: 2 R l sin(theta) + pi R^2 |cos(theta)|
        # (for a segment with R/l = 0.5, the default arm's mid segment ~ 7 mm / 12.5 mm)
        sp = segment_params(cfg)
        rbar = 0.5 * (sp.radii[10] + sp.radii[9])
        l = sp.h0[9]
        ar = 2 * rbar * l * s + math.pi * rbar**2 * abs(c)
        rows.append([th, f"{cd:.3f}", f"{cl:.3f}", f"{ar / (2 * rbar * l):.2f}"])
    table(["θ (deg)", "C_d", "C_l", "A_r(θ)/(2R̄l), segment 10"], rows)
    print(f"perpendicular/tangential drag at equal speed: {(h.cf + h.cd90) / h.cf:.0f}:1\n")

    # (4b) arm rotating rigidly about the joint at platform 1: plugin torque vs the integral
    # of distributed cross-flow drag along the arm (exact for a slender body)
    print("### (4b) Drag torque of a straight arm rotating rigidly (ω = 2 rad/s)\n")
    rows = []
    for n in (10, 20, 40):
        ov = ["robot='arm'", f"arm.n_segments={n}", "buoyancy.enabled=false", "gravity=0"]
        model = build_model(load_config(overrides=ov))
        model_off = build_model(load_config(overrides=ov + ["hydrodynamics.enabled=false"]))
        w = 2.0
        tq = []
        for mdl in (model, model_off):
            d = mujoco.MjData(mdl)
            d.qvel[mdl.jnt_dofadr[mdl.joint(nm.bend_u(1, 1)).id]] = w
            mujoco.mj_forward(mdl, d)
            tq.append(d.qfrc_passive[mdl.jnt_dofadr[mdl.joint(nm.bend_u(1, 1)).id]])
        torque = tq[0] - tq[1]
        sp = segment_params(load_config(overrides=ov))
        L = float(np.sum(sp.h0))
        s = np.linspace(sp.h0[0], L, 20001)  # distance from the pivot at platform 1
        z = s  # arc position from the base
        R = np.interp(z, np.concatenate([[0], np.cumsum(sp.h0)]), sp.radii)
        r = s - sp.h0[0]
        rho = cfg.water.density_kg_m3
        exact = -np.trapezoid(0.5 * rho * (h.cf + h.cd90) * 2 * R * (w * r) ** 2 * r, s)
        rows.append([n, f"{torque * 1e6:.2f}", f"{exact * 1e6:.2f}",
                     f"{100 * (torque / exact - 1):+.1f} %"])
    table(["segments", "plugin torque (µN·m)", "distributed drag integral (µN·m)", "difference"],
          rows)

    # one segment spinning about its own centroid: what the centroid-only model omits
    sp = segment_params(cfg)
    rho = cfg.water.density_kg_m3
    rows = []
    for j in (1, 10, 20):
        rbar, l = 0.5 * (sp.radii[j] + sp.radii[j - 1]), sp.h0[j - 1]
        # integral of 1/2 rho cd90 2R (w s)^2 s over s in [-l/2, l/2], both halves: w^2 rho cd90 R l^4/32
        t_missing = rho * h.cd90 * rbar * l**4 / 32.0
        rows.append([j, f"{t_missing * 1e9:.3f}"])
    print("Drag torque a segment spinning about its own centroid would feel (omitted), per "
          "(rad/s)²:\n")
    table(["segment", "omitted torque (nN·m per (rad/s)²)"], rows)

    # objects: quadratic drag at the centre of mass (hydrodynamics plugin), no added mass
    from octomj.config import ObjectConfig
    from octomj.model.scene import object_drag_area
    ob = ObjectConfig()
    r = ob.size_m[0]
    vol = 4 / 3 * math.pi * r**3
    drag = 0.5 * rho * object_drag_area(ob.shape, ob.size_m) * 1.0
    net_w = (ob.mass_kg - rho * vol) * 9.81
    print(f"Default object (sphere r = {1000 * r:.0f} mm, {ob.mass_kg} kg, V = {vol * 1e6:.1f} cm³): "
          f"drag at 1 m/s with C_d = 0.47 on pi r²: {drag:.3f} N (modelled); its weight in "
          f"water {net_w:.4f} N; terminal sinking speed "
          f"{math.sqrt(2 * net_w / (rho * object_drag_area(ob.shape, ob.size_m))):.3f} m/s. "
          f"Its added mass, {0.5 * rho * vol:.3f} kg (half the displaced water), is not "
          f"modelled: a thrown object decelerates {1 + 0.5 * rho * vol / ob.mass_kg:.2f}x "
          "faster here than it would.\n")


# ----------------------------------------------------------------------------- (6) suckers


def section_suckers():
    from octomj.sim.suckers import series, weld_solref

    cfg = load_config(overrides=["robot='arm'"])
    model = build_model(cfg)
    s, ob = cfg.suckers, load_config().objects
    from octomj.config import ObjectConfig
    o = ObjectConfig()
    print("### (6) Sucker weld: Eq. 25 series K, C vs what the weld realises\n")
    rows = []
    for dt in (0.001, 0.0025):
        for target in ("ground", "object"):
            for j in (1, 10, 18, 20):
                m_seg = float(model.body_mass[model.body(nm.segment(1, j)).id])
                if target == "ground":
                    K, C, me = s.stiffness_n_per_m, s.damping_n_s_per_m, m_seg
                else:
                    K = series(s.stiffness_n_per_m, o.stiffness_n_per_m)
                    C = series(s.damping_n_s_per_m, o.damping_n_s_per_m)
                    me = m_seg * o.mass_kg / (m_seg + o.mass_kg)
                # the weld's floor: 2 dt or suckers.min_timeconst_s (10 ms), as Suckers uses
                tau, zeta = weld_solref(K, C, me, max(dt, 0.5 * s.min_timeconst_s))
                # MuJoCo: reference acceleration -b v - k x with k = 1/(dmax^2 tau^2 zeta^2),
                # b = 2/(dmax tau); the solved acceleration is d times it (d = solimp impedance,
                # default 0.9 at zero violation, dmax = 0.95)
                dmin, dmax = 0.9, 0.95
                Kr = dmin * me / (dmax**2 * tau**2 * zeta**2)
                Cr = dmin * me * 2 / (dmax * tau)
                rows.append([f"{1000 * dt:g} ms", target, j, f"{1000 * m_seg:.2f} g",
                             f"{K:.0f}", f"{Kr:.0f}", f"{Kr / K:.3g}", f"{C:.0f}", f"{Cr:.3g}",
                             f"({tau:.4f}, {zeta:.3g})"])
    table(["dt", "target", "segment", "segment mass", "K Eq. 25 (N/m)", "K realised (N/m)",
           "ratio", "C Eq. 25 (N·s/m)", "C realised", "solref (τ, ζ)"], rows)
    del ob


# ------------------------------------------------------------------- (6) the reduced arm


def propagated_radii(sp, h):
    """The shared-platform map: R_0 fixed, each R_j solved from V_j = V_j0 given R_{j-1} and
    h_j (Eq. 20 as a quadratic in R_j); NaN from the first segment with no positive root."""
    r = np.full(sp.n + 1, np.nan)
    r[0] = sp.radii[0]
    for j in range(1, sp.n + 1):
        c = 3.0 * sp.volume0[j - 1] / (math.pi * h[j - 1])  # R^2 + R R_b + R_b^2 = c
        disc = 4.0 * c - 3.0 * r[j - 1] ** 2
        if not disc > 0.0:
            break
        root = 0.5 * (-r[j - 1] + math.sqrt(disc))
        if not root > 0.0:
            break
        r[j] = root
    return r


def section_radius():
    from octomj.controllers.cns import Gait, SwimGait  # noqa: F401

    cfg = load_config()
    sp = segment_params(cfg)
    print("### (7a) Radius map of the reduced arm: shared platforms against per segment\n")
    h = sp.h0.copy()
    h[0] *= 1.1  # segment 1 stretched by 10 %, every other strut at its nominal length
    prop = propagated_radii(sp, h) / sp.radii
    own = np.ones(sp.n + 1)
    own[1] = 1.0 / math.sqrt(1.1)  # per segment: only segment 1's radii change
    rows = [[j, f"{prop[j]:.4f}", f"{own[j]:.4f}"] for j in (1, 2, 3, 4, 10, 19, 20)]
    table(["platform j", "R_j/R_j0, shared platforms", "R_t/R_t0 of segment j, per segment"],
          rows)
    rng = np.random.default_rng(0)
    rows = []
    for spread in (0.05, 0.1, 0.2, 0.3):
        fail, worst = 0, 0.0
        for _ in range(2000):
            r = propagated_radii(sp, sp.h0 * rng.uniform(1 - spread, 1 + spread, sp.n))
            if np.isnan(r).any():
                fail += 1
            else:
                worst = max(worst, float(np.max(np.abs(r / sp.radii - 1.0))))
        rows.append([f"±{100 * spread:.0f} %", f"{100 * fail / 2000:.1f} %",
                     f"{100 * worst:.0f} %", f"{100 * (1 / math.sqrt(1 - spread) - 1):.1f} %"])
    table(["random strut strains", "shared: states with no radius", "shared: largest |R/R0 - 1|",
           "per segment: largest |R/R0 - 1|"], rows)

    print("### (7b) The radial piston's mass: kept at the nominal pose (default) or dropped\n")
    cases = {"kept": (), "dropped": ("muscles.radial.mass_kg=1e-9",)}
    res = {k: (run_scenario("elongate", ov, duration=0.5), run_scenario("elongate", ov),
               run_scenario("swim", ov)) for k, ov in cases.items()}
    rows = []
    for i, (what, key, scale, unit) in enumerate((
            ("elongate, arm length change at 0.5 s", "dl", 100, "%"),
            ("elongate, arm length change at 2.5 s", "dl", 100, "%"),
            ("swim, body displacement", "displacement", 1, "m"))):
        a, b = res["kept"][i][key] * scale, res["dropped"][i][key] * scale
        rows.append([what, f"{a:.6f} {unit}", f"{b:.6f} {unit}", f"{a - b:.2g} {unit}"])
    table(["", "M_r (dR/dh)^2 at h0 on the strut (default)", "dropped (M_r = 1e-9 kg)",
           "difference"], rows)


def section_forms():
    from octomj.scenarios import compute_metrics, load_scenario
    from octomj.tasks import headline_metric

    print("### (7c) Every scenario in both arm forms (seed 0, the default 2.5 ms step)\n")
    rows = []
    for name in ("reach", "fetch", "elongate", "shorten", "pick_throw", "crawl", "swim"):
        row = [name, headline_metric(name)]
        for mode in ("exact", "constraint"):
            sc = load_scenario(name, overrides=[f"volume.mode='{mode}'"])
            sim = sc.simulation(seed=0)
            t0 = time.perf_counter()
            sim.run(sc.duration_s)
            wall = time.perf_counter() - t0
            met = compute_metrics(sc, sim)
            value = "diverged" if met["diverged"] else f"{met[headline_metric(name)]:.4g}"
            row += [value, f"{100 * met['max_volume_error']:.2g} %", f"{sc.duration_s / wall:.1f}×"]
        rows.append(row)
    table(["scenario", "headline", "reduced arm", "max volume error", "real time",
           "radius joints + solver", "max volume error", "real time"], rows)


SECTIONS = {"tendons": section_tendons, "volume": section_volume, "mass": section_mass,
            "hydro": section_hydro, "suckers": section_suckers, "radius": section_radius,
            "forms": section_forms}

if __name__ == "__main__":
    import octomj  # noqa: F401  (loads the plugins)

    names = sys.argv[1:] or list(SECTIONS)
    for name in names:
        t0 = time.perf_counter()
        SECTIONS[name]()
        print(f"<!-- {name}: {time.perf_counter() - t0:.1f} s -->\n")
