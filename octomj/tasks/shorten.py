"""Shortening (paper Fig. 12, right): the arm shortens by longitudinal contraction at constant
volume. Scenario: ``arm_length_change`` as for elongation (negative when it shortens)."""

from __future__ import annotations

from .base import Task
from .elongate import arm_length_metrics

TASK = Task(name="shorten", description="the arm shortens by longitudinal contraction",
            headline="arm_length_change", metrics=arm_length_metrics, params=("arm",))
