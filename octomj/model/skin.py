"""The arm's surface as a MuJoCo skin: one closed tube per arm, bound to its platform bodies,
so that every renderer (MuJoCo's viewer, dm_control's ``physics.render``, any host loading
the MJCF) draws each arm as one continuous tapered surface at any state.

Ring j (j = 0 at the arm base, n at the tip) is a circle of ``SECTIONS`` vertices of the
nominal platform radius R_j0 centred on platform j, bound to that platform's body (the arm
base body for j = 0) with weight 1, so the surface between rings j - 1 and j is the
segment's frustum between its two platforms, following strut length and bend. The tip and
the base are closed by a fan around a centre vertex. Vertices are given in the arm base
frame of the straight nominal arm (ring j at z = h0_1 + ... + h0_j) with each bone's bind
pose there, so the surface is watertight and outward-facing in that pose (checked with
trimesh). Radii shown are the nominal ones: octomj's own renderer scales each ring to the
current radius (:mod:`octomj.render.renderer`).
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import naming as nm
from .params import SegmentParams

SECTIONS = 16  # vertices per ring


def tube(radii: np.ndarray, z: np.ndarray, sections: int = SECTIONS) -> tuple:
    """(vertices (V, 3), faces (F, 3), ring of each vertex (V,)) of a closed tube through
    circles of ``radii`` at heights ``z``, outward-facing, watertight."""
    import trimesh  # here, not at the top: it takes ~0.7 s to import, only a build needs it

    phi = 2.0 * math.pi * np.arange(sections) / sections
    rings = len(radii)
    verts = [np.column_stack([r * np.cos(phi), r * np.sin(phi), np.full(sections, zk)])
             for r, zk in zip(radii, z)]
    verts.append([[0.0, 0.0, z[0]], [0.0, 0.0, z[-1]]])  # base and tip centres
    verts = np.concatenate([np.asarray(v, dtype=float) for v in verts])
    base_c, tip_c = rings * sections, rings * sections + 1
    faces = []
    for k in range(rings - 1):
        for s in range(sections):
            a, b = k * sections + s, k * sections + (s + 1) % sections
            faces += [[a, b, b + sections], [a, b + sections, a + sections]]
    last = (rings - 1) * sections
    for s in range(sections):
        faces.append([base_c, (s + 1) % sections, s])
        faces.append([tip_c, last + s, last + (s + 1) % sections])
    mesh = trimesh.Trimesh(verts, np.asarray(faces), process=False)
    mesh.fix_normals()  # consistent, outward winding
    if not mesh.is_watertight or mesh.volume <= 0.0:
        raise RuntimeError("arm skin: the tube is not a closed, outward-facing surface")
    ring = np.concatenate([np.repeat(np.arange(rings), sections), [0, rings - 1]])
    return np.asarray(mesh.vertices), np.asarray(mesh.faces), ring


def add_arm_skin(spec: mujoco.MjSpec, m: int, sp: SegmentParams, group: int,
                 rgba) -> mujoco.MjsSkin:
    """The skin of arm ``m`` (bodies ``arm_base(m)``, ``segment(m, 1..n)``)."""
    z = np.concatenate([[0.0], np.cumsum(np.asarray(sp.h0, dtype=float))])
    verts, faces, ring = tube(np.asarray(sp.radii, dtype=float), z)
    bones = [nm.arm_base(m)] + [nm.segment(m, j) for j in range(1, sp.n + 1)]
    skin = spec.add_skin()
    skin.name = nm.skin(m)
    skin.vert = verts.ravel().tolist()
    skin.face = faces.ravel().astype(int).tolist()
    skin.bodyname = bones
    skin.bindpos = np.column_stack([np.zeros((len(z), 2)), z]).ravel().tolist()
    skin.bindquat = [1.0, 0.0, 0.0, 0.0] * len(bones)
    skin.vertid = [np.flatnonzero(ring == k).tolist() for k in range(len(bones))]
    skin.vertweight = [[1.0] * int(np.sum(ring == k)) for k in range(len(bones))]
    skin.group = group
    skin.rgba = list(rgba)
    return skin
