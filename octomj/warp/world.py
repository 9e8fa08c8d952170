"""The task definitions (:mod:`octomj.tasks`) on a MuJoCo Warp batch: one world at a time.

* :func:`warp_task_config`: the configuration of a task's environment,
  :func:`octomj.env.task_config` (the task's changes, the environments' muscle activation
  time constant, ``n_segments``, overrides), with one substitution: MuJoCo Warp has only the
  CG and Newton solvers, so PGS (swim's choice, for speed on MuJoCo C) becomes Newton, the
  project's reference solver (``config.sim.solver``); any other solver is kept.
* :func:`warp_task_models`: the task's model (its markers, e.g. reach's mocap target,
  :func:`octomj.env.physics.make_xml`) without the C engine plugins (:mod:`.model`).
* :class:`WorldPhysics`: named state queries of one world, for the task's objective and for
  :class:`octomj.env.OctoTask`'s observation, bound, action and reset code. It is an
  :class:`octomj.env.Physics` of the plugin-free model (so ``h()``, ``alpha()``, ...,
  ``tip_positions()``, ``body_*()``, ``control_effort()``, ``cfg``, ``observer`` and
  ``data`` are the very queries the dm_control and Gymnasium environments use) holding a
  copy of world ``i``'s state (qpos, qvel, act, ctrl, mocap, time) taken from the batch,
  with its kinematics (``xpos``, ``xmat``, ``site_xpos``) recomputed on the host in float64.
  Worlds go through it one after another in a Python loop: correct, not fast (about a
  kinematics pass and the objective's numpy per world and control step).

Suckers: :class:`octomj.warp.suckers.BatchSuckers` keeps one ``octomj.sim.suckers.Suckers`` per
world and runs it on this Physics; their targets are the ground (crawl) and objects (fetch),
each with its own connect in the Warp model (:func:`octomj.warp.model.add_target_connects`).
"""

from __future__ import annotations

from dataclasses import replace

import mujoco
import numpy as np

from ..config import Config
from ..env import ACTIVATION_TIME_S, Physics, env_task, task_config
from ..env.physics import make_xml
from ..tasks import ENV_TASKS, Task
from .model import Models, build

#: MuJoCo Warp's stand-in for a solver it does not have
SOLVER_SUBSTITUTES = {"pgs": "newton"}


def needs_suckers(task: str) -> bool:
    return bool(env_task(task).env.objective.uses_suckers)


#: the environment tasks that run on MuJoCo Warp: all of them (suckers on the ground or on
#: an object: :mod:`octomj.warp.suckers`)
WARP_TASKS = tuple(ENV_TASKS)


def warp_task(task: str) -> Task:
    """The task of a Warp environment; ValueError for a task without one."""
    if task not in WARP_TASKS:
        raise ValueError(f"task = {task!r} has no environment: the Warp environments are "
                         + ", ".join(WARP_TASKS))
    return env_task(task)


def warp_task_config(task: str, n_segments: int | None = None, overrides=(), config=None,
                     activation_time_s: float | None = ACTIVATION_TIME_S,
                     action_level: str = "muscle") -> Config:
    """:func:`octomj.env.task_config` with the solver MuJoCo Warp has (module docstring)."""
    warp_task(task)
    cfg = task_config(task, n_segments, overrides, config, activation_time_s, action_level)
    solver = SOLVER_SUBSTITUTES.get(cfg.sim.solver)
    if solver is not None:
        cfg = replace(cfg, sim=replace(cfg.sim, solver=solver))
    return cfg


def warp_task_models(task: str, cfg: Config, with_c: bool = False) -> Models:
    """The task's model of ``cfg`` (with its markers), ready for :class:`BatchSim`."""
    return build(cfg, with_c=with_c, xml=make_xml(warp_task(task), cfg))


class WorldPhysics:
    """One world of a batch at a time, as an :class:`octomj.env.Physics` (module docstring).

    ``physics``: the Physics; :meth:`load` copies world ``i`` of a state dict (from
    :meth:`read`) into it and recomputes its kinematics; :meth:`state` is its state to write
    back into a world (:meth:`write`) after a reset drew initial conditions on it.
    """

    FIELDS = ("qpos", "qvel", "act", "ctrl", "mocap_pos", "mocap_quat")

    def __init__(self, models: Models):
        self.physics = Physics.from_xml_string(models.bare_xml)
        self.physics.cfg = models.cfg
        d = self.physics.data.ptr
        self.fields = tuple(f for f in self.FIELDS if getattr(d, f).size)
        self.world = -1  # the world loaded last

    @property
    def model(self) -> mujoco.MjModel:
        return self.physics.model.ptr

    @property
    def data(self) -> mujoco.MjData:
        return self.physics.data.ptr

    def read(self, sim) -> dict[str, np.ndarray]:
        """Every world's state from a :class:`BatchSim`, as host copies."""
        out = {f: np.array(sim.get(f)) for f in self.fields}
        out["time"] = np.array(sim.time())
        return out

    def kinematics(self) -> None:
        mujoco.mj_kinematics(self.model, self.data)

    def load(self, state: dict[str, np.ndarray], i: int) -> Physics:
        """World ``i`` of ``state`` into the Physics, with its kinematics."""
        d = self.data
        for f in self.fields:
            getattr(d, f)[:] = state[f][i]
        d.time = float(state["time"][i])
        self.kinematics()
        self.world = int(i)
        return self.physics

    def state(self) -> dict[str, np.ndarray]:
        """The Physics' state (copies), for :meth:`write`."""
        return {f: getattr(self.data, f).copy() for f in self.fields}

    def write(self, sim, rows: dict[int, dict[str, np.ndarray]]) -> None:
        """{world: :meth:`state`} into those worlds of ``sim`` (the others untouched)."""
        for f in self.fields:
            sim.set_worlds(f, {w: s[f] for w, s in rows.items()})
