"""The joints' damping stepped through their inertia (``sim.implicit_damping = "inertia"``):
folding dt * C into a spec's armature, and reading and editing a model built that way."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import naming as nm
from ..validation import check_integer


def fold_damping_into_inertia(spec: mujoco.MjSpec, dt: float) -> None:
    """Step the joints' damping implicitly through their inertia: armature += dt * C on
    every joint, and MuJoCo's Euler without its damping pass.

    Semi-implicit Euler with implicit damping solves (M + dt C) dv = dt f(q, v) with the
    damping force -C v in f; MuJoCo's euler and implicitfast factorise M for the forward
    dynamics and then M + dt C again for the update. With dt C in the armature the first
    factorisation is already that of M + dt C: the same update for the smooth forces at one
    factorisation, and the constraint solver works with the inertia the update uses. The
    physical armature is ``dof_armature - dt * dof_damping`` (:func:`physical_armature`);
    the model is built for its timestep (the step is kept as a custom numeric): change the
    step through the configuration, and damping through :func:`add_dof_damping`.
    """
    for joint in spec.joints:
        damping = np.asarray(joint.damping, dtype=float)
        if damping[1:].any():
            raise ValueError(f"joint {joint.name!r}: only linear damping folds into inertia")
        if damping[0] > 0.0:
            joint.armature = float(joint.armature) + dt * float(damping[0])
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_EULER
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_EULERDAMP
    spec.add_numeric(name=nm.DAMPING_INERTIA_DT, data=[float(dt)])


def damping_inertia_dt(model: mujoco.MjModel) -> float:
    """The timestep whose dt * damping the model's armature carries; 0 where it carries none."""
    i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_NUMERIC, nm.DAMPING_INERTIA_DT)
    return float(model.numeric_data[model.numeric_adr[i]]) if i >= 0 else 0.0


def add_dof_damping(model: mujoco.MjModel, dof: int, damping: float) -> None:
    """Add joint damping (N s/m or N m s/rad) to a compiled model's dof, keeping a model
    whose damping sits in its inertia consistent (its armature gains dt * damping too)."""
    dof = check_integer("dof", dof, ge=0, le=model.nv - 1)
    total = float(model.dof_damping[dof]) + float(damping)
    if not (math.isfinite(float(damping)) and total >= 0.0):
        raise ValueError(f"damping = {damping!r}: expected a finite number leaving the dof's "
                         f"damping >= 0 (it is {float(model.dof_damping[dof]):g})")
    model.dof_damping[dof] = total
    model.dof_armature[dof] += damping_inertia_dt(model) * float(damping)


def physical_armature(model: mujoco.MjModel) -> np.ndarray:
    """(nv,) each dof's own armature (the piston and muscle masses), without dt * damping."""
    return model.dof_armature - damping_inertia_dt(model) * model.dof_damping
