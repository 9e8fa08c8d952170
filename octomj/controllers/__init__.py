"""Controllers: the PNS (one per arm), the CNS that schedules it, and eight-arm gaits."""

from .base import Action, Controller, Idle, Observation, SuckerCommand
from .gaits import GaitArrays
from .closed_loop import ReachTo
from .cns import CrawlGait, Gait, Phases, Schedule, SwimGait, from_spec
from .pns import PNS, Bend, Elongate, Grasp, Reach, Release, Shorten

__all__ = ["Action", "GaitArrays", "Bend", "Controller", "CrawlGait", "Elongate", "Gait", "Grasp", "Idle",
           "Observation", "PNS", "Phases", "SuckerCommand", "Reach", "ReachTo", "Release", "Schedule", "Shorten",
           "SwimGait",
           "from_spec"]
