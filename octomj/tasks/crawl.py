"""Crawling (paper Fig. 14a): the arms push against the floor with their suckers and the body
moves along a commanded direction (:mod:`octomj.tasks.locomotion`)."""

from __future__ import annotations

from .base import EnvSpec, Task
from .locomotion import LocomotionObjective, metrics


class CrawlObjective(LocomotionObjective):
    __doc__ = ("The octopus on the floor, suckers available (one value per arm). "
               + LocomotionObjective.__doc__)
    uses_suckers = True


TASK = Task(
    name="crawl", description="the body crawls on the floor along a commanded direction",
    headline="body_displacement_m", metrics=metrics, params=("direction_deg",),
    env=EnvSpec(
        objective=CrawlObjective,
        # on the floor: the body resting just above the sand, the arms sloping down 7 deg so
        # that their distal halves lie within the suckers' reach of the sand
        config={"arms.pitch_deg": [-7.0] * 8, "body.height_m": 0.042},
        # every action level steps at the default 2.5 ms: the bend-rate bound
        # (muscles.max_curvature_rate_rad_m_s) keeps a sucker-held tip from whipping about its
        # sucker point, which had needed a 1.25 ms step at the CNS level
        time_limit_s=10.0, gym_id="octomj/Crawl-v0", robot="octopus", gait="crawl"))
