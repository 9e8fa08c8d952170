"""The arm's shape in a rendered scene: the segments' static truncated-cone meshes posed on
the simulated arm (strut length, current radii, bend), with spheres closing the joints."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import naming as nm
from ..kinematics import ArmIndex, count_arms


class ShapeFollower:
    """Poses the segments' visual meshes in a scene on the simulated arm.

    The mesh of segment j is a truncated cone at nominal geometry: base (radius R_b0) at
    body z = -h0, platform (R_t0) at z = 0, attached to platform body j. Physically the
    segment spans from its parent's origin p0 (the arm base for j = 1, else platform
    j - 1) to its own origin p1, while platform j's frame is turned by the universal
    joint at p1, so drawing the mesh in the platform frame would pivot every cone about
    its top and open wedge gaps when the arm bends. Instead, after ``update_scene``,
    every segment's scene geom is posed in a frame with origin p1, z axis
    u = (p1 - p0) / |p1 - p0| and x axis the platform's x projected normal to u (a stable
    roll), and scaled in that frame by ``diag(s_r, s_r, |p1 - p0| / h0)`` with
    s_r = (R_t + R_b) / (R_t0 + R_b0), the segment's current radii over their nominal ones
    (:meth:`ArmIndex.radii`, either arm form): the cone then runs
    exactly from p0 to p1. MuJoCo recentres a mesh geom on its centroid and turns it to
    its principal axes; the model's ``geom_pos`` / ``geom_quat`` (the mesh frame in the
    nominal segment frame) carry that offset, so with A = R diag(s_r, s_r, s_z) the scene
    geom gets ``mat = A geom_mat`` and ``pos = p1 + A geom_pos``. The renderer draws
    meshes with ``glMultMatrix(mat)`` and ``GL_NORMALIZE``, so a non-orthonormal ``mat``
    scales the mesh and keeps its shading right.

    Where two segments meet, their end faces are normal to different axes; a sphere at
    each inner platform centre (``joints=True``) fills the wedge between them so the arm
    reads as one continuous tube. Its radius is the smaller of the two drawn end radii
    there, times ``JOINT_RADIUS_FACTOR`` (just under the rims of the 24-sided cones, so
    the surfaces fight little in the depth buffer). A sphere costs about as much to draw as
    ten segment meshes on a CPU renderer, so joints bent by less than
    ``JOINT_MIN_ANGLE`` (where the gap is under a hundredth of the radius) get none. The
    spheres go into the scene's spare geom slots (as many as ``scene.maxgeom`` leaves).
    """

    JOINT_RADIUS_FACTOR = 0.997  # smaller leaves hairline notches at the rims, larger
    # pokes through the cone's facets (cos(pi / 24) = 0.991) and fights them in depth
    JOINT_MIN_ANGLE = 0.005  # rad

    def __init__(self, model: mujoco.MjModel, joints: bool = True):
        geom, top0, base0, inner, arms = ([] for _ in range(5))
        obj = mujoco.mjtObj
        for m in range(1, count_arms(model) + 1):
            index = ArmIndex.from_model(model, m)
            ids = [mujoco.mj_name2id(model, obj.mjOBJ_GEOM, nm.visual(m, j))
                   for j in range(1, index.n + 1)]
            if not ids or min(ids) < 0 or any(
                    model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH for g in ids):
                continue
            arms.append(index)
            geom.extend(ids)
            top0.extend(index.nominal_radii[1:])
            base0.extend(index.nominal_radii[:-1])
            inner.extend([True] * (index.n - 1) + [False])  # followed by another segment
        self._arms = arms
        self._h0 = np.concatenate([a.nominal_struts for a in arms]) if arms else np.zeros(0)
        self._top0 = np.asarray(top0, dtype=float)
        self._base0 = np.asarray(base0, dtype=float)
        self._r0_sum = self._top0 + self._base0
        self._inner = np.asarray(inner, dtype=bool)
        self.joints = bool(joints)
        self.geom_ids = np.asarray(geom, dtype=int)
        self.body_ids = np.asarray(model.geom_bodyid[self.geom_ids], dtype=int)
        self.parent_ids = np.asarray(model.body_parentid[self.body_ids], dtype=int)
        # the mesh frame in the nominal segment frame (origin: platform centre, z: axis)
        self._mesh_pos = np.asarray(model.geom_pos[self.geom_ids], dtype=float).reshape(-1, 3)
        mats = np.zeros((len(geom), 9))
        for k, gid in enumerate(self.geom_ids):
            mujoco.mju_quat2Mat(mats[k], model.geom_quat[gid])
        self._mesh_mat = mats.reshape(-1, 3, 3)
        # model geom id -> row in the arrays above (-1: not a segment visual)
        self._row = np.full(model.ngeom, -1, dtype=int)
        self._row[self.geom_ids] = np.arange(len(geom))

    def __len__(self) -> int:
        return len(self.geom_ids)

    def scales(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """(radial, axial) scale factors of every segment visual, from ``data``.

        Radial: current over nominal mean radius (R_t + R_b) / (R_t0 + R_b0); axial: the
        current segment length |p1 - p0| over h0.
        """
        radii = [a.radii(data.qpos) for a in self._arms]
        radial = (np.concatenate([t + b for t, b in radii]) if radii else np.zeros(0)) \
            / self._r0_sum
        length = np.linalg.norm(data.xpos[self.body_ids] - data.xpos[self.parent_ids], axis=1)
        return radial, length / self._h0

    def frames(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """(origin p1 (n, 3), rotation (n, 3, 3)) of every segment's drawing frame: z along
        p1 - p0, x the platform's x axis projected normal to it."""
        p1 = data.xpos[self.body_ids]
        axis = p1 - data.xpos[self.parent_ids]
        length = np.linalg.norm(axis, axis=1)
        rot = data.xmat[self.body_ids].reshape(-1, 3, 3)
        z = np.where(length[:, None] > 1e-12, axis / np.maximum(length, 1e-300)[:, None],
                     rot[:, :, 2])
        x = rot[:, :, 0]
        x = x - np.sum(x * z, axis=1)[:, None] * z
        xn = np.linalg.norm(x, axis=1)
        bad = xn < 1e-9  # platform x along the segment axis (a > 90 degree bend): use y
        if bad.any():
            y_alt = rot[bad, :, 1]
            x[bad] = np.cross(y_alt, z[bad])
            xn[bad] = np.linalg.norm(x[bad], axis=1)
        x /= xn[:, None]
        y = np.cross(z, x)
        return p1, np.stack([x, y, z], axis=2)

    def apply(self, scene: mujoco.MjvScene, data: mujoco.MjData) -> int:
        """Pose the segment geoms of ``scene`` (filled from ``data``) and add the joint
        spheres; returns how many segment geoms were posed."""
        if not len(self):
            return 0
        radial, axial = self.scales(data)
        p1, rot = self.frames(data)
        # A = R diag(s_r, s_r, s_z): the nominal segment frame -> world, scaled
        a = rot * np.stack([radial, radial, axial], axis=1)[:, None, :]
        mats = a @ self._mesh_mat
        pos = p1 + np.einsum("nij,nj->ni", a, self._mesh_pos)
        geom_obj = int(mujoco.mjtObj.mjOBJ_GEOM)
        rows = []
        ngeom = scene.ngeom
        geoms = scene.geoms
        for k in range(ngeom):
            g = geoms[k]
            if g.objtype != geom_obj:
                continue
            objid = g.objid
            row = self._row[objid] if 0 <= objid < len(self._row) else -1
            if row < 0:
                continue
            g.mat[:] = mats[row]
            g.pos[:] = pos[row]
            rows.append((row, k))
        if self.joints:
            self._add_joints(scene, rows, p1, rot[:, :, 2], radial)
        return len(rows)

    def _add_joints(self, scene, rows, p1, axis, radial) -> None:
        """A sphere at each inner platform centre where the arm bends (see the class doc)."""
        n = len(self)
        nxt = np.minimum(np.arange(n) + 1, n - 1)  # the next segment (same arm if inner)
        cos_bend = np.sum(axis * axis[nxt], axis=1)
        want = self._inner & (cos_bend < math.cos(self.JOINT_MIN_ANGLE))
        # drawn end radii: top of this cone, base of the next (both nominally R_t0 here)
        radius = self.JOINT_RADIUS_FACTOR * self._top0 * np.minimum(radial, radial[nxt])
        sphere = int(mujoco.mjtGeom.mjGEOM_SPHERE)
        eye = np.eye(3).ravel()
        size = np.zeros(3)
        for row, k in rows:
            if not want[row]:
                continue
            if scene.ngeom >= scene.maxgeom:
                break
            src = scene.geoms[k]
            g = scene.geoms[scene.ngeom]
            size[0] = radius[row]
            mujoco.mjv_initGeom(g, sphere, size, p1[row], eye, src.rgba)
            g.emission, g.specular, g.shininess = src.emission, src.specular, src.shininess
            g.reflectance, g.matid = src.reflectance, src.matid
            # mjv_initGeom leaves these to the caller: a decoration of no model object
            g.objtype, g.objid = int(mujoco.mjtObj.mjOBJ_UNKNOWN), -1
            g.category, g.segid = src.category, scene.ngeom
            scene.ngeom += 1


# ----------------------------------------------------------------------------- renderer
