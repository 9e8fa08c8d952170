"""Fetching (paper Fig. 11): grasp an object with the suckers and bring it to the mouth.

Scenario: the object's distance to the mouth at the end (the octopus' mouth site, or
``mouth_m`` for a single arm). Environment: the single arm 8 cm above the floor with a
0.05 kg sphere resting within reach, and a world site where the mouth would be if the arm
were arm 1 of the octopus.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from dm_control.utils import rewards

from .. import naming as nm
from ..config import Config
from ..errors import ConfigError
from ..mjcf_builder import arm_base_frame
from ..validation import check_number
from .base import (EnvSpec, Objective, Recorded, Task, free_velocity_bounds, offset_bounds,
                   position_bounds, scalar)

FETCH_OBJECT = "object"


def metrics(rec: Recorded) -> dict:
    model = rec.model
    b = model.body(rec.object_name()).id
    d = rec.at(rec.qpos[-1])
    mouth_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, nm.MOUTH_SITE)
    if "mouth_m" in rec.params or mouth_id < 0:
        mouth = np.asarray(rec.params.get("mouth_m", (np.nan,) * 3))
    else:
        mouth = d.site_xpos[mouth_id].copy()
    return {"object_mouth_distance_m": float(np.linalg.norm(d.xpos[b] - mouth))}


def check(params, cfg: Config) -> None:
    if not cfg.objects:
        raise ConfigError("config.objects", [], "fetch needs an object ([[config.objects]])")
    if cfg.robot == "arm" and "mouth_m" not in params:
        raise ConfigError("metrics.mouth_m", None,
                          "required for fetch with a single arm: [x, y, z] in metres")


def single_arm_mouth(cfg: Config) -> np.ndarray:
    """Where the body's mouth would be for a single arm mounted as arm 1 of the octopus."""
    a = cfg.single_arm
    rot = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))
    return np.asarray(a.base_pos_m) - cfg.body.radius_m * (rot[:, 2] + np.array([0, 0, 1.0]))


def markers(spec: mujoco.MjSpec, cfg: Config) -> None:
    """The mouth: a world site."""
    spec.worldbody.add_site(name=nm.MOUTH_SITE, pos=single_arm_mouth(cfg).tolist(),
                            size=[0.006, 0, 0], group=0, rgba=[0.2, 0.1, 0.1, 1])


def env_check(cfg: Config) -> None:
    if not any(o.name == FETCH_OBJECT for o in cfg.objects):
        raise ValueError(f"task 'fetch' needs an object named {FETCH_OBJECT!r}")


class FetchObjective(Objective):
    """Bring the 0.05 kg object to the mouth with the single arm and its suckers.

    Reward terms: ``approach`` = 0.2 tolerance(nearest sucker-object surface distance,
    (0, A_d), margin = arm length / 2); ``grasp`` = 0.3 if any sucker holds the object;
    ``deliver`` = tolerance(|object - mouth|, (0, deliver_radius), margin = arm length,
    gaussian); ``control`` = -control_cost * mean(ctrl^2); with ``precision_margin_m`` > 0
    also ``precision``, the deliver tolerance with that margin (the reach's sharper term for
    the last centimetres; 0, the default: no such term).
    """

    uses_suckers = True

    def __init__(self, deliver_radius_m: float = 0.03, precision_margin_m: float = 0.0,
                 **kwargs):
        super().__init__(**kwargs)
        self.deliver_radius_m = check_number("deliver_radius_m", deliver_radius_m, gt=0.0,
                                             argument=True)
        self.precision_margin_m = check_number("precision_margin_m", precision_margin_m,
                                               ge=0.0, argument=True)

    def randomize(self, physics, random):
        cfg = physics.cfg
        obj = next(o for o in cfg.objects if o.name == FETCH_OBJECT)
        _, free = physics.observer.objects[FETCH_OBJECT]
        qa, _ = free
        pos = np.asarray(obj.pos_m, dtype=float).copy()
        pos[0] += random.uniform(-0.03, 0.03)
        pos[1] += random.uniform(-0.02, 0.02)
        physics.data.qpos[qa:qa + 3] = pos

    @staticmethod
    def _object_radius(physics) -> float:
        obj = next(o for o in physics.cfg.objects if o.name == FETCH_OBJECT)
        return float(obj.size_m[0]) if obj.shape != "box" else float(min(obj.size_m))

    def task_observations(self, physics):
        p = physics.object_position(FETCH_OBJECT)
        mouth = physics.mouth_position()
        return {"object_pos": p, "object_vel": physics.object_velocity(FETCH_OBJECT),
                "mouth_pos": mouth, "object_to_mouth": mouth - p,
                "tip_to_object": p - physics.tip_positions()[..., 0, :]}

    def observation_bounds(self, physics):
        return {"object_pos": position_bounds(), "object_vel": free_velocity_bounds(),
                "mouth_pos": position_bounds(), "object_to_mouth": offset_bounds(),
                "tip_to_object": offset_bounds()}

    def reward_terms(self, physics):
        cfg = physics.cfg
        p = physics.object_position(FETCH_OBJECT)
        suck = physics.sucker_positions()
        suck = suck.reshape(suck.shape[:-3] + (-1, 3))  # (..., n_arms * n, 3)
        gap = scalar(np.min(np.linalg.norm(suck - p[..., None, :], axis=-1), axis=-1)
                     - self._object_radius(physics))
        held = physics.holds(FETCH_OBJECT)
        d = scalar(np.linalg.norm(physics.mouth_position() - p, axis=-1))
        L = cfg.arm.length_m
        terms = {
            "approach": 0.2 * rewards.tolerance(
                np.maximum(gap, 0.0), bounds=(0.0, cfg.suckers.activation_distance_m),
                margin=0.5 * L),
            "grasp": scalar(np.where(held, 0.3, 0.0)),
            "deliver": rewards.tolerance(d, bounds=(0.0, self.deliver_radius_m), margin=L)}
        if self.precision_margin_m > 0.0:
            terms["precision"] = rewards.tolerance(d, bounds=(0.0, self.deliver_radius_m),
                                                   margin=self.precision_margin_m)
        terms["control"] = self.control_term(physics)
        return terms


TASK = Task(
    name="fetch", description="grasp an object and bring it to the mouth",
    headline="object_mouth_distance_m", metrics=metrics, check=check,
    params=("object", "mouth_m"),
    env=EnvSpec(
        objective=FetchObjective,
        # the arm lies 8 cm above the floor; the object rests on the floor in front of it
        config={"robot": "arm", "single_arm.base_pos_m": [0.0, 0.0, 0.08],
                "objects": [{"name": FETCH_OBJECT, "pos_m": [0.15, 0.0, 0.022]}]},
        time_limit_s=5.0, gym_id="octomj/Fetch-v0", robot="arm", markers=markers,
        check=env_check))
