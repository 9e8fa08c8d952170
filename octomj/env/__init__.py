"""Reinforcement-learning environments on the octomj robot.

``octomj.env.load(task, seed=None, action_level="muscle", **kwargs)`` gives a dm_control
``control.Environment`` for ``reach``, ``fetch``, ``swim`` or ``crawl`` (see
:mod:`octomj.env.environment`; each task is defined in :mod:`octomj.tasks`);
:class:`BatchEnvironment` N MuJoCo C worlds of one behind one dm_env-style interface, on one
thread per core (:mod:`octomj.env.batch_env`; :func:`octomj.batched.load_batch` makes a batch
of either backend). The package is
laid out as dm_control's suite is: :mod:`~octomj.env.physics` (the model and named state
queries), :mod:`~octomj.env.actions` (the action map), :mod:`~octomj.env.task` (the dm_control
task around a task's objective), :mod:`~octomj.env.environment` (the loop and ``load``) and,
when gymnasium is installed, :mod:`~octomj.env.gym`. Importing this package registers
``octomj/Reach-v0``, ``octomj/Fetch-v0``, ``octomj/Swim-v0`` and ``octomj/Crawl-v0`` with
gymnasium if it is installed; gymnasium is optional and ``import octomj`` never needs it.
"""

from __future__ import annotations

# before dm_control picks its OpenGL backend: headless EGL unless the user chose one
from .. import render as _render  # noqa: F401  isort: skip

from .actions import ACTION_LEVELS, CNS_PARAMS
from .batch_env import BatchEnvironment, available_cores, batch_steps_per_second
from .environment import (ACTIVATION_TIME_S, CONTROL_DT, TASKS, Environment, env_task, load,
                          steps_per_second, task_config)
from .physics import Physics
from .task import OctoTask

try:
    import gymnasium as _gymnasium  # noqa: F401
except ImportError:  # gymnasium is optional
    HAVE_GYMNASIUM = False
else:
    HAVE_GYMNASIUM = True

if HAVE_GYMNASIUM:
    from .gym import ENV_IDS, OctoGymEnv, register_envs

    register_envs()

__all__ = ["ACTION_LEVELS", "CNS_PARAMS", "ACTIVATION_TIME_S", "CONTROL_DT", "TASKS",
           "BatchEnvironment", "Environment", "OctoTask", "Physics", "env_task", "load",
           "steps_per_second", "batch_steps_per_second", "available_cores",
           "task_config", "HAVE_GYMNASIUM"]
if HAVE_GYMNASIUM:
    __all__ += ["ENV_IDS", "OctoGymEnv", "register_envs"]
