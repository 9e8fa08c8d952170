import mujoco
import numpy as np

from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import build_model


def test_arm_hanging_in_water_settles_without_drift():
    """No muscle input, equivalent gravity in water: the arm sags and comes to rest.

    Bar: within 5 s simulated, no NaN, no MuJoCo warning, the tip moves < 1 mm over the
    last 0.5 s and ends below its start (it sags under g_e, it does not float away).
    """
    model = build_model(load_config(overrides=["robot='arm'"]))
    data = mujoco.MjData(model)
    tip = model.body(nm.segment(1, 20)).id
    mujoco.mj_forward(model, data)
    start = data.xpos[tip].copy()
    steps = int(round(5.0 / model.opt.timestep))
    late = steps - int(round(0.5 / model.opt.timestep))
    path = np.empty((steps, 3))
    for k in range(steps):
        mujoco.mj_step(model, data)
        path[k] = data.xpos[tip]
    assert np.isfinite(path).all() and all(w.number == 0 for w in data.warning)
    assert np.ptp(path[late:], axis=0).max() < 1e-3
    assert path[-1, 2] < start[2] - 1e-3
    assert np.abs(data.qvel).max() < 0.05
