"""Elongation (paper Fig. 12, left): the arm lengthens by radial contraction at constant volume.

Scenario: the relative change of the measured arm's length from the first to the last
recorded state (``arm_length_change``, positive when it lengthens).
"""

from __future__ import annotations

from ..kinematics import ArmIndex, ArmState
from .base import Recorded, Task


def arm_length_metrics(rec: Recorded) -> dict:
    """Length of arm ``rec.arm`` at the first and last recorded states, and their ratio - 1."""
    idx = ArmIndex.from_model(rec.model, rec.arm)
    l0 = ArmState.from_qpos(idx, rec.qpos[0]).length()
    l1 = ArmState.from_qpos(idx, rec.qpos[-1]).length()
    return {"arm_length_change": (l1 - l0) / l0, "arm_length_initial_m": l0,
            "arm_length_final_m": l1}


TASK = Task(name="elongate", description="the arm lengthens by radial contraction",
            headline="arm_length_change", metrics=arm_length_metrics, params=("arm",))
