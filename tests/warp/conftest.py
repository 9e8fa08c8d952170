"""Shared fixtures of the MuJoCo Warp tests (skipped where mujoco-warp is not installed).

Warp compiles its kernels on first use (~30 s on one CPU core, then cached in Warp's kernel
cache directory), so the models are built once per session and kept small (4 segments); they are the task
definitions' configurations (:func:`octomj.warp.world.warp_task_config`).
"""

from __future__ import annotations

import importlib.util

import pytest

if importlib.util.find_spec("mujoco_warp") is None:  # optional dependency: the warp extra
    collect_ignore_glob = ["test_*.py"]
else:
    from octomj.warp.batch import quiet_warp

    quiet_warp()


@pytest.fixture(scope="session")
def swim_models():
    from octomj.warp.model import build
    from octomj.warp.world import warp_task_config
    return build(warp_task_config("swim", 4), with_c=True)


@pytest.fixture(scope="session")
def swim_sim(swim_models):
    from octomj.warp.batch import BatchSim
    return BatchSim(models=swim_models, nworld=3, device="cpu")
