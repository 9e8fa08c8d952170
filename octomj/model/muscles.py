"""The muscles of a segment in MJCF: the four longitudinal muscles as tendons (fixed, Eq. 4
linearised, or spatial between ring sites) with their actuators, and the radial muscle's
actuator (on the strut in the reduced arm, on the radius joint's tendon otherwise)."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import naming as nm
from ..config import Config
from .params import SegmentParams, radius_gradient0


def fixed_rest_length(sp: SegmentParams, k: int, j: int) -> float:
    """Rest length of a fixed (linearised) longitudinal tendon: the straight pose has L = h0
    there, so L_o shifts by the taper term sqrt(h0^2 + (R_t - R_b)^2) - h0."""
    taper = math.hypot(sp.h0[k], sp.radii[j] - sp.radii[k]) - sp.h0[k]
    return float(sp.long_rest[k] - taper)


# (cos, sin) of the four muscles' ring angles 0, 90, 180, 270 deg, exactly: math.cos(pi / 2)
# is 6e-17, a tendon wrap that only rounding made nonzero
RING_COS_SIN = ((1.0, 0.0), (0.0, 1.0), (-1.0, 0.0), (0.0, -1.0))


def add_muscles(spec, m, j, k, sp: SegmentParams, cfg: Config, classes) -> None:
    """The four longitudinal muscles (Eq. 7) and the radial muscle (Eq. 15) of one segment."""
    act_cfg = (cfg.muscles.longitudinal, cfg.muscles.radial)
    for i, (cos, sin) in zip(nm.LONGITUDINAL, RING_COS_SIN):
        name = nm.longitudinal(m, j, i)
        tendon = spec.add_tendon(name=name, default=classes["muscle"])
        if cfg.sim.tendon_model == "spatial":
            tendon.stiffness = [float(sp.long_stiffness[k]), 0, 0]
            tendon.damping = [float(sp.long_damping[k]), 0, 0]
            tendon.armature = float(sp.long_mass[k])
            tendon.springlength = [float(sp.long_rest[k])] * 2
            tendon.wrap_site(nm.ring_site(m, j - 1, i))
            tendon.wrap_site(nm.ring_site(m, j, i))
        else:
            # Eq. 4 linearised about the straight pose: L_i ~ h - R cos(th) alpha + R sin(th) beta;
            # its spring, damper and mass are on the joints (_platform_passive). Each muscle
            # lies on one bend axis, so it wraps the strut and one bend joint only.
            r = float(sp.radii[j])
            tendon.wrap_joint(nm.strut(m, j), 1.0)
            if cos:
                tendon.wrap_joint(nm.bend_v(m, j), -r * cos)
            if sin:
                tendon.wrap_joint(nm.bend_u(m, j), r * sin)
        _add_muscle_actuator(spec, name, float(sp.long_max_force[k]), act_cfg[0], classes)
    if cfg.radius_joints:
        radial = spec.add_tendon(name=nm.radial(m, j), default=classes["muscle"])
        radial.wrap_joint(nm.radius(m, j), 1.0)
        _add_muscle_actuator(spec, nm.radial(m, j), float(sp.radial_max_force[k]), act_cfg[1],
                             classes)
    else:
        # the reduced arm: the radial force F acts on the strut as F dR_t/dh; MuJoCo applies
        # the nominal gear dR_t/dh(h0), the octomj.radial plugin the rest (if exact)
        _add_muscle_actuator(spec, nm.radial(m, j), float(sp.radial_max_force[k]), act_cfg[1],
                             classes, joint=nm.strut(m, j), gear=radius_gradient0(sp, k))


def _add_muscle_actuator(spec, target: str, max_force: float, mcfg, classes,
                         joint: str | None = None, gear: float = 1.0) -> None:
    """Contraction only: force = -max_force * activation (negative = tension), ctrl in [0, 1].

    On the tendon ``target`` (named like the actuator), or on ``joint`` with ``gear``."""
    if joint is None:
        act = spec.add_actuator(name=target, default=classes["muscle"],
                                trntype=mujoco.mjtTrn.mjTRN_TENDON, target=target)
    else:
        act = spec.add_actuator(name=target, default=classes["muscle"],
                                trntype=mujoco.mjtTrn.mjTRN_JOINT, target=joint)
        g = np.zeros(len(act.gear))
        g[0] = gear
        act.gear = g.tolist()
    act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    act.biastype = mujoco.mjtBias.mjBIAS_NONE
    gain = np.zeros(len(act.gainprm))
    gain[0] = -max_force
    act.gainprm = gain.tolist()
    if mcfg.activation_time_s > 0.0:
        act.dyntype = mujoco.mjtDyn.mjDYN_FILTEREXACT
        dyn = np.zeros(len(act.dynprm))
        dyn[0] = mcfg.activation_time_s
        act.dynprm = dyn.tolist()
