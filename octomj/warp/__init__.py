"""Batched simulation on MuJoCo Warp: thousands of octopuses stepped together.

Needs the ``warp`` extra (``pip install 'octomj[warp]'``: mujoco-warp 4.0.0, warp-lang); runs
on Warp's CPU device or a CUDA GPU. ``import octomj`` never imports this package.

* :mod:`~octomj.warp.model`: the model without its C engine plugins, their configurations
  and the arm topology;
* :mod:`~octomj.warp.forces`: the plugins' forces (drag and lift of Eq. 24, body damping,
  buoyancy, the radial-muscle remainder) as Warp kernels in a passive-force callback;
* :mod:`~octomj.warp.batch`: :class:`BatchSim`, N worlds with per-world controls, welds,
  resets, divergence flags and recording;
* :mod:`~octomj.warp.compare`: trajectories against MuJoCo C on the same controls;
* :mod:`~octomj.warp.bench`: ``octomj bench --backend warp --worlds N``;
* :mod:`~octomj.warp.world`: the task definitions (:mod:`octomj.tasks`) on one world of a
  batch: the Warp configuration of a task, its model, named state queries per world;
* :mod:`~octomj.warp.suckers`: :class:`BatchSuckers`, the sucker rules
  (:class:`octomj.sim.suckers.SuckerArrays`) of every world (the ground or an object: one
  connect per target in the Warp model, since MuJoCo Warp shares ``eq_obj2id`` across
  worlds);
* :mod:`~octomj.warp.vector_env`: swim, reach, crawl and fetch as a
  ``gymnasium.vector.VectorEnv``, read from their task definitions;
* :mod:`~octomj.warp.batch_env`: the same worlds behind the dm_env-style batch interface
  (:func:`octomj.batched.load_batch` with ``backend="warp"``).

The environments (``WarpVectorEnv``, ``WARP_TASKS``) need gymnasium and dm-control and are
imported on first use, so that the batch and its bench run without them.
"""

from __future__ import annotations

from .batch import BatchSim
from .forces import PassiveForces
from .model import build, split_plugins

__all__ = ["BatchSim", "PassiveForces", "build", "split_plugins", "WARP_TASKS",
           "WarpVectorEnv"]


def __getattr__(name: str):
    if name in ("WARP_TASKS", "WarpVectorEnv"):
        from . import vector_env

        return getattr(vector_env, name)
    raise AttributeError(f"module 'octomj.warp' has no attribute {name!r}")
