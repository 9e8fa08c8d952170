"""MuJoCo Warp against MuJoCo C on the same controls: the equivalence numbers.

:func:`trajectory_deviation` runs the C model (with the engine plugins) under a control
function evaluated on the C state, records the controls of every control period, replays
them on :class:`~octomj.warp.batch.BatchSim` (every world the same) and compares the body
positions ``xpos`` at every control period. The deviation is relative: the largest
distance between a body's positions in the two runs over the arm length.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import naming as nm
from ..config import Config
from ..controllers.gaits import Gait, SwimGait
from .batch import BatchSim
from .model import build

CONTROL_PERIOD_S = 0.01


def wave_controls(model: mujoco.MjModel):
    """Open-loop controls for a single arm: travelling waves, 1 Hz, phase per actuator."""
    lo, hi = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]
    phase = np.arange(model.nu) * 0.7

    def control(data: mujoco.MjData) -> np.ndarray:
        c = 0.5 * (1.0 + np.sin(2.0 * math.pi * data.time + phase))
        return np.clip(c, lo, hi)
    return control


def swim_controls(model: mujoco.MjModel):
    """The swimming gait (``Gait(SwimGait())``) on the C state."""
    gait = Gait(SwimGait())
    gait.reset(model, np.random.default_rng(0))
    body = model.body(nm.BODY).id
    qadr = int(model.jnt_qposadr[model.body_jntadr[body]])
    lo, hi = model.actuator_ctrlrange[:, 0], model.actuator_ctrlrange[:, 1]

    def control(data: mujoco.MjData) -> np.ndarray:
        action = gait(data.time, {"body_quat": data.qpos[qadr + 3:qadr + 7]})
        return np.clip(action.ctrl, lo, hi)
    return control


@dataclass
class Deviation:
    max_relative: float      # max over bodies, times, worlds of |x_warp - x_c| / arm length
    final_relative: float    # the same at the last time
    worlds_identical: bool   # every world of the batch gave the same trajectory
    steps: int
    arm_length_m: float


def trajectory_deviation(cfg: Config, duration_s: float = 0.5, nworld: int = 1,
                         controls=None, device=None, sim: BatchSim | None = None) -> Deviation:
    """Run C and Warp from the home state on the same controls (module docstring)."""
    if sim is None:
        models = build(cfg, with_c=True)
        sim = BatchSim(models=models, nworld=nworld, device=device)
    else:
        models = sim.models
        if models.c is None:
            models.c = build(sim.cfg, with_c=True).c
        sim.reset()
    mc = models.c
    dc = mujoco.MjData(mc)
    key = mujoco.mj_name2id(mc, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
    if key >= 0:
        mujoco.mj_resetDataKeyframe(mc, dc, key)
    mujoco.mj_forward(mc, dc)
    control = (controls or (swim_controls if cfg.robot == "octopus" else wave_controls))(mc)
    sub = max(1, int(round(CONTROL_PERIOD_S / sim.dt)))
    n_ctrl = max(1, int(round(duration_s / (sub * sim.dt))))
    worst = final = 0.0
    identical = True
    length = float(cfg.arm.length_m)
    for _ in range(n_ctrl):
        dc.ctrl[:] = control(dc)
        sim.set_ctrl(dc.ctrl)
        mujoco.mj_step(mc, dc, sub)
        sim.step(sub)
        xw = sim.get("xpos")
        err = np.linalg.norm(xw - dc.xpos[None], axis=2).max() / length
        identical = identical and bool((xw == xw[:1]).all())
        worst = max(worst, float(err)) if np.isfinite(err) else math.inf
        final = float(err)
    return Deviation(worst, final, identical, n_ctrl * sub, length)
