"""Swimming (paper Fig. 14b): the eight arms stroke together and the body moves through open
water. Scenario and environment measure the body's progress along the commanded direction
(:mod:`octomj.tasks.locomotion`)."""

from __future__ import annotations

from .base import EnvSpec, Task
from .locomotion import LocomotionObjective, metrics


class SwimObjective(LocomotionObjective):
    __doc__ = "The octopus in open water. " + LocomotionObjective.__doc__


TASK = Task(
    name="swim", description="the body swims along a commanded direction",
    headline="body_displacement_m", metrics=metrics, params=("direction_deg",),
    env=EnvSpec(
        objective=SwimObjective,
        # Open water: the body starts high so that a stroke does not reach the floor in an
        # episode, and the robot is trimmed to neutral buoyancy as the swim scenario's (the
        # arms' excess weight in water carried by a lighter body; untrimmed, the idle robot
        # sinks at ~9 cm/s, its terminal speed in arm drag). PGS: random strokes drive a few
        # bend joints into their limits; Newton's solve of those few rows factors the whole
        # 486-dof Hessian (137 -> 210 steps/s measured; with crawl's hundreds of contact and
        # sucker rows Newton is the faster)
        config={"body.height_m": 1.5, "body.density_kg_m3": 992.0, "sim.solver": "pgs"},
        time_limit_s=10.0, gym_id="octomj/Swim-v0", robot="octopus", gait="swim"))
