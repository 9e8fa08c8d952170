"""Config -> MjSpec -> MJCF: the paper's robot (Figs. 2, 8) as a MuJoCo model.

Each segment j of arm m is the moving platform body ``arm{m}_seg{jj}``, placed at the end of
the previous one. Its joints, applied in this order, are the strut (slide along the base's z,
qpos = h), then the universal joint: ``bend_u`` about the platform's u (x) axis (beta) and
``bend_v`` about its v (y) axis (alpha), so ^{j-1}R_j = R_x(beta) R_y(alpha). In the
reduced arm (the default, ``volume.mode = 'exact'``) there is no radius joint: a segment's
radii follow from its strut, R = R0 sqrt(h0/h), and its radial actuator acts on the strut.
With radius joints a child body ``..._ring`` slides along x with qpos = R_t (the radial
piston) and the radial actuator drives a fixed tendon on it. The four longitudinal muscles
``..._long1..4`` sit at 0, 90, 180, 270 degrees: fixed tendons, Eq. 4 linearised in h,
alpha and beta (default), or spatial tendons between ring sites on the base (radius R_b)
and the platform (R_t). Masses: the segment's tissue rides on the platform body. What is
seen: each arm is one skin ``arm{m}_skin`` bound to its platforms (:mod:`octomj.model.skin`,
visual group 2); what collides: a capsule per segment (group 3).

The robot and the scene (floor, lights, cameras) are built by separate functions into one
spec; static parts are declared once in default classes, only what repeats is looped.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from . import naming as nm
from . import plugins
from .config import Config, check
from .version import __version__
from .model.params import (SegmentParams, added_mass, added_rotational_inertia, bend_damping_floor,
                           hinge_armature, radius_gradient0, segment_params)
from .model import mantle
from .model.skin import add_arm_skin
from .model.muscles import add_muscles, fixed_rest_length
from .model.scene import (ROBOT_BIT, ROBOT_COLLISION_CLASS, WORLD_BIT, add_objects, add_robot_contacts,
                    add_scene, object_drag_area)
from .model.damping import (add_dof_damping, damping_inertia_dt,  # noqa: F401 (API)
                           fold_damping_into_inertia, physical_armature)

VISUAL_GROUP, COLLISION_GROUP = 2, 3
VISUAL_RGBA = (0.85, 0.42, 0.33, 1.0)  # the arms' skin and the body
RING_MASS_FRACTION = 1e-3  # the ring body only carries the radius DOF; its inertia is armature
SUCKER_SOLREF = (0.005, 1.0)
# Impedance of the volume equality: near-hard (d = 0.9999) so muscle forces leave little
# violation: in steady state it scales with (1 - d) tau^2 (MuJoCo default 0.9-0.95 leaves
# ~10% volume error under full activation, 0.999 ~3% at a 2 ms step).
VOLUME_SOLIMP = (0.9999, 0.9999, 0.001, 0.5, 2.0)
# The bend hinges' limits: MuJoCo's default (0.02 s; d = 0.9-0.95) lets 5-10 % of a strong
# muscle's acceleration through a limit, and under random full activations a light segment
# went several radians past its limit (a 3-segment arm to a whole turn). A 5 ms time
# constant (2 steps of 2.5 ms; MuJoCo raises it to 2 dt at larger steps) and d up to 0.9999
# keep it within ~0.25 rad of the limit under the same actions (docs/model.md). The struts'
# limits are held the same way: at MuJoCo's default a sucker-held tip strut under bang-bang
# commands was crushed through zero length, where the reduced arm's radius R0 sqrt(h0/h)
# and the radial plugin's forces diverge.
BEND_LIMIT_SOLREF = (0.005, 1.0)
BEND_LIMIT_SOLIMP = (0.99, 0.9999, 0.001, 0.5, 2.0)

_SOLVERS = {"newton": mujoco.mjtSolver.mjSOL_NEWTON, "pgs": mujoco.mjtSolver.mjSOL_PGS,
            "cg": mujoco.mjtSolver.mjSOL_CG}
_INTEGRATORS = {
    "euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
    "rk4": mujoco.mjtIntegrator.mjINT_RK4,
}


def arm_base_frame(yaw_rad: float, pitch_rad: float) -> np.ndarray:
    """Rotation of an arm base (Eq. 28's ^C T_0): z out along the arm, x horizontal, y = z x x.

    The ventral side (suckers) is local -y: downwards for a horizontal arm.
    """
    z = np.array([math.cos(pitch_rad) * math.cos(yaw_rad),
                  math.cos(pitch_rad) * math.sin(yaw_rad), math.sin(pitch_rad)])
    x = np.array([-math.sin(yaw_rad), math.cos(yaw_rad), 0.0])
    y = np.cross(z, x)
    return np.column_stack([x, y, z])


def _quat(mat: np.ndarray) -> list[float]:
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(mat).ravel())
    return q.tolist()


def _add_defaults(spec: mujoco.MjSpec) -> dict[str, mujoco.MjsDefault]:
    main = spec.default
    main.geom.rgba = [0.85, 0.45, 0.35, 1.0]
    visual = spec.add_default("visual", main)
    visual.geom.contype = 0
    visual.geom.conaffinity = 0
    visual.geom.group = VISUAL_GROUP
    visual.geom.density = 0.0
    visual.geom.rgba = list(VISUAL_RGBA)
    collision = spec.add_default(ROBOT_COLLISION_CLASS, main)
    collision.geom.contype = ROBOT_BIT
    collision.geom.conaffinity = WORLD_BIT
    collision.geom.group = COLLISION_GROUP
    collision.geom.density = 0.0
    collision.geom.condim = 3
    collision.geom.friction = [1.0, 0.005, 0.0001]
    collision.geom.rgba = [0.4, 0.6, 0.9, 0.4]
    muscle = spec.add_default("muscle", main)
    muscle.actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_TRUE
    muscle.actuator.ctrlrange = [0.0, 1.0]
    muscle.tendon.rgba = [0.7, 0.1, 0.1, 1.0]
    muscle.tendon.width = 0.0005
    site = spec.add_default("ring", main)
    site.site.size = [0.0008, 0.0, 0.0]
    site.site.group = 4
    site.site.rgba = [0.9, 0.9, 0.2, 1.0]
    return {"visual": visual, "collision": collision, "muscle": muscle, "ring": site}


def _set_options(spec: mujoco.MjSpec, cfg: Config) -> None:
    spec.modelname = "octomj"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    opt = spec.option
    opt.timestep = cfg.sim.timestep_s
    opt.integrator = _INTEGRATORS[cfg.sim.integrator]
    opt.solver = _SOLVERS[cfg.sim.solver]
    jacobian = cfg.sim.jacobian
    if jacobian == "auto":
        jacobian = "dense" if cfg.n_arms == 1 else "sparse"
    opt.jacobian = (mujoco.mjtJacobian.mjJAC_DENSE if jacobian == "dense"
                    else mujoco.mjtJacobian.mjJAC_SPARSE)
    opt.gravity = [0.0, 0.0, -cfg.gravity]
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 720
    spec.visual.quality.shadowsize = 2048
    spec.stat.extent = cfg.arm.length_m * (2.5 if cfg.robot == "octopus" else 1.5)
    # where MuJoCo's free camera looks (dm_control's camera_id=-1, the interactive viewer):
    # the robot at its start, not the mean of the scene's bodies
    if cfg.robot == "octopus":
        center = [0.0, 0.0, cfg.body.height_m]
    else:
        a = cfg.single_arm
        axis = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))[:, 2]
        center = (np.asarray(a.base_pos_m) + 0.5 * cfg.arm.length_m * axis).tolist()
    spec.stat.center = center


def _add_arm(spec: mujoco.MjSpec, parent: mujoco.MjsBody, m: int, pos, rot: np.ndarray,
             sp: SegmentParams, cfg: Config, classes: dict) -> None:
    """One arm of n segments rooted at ``parent``, base frame at ``pos`` with rotation ``rot``."""
    mus = cfg.muscles
    angles = [0.5 * math.pi * k for k in range(4)]
    m_base = 0.5 * float(sp.mass[0])  # half of segment 1 (lumped masses, see below)
    base = parent.add_body(name=nm.arm_base(m), pos=list(pos), quat=_quat(rot), mass=m_base,
                           ipos=[0, 0, 0], explicitinertial=True,
                           inertia=[m_base * sp.radii[0] ** 2 / 2] * 3)
    # attachment sites of the spatial tendons (with fixed tendons they would only cost time:
    # MuJoCo places every site at every step)
    spatial = cfg.sim.tendon_model == "spatial"
    for i, th in zip(nm.LONGITUDINAL, angles if spatial else ()):
        base.add_site(name=nm.ring_site(m, 0, i), default=classes["ring"],
                      pos=[sp.radii[0] * math.cos(th), sp.radii[0] * math.sin(th), 0.0])
    spec.add_numeric(name=nm.base_radius(m), data=[float(sp.radii[0])])
    spec.add_numeric(name=nm.nominal_radii(m), data=[float(r) for r in sp.radii])
    spec.add_numeric(name=nm.nominal_struts(m), data=[float(h) for h in sp.h0])
    reduced = not cfg.radius_joints

    body = base
    for j in range(1, sp.n + 1):
        k = j - 1
        h, r_b, r_t = sp.h0[k], sp.radii[k], sp.radii[j]
        r_mean = 0.5 * (r_b + r_t)
        # lumped masses: platform j carries half of segment j and half of segment j + 1
        # (the arm base keeps half of segment 1), as a slice of tissue of radius R_t
        mass = float(0.5 * (sp.mass[k] + (sp.mass[j] if j < sp.n else 0.0)))
        half_len = 0.5 * float(h + (sp.h0[j] if j < sp.n else 0.0))
        inertia_r = mass * (3 * r_t**2 + half_len**2) / 12.0
        slice_inertia = inertia_r + added_rotational_inertia(cfg, r_t, half_len)  # transverse
        water = added_mass(cfg, r_t, half_len)
        body = body.add_body(
            name=nm.segment(m, j), pos=[0.0, 0.0, float(h)], mass=mass + water,
            ipos=[0.0, 0.0, 0.0], inertia=[slice_inertia] * 2 + [0.5 * mass * r_t**2],
            explicitinertial=True,
        )
        if water > 0.0:  # the added water moves with the segment but weighs nothing
            body.gravcomp = water / (mass + water)
        strut, bend = _platform_passive(sp, k, j, cfg.sim.tendon_model == "fixed", reduced,
                                        cfg.volume.radial_forces == "linear")
        floor = bend_damping_floor(sp, k, j, mus.max_curvature_rate_rad_m_s)
        bend = (bend[0], bend[1] + floor,
                bend[2] + hinge_armature(cfg, sp, k, r_mean, slice_inertia))
        _add_piston(body, nm.strut(m, j), [0, 0, 1], h, *strut, mus.strut_range,
                    solref=BEND_LIMIT_SOLREF, solimp=BEND_LIMIT_SOLIMP)
        for name, axis in ((nm.bend_u(m, j), [1, 0, 0]), (nm.bend_v(m, j), [0, 1, 0])):
            body.add_joint(name=name, type=mujoco.mjtJoint.mjJNT_HINGE, axis=axis,
                           limited=mujoco.mjtLimited.mjLIMITED_TRUE,
                           range=[-mus.bend_limit_rad, mus.bend_limit_rad],
                           stiffness=[bend[0], 0, 0], damping=[bend[1], 0, 0],
                           armature=bend[2], solref_limit=list(BEND_LIMIT_SOLREF),
                           solimp_limit=list(BEND_LIMIT_SOLIMP))
        if not reduced:
            ring = body.add_body(
                name=nm.ring(m, j), mass=RING_MASS_FRACTION * mass, ipos=[0, 0, 0],
                inertia=[max(RING_MASS_FRACTION * inertia_r, 1e-12)] * 3,
                explicitinertial=True,
            )
            _add_piston(ring, nm.radius(m, j), [1, 0, 0], r_t, sp.radial_rest[k],
                        sp.radial_stiffness[k], sp.radial_damping[k], sp.radial_mass[k],
                        mus.radius_range)
        for i, th in zip(nm.LONGITUDINAL, angles if spatial else ()):
            body.add_site(name=nm.ring_site(m, j, i), default=classes["ring"],
                          pos=[r_t * math.cos(th), r_t * math.sin(th), 0.0])
        s_height = cfg.suckers.height_fraction * r_mean
        sucker_pos = [0.0, -(r_mean + s_height), -0.5 * h]  # the tip of the sucker, mid-segment
        body.add_site(name=nm.sucker(m, j), pos=sucker_pos,
                      size=[0.35 * r_mean, 0, 0], group=4, rgba=[0.95, 0.85, 0.8, 1])
        body.add_geom(name=nm.collision(m, j), default=classes["collision"],
                      type=mujoco.mjtGeom.mjGEOM_CAPSULE, size=[r_mean, 0, 0],
                      fromto=[0, 0, -h, 0, 0, 0])
        add_muscles(spec, m, j, k, sp, cfg, classes)
        # Eq. 25 is a force at the sucker, no torque: a connect (ball joint) anchored at the
        # sucker point. data = [anchor (body1 frame), anchor (body2 frame)]; the second is
        # written at activation time (suckers.py), so that nothing jumps
        point = spec.add_equality(
            name=nm.sucker(m, j), type=mujoco.mjtEq.mjEQ_CONNECT,
            objtype=mujoco.mjtObj.mjOBJ_BODY, name1=nm.segment(m, j), name2="world",
            active=False, solref=list(SUCKER_SOLREF),
        )
        data = np.array(point.data)
        data[0:6] = sucker_pos + sucker_pos
        point.data = data.tolist()
    add_arm_skin(spec, m, sp, VISUAL_GROUP, VISUAL_RGBA)


def _platform_passive(sp: SegmentParams, k: int, j: int, fold: bool, reduced: bool = False,
                      linear_radial: bool = False):
    """Passive values of the strut, (rest, K, C, M), and of each bend hinge, (K, C, M).

    In the reduced arm the radial piston moves with the strut, Rdot = g hdot: its damping
    and mass at the nominal pose, C_r g0^2 and M_r g0^2, join the strut's (the octomj.radial
    plugin adds the damping's change with h, and the radial spring). With
    ``linear_radial`` (no plugin) the radial spring joins too, linearised at the nominal
    pose: K_r g0^2 about the strut length where g0 (h - h0) = R_o - R_t0.

    With fixed tendons (Eq. 4 linearised, moment arms R cos(th), R sin(th) at th = 0, 90,
    180, 270 deg) the four longitudinal muscles' springs, dampers and piston masses sum
    exactly to diagonal joint terms: 4 K_l on the strut (rest lengths combined) and
    2 K_l R^2 on each bend hinge (rest 0), the cross terms cancelling; likewise for C_l and
    M_l. They are put there (the tendons keep only the muscle forces): the same equations,
    but damping on joints alone is what MuJoCo's integrators treat implicitly at least cost.
    Spatial tendons are not linear in the joints and keep their own passive terms.
    """
    rest, ks, cs, ms = (float(sp.strut_rest[k]), float(sp.strut_stiffness[k]),
                        float(sp.strut_damping[k]), float(sp.strut_mass[k]))
    if reduced:
        g0 = radius_gradient0(sp, k)
        cs += g0 * g0 * float(sp.radial_damping[k])
        ms += g0 * g0 * float(sp.radial_mass[k])
        if linear_radial:
            kr = g0 * g0 * float(sp.radial_stiffness[k])
            h_rest = float(sp.h0[k]) + (float(sp.radial_rest[k]) - float(sp.radii[j])) / g0
            if ks + kr > 0.0:
                rest = (ks * rest + kr * h_rest) / (ks + kr)
            ks += kr
    if not fold:
        return (rest, ks, cs, ms), (0.0, 0.0, 0.0)
    kl, cl, ml = (float(sp.long_stiffness[k]), float(sp.long_damping[k]),
                  float(sp.long_mass[k]))
    k_total = ks + 4.0 * kl
    if k_total > 0.0:
        rest = (ks * rest + 4.0 * kl * fixed_rest_length(sp, k, j)) / k_total
    r2 = 2.0 * float(sp.radii[j]) ** 2
    return (rest, k_total, cs + 4.0 * cl, ms + 4.0 * ml), (r2 * kl, r2 * cl, r2 * ml)


def _add_piston(body, name, axis, nominal, rest, stiffness, damping, mass, limits,
                solref=None, solimp=None) -> None:
    """A piston of Eqs. 11/15 as a slide joint: qpos is its length (ref = nominal), spring
    K_s to the rest length, damping C_v, piston mass M as armature, range as fractions
    (limits held with ``solref``/``solimp``, MuJoCo's defaults if None)."""
    lo, hi = limits
    extra = {} if solref is None else {"solref_limit": list(solref),
                                       "solimp_limit": list(solimp)}
    body.add_joint(**extra,
        name=name, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis, ref=float(nominal),
        springref=float(rest), stiffness=[float(stiffness), 0, 0],
        damping=[float(damping), 0, 0], armature=float(mass),
        limited=mujoco.mjtLimited.mjLIMITED_TRUE, range=[lo * nominal, hi * nominal],
    )


def _add_volume_constraints(spec, m, sp: SegmentParams, cfg: Config) -> None:
    """Constant volume through the solver: a joint equality h - h0 = P(R_t - R_t0) per segment.

    Eq. 20 with the base radius in its nominal ratio rho = R_b0/R_t0 to the platform radius
    gives h = 3 V0 / (pi R_t^2 (1 + rho + rho^2)); for the first segment R_b is the fixed arm
    base radius, h = 3 V0 / (pi (R_t^2 + R_t R_b + R_b^2)). A quartic P fits either within
    0.4% for R_t in [0.8, 1.25] R_t0 (1.2% at the ends of [0.7, 1.5], the default radius range).
    Two forms (``volume.constraint_form``):

    - ``both_radii`` (default, segments 2..n): a tendon equality h = P(R_t + c R_b), first-order
      exact in both radii. To first order it leaves the alternating radius mode
      R_j = R + (-1)^j e free along the chain; the radial springs hold it (params.py).
    - ``own_radius``: a joint equality h = P(R_t), each segment's own radius only (segment 1
      always, its base ring being fixed). No free mode, but where neighbouring radii change
      unequally the ratio moves and the volume is off by that change.

    Either way the reported volume error (from qpos, Eq. 20) measures what is left.
    """
    timeconst = cfg.volume.constraint_timeconst_s or 2.0 * cfg.sim.timestep_s
    lo, hi = cfg.muscles.radius_range
    for j in range(1, sp.n + 1):
        k = j - 1
        r0, rb0, v0 = sp.radii[j], sp.radii[k], sp.volume0[k]
        if j == 1:
            h_of = lambda r: 3 * v0 / (math.pi * (r * r + r * rb0 + rb0 * rb0))  # noqa: E731
        else:
            rho = rb0 / r0
            h_of = lambda r: 3 * v0 / (math.pi * r * r * (1 + rho + rho * rho))  # noqa: E731
        x = np.linspace((lo - 1.0) * r0, (hi - 1.0) * r0, 400)
        y = h_of(r0 + x) - h_of(r0)
        basis = np.column_stack([x**p for p in range(1, 5)])
        # relative least squares: weight by 1/h so the fit is uniform in relative error
        w = 1.0 / h_of(r0 + x)
        coef, *_ = np.linalg.lstsq(basis * w[:, None], y * w, rcond=None)
        if j == 1 or cfg.volume.constraint_form == "own_radius":
            eq = spec.add_equality(
                name=nm.volume(m, j), type=mujoco.mjtEq.mjEQ_JOINT,
                objtype=mujoco.mjtObj.mjOBJ_JOINT, name1=nm.strut(m, j),
                name2=nm.radius(m, j), solref=[timeconst, 1.0], solimp=list(VOLUME_SOLIMP),
            )
        else:
            # first-order exact in both radii: s = R_t + c R_b with c = dV/dR_b / dV/dR_t at
            # the nominal pose; P fitted along uniform scaling (x = s - s0 = (1 + c rho) dR_t)
            c = (r0 + 2 * rb0) / (2 * r0 + rb0)
            th = spec.add_tendon(name=nm.volume(m, j) + "_h")
            th.wrap_joint(nm.strut(m, j), 1.0)
            ts = spec.add_tendon(name=nm.volume(m, j) + "_s")
            ts.wrap_joint(nm.radius(m, j), 1.0)
            ts.wrap_joint(nm.radius(m, j - 1), float(c))
            coef = coef / (1.0 + c * rb0 / r0) ** np.arange(1, 5)
            eq = spec.add_equality(
                name=nm.volume(m, j), type=mujoco.mjtEq.mjEQ_TENDON,
                objtype=mujoco.mjtObj.mjOBJ_TENDON, name1=th.name, name2=ts.name,
                solref=[timeconst, 1.0], solimp=list(VOLUME_SOLIMP),
            )
        data = np.zeros(len(eq.data))
        data[1:5] = coef
        eq.data = data.tolist()


def add_robot(spec: mujoco.MjSpec, cfg: Config, buoyant: dict[str, float] | None = None) -> None:
    """The octopus (eight arms on a free body, Eqs. 26-28) or a single arm on a fixed base."""
    sp = segment_params(cfg)
    classes = _add_defaults(spec)
    if cfg.robot == "octopus":
        b = cfg.body
        volume = 4.0 / 3.0 * math.pi * b.radius_m**3
        mass = b.mass_kg if b.mass_kg is not None else b.density_kg_m3 * volume
        inertia = b.inertia_kg_m2 if b.inertia_kg_m2 is not None else 0.4 * mass * b.radius_m**2
        root = spec.worldbody.add_body(name=nm.BODY, pos=[0, 0, b.height_m], mass=mass,
                                       ipos=[0, 0, 0],
                                       inertia=[inertia] * 3, explicitinertial=True)
        root.add_freejoint(name=nm.BODY_FREE)
        root.add_geom(name="body_visual", default=classes["visual"],
                      type=mujoco.mjtGeom.mjGEOM_ELLIPSOID,
                      size=[b.radius_m, b.radius_m, 1.15 * b.radius_m],
                      rgba=[0.8, 0.4, 0.32, 1])
        root.add_geom(name="body_collision", default=classes["collision"],
                      type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[b.radius_m, 0, 0])
        root.add_site(name=nm.MOUTH_SITE, pos=[0, 0, -b.radius_m], size=[0.004, 0, 0],
                      group=4, rgba=[0.2, 0.1, 0.1, 1])
        for m in range(1, cfg.n_arms + 1):
            yaw = math.radians(cfg.arms.yaw_deg[m - 1])
            pitch = math.radians(cfg.arms.pitch_deg[m - 1])
            rot = arm_base_frame(yaw, pitch)
            _add_arm(spec, root, m, b.radius_m * rot[:, 2], rot, sp, cfg, classes)
        if cfg.mantle.enabled:  # after the arms: their elements keep their indices
            _add_mantle(spec, root, cfg, classes, mass)
        extra = {nm.BODY: volume}
    else:
        a = cfg.single_arm
        rot = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))
        _add_arm(spec, spec.worldbody, 1, a.base_pos_m, rot, sp, cfg, classes)
        extra = {}
    extra.update(buoyant or {})
    if cfg.radius_joints and cfg.volume.mode in ("constraint", "both"):
        for m in range(1, cfg.n_arms + 1):
            _add_volume_constraints(spec, m, sp, cfg)
    spec.add_key(name=nm.HOME_KEY)
    drag = {o.name: object_drag_area(o.shape, o.size_m, o.drag_coefficient)
            for o in cfg.objects}
    plugins.attach(spec, cfg, extra, {k: v for k, v in drag.items() if v > 0.0})


def _add_mantle(spec, root, cfg: Config, classes, mass: float) -> None:
    """The mantle and funnel on the body, their mass taken from the body's so that the
    robot's mass and centre of mass stay those of the body without them."""
    mantle.check(cfg)
    moved = mantle.add_mantle(spec, root, cfg, classes)
    funnel = spec.body(nm.FUNNEL)
    # the funnel's centre of mass below the body's centre: the body's own moves up to match
    below = -(funnel.pos[2] + funnel.ipos[2]) * mantle.FUNNEL_MASS_KG
    root.mass = mass - moved
    root.ipos = [0.0, 0.0, below / root.mass]


def build_spec(cfg: Config | None = None) -> mujoco.MjSpec:
    """The full model (scene + robot) as an MjSpec; pure function of the configuration.

    The robot's geoms collide by their collision bits here, so that a geom added to the
    spec touches the robot as its bits say; :func:`finish_spec` (what octomj's own builds
    do before compiling) lists the contacts as pairs."""
    cfg = check(cfg or Config())
    spec = mujoco.MjSpec()
    _set_options(spec, cfg)
    add_scene(spec, cfg)
    add_robot(spec, cfg, add_objects(spec, cfg))
    if cfg.sim.damping_in_inertia():
        fold_damping_into_inertia(spec, cfg.sim.timestep_s)
    return spec


def finish_spec(spec: mujoco.MjSpec, cfg: Config) -> mujoco.MjSpec:
    """What octomj does to a spec once it holds every geom, before compiling it: with
    ``sim.contacts = "pairs"`` the robot's contacts become explicit pairs
    (:func:`octomj.model.scene.add_robot_contacts`)."""
    if cfg.sim.contacts == "pairs":
        add_robot_contacts(spec)
    return spec


def to_xml(cfg: Config | None = None) -> str:
    """The MJCF text of the model (MuJoCo writes 6 significant digits), with a comment at
    its top saying what a MuJoCo host needs to load it."""
    cfg = cfg or Config()
    spec = finish_spec(build_spec(cfg), cfg)
    spec.compile()  # validates, and resolves derived attributes before writing
    return spec_xml(spec)


def spec_xml(spec: mujoco.MjSpec) -> str:
    """``spec.to_xml()`` with the :func:`loading_note` in front (compile the spec first)."""
    return loading_note(spec) + spec.to_xml()


def loading_note(spec: mujoco.MjSpec) -> str:
    """An XML comment: which engine plugins the model uses and how to load them."""
    used = sorted({p.plugin_name for p in spec.plugins})
    if not used:
        return (f"<!-- Written by octomj {__version__}. It uses no engine plugins: any "
                "MuJoCo host loads it as it is. -->\n")
    return (f"<!-- Written by octomj {__version__}. It uses the MuJoCo engine plugins "
            f"{', '.join(used)} from octomj's plugin library. Register them before loading "
            "it: in Python `import octomj`, or in any MuJoCo host "
            "mujoco.mj_loadPluginLibrary(PATH) with the PATH that `octomj plugins` prints "
            "(for MuJoCo's simulate program, copy that file into its plugin folder). -->\n")


def build_model(cfg: Config | None = None) -> mujoco.MjModel:
    """The compiled model, compiled from its own MJCF text so that the file a run writes
    (``model.xml``) is exactly the model it simulated, to the last digit."""
    return mujoco.MjModel.from_xml_string(to_xml(cfg))
