"""Plain-numpy reference for the octomj force plugins (Eqs. 18-24, 26).

Written independently of the C code: segment topology from names, point velocities and
generalized forces through ``mujoco.mj_jac`` (J^T f) rather than cvel/cdof, parameters
straight from a :class:`octomj.config.Config`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np


@dataclass
class Segment:
    body: int
    pbody: int
    strut_q: int
    strut_v: int
    rad_q: int
    rad_v: int
    rb_q: int | None
    rb_v: int | None
    rb_const: float
    long_act: list[int] = field(default_factory=list)
    long_ten: list[int] = field(default_factory=list)
    radial_act: int = -1
    # the reduced arm (rad_q None): nominal strut and radii, R = R0 sqrt(h0 / h)
    h0: float = 0.0
    rt0: float = 0.0
    rb0: float = 0.0
    index: int = 0  # segment number over all arms, base first (plugin attribute order)


def _id(m, obj, name):
    return mujoco.mj_name2id(m, obj, name)


def topology(m: mujoco.MjModel) -> list[Segment]:
    segs = []
    for a in range(1, 9):
        if _id(m, mujoco.mjtObj.mjOBJ_BODY, f"arm{a}_seg01") < 0:
            break
        rb = float(m.numeric(f"arm{a}_base_radius").data[0])
        prev = m.body(f"arm{a}_base").id
        prev_q = prev_v = None
        j = 1
        while _id(m, mujoco.mjtObj.mjOBJ_BODY, f"arm{a}_seg{j:02d}") >= 0:
            name = f"arm{a}_seg{j:02d}"
            js = m.joint(name + "_strut")
            if _id(m, mujoco.mjtObj.mjOBJ_JOINT, name + "_radius") >= 0:
                jr = m.joint(name + "_radius")
                rad_q, rad_v, nominal = int(jr.qposadr[0]), int(jr.dofadr[0]), {}
            else:
                r0 = m.numeric(f"arm{a}_nominal_radii").data
                nominal = dict(h0=float(m.numeric(f"arm{a}_nominal_struts").data[j - 1]),
                               rt0=float(r0[j]), rb0=float(r0[j - 1]))
                rad_q = rad_v = None
            seg = Segment(
                body=m.body(name).id, pbody=prev,
                strut_q=int(js.qposadr[0]), strut_v=int(js.dofadr[0]),
                rad_q=rad_q, rad_v=rad_v, index=len(segs), **nominal,
                rb_q=prev_q, rb_v=prev_v, rb_const=rb,
                long_act=[_id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{name}_long{i}") for i in range(1, 5)],
                long_ten=[_id(m, mujoco.mjtObj.mjOBJ_TENDON, f"{name}_long{i}") for i in range(1, 5)],
                radial_act=_id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, f"{name}_radial"),
            )
            segs.append(seg)
            prev, prev_q, prev_v = seg.body, seg.rad_q, seg.rad_v
            j += 1
    return segs


def radii(seg: Segment, qpos) -> tuple[float, float]:
    if seg.rad_q is None:  # volume-keeping: V = V0 when both radii scale by sqrt(h0 / h)
        s = math.sqrt(seg.h0 / qpos[seg.strut_q])
        return seg.rt0 * s, seg.rb0 * s
    rt = qpos[seg.rad_q]
    rb = qpos[seg.rb_q] if seg.rb_q is not None else seg.rb_const
    return float(rt), float(rb)


def volume(seg: Segment, qpos) -> float:
    rt, rb = radii(seg, qpos)
    return math.pi * qpos[seg.strut_q] * (rt * rt + rt * rb + rb * rb) / 3.0


def _jac(m, d, point, body):
    jp = np.zeros((3, m.nv))
    jr = np.zeros((3, m.nv))
    mujoco.mj_jac(m, d, jp, jr, np.asarray(point, float), body)
    return jp, jr


def point_velocity(m, d, point, body) -> np.ndarray:
    jp, _ = _jac(m, d, point, body)
    return jp @ d.qvel


def apply_force(m, d, qfrc, body, force, point, torque=None):
    jp, jr = _jac(m, d, point, body)
    qfrc += jp.T @ np.asarray(force, float)
    if torque is not None:
        qfrc += jr.T @ np.asarray(torque, float)


def apply_segment_force(m, d, qfrc, seg, force):
    """A force at the centroid c = (p0 + p1)/2, which moves as the mean of the two ends:
    its generalized force is (J_p0 + J_p1)^T F / 2."""
    apply_force(m, d, qfrc, seg.pbody, 0.5 * force, d.xpos[seg.pbody].copy())
    apply_force(m, d, qfrc, seg.body, 0.5 * force, d.xpos[seg.body].copy())


def coefficients(hyd, sin_t: float, cos_t: float) -> tuple[float, float]:
    if hyd.table_theta_deg:
        th = math.degrees(math.atan2(sin_t, cos_t))
        return (float(np.interp(th, hyd.table_theta_deg, hyd.table_cd)),
                float(np.interp(th, hyd.table_theta_deg, hyd.table_cl)))
    return hyd.cf + hyd.cd90 * sin_t**3, hyd.cd90 * sin_t**2 * cos_t


def segment_flow_forces(m, d, cfg, seg: Segment):
    """(drag, lift, centroid, relative velocity U, axis e, area A) of one segment."""
    p0, p1 = d.xpos[seg.pbody].copy(), d.xpos[seg.body].copy()
    c = 0.5 * (p0 + p1)
    axis = p1 - p0
    length = np.linalg.norm(axis)
    e = axis / length
    U = 0.5 * (point_velocity(m, d, p0, seg.pbody) + point_velocity(m, d, p1, seg.body))
    U = U - np.asarray(cfg.water.current_m_s, float)
    rt, rb = radii(seg, d.qpos)
    A = 2.0 * 0.5 * (rt + rb) * length
    zero = np.zeros(3)
    speed = np.linalg.norm(U)
    if speed < 1e-12:
        return zero, zero, c, U, e, A
    u = U / speed
    cos_t = abs(u @ e)
    sin_t = np.linalg.norm(np.cross(u, e))
    cd, cl = coefficients(cfg.hydrodynamics, sin_t, cos_t)
    rho = cfg.water.density_kg_m3
    drag = -0.5 * rho * cd * A * speed * U
    lv = (u @ e) * e - cos_t**2 * u
    ln = np.linalg.norm(lv)
    lift = 0.5 * rho * cl * A * speed**2 * lv / ln if ln > 1e-12 else zero
    return drag, lift, c, U, e, A


def hydrodynamics_qfrc(m, d, cfg) -> np.ndarray:
    qfrc = np.zeros(m.nv)
    for seg in topology(m):
        drag, lift, c, *_ = segment_flow_forces(m, d, cfg, seg)
        apply_segment_force(m, d, qfrc, seg, drag + lift)
    b = _id(m, mujoco.mjtObj.mjOBJ_BODY, "body")
    if b >= 0:
        pc = d.xipos[b].copy()
        v = point_velocity(m, d, pc, b)
        _, jr = _jac(m, d, pc, b)
        omega = jr @ d.qvel
        force = -cfg.body.linear_damping_n_s_per_m * (v - np.asarray(cfg.water.current_m_s))
        torque = -cfg.body.angular_damping_n_m_s * omega
        apply_force(m, d, qfrc, b, force, pc, torque)
    return qfrc


def buoyancy_qfrc(m, d, cfg, extra: dict[str, float] | None = None) -> np.ndarray:
    qfrc = np.zeros(m.nv)
    rho = cfg.water.density_kg_m3
    g = np.array(m.opt.gravity)
    for seg in topology(m):
        apply_segment_force(m, d, qfrc, seg, -rho * volume(seg, d.qpos) * g)
    for name, vol in (extra or {}).items():
        b = m.body(name).id
        apply_force(m, d, qfrc, b, -rho * vol * g, d.xipos[b].copy())
    return qfrc


def actuator_force(m, d, a: int) -> float:
    if a < 0:
        return 0.0
    if m.actuator_dyntype[a] != mujoco.mjtDyn.mjDYN_NONE:
        x = d.act[m.actuator_actadr[a] + m.actuator_actnum[a] - 1]
    else:
        x = d.ctrl[a]
        if m.actuator_ctrllimited[a]:
            x = np.clip(x, *m.actuator_ctrlrange[a])
    return float(m.actuator_gainprm[a, 0] * x)


def tendon_jacobian(m, d) -> np.ndarray:
    J = np.zeros((m.ntendon, m.nv))
    for t in range(m.ntendon):
        adr, nnz = m.ten_J_rowadr[t], m.ten_J_rownnz[t]
        J[t, m.ten_J_colind[adr:adr + nnz]] = d.ten_J[adr:adr + nnz]
    return J


def isovolume_qfrc(m, d, cfg) -> np.ndarray:
    vol = cfg.volume
    qfrc = np.zeros(m.nv)
    J = tendon_jacobian(m, d)
    q0, q = m.qpos0, d.qpos
    for seg in topology(m):
        V0, V = volume(seg, q0), volume(seg, q)
        rt, rb = radii(seg, q)
        h = q[seg.strut_q]
        e = (V0 - V) / V0
        gk = -vol.bulk_modulus_pa / V0 * (V - V0)
        qfrc[seg.strut_v] += gk * math.pi * (rt * rt + rt * rb + rb * rb) / 3
        qfrc[seg.rad_v] += gk * math.pi * h * (2 * rt + rb) / 3
        if seg.rb_v is not None:
            qfrc[seg.rb_v] += gk * math.pi * h * (rt + 2 * rb) / 3
        xi = vol.k_l * abs(actuator_force(m, d, seg.radial_act)) * e
        for t in seg.long_ten:
            if t >= 0:
                qfrc += J[t] * xi
        total = sum(actuator_force(m, d, a) for a in seg.long_act)
        qfrc[seg.rad_v] += vol.k_r * abs(total) * e
    return qfrc


def radial_qfrc(m, d, cfg) -> np.ndarray:
    """The reduced arm's radial piston on the strut by virtual work, Q = F dR_t/dh, less
    the nominal part MuJoCo applies itself (actuator gear and joint damping at h0)."""
    from octomj.model.params import segment_params

    sp = segment_params(cfg)
    qfrc = np.zeros(m.nv)
    for seg in topology(m):
        k = seg.index % sp.n
        h, hdot = d.qpos[seg.strut_q], d.qvel[seg.strut_v]
        rt, _ = radii(seg, d.qpos)
        # dR_t/dh by a central difference of the radius map
        eps = 1e-5 * h  # truncation ~eps^2, rounding ~1e-16/eps: both < 1e-10
        q = d.qpos.copy()
        q[seg.strut_q] = h + eps
        up = radii(seg, q)[0]
        q[seg.strut_q] = h - eps
        g = (up - radii(seg, q)[0]) / (2 * eps)
        g0 = -0.5 * seg.rt0 / seg.h0
        force = (actuator_force(m, d, seg.radial_act)
                 - sp.radial_stiffness[k] * (rt - sp.radial_rest[k]) - sp.radial_damping[k] * g * hdot)
        qfrc[seg.strut_v] += force * g
        # MuJoCo's part: gear g0 on the actuator, damping C g0^2 on the joint
        qfrc[seg.strut_v] -= actuator_force(m, d, seg.radial_act) * g0
        qfrc[seg.strut_v] += sp.radial_damping[k] * g0 * g0 * hdot
    return qfrc


def plugin_qfrc(m, d, cfg, extra: dict[str, float] | None = None) -> np.ndarray:
    """Sum of the forces of every plugin ``cfg`` enables."""
    q = np.zeros(m.nv)
    if cfg.volume.mode == "exact":
        q += radial_qfrc(m, d, cfg)
    if cfg.hydrodynamics.enabled:
        q += hydrodynamics_qfrc(m, d, cfg)
    if cfg.buoyancy.enabled:
        q += buoyancy_qfrc(m, d, cfg, extra)
    if cfg.volume.mode in ("penalty", "both"):
        q += isovolume_qfrc(m, d, cfg)
    return q
