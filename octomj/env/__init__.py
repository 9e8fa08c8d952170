"""Reinforcement-learning environments on the octomj robot.

``octomj.env.load(task, seed=None, action_level="muscle", **kwargs)`` gives a dm_control
``control.Environment`` for ``reach``, ``fetch``, ``swim`` or ``crawl`` (see
:mod:`octomj.env.suite`). When gymnasium is installed, importing this package also registers
``octomj/Reach-v0``, ``octomj/Fetch-v0``, ``octomj/Swim-v0`` and ``octomj/Crawl-v0``
(:mod:`octomj.env.gym`); gymnasium is optional and ``import octomj`` never needs it.
"""

from __future__ import annotations

from .suite import (ACTION_LEVELS, CNS_PARAMS, TASKS, Environment, Physics, load,
                    steps_per_second, task_config)

try:
    import gymnasium as _gymnasium  # noqa: F401
except ImportError:  # gymnasium is optional
    HAVE_GYMNASIUM = False
else:
    HAVE_GYMNASIUM = True

if HAVE_GYMNASIUM:
    from .gym import ENV_IDS, OctoGymEnv, register_envs

    register_envs()

__all__ = ["ACTION_LEVELS", "CNS_PARAMS", "TASKS", "Environment", "Physics", "load",
           "steps_per_second", "task_config", "HAVE_GYMNASIUM"]
if HAVE_GYMNASIUM:
    __all__ += ["ENV_IDS", "OctoGymEnv", "register_envs"]
