"""Reaching (paper Fig. 10): the tip of one arm to a target point.

Scenario: the tip's distance to ``target_m`` at the end. Environment: the single arm on a
fixed base; the target is drawn within reach (40-90 % of the arm length, within 60 deg of
the arm's axis) and drawn in the model as a mocap sphere.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from dm_control.utils import rewards

from .. import naming as nm
from ..config import Config
from ..errors import ConfigError
from ..kinematics import ArmIndex
from ..mjcf_builder import arm_base_frame
from ..validation import check_number
from .base import (EnvSpec, Objective, Recorded, Task, offset_bounds, position_bounds,
                   scalar)

TARGET_NAME = "target"


def metrics(rec: Recorded) -> dict:
    model = rec.model
    tip = model.body(nm.segment(rec.arm, ArmIndex.from_model(model, rec.arm).n)).id
    d = rec.at(rec.qpos[-1])
    target = np.asarray(rec.params["target_m"])
    return {"tip_target_distance_m": float(np.linalg.norm(d.xpos[tip] - target)),
            "tip_final_pos_m": d.xpos[tip].tolist()}


def check(params, cfg: Config) -> None:
    if "target_m" not in params:
        raise ConfigError("metrics.target_m", None, "required for reach: [x, y, z] in metres")


def markers(spec: mujoco.MjSpec, cfg: Config) -> None:
    """The target: a mocap sphere that the objective moves."""
    body = spec.worldbody.add_body(name=TARGET_NAME, mocap=True, pos=[0.2, 0.0, 0.3])
    body.add_geom(name=TARGET_NAME, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.008, 0, 0],
                  contype=0, conaffinity=0, group=0, rgba=[0.2, 0.9, 0.3, 0.6])


class ReachObjective(Objective):
    """Tip of the single arm to a target point.

    Reward terms: ``reach`` = tolerance(|tip - target|, bounds (0, target_radius), margin =
    arm length / 2, gaussian) in [0, 1]; ``control`` = -control_cost * mean(ctrl^2); with
    ``precision_margin_m`` > 0 also ``precision``, the same tolerance with that margin (a
    sharper peak for the last centimetres; 0, the default: no such term).
    """

    episode_state = ("target",)

    def __init__(self, target_radius_m: float = 0.01, precision_margin_m: float = 0.0,
                 **kwargs):
        super().__init__(**kwargs)
        self.target_radius_m = check_number("target_radius_m", target_radius_m, gt=0.0,
                                            argument=True)
        self.precision_margin_m = check_number("precision_margin_m", precision_margin_m,
                                               ge=0.0, argument=True)
        self.target = np.zeros(3)

    def randomize(self, physics, random):
        cfg = physics.cfg
        length = cfg.arm.length_m
        a = cfg.single_arm
        rot = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))
        r = random.uniform(0.4, 0.9) * length
        theta = math.radians(random.uniform(0.0, 60.0))
        phi = random.uniform(0.0, 2 * math.pi)
        local = r * np.array([math.sin(theta) * math.cos(phi),
                              math.sin(theta) * math.sin(phi), math.cos(theta)])
        target = np.asarray(a.base_pos_m) + rot @ local
        target[2] = max(target[2], 0.02)
        self.target = target
        physics.data.mocap_pos[0] = target

    def task_observations(self, physics):
        tip = physics.tip_positions()[..., 0, :]
        return {"target": self.target.copy(), "tip_to_target": self.target - tip}

    def observation_bounds(self, physics):
        return {"target": position_bounds(), "tip_to_target": offset_bounds()}

    def reward_terms(self, physics):
        d = scalar(np.linalg.norm(physics.tip_positions()[..., 0, :] - self.target, axis=-1))
        margin = 0.5 * physics.cfg.arm.length_m
        terms = {"reach": rewards.tolerance(d, bounds=(0.0, self.target_radius_m),
                                            margin=margin)}
        if self.precision_margin_m > 0.0:
            terms["precision"] = rewards.tolerance(d, bounds=(0.0, self.target_radius_m),
                                                   margin=self.precision_margin_m)
        terms["control"] = self.control_term(physics)
        return terms


TASK = Task(
    name="reach", description="the tip of one arm to a target point",
    headline="tip_target_distance_m", metrics=metrics, check=check, params=("target_m", "arm"),
    env=EnvSpec(objective=ReachObjective, config={"robot": "arm"}, time_limit_s=5.0,
                gym_id="octomj/Reach-v0", robot="arm", markers=markers))
