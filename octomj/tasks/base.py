"""What a task declares, and the pieces that several tasks share.

A :class:`Task` is the single definition of one of the paper's simulations: the metrics a
recorded run is judged by (with its headline metric) and, where reinforcement learning makes
sense, an :class:`EnvSpec`: the configuration changes of its environment, the markers its
model adds, its :class:`Objective` (initial conditions, task observations, reward terms),
its time limit and its Gymnasium id. The scenario file of the same name (``octomj run``)
holds the configuration and controller of the paper's run.

Objectives are plain classes on purpose: the dm_control adapter (:mod:`octomj.env`) owns the
random state, the action map and the loop, so this package needs neither dm_control nor a
renderer.
"""

from __future__ import annotations

import abc
import copy
import inspect
import math
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Sequence

import mujoco
import numpy as np

from .. import naming as nm
from ..config import Config
from ..errors import ConfigError
from ..sim.observation import free_joint


# ----------------------------------------------------------------------------- declarations


def _no_check(params: Mapping, cfg: Config) -> None:
    return None


def _no_markers(spec: mujoco.MjSpec, cfg: Config) -> None:
    return None


@dataclass(frozen=True)
class EnvSpec:
    """The environment of a task (see :mod:`octomj.env`)."""

    objective: type                        # an Objective subclass
    config: Mapping[str, Any]              # configuration changes {dotted key: value}
    time_limit_s: float                    # episode length (s)
    gym_id: str                            # the Gymnasium id
    robot: str                             # the robot the objective is written for
    markers: Callable[[mujoco.MjSpec, Config], None] = _no_markers  # world markers
    check: Callable[[Config], None] = lambda cfg: None  # further needs of the objective
    # further changes at the CNS action level (whole-arm commands), after ``config``
    cns_config: Mapping[str, Any] = field(default_factory=dict)
    # the scenario whose [controller] gait the ``gait`` action level corrects (None: none)
    gait: str | None = None


def objective_parameters(cls: type) -> list[str]:
    """The keyword arguments an Objective subclass takes (its own and its bases')."""
    names: list[str] = []
    for klass in cls.__mro__:
        init = klass.__dict__.get("__init__")
        if init is None or klass is object:
            continue
        for p in inspect.signature(init).parameters.values():
            if p.kind is p.KEYWORD_ONLY or p.kind is p.POSITIONAL_OR_KEYWORD:
                if p.name != "self" and p.name not in names:
                    names.append(p.name)
    return names


def make_objective(spec: "EnvSpec", kwargs: Mapping[str, Any],
                   also: tuple[str, ...] = ()) -> "Objective":
    """``spec.objective(**kwargs)``, an unknown keyword refused by name (ConfigError; ``also``:
    the other keywords the caller takes, listed in the message)."""
    allowed = objective_parameters(spec.objective)
    for key in kwargs:
        if key not in allowed:
            others = f"; the environment also takes {', '.join(also)}" if also else ""
            raise ConfigError(key, kwargs[key], "not an argument of this environment; its "
                              f"task's objective takes {', '.join(allowed) or 'none'}" + others,
                              argument=True)
    return spec.objective(**kwargs)


@dataclass(frozen=True)
class Task:
    """One task: what its runs are measured by, and its environment (None: no environment)."""

    name: str
    description: str
    headline: str                          # the metric that sums up a run
    metrics: Callable[["Recorded"], dict]  # the task's metrics of a recorded run
    check: Callable[[Mapping, Config], None] = _no_check  # needs of its [metrics] table
    summary: tuple[str, ...] = ()          # metrics shown before the headline in a summary
    env: EnvSpec | None = None
    params: tuple[str, ...] = field(default=())  # [metrics] keys it reads


# ----------------------------------------------------------------------------- recorded runs


class Recorded:
    """A recorded run as the metrics see it: model, configuration, trajectory arrays and the
    scenario's [metrics] parameters, with forward kinematics of any recorded state."""

    def __init__(self, model: mujoco.MjModel, cfg: Config, trajectory: Mapping[str, np.ndarray],
                 params: Mapping[str, Any]):
        self.model, self.cfg, self.traj, self.params = model, cfg, trajectory, params
        self._data = mujoco.MjData(model)

    @property
    def qpos(self) -> np.ndarray:
        return self.traj["qpos"]

    @property
    def time(self) -> np.ndarray:
        return self.traj["time"]

    @property
    def arm(self) -> int:
        """The arm measured (``arm`` in [metrics], default 1)."""
        return int(self.params.get("arm", 1))

    def at(self, qpos) -> mujoco.MjData:
        """A scratch MjData with ``qpos`` and its kinematics."""
        self._data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, self._data)
        return self._data

    def object_name(self) -> str | None:
        """``object`` in [metrics], else the first object of the configuration."""
        if "object" in self.params:
            return self.params["object"]
        return self.cfg.objects[0].name if self.cfg.objects else None

    def body_free(self) -> int | None:
        """qpos address of the body's free joint (None for a single arm)."""
        bid = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, nm.BODY)
        free = free_joint(self.model, bid) if bid >= 0 else None
        return None if free is None else free[0]


def body_length_m(cfg: Config) -> float:
    """Body diameter + 2 arm lengths for the octopus; the arm length for a single arm."""
    if cfg.robot == "octopus":
        return 2.0 * cfg.body.radius_m + 2.0 * cfg.arm.length_m
    return cfg.arm.length_m


def require_object(task: str) -> Callable[[Mapping, Config], None]:
    """The check of a task that needs an object in the configuration."""
    def check(params: Mapping, cfg: Config) -> None:
        if not cfg.objects:
            raise ConfigError("config.objects", [], f"{task} needs an object ([[config.objects]])")
    return check


# ----------------------------------------------------------------------------- headings


def heading(direction_deg: float) -> np.ndarray:
    """The unit vector of a horizontal direction (degrees from +x towards +y)."""
    a = math.radians(float(direction_deg))
    return np.array([math.cos(a), math.sin(a)])


def along(delta_xy: np.ndarray, direction: np.ndarray) -> float:
    """The component of a horizontal displacement or velocity along ``direction`` (m)."""
    return float(delta_xy @ direction)


def along_each(delta_xy: np.ndarray, direction: np.ndarray) -> np.ndarray:
    """:func:`along` over a leading world axis (or none): (..., 2) against (..., 2)."""
    return delta_xy[..., 0] * direction[..., 0] + delta_xy[..., 1] * direction[..., 1]


def scalar(x):
    """A 0-d result as a float, a batch's (N,) array as it is: the objectives compute one
    world's terms and a batch's with the same code."""
    return float(x) if np.ndim(x) == 0 else np.asarray(x)


# ----------------------------------------------------------------------------- observations

#: Bounds of observed quantities that have no natural one. A state beyond them has left any
#: motion this robot makes (random bang-bang policies stay below 300 rad/s and 7 m/s, measured)
#: and the environment ends the episode there as a divergence.
MAX_SPEED_M_S = 50.0       # linear velocities and strut rates
MAX_RATE_RAD_S = 5000.0    # angular velocities and bend rates
WORLD_M = 100.0            # world positions: the configuration's bound on placements


def box(shape, lo: float, hi: float) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) arrays of ``shape`` filled with ``lo`` and ``hi``."""
    return np.full(shape, float(lo)), np.full(shape, float(hi))


def position_bounds(shape=(3,)) -> tuple[np.ndarray, np.ndarray]:
    return box(shape, -WORLD_M, WORLD_M)


def offset_bounds(shape=(3,)) -> tuple[np.ndarray, np.ndarray]:
    """A difference of two world positions."""
    return box(shape, -2.0 * WORLD_M, 2.0 * WORLD_M)


def free_velocity_bounds() -> tuple[np.ndarray, np.ndarray]:
    """A free joint's qvel: linear (m/s) then angular (rad/s)."""
    hi = np.array([MAX_SPEED_M_S] * 3 + [MAX_RATE_RAD_S] * 3)
    return -hi, hi


# ----------------------------------------------------------------------------- objectives


class Objective(abc.ABC):
    """What an environment asks of the agent: initial conditions (drawn from the episode's
    random state), the task's own observations and the reward terms (already weighted; the
    reward is their sum).

    ``physics`` is :class:`octomj.env.Physics` (named state queries); ``random`` is the
    episode's ``numpy.random.RandomState``, owned by the environment's task.
    """

    uses_suckers = False
    #: the attributes that :meth:`randomize` draws per episode (arrays); a batch of worlds
    #: stacks them (:meth:`stacked`), and every other method works on one world's Physics
    #: or on a batch's (a leading world axis on every query and on these attributes)
    episode_state: tuple[str, ...] = ()

    def __init__(self, control_cost: float = 0.01):
        self.control_cost = float(control_cost)

    @classmethod
    def stacked(cls, objectives: Sequence["Objective"]) -> "Objective":
        """One objective for a batch of worlds: a copy of the first with each episode state
        attribute stacked over ``objectives`` (world i's in row i)."""
        out = copy.copy(objectives[0])
        for name in cls.episode_state:
            setattr(out, name, np.stack([np.asarray(getattr(o, name)) for o in objectives]))
        return out

    def subset(self, rows) -> "Objective":
        """This stacked objective for the worlds ``rows`` only (a mask or indices): a copy
        whose episode state holds those rows."""
        if not self.episode_state:
            return self
        out = copy.copy(self)
        for name in self.episode_state:
            setattr(out, name, getattr(self, name)[rows])
        return out

    def restack(self, objectives: Sequence["Objective"], worlds) -> None:
        """Rows ``worlds`` of this stacked objective from those worlds' objectives (after
        their episodes were drawn anew)."""
        for name in self.episode_state:
            rows = getattr(self, name)
            for i in worlds:
                rows[int(i)] = getattr(objectives[int(i)], name)

    def randomize(self, physics, random: np.random.RandomState) -> None:
        """Task-specific initial conditions (positions before the first forward pass)."""

    def task_observations(self, physics) -> dict[str, np.ndarray]:
        return {}

    def observation_bounds(self, physics) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """(low, high) of every entry of :meth:`task_observations`, same keys and shapes."""
        return {}

    @abc.abstractmethod
    def reward_terms(self, physics) -> dict[str, float]:
        """Named reward terms (already weighted); the reward is their sum."""

    def control_term(self, physics):
        """``-control_cost * mean(ctrl^2)`` (a float, or (N,) for a batch)."""
        return -self.control_cost * physics.control_effort()
