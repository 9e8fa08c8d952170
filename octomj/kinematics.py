"""Arm kinematics from a state, without stepping: Eqs. 1-6, 20 and 28.

A segment's platform frame B sits at p = [0, 0, h] in its base frame A and is rotated by
the universal joint, ^A R_B = R_x(beta) R_y(alpha) (``bend_u`` = beta about u = x first,
then ``bend_v`` = alpha about v = y), matching the joint order of the MuJoCo model.
Longitudinal muscle i is anchored at angle theta_i = (i - 1) * 90 deg on the base ring
(radius R_b) and on the platform ring (radius R_t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from . import naming as nm
from .config import load_config
from .mjcf_builder import arm_base_frame, build_model
from .model.params import frustum_volume

RING_ANGLES = np.array([0.0, 0.5, 1.0, 1.5]) * math.pi


def rot_x(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_y(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def homogeneous(rot: np.ndarray, pos) -> np.ndarray:
    t = np.eye(4)
    t[:3, :3] = rot
    t[:3, 3] = pos
    return t


def platform_rotation(alpha: float, beta: float) -> np.ndarray:
    """^A R_B of Eq. 2."""
    return rot_x(beta) @ rot_y(alpha)


def segment_transform(h: float, alpha: float, beta: float) -> np.ndarray:
    """^{j-1}T_j of Eq. 5."""
    return homogeneous(platform_rotation(alpha, beta), [0.0, 0.0, h])


def chain_transforms(h, alpha, beta) -> np.ndarray:
    """(n+1, 4, 4): ^0T_j for j = 0..n (Eq. 6); entry 0 is the identity (the arm base)."""
    n = len(h)
    out = np.empty((n + 1, 4, 4))
    out[0] = np.eye(4)
    for j in range(n):
        out[j + 1] = out[j] @ segment_transform(h[j], alpha[j], beta[j])
    return out


def ring_points(radius: float) -> np.ndarray:
    """(4, 3): attachment points of the four longitudinal muscles on a ring."""
    return np.column_stack([radius * np.cos(RING_ANGLES), radius * np.sin(RING_ANGLES),
                            np.zeros(4)])


def muscle_vectors(h: float, alpha: float, beta: float, r_base: float, r_top: float):
    """(4, 3): d_i = p + ^A R_B ^B b_i - a_i (Eqs. 1-3), in the base frame A."""
    p = np.array([0.0, 0.0, h])
    b = ring_points(r_top) @ platform_rotation(alpha, beta).T
    return p + b - ring_points(r_base)


def muscle_lengths(h, alpha, beta, r_base, r_top) -> np.ndarray:
    """(4,): L_i of Eq. 4. The paper writes d_i^T d_i; the length is its square root."""
    d = muscle_vectors(h, alpha, beta, r_base, r_top)
    return np.sqrt(np.einsum("ij,ij->i", d, d))


def segment_volumes(h, r_top, r_base) -> np.ndarray:
    """Eq. 20 for every segment; r_base[j] = r_top[j-1] along an arm."""
    return frustum_volume(np.asarray(h), np.asarray(r_top), np.asarray(r_base))


def base_transform(yaw_rad: float, pitch_rad: float, body_radius: float) -> np.ndarray:
    """^C T_{0,m} of Eq. 28: arm base on the body surface at yaw psi_m, pitch phi_m."""
    rot = arm_base_frame(yaw_rad, pitch_rad)
    return homogeneous(rot, body_radius * rot[:, 2])


def body_transform(pos, quat) -> np.ndarray:
    """^G T_C(X, Phi): the body pose in the world frame."""
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, dtype=float))
    return homogeneous(mat.reshape(3, 3), pos)


def world_transforms(body_T: np.ndarray, base_T: np.ndarray, h, alpha, beta) -> np.ndarray:
    """(n+1, 4, 4): ^G T_{j,m} = ^G T_C ^C T_{0,m} ^0 T_{1,m} ... (Eq. 28)."""
    return np.einsum("ab,jbc->jac", body_T @ base_T, chain_transforms(h, alpha, beta))


# ----------------------------------------------------------------------- reading a state


@dataclass(frozen=True)
class ArmIndex:
    """qpos addresses of one arm's joints in a compiled model, and its nominal geometry.

    ``radius`` holds the radius joints' qpos addresses, or is None in the reduced arm,
    whose radii follow from the struts (:meth:`radii`)."""

    arm: int
    strut: np.ndarray
    bend_u: np.ndarray
    bend_v: np.ndarray
    radius: np.ndarray | None
    base_radius: float
    base_body: int
    segment_bodies: np.ndarray
    nominal_radii: np.ndarray  # (n+1,) R_j0, the arm base first
    nominal_struts: np.ndarray  # (n,) h_j0

    @classmethod
    def from_model(cls, model: mujoco.MjModel, m: int) -> "ArmIndex":
        def adr(name):
            return int(model.jnt_qposadr[model.joint(name).id])

        n = count_segments(model, m)
        j = range(1, n + 1)
        strut = np.array([adr(nm.strut(m, k)) for k in j], dtype=int)
        base_radius = float(model.numeric(nm.base_radius(m)).data[0])
        has_radius = n > 0 and mujoco.mj_name2id(
            model, mujoco.mjtObj.mjOBJ_JOINT, nm.radius(m, 1)) >= 0
        radius = np.array([adr(nm.radius(m, k)) for k in j], dtype=int) if has_radius else None
        if has_radius:
            radii0 = np.concatenate([[base_radius], model.qpos0[radius]])
            struts0 = model.qpos0[strut].copy()
        else:
            radii0 = np.array(model.numeric(nm.nominal_radii(m)).data, dtype=float)
            struts0 = np.array(model.numeric(nm.nominal_struts(m)).data, dtype=float)
            if len(radii0) != n + 1 or len(struts0) != n:
                raise ValueError(f"arm {m}: numerics {nm.nominal_radii(m)} and "
                                 f"{nm.nominal_struts(m)} need {n + 1} and {n} values")
        return cls(
            arm=m, strut=strut,
            bend_u=np.array([adr(nm.bend_u(m, k)) for k in j], dtype=int),
            bend_v=np.array([adr(nm.bend_v(m, k)) for k in j], dtype=int),
            radius=radius, base_radius=base_radius,
            base_body=model.body(nm.arm_base(m)).id,
            segment_bodies=np.array([model.body(nm.segment(m, k)).id for k in j], dtype=int),
            nominal_radii=radii0, nominal_struts=struts0,
        )

    @property
    def n(self) -> int:
        return len(self.strut)

    @property
    def reduced(self) -> bool:
        return self.radius is None

    def radii(self, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(R_t, R_b) of every segment, each (..., n) for qpos (..., nq).

        Radius joints: R_t from qpos, R_b the previous platform's (the base radius for the
        first). Reduced arm: both scale with sqrt(h0 / h), the volume-preserving map."""
        q = np.asarray(qpos)
        if self.radius is not None:
            top = q[..., self.radius]
            base = np.concatenate([np.full(top.shape[:-1] + (1,), self.base_radius),
                                   top[..., :-1]], axis=-1)
            return top, base
        scale = reduced_radius_scale(q[..., self.strut], self.nominal_struts)
        return self.nominal_radii[1:] * scale, self.nominal_radii[:-1] * scale


def count_segments(model: mujoco.MjModel, m: int = 1) -> int:
    n = 0
    while mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm.segment(m, n + 1)) >= 0:
        n += 1
    return n


def count_arms(model: mujoco.MjModel) -> int:
    m = 0
    while mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, nm.arm_base(m + 1)) >= 0:
        m += 1
    return m


def reduced_radius_scale(h, h0) -> np.ndarray:
    """sqrt(h0 / h): the reduced arm's radii over their nominal values (volume exact). A strut
    pushed through its limit towards zero keeps a finite radius (h clamped at 1e-6 h0, as in
    the plugins)."""
    h0 = np.asarray(h0, dtype=float)
    return np.sqrt(h0 / np.maximum(np.asarray(h, dtype=float), 1e-6 * h0))


def segment_radii(model: mujoco.MjModel, qpos: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(R_t, R_b): the platform (top) and base radius of every segment, each (n_arms, n) for
    qpos (nq,) or (T, n_arms, n) for a trajectory (T, nq); either arm form."""
    q = np.asarray(qpos, dtype=float)
    tops, bases = [], []
    for m in range(1, count_arms(model) + 1):
        top, base = ArmIndex.from_model(model, m).radii(q)
        tops.append(top)
        bases.append(base)
    if not tops:
        empty = np.zeros(q.shape[:-1] + (0, 0))
        return empty, empty.copy()
    return np.stack(tops, axis=-2), np.stack(bases, axis=-2)


@dataclass(frozen=True)
class ArmState:
    """h, alpha, beta, R_t and R_b per segment (base first)."""

    h: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    radius: np.ndarray
    base_radii: np.ndarray

    @classmethod
    def from_qpos(cls, index: ArmIndex, qpos: np.ndarray) -> "ArmState":
        top, base = index.radii(qpos)
        return cls(h=qpos[index.strut].copy(), alpha=qpos[index.bend_v].copy(),
                   beta=qpos[index.bend_u].copy(), radius=np.array(top, dtype=float),
                   base_radii=np.array(base, dtype=float))

    @property
    def base_radius(self) -> float:
        """R_b of the first segment."""
        return float(self.base_radii[0])

    def volumes(self) -> np.ndarray:
        return segment_volumes(self.h, self.radius, self.base_radii)

    def transforms(self) -> np.ndarray:
        """^0T_j, j = 0..n, in the arm base frame."""
        return chain_transforms(self.h, self.alpha, self.beta)

    def muscle_lengths(self) -> np.ndarray:
        """(n, 4) Eq. 4 lengths."""
        rb = self.base_radii
        return np.array([muscle_lengths(self.h[j], self.alpha[j], self.beta[j], rb[j],
                                        self.radius[j]) for j in range(len(self.h))])

    def backbone(self) -> np.ndarray:
        """(n+1, 3): platform centres from the base to the tip, in the arm base frame."""
        return self.transforms()[:, :3, 3]

    def length(self) -> float:
        """Arc length of the backbone polyline (the sum of strut lengths)."""
        return float(np.sum(self.h))

    def tip_pose(self) -> np.ndarray:
        return self.transforms()[-1]


def base_world_transform(model: mujoco.MjModel, data: mujoco.MjData, index: ArmIndex):
    """^G T_0 of an arm base from the model's own kinematics (for composing Eq. 28)."""
    b = index.base_body
    return homogeneous(data.xmat[b].reshape(3, 3), data.xpos[b])


def arm_world_transforms(model: mujoco.MjModel, qpos: np.ndarray, m: int) -> np.ndarray:
    """Eq. 28 evaluated from qpos alone: body pose (free joint) x base placement x chain."""
    index = ArmIndex.from_model(model, m)
    state = ArmState.from_qpos(index, qpos)
    base_body = index.base_body
    parent = model.body_parentid[base_body]
    base_local = homogeneous(_quat_mat(model.body_quat[base_body]), model.body_pos[base_body])
    if parent == 0:
        outer = np.eye(4)
    else:
        jnt = model.body_jntadr[parent]
        adr = model.jnt_qposadr[jnt]
        outer = body_transform(qpos[adr:adr + 3], qpos[adr + 3:adr + 7])
    return world_transforms(outer, base_local, state.h, state.alpha, state.beta)


def quat_to_mat(quat: np.ndarray) -> np.ndarray:
    """(..., 4) quaternions (w, x, y, z; normalised here, as MuJoCo's kinematics does) to
    (..., 3, 3) rotation matrices."""
    q = quat / np.linalg.norm(quat, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    out = np.empty(q.shape[:-1] + (3, 3))
    out[..., 0, 0] = w * w + x * x - y * y - z * z
    out[..., 0, 1] = 2 * (x * y - w * z)
    out[..., 0, 2] = 2 * (x * z + w * y)
    out[..., 1, 0] = 2 * (x * y + w * z)
    out[..., 1, 1] = w * w - x * x + y * y - z * z
    out[..., 1, 2] = 2 * (y * z - w * x)
    out[..., 2, 0] = 2 * (x * z - w * y)
    out[..., 2, 1] = 2 * (y * z + w * x)
    out[..., 2, 2] = w * w - x * x - y * y + z * z
    return out


def _quat_mat(quat) -> np.ndarray:
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, dtype=float))
    return mat.reshape(3, 3)


def volume_error(model: mujoco.MjModel, qpos: np.ndarray) -> np.ndarray:
    """(V - V0)/V0 per segment from qpos (Eq. 20): (n_arms, n) for qpos (nq,), or
    (T, n_arms, n) for a trajectory (T, nq)."""
    q = np.asarray(qpos)
    rows = np.atleast_2d(q)
    out = []
    for m in range(1, count_arms(model) + 1):
        index = ArmIndex.from_model(model, m)

        def volumes(x):
            top, base = index.radii(x)
            return segment_volumes(x[..., index.strut], top, base)

        v0 = segment_volumes(index.nominal_struts, index.nominal_radii[1:],
                             index.nominal_radii[:-1])
        out.append((volumes(rows) - v0) / v0)
    err = np.stack(out, axis=1) if out else np.zeros((len(rows), 0, 0))
    return err[0] if q.ndim == 1 else err


def tendon_length_error(bend: float, tendon_model: str, radius_scale: float = 1.0,
                        n: int = 8) -> float:
    """Max relative |L_tendon - L_Eq4| / L_Eq4 of a single n-segment arm bent by ``bend`` rad
    about u and ``bend``/2 about v in every segment, radii scaled by ``radius_scale``: how far
    the model's tendons (``"spatial"`` or ``"fixed"``) are from Eq. 4."""
    model = build_model(load_config(overrides={
        "robot": "arm", "arm.n_segments": int(n), "sim.tendon_model": tendon_model,
        "volume.mode": "constraint"}))
    data = mujoco.MjData(model)
    index = ArmIndex.from_model(model, 1)
    qpos = model.qpos0.copy()
    qpos[index.bend_u] = bend
    qpos[index.bend_v] = 0.5 * bend
    qpos[index.radius] *= radius_scale
    data.qpos[:] = qpos
    mujoco.mj_fwdPosition(model, data)
    eq4 = ArmState.from_qpos(index, qpos).muscle_lengths()
    tendons = np.array([[data.ten_length[model.tendon(nm.longitudinal(1, j, i)).id]
                         for i in nm.LONGITUDINAL] for j in range(1, index.n + 1)])
    return float(np.max(np.abs(tendons - eq4) / eq4))
