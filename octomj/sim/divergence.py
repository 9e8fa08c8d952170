"""Why a simulation diverged, in one line: MuJoCo's instability warnings (with the DOF's joint
name), a non-finite state, or kinetic energy past the runaway bound, and what to try."""

from __future__ import annotations

import mujoco
import numpy as np

from ..config import Config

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


def no_step_runs(finest: float, joint: str | None) -> str:
    """The advice when no probed step up to ``finest`` runs to the end of the run."""
    where = f"; the fastest joint before it diverged: {joint!r}" if joint else ""
    return (f"no step down to {finest:g} s runs to the end either{where}; a stiffer element "
            "than the step resolves: the bend-rate bound (muscles.max_curvature_rate_rad_m_s),"
            " the suckers' weld time constant (suckers.min_timeconst_s) or their gain "
            "(suckers.gain) set it")


def fastest_joint(m: mujoco.MjModel, qvel: np.ndarray) -> str | None:
    """The joint of the largest |qvel| entry of the last recorded state (``qvel``: one
    state, or the recorded states, a row each); None if there is none or it is not finite."""
    qvel = np.asarray(qvel)
    last = qvel[-1] if qvel.ndim == 2 and len(qvel) else qvel if qvel.ndim == 1 else None
    if last is None or not len(last) or not np.all(np.isfinite(last)):
        return None
    return m.joint(int(m.dof_jntid[int(np.argmax(np.abs(last)))])).name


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


class QuietWarnings:
    """Keeps MuJoCo's warning text (``mju_warning``) off the log while environments step:
    an environment reports a divergence once, as its ``divergence_message`` and
    ``divergence_count``, instead of one log line per diverged episode during training.

    MuJoCo's warning handler is one per process, so entries are counted under a lock (the
    threaded batch steps several environments at once): the first ``with`` installs the
    silent handler, the last one out puts the previous handler (dm_control's) back. The
    warnings themselves still reach ``data.warning``, where the checks read them."""

    def __init__(self):
        import threading

        self._lock = threading.Lock()
        self._depth = 0
        self._previous = None

    @staticmethod
    def _drop(message) -> None:  # the state's warning counters carry what matters
        pass

    def __enter__(self):
        with self._lock:
            if self._depth == 0:
                self._previous = mujoco.get_mju_user_warning()
                mujoco.set_mju_user_warning(self._drop)
            self._depth += 1
        return self

    def __exit__(self, *exc):
        with self._lock:
            self._depth -= 1
            if self._depth == 0:
                mujoco.set_mju_user_warning(self._previous)
                self._previous = None
        return False


#: the one guard of MuJoCo's process-wide warning handler
QUIET_WARNINGS = QuietWarnings()
