"""Pick-up and throw (paper Fig. 13): the suckers grasp an object, the arm swings and lets
go. Scenario: whether the object was held, when it was released and how far it flew
horizontally from release to its first touch of the floor (or the end of the run)."""

from __future__ import annotations

import mujoco
import numpy as np

from .. import naming as nm
from .base import Recorded, Task, require_object

LANDED_M = 1e-3  # the object has landed when it is this close to the floor


def metrics(rec: Recorded) -> dict:
    model = rec.model
    b = model.body(rec.object_name()).id
    held = (rec.traj["sucker_body"] == b).reshape(len(rec.time), -1).any(axis=1)
    out = {"object_attached": bool(held.any()), "throw_distance_m": 0.0,
           "release_time_s": None}
    if not held.any():
        return out
    last = int(np.flatnonzero(held)[-1])
    if last == len(held) - 1:
        return out  # still held at the end
    rel = last + 1
    qa = int(model.jnt_qposadr[model.body_jntadr[b]])
    pos = rec.qpos[:, qa:qa + 3]
    floor = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, nm.FLOOR)
    geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == b]
    end = len(held) - 1
    if floor >= 0 and geoms:
        for k in range(rel + 1, len(held)):
            d = rec.at(rec.qpos[k])
            dist = min(mujoco.mj_geomDistance(model, d, g, floor, 0.01, None) for g in geoms)
            if dist <= LANDED_M:
                end = k
                break
    out["release_time_s"] = float(rec.time[rel])
    out["landing_time_s"] = float(rec.time[end])
    out["throw_distance_m"] = float(np.linalg.norm(pos[end, :2] - pos[rel, :2]))
    return out


TASK = Task(name="pick_throw", description="grasp an object, swing and throw it",
            headline="throw_distance_m", metrics=metrics, check=require_object("pick_throw"),
            summary=("object_attached",), params=("object",))
