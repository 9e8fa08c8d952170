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
from .mjcf_builder import arm_base_frame
from .params import frustum_volume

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
    """qpos addresses of one arm's joints in a compiled model."""

    arm: int
    strut: np.ndarray
    bend_u: np.ndarray
    bend_v: np.ndarray
    radius: np.ndarray
    base_radius: float
    base_body: int
    segment_bodies: np.ndarray

    @classmethod
    def from_model(cls, model: mujoco.MjModel, m: int) -> "ArmIndex":
        def adr(name):
            return int(model.jnt_qposadr[model.joint(name).id])

        n = count_segments(model, m)
        j = range(1, n + 1)
        return cls(
            arm=m,
            strut=np.array([adr(nm.strut(m, k)) for k in j]),
            bend_u=np.array([adr(nm.bend_u(m, k)) for k in j]),
            bend_v=np.array([adr(nm.bend_v(m, k)) for k in j]),
            radius=np.array([adr(nm.radius(m, k)) for k in j]),
            base_radius=float(model.numeric(nm.base_radius(m)).data[0]),
            base_body=model.body(nm.arm_base(m)).id,
            segment_bodies=np.array([model.body(nm.segment(m, k)).id for k in j]),
        )

    @property
    def n(self) -> int:
        return len(self.strut)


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


@dataclass(frozen=True)
class ArmState:
    """h, alpha, beta and R_t per segment (base first), R_b of the first segment."""

    h: np.ndarray
    alpha: np.ndarray
    beta: np.ndarray
    radius: np.ndarray
    base_radius: float

    @classmethod
    def from_qpos(cls, index: ArmIndex, qpos: np.ndarray) -> "ArmState":
        return cls(h=qpos[index.strut].copy(), alpha=qpos[index.bend_v].copy(),
                   beta=qpos[index.bend_u].copy(), radius=qpos[index.radius].copy(),
                   base_radius=index.base_radius)

    @property
    def base_radii(self) -> np.ndarray:
        return np.concatenate([[self.base_radius], self.radius[:-1]])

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
            r = x[..., index.radius]
            rb = np.concatenate([np.full(r.shape[:-1] + (1,), index.base_radius), r[..., :-1]],
                                axis=-1)
            return segment_volumes(x[..., index.strut], r, rb)

        v0 = volumes(model.qpos0)
        out.append((volumes(rows) - v0) / v0)
    err = np.stack(out, axis=1) if out else np.zeros((len(rows), 0, 0))
    return err[0] if q.ndim == 1 else err


def tendon_length_error(bend: float, tendon_model: str, radius_scale: float = 1.0,
                        n: int = 8) -> float:
    """Max relative |L_tendon - L_Eq4| / L_Eq4 of a single n-segment arm bent by ``bend`` rad
    about u and ``bend``/2 about v in every segment, radii scaled by ``radius_scale``: how far
    the model's tendons (``"spatial"`` or ``"fixed"``) are from Eq. 4."""
    from .config import load_config
    from .mjcf_builder import build_model

    model = build_model(load_config(overrides=["robot='arm'", f"arm.n_segments={n}",
                                               f"sim.tendon_model='{tendon_model}'"]))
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
