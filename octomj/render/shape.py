"""The arm's shape in a rendered scene at its current radii.

Each arm is drawn by its skin (:mod:`octomj.model.skin`), which MuJoCo poses on the platform
bodies at the nominal radii. The radii of the reduced arm follow the struts (R = R0
sqrt(h0/h): an elongated arm is thinner), so after ``update_scene`` :class:`SkinRadii`
scales every ring of the skin about its platform centre to the current radius: ring j,
between segments j and j + 1, takes the mean of segment j's top and segment j + 1's base
radius (:meth:`octomj.kinematics.ArmIndex.radii`, either arm form); the base ring takes
segment 1's base radius and the tip ring segment n's top radius.
"""

from __future__ import annotations

import mujoco
import numpy as np

from .. import naming as nm
from ..kinematics import ArmIndex, count_arms


class SkinRadii:
    """Scales the rings of every arm skin in a scene to the arm's current radii."""

    def __init__(self, model: mujoco.MjModel):
        self.model = model
        self.n_arms = count_arms(model)
        # the arms' indices, once: a frame only reads radii from them
        self.arms = [ArmIndex.from_model(model, m) for m in range(1, self.n_arms + 1)]
        self.skins = []  # (skin id, arm index, vertex ids, ring of each, ring body ids, R0)
        for m in range(1, self.n_arms + 1):
            sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SKIN, nm.skin(m))
            if sid < 0:
                continue
            bones = range(model.skin_boneadr[sid], model.skin_boneadr[sid] + model.skin_bonenum[sid])
            verts, rings, bodies = [], [], []
            for k, b in enumerate(bones):
                adr, num = model.skin_bonevertadr[b], model.skin_bonevertnum[b]
                verts.append(model.skin_bonevertid[adr:adr + num])
                rings.append(np.full(num, k))
                bodies.append(int(model.skin_bonebodyid[b]))
            r0 = np.asarray(model.numeric(nm.nominal_radii(m)).data, dtype=float) if \
                mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, nm.nominal_radii(m)) >= 0 \
                else None
            self.skins.append((sid, m - 1, np.concatenate(verts), np.concatenate(rings),
                               np.array(bodies), r0))

    def ring_radii(self, data: mujoco.MjData) -> np.ndarray:
        """(n_arms, n + 1) current radius of every ring, base first."""
        top, base = (np.array(r) for r in zip(*(a.radii(data.qpos) for a in self.arms)))
        inner = 0.5 * (top[:, :-1] + base[:, 1:])
        return np.concatenate([base[:, :1], inner, top[:, -1:]], axis=1)

    def apply(self, scene: mujoco.MjvScene, data: mujoco.MjData) -> None:
        if not self.skins or scene.nskin == 0:
            return
        radii = self.ring_radii(data)
        flat = scene.skinvert
        for sid, arm, verts, rings, bodies, r0 in self.skins:
            if r0 is None or sid >= scene.nskin:
                continue
            adr, num = int(scene.skinvertadr[sid]), int(scene.skinvertnum[sid])
            v = flat[3 * adr:3 * (adr + num)].reshape(num, 3)
            centre = data.xpos[bodies][rings]
            scale = (radii[arm] / r0)[rings][:, None]
            v[verts] = centre + scale * (v[verts] - centre)
