"""Crawling (paper Fig. 11): the arms push against the floor with their suckers and the body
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
        time_limit_s=10.0, gym_id="octomj/Crawl-v0", robot="octopus",
        # whole-arm commands co-contract an arm's muscles: a tip held by its sucker then
        # whips about the sucker point at up to ~800 rad/s, which a 2.5 ms step does not
        # resolve (random CNS actions: 13 of 24 episodes diverged within 10 s, measured);
        # half the step resolves it (none of the 24), with the welds of the 2.5 ms step
        cns_config={"sim.timestep_s": 0.00125, "suckers.min_timeconst_s": 0.005}))
