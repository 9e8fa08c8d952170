"""Why a simulation diverged, in one line: MuJoCo's instability warnings (with the DOF's joint
name), a non-finite state, or kinetic energy past the runaway bound, and what to try."""

from __future__ import annotations

import mujoco
import numpy as np

from .config import Config

KE_RUNAWAY_FACTOR = 1000.0
KE_REFERENCE_SPEED_M_S = 10.0

_W = mujoco.mjtWarning
BAD_WARNINGS = {
    int(_W.mjWARN_BADQPOS): ("qpos", "Nan, Inf or huge value in QPOS at DOF {}"),
    int(_W.mjWARN_BADQVEL): ("qvel", "Nan, Inf or huge value in QVEL at DOF {}"),
    int(_W.mjWARN_BADQACC): ("qacc", "Nan, Inf or huge value in QACC at DOF {}"),
}


def suggest(timestep: float, cfg: Config, note: str = "") -> str:
    """The advice at the end of a divergence message."""
    text = f"try --set sim.timestep_s={timestep:g}{note}"
    if cfg.sim.integrator == "euler":
        text += " or --set sim.integrator='implicitfast'"
    return text


def divergence_message(m: mujoco.MjModel, d: mujoco.MjData, t: float, suggestion: str,
                       ke_bound: float, total_mass: float, nonfinite: bool = False) -> str:
    """The message of a run that diverged at time ``t`` (the state ``d`` as it stopped)."""
    if nonfinite:
        bad = np.flatnonzero(~np.isfinite(np.concatenate([d.qpos, d.qvel])))
        return (f"simulation diverged at t = {t:.3f} s: NaN/Inf in the state "
                f"({len(bad)} entries of qpos/qvel); likely cause: time step too large for "
                f"the stiffest element or a non-finite force — {suggestion}")
    for w, (what, text) in BAD_WARNINGS.items():
        if d.warning.number[w]:
            dof = int(d.warning.lastinfo[w])
            where = ""
            if 0 <= dof < m.nv:
                where = f", joint {m.joint(int(m.dof_jntid[dof])).name!r}"
            return (f"simulation diverged at t = {t:.3f} s: NaN/Inf in {what} "
                    f"(MuJoCo: '{text.format(dof)}'{where}); likely cause: time step too large "
                    f"for the stiffest element — {suggestion}")
    ke = float(d.energy[1])
    return (f"simulation diverged at t = {t:.3f} s: kinetic energy {ke:.3g} J exceeds the "
            f"runaway bound {ke_bound:.3g} J ({KE_RUNAWAY_FACTOR:g} x total mass "
            f"{total_mass:.3g} kg x ({KE_REFERENCE_SPEED_M_S:g} m/s)^2 / 2); likely cause: "
            f"forces too strong for the time step (an actuator, a sucker or a plugin "
            f"term) — {suggestion}")
