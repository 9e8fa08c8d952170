"""Controllers: the PNS (one per arm), the CNS that schedules it, and eight-arm gaits."""

from .base import Action, Controller, Idle, Observation

__all__ = ["Action", "Controller", "Idle", "Observation"]
