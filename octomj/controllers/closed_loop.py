"""Closed-loop CNS programs that use observations (registered by name for scenario files).

The paper's controller is open loop; these add proprioceptive/exteroceptive feedback at the
CNS level only: they still send the PNS stereotyped commands (reach, bend, shorten, grasp)
and adjust the commands' parameters from what they observe. Their only state is the
feedback integrator, reset with ``reset``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from .. import naming as nm
from ..arrays import clip
from ..kinematics import ArmIndex
from ..validation import XYZ, setting
from .base import Action, Observation
from .pns import ArmMuscles, Reach


def _base_pose(model: mujoco.MjModel, obs: Observation, arm: int):
    """World position and rotation of an arm base, from the model and the observed body pose."""
    b = model.body(nm.arm_base(arm)).id
    local = np.zeros(9)
    mujoco.mju_quat2Mat(local, model.body_quat[b])
    local = local.reshape(3, 3)
    parent = model.body_parentid[b]
    if parent == 0 or "body_pos" not in obs:
        return np.array(model.body_pos[b]), local
    rot = np.zeros(9)
    mujoco.mju_quat2Mat(rot, np.asarray(obs["body_quat"], dtype=float))
    rot = rot.reshape(3, 3)
    return np.asarray(obs["body_pos"]) + rot @ model.body_pos[b], rot @ local


@dataclass
class ReachTo:
    """Reach (Table 1) towards a point: the open-loop reach of the PNS, aimed by the CNS.

    The aim (the bend near the base: direction about the arm axis and level) starts from a
    static estimate and, once the stiffening front has reached the tip, is corrected by
    integral feedback on the tip-to-target error seen in the arm's base frame; the stiffening
    (radial) level is corrected the same way along the arm, lengthening or shortening it.
    """

    target_m: tuple[float, float, float] = setting((0.2, 0.0, 0.45), expected=XYZ)
    arm: int = setting(1, ge=1, le=8)
    start_s: float = 0.5
    duration_s: float = 1.0
    prepare_s: float = 0.5
    aim_segments: int = 4
    curl_level: float = 0.3
    curl_decay_segments: float = 2.0
    stiffen_level: float = 0.4
    front_width_segments: float = 2.0
    end_segments: float = 3.5
    aim_gain: float = 1.0  # integral gain: level per metre per second
    aim_proportional: float = 1.0  # level per metre
    length_gain: float = 1.0
    settle_s: float = 0.0
    _aim: np.ndarray = field(default=None, init=False, repr=False)
    _aim_p: np.ndarray = field(default=None, init=False, repr=False)
    _stiffen: float = field(default=0.0, init=False, repr=False)
    _last_t: float = field(default=0.0, init=False, repr=False)

    def reset(self, model: mujoco.MjModel, rng: np.random.Generator) -> None:
        self.model = model
        self.nu = model.nu
        self.muscles = ArmMuscles(model, self.arm)
        self._aim = None
        self._aim_p = np.zeros(2)
        self._stiffen = self.stiffen_level
        self._last_t = 0.0

    def _initial_aim(self, obs) -> np.ndarray:
        pos, rot = _base_pose(self.model, obs, self.arm)
        local = rot.T @ (np.asarray(self.target_m) - pos)
        tilt = math.atan2(math.hypot(local[0], local[1]), local[2])
        # static bend of segment j at activation a: a F_max r / K_bend, with r the radius of
        # its platform ring (where the muscles attach) and K_bend = 2 k_t r^2 from the four
        # muscles (on the hinge itself with fixed tendons, on the tendons with spatial ones);
        # summed over the aim region
        m = self.model
        per_level = 0.0
        radii0 = ArmIndex.from_model(m, self.arm).nominal_radii
        for j in range(1, self.aim_segments + 1):
            name = nm.longitudinal(self.arm, j, 1)
            f_max = -m.actuator_gainprm[m.actuator(name).id, 0]
            r = radii0[j]
            k_bend = (float(m.jnt_stiffness[m.joint(nm.bend_u(self.arm, j)).id])
                      + 2.0 * r * r * float(m.tendon_stiffness[m.tendon(name).id]))
            per_level += f_max * r / k_bend
        level = min(1.0, tilt / max(per_level, 1e-9))
        az = math.atan2(local[1], local[0])
        return level * np.array([math.cos(az), math.sin(az)])

    def command(self) -> Reach:
        aim = self._aim + self._aim_p
        level = float(np.linalg.norm(aim))
        direction = math.degrees(math.atan2(aim[1], aim[0]))
        return Reach(start_s=self.start_s, duration_s=self.duration_s,
                     prepare_s=self.prepare_s, direction_deg=direction,
                     aim_segments=self.aim_segments, aim_level=min(level, 1.0),
                     curl_level=self.curl_level, curl_decay_segments=self.curl_decay_segments,
                     stiffen_level=max(float(self._stiffen), 0.0),
                     front_width_segments=self.front_width_segments,
                     end_segments=self.end_segments, curl_direction_deg=direction + 180.0)

    def __call__(self, t: float, obs: Observation) -> Action:
        if self._aim is None:
            self._aim = self._initial_aim(obs)
        dt, self._last_t = max(t - self._last_t, 0.0), t
        if t > self.start_s + self.duration_s + self.settle_s and "tip_pos" in obs:
            pos, rot = _base_pose(self.model, obs, self.arm)
            tip = np.asarray(obs["tip_pos"])[self.arm - 1]
            err = rot.T @ (np.asarray(self.target_m) - tip)
            self._aim = self._aim + self.aim_gain * err[:2] * dt
            norm = np.linalg.norm(self._aim)
            if norm > 1.0:
                self._aim /= norm
            self._aim_p = self.aim_proportional * err[:2]
            along = (tip - pos) / max(np.linalg.norm(tip - pos), 1e-9)
            self._stiffen = float(np.clip(self._stiffen + self.length_gain
                                          * float((rot @ err) @ along) * dt, -1.0, 1.0))
        ctrl = np.zeros(self.nu)
        long, radial = self.command().activations(t, self.muscles.n)
        if self._stiffen < 0.0:  # too long even unstiffened: shorten beyond the aim region
            k = self.aim_segments
            long[k:] += -self._stiffen
        ctrl[self.muscles.long] = clip(long, 0.0, 1.0)
        ctrl[self.muscles.radial] = clip(radial, 0.0, 1.0)
        return Action(ctrl)


#: scenario ``[controller]`` types: dataclasses whose (init) fields the table sets
CLOSED_LOOP: dict[str, type] = {"reach_to": ReachTo}
