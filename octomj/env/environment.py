"""dm_control environments on the octomj robot: ``load(task, ...)``.

``load(task, seed=None, action_level="muscle", **kwargs)`` returns a
``dm_control.rl.control.Environment`` built in the manner of ``dm_control/suite``: a
:class:`~octomj.env.physics.Physics` with named state queries, an
:class:`~octomj.env.task.OctoTask` that owns the random state (``task.random``) around the
task's objective (:mod:`octomj.tasks`: ``reach``, ``fetch``, ``swim``, ``crawl``), and one
control step of ``control_dt`` seconds (default 0.02 s, i.e. ``control_dt / sim.timestep_s``
physics steps).

Tasks
    ``reach``  single arm on a fixed base; bring the tip to a target drawn by the task's RNG
               within reach (40-90 % of the arm length, within 60 deg of the arm's axis).
    ``fetch``  single arm, low over the floor, with a 0.05 kg sphere resting within reach;
               bring the object to the mouth (a world site where the octopus' mouth would be
               if this were arm 1: base - R_body (z_arm + z_world)).
    ``swim``   the eight-arm octopus in open water; move the body along a commanded
               horizontal direction (random each episode unless ``direction_deg`` is given).
    ``crawl``  the octopus on the floor with suckers; make forward progress along the
               commanded direction.

Actions (``action_level``)
    ``"muscle"``  every actuator's activation in [0, 1] (the actuators' ctrlrange), in the
                  model's actuator order (arm by arm, segment by segment: long1..long4,
                  radial); for fetch and crawl one sucker value per arm follows.
    ``"cns"``     per arm six stereotyped-command parameters, the activations of the PNS
                  commands of :mod:`octomj.controllers.pns` (Elongate, Shorten, Bend) each
                  control step:
                  ``[elongate level, shorten level, bend level, bend cos, bend sin,
                  bend centre]`` (levels and centre in [0, 1], cos/sin in [-1, 1]). The bend
                  direction is atan2(sin, cos) in the arm frame (0 deg = muscle 1, 270 deg =
                  the sucker side), its level is scaled by min(1, hypot(cos, sin)) so that the
                  map is continuous through (0, 0); the bent region is ``bend_width`` (a
                  fraction of the arm, default 0.3) centred at ``centre`` (0 = base,
                  1 = tip). Fetch and crawl add one sucker value per arm, in arm order, after
                  all the arms' command parameters.
    ``"gait"``    swim and crawl: the task's scenario gait aimed at the episode's direction
                  (:class:`octomj.controllers.gaits.GaitArrays`), with one correction per
                  arm in [-1, 1] added to that arm's stroke drive (swim) or push weight
                  (crawl, whose gait works the suckers), each clipped to [0, 1]; zeros are
                  the scripted gait.
    The mantle (``overrides={"mantle.enabled": True}``, any eight-arm task): its circular
    muscle's activation in [0, 1] and the funnel's aim about the body's x and y axes in
    [-1, 1] (fractions of ``mantle.funnel_range_deg``), named ``mantle_circular``,
    ``funnel_x``, ``funnel_y``: the last three actuators at the muscle level, three entries
    after the arms' at the CNS and gait levels (before any sucker values).
    An action must have the spec's shape and finite entries (else a ValueError names it);
    entries outside the spec's bounds are clipped to them, as a policy's unbounded samples
    (a Gaussian's) are taken by most RL code.
    Sucker value s in [0, 1] (both levels): below ``sucker_threshold`` (0.5) the arm's
    suckers are disarmed and release (K_c = 0); at or above it every sucker of the arm is
    armed with K_c = s * suckers.gain and attaches when within A_d of the object or floor
    (``Suckers.command`` + ``Suckers.update`` before each control step).

Observations
    An ordered dict of float64 arrays in bounded specs (``env.observation_spec()``: every
    entry a ``BoundedArray`` named by its key, see :mod:`octomj.env.task` for the bounds):
    ``h, alpha, beta, radius`` and their ``*_dot`` rates, (n_arms, n); ``tip_pos``
    (n_arms, 3); ``activation`` (nu,), the muscles' activation states (the tasks use 30 ms
    first-order activation dynamics, :data:`ACTIVATION_TIME_S`); with suckers
    ``sucker_attached`` (n_arms, n), which segments hold (the action arms a whole arm, the
    segments attach one by one as they come within reach), and ``sucker_gain`` (n_arms,),
    the K_c each arm's suckers are armed with (what its sucker action sets); per task the
    target, object, mouth, body pose and velocity and the commanded direction.

Actions
    A float64 ``BoundedArray`` whose name joins every entry's label by tabs (dm_control's
    convention for multi-actuator specs): the actuator names, or ``arm{m}_{parameter}``
    (CNS), then ``arm{m}_sucker``.

Rewards
    The reward is the sum of the task's reward terms; ``env.reward_terms`` holds the terms
    of the last step ({name: value}; zeros after a divergence), as Gymnasium's ``info``
    reports them (``reward_<name>``).

Divergence
    A step whose physics raises MuJoCo's instability warnings (or leaves a non-finite state)
    ends the episode: the TimeStep is LAST with reward 0 and discount 0, the physics is reset
    to the home pose, and ``env.diverged`` is True until the next reset. The cause is
    reported once, in ``env.divergence_message`` (and Gymnasium's ``info``), and counted in
    ``env.divergence_count``; MuJoCo's own warning line is kept off the log while the
    environment steps, so a long training run is not flooded with them.
"""

from __future__ import annotations

import time

import collections

import dm_env
import mujoco
import numpy as np
from dm_control.rl import control
from dm_env import specs

from .. import naming as nm
from .. import tasks as _tasks
from ..sim.divergence import QUIET_WARNINGS
from ..config import Config, deep_update, from_dict, parse_overrides
from ..io import read_toml
from ..tasks import Task
from ..errors import ConfigError
from ..tasks.base import make_objective
from ..validation import check_integer, check_number, check_seed, check_substeps
from .physics import make_physics
from .task import OctoTask

#: the tasks with an environment
TASKS = _tasks.ENV_TASKS
CONTROL_DT = 0.02
# First-order muscle activation dynamics of the environments (s). The simulator's default is
# 0 (force follows the command at once); under a random or bang-bang policy that whips the
# distal segments to their bend limits at several hundred rad/s, and crawling with suckers on
# the floor then diverges. 30 ms is within measured muscle activation times (tens of ms).
ACTIVATION_TIME_S = 0.03
#: keyword arguments of :func:`load` that go to the dm_control task rather than the objective
_TASK_KWARGS = ("joint_noise_rad", "bend_width", "sucker_threshold", "correction_bound")


def env_task(task: str) -> Task:
    """The :class:`octomj.tasks.Task` of an environment name; ValueError for any other."""
    t = _tasks.TASKS.get(task.lower()) if isinstance(task, str) else None  # any case
    if t is None or t.env is None:
        scenario = (f" ({task!r} is a scenario with no environment: octomj run {t.name})"
                    if t is not None else "")
        raise ConfigError("task", task, f"expected one of {', '.join(TASKS)}{scenario}",
                          argument=True)
    return t


def task_config(task: str, n_segments: int | None = None, overrides=(), config=None,
                activation_time_s: float | None = ACTIVATION_TIME_S,
                action_level: str = "muscle") -> Config:
    """The configuration a task uses: the task's own changes (and those of its CNS action
    level, with ``action_level = "cns"``), the muscle activation time constant (None: the
    configuration's own), then ``n_segments``, then ``overrides`` (dotted ``KEY=VALUE``
    strings or a mapping of dotted keys to values), on top of ``config`` (a TOML path) if
    given, else the defaults."""
    spec = env_task(task).env
    changes = dict(spec.config)
    if action_level == "cns":
        changes.update(spec.cns_config)
    if activation_time_s is not None:
        changes["muscles.longitudinal.activation_time_s"] = float(activation_time_s)
        changes["muscles.radial.activation_time_s"] = float(activation_time_s)
    if n_segments is not None:  # checked with the configuration's own rule (an integer)
        changes["arm.n_segments"] = n_segments
    data = read_toml(config) if config else {}
    data = deep_update(deep_update(data, parse_overrides(changes)), parse_overrides(overrides))
    cfg = from_dict(data)
    if cfg.robot != spec.robot:
        raise ValueError(f"task {task!r} needs robot = {spec.robot!r}")
    spec.check(cfg)
    return cfg


class Environment(control.Environment):
    """``control.Environment`` that ends an episode cleanly when the physics diverges."""

    def __init__(self, physics, task: OctoTask, cfg: Config, task_name: str, **kwargs):
        self.cfg = cfg              # the configuration the model was built from
        self.task_name = task_name  # the task's name (octomj.tasks)
        self.diverged = False
        self.divergence_message = ""
        self.divergence_count = 0   # episodes this environment ended by a divergence
        self.reward_terms: dict[str, float] = {}  # the last step's reward terms (sum: reward)
        super().__init__(physics, task, **kwargs)

    def reset(self, seed: int | None = None):
        """A new episode; with ``seed``, the task's random state starts anew from it, so the
        episode is the one a fresh ``load(task, seed=seed)`` would begin."""
        if seed is not None:
            _check_seed(seed)
            self._task._random = np.random.RandomState(seed)
        self.diverged = False
        self.divergence_message = ""
        ts = super().reset()
        self.reward_terms = dict(self._task.reward_terms(self._physics))
        return ts

    def step(self, action):
        if self._reset_next_step:
            return self.reset()
        physics = self._physics
        t0 = physics.data.time
        try:
            with QUIET_WARNINGS:  # reported once, as divergence_message (not a log line)
                ts = super().step(action)
        except control.PhysicsError as exc:
            return self._diverge(str(exc), t0)
        if not physics.state_is_finite():
            return self._diverge("non-finite state", t0)
        outside = self._task.out_of_bounds(physics, self._task.last_observation)
        if outside is not None:
            return self._diverge(outside, t0)
        self.reward_terms = dict(self._task.reward_terms(physics))
        return ts

    def observation_spec(self):
        """Bounded float64 specs of every observation entry (one flat spec with
        ``flat_observation``)."""
        spec = self._task.observation_spec(self._physics)
        if not self._flat_observation:
            return spec
        lo = np.concatenate([s.minimum.ravel() for s in spec.values()])
        hi = np.concatenate([s.maximum.ravel() for s in spec.values()])
        key = control.FLAT_OBSERVATION_KEY
        return collections.OrderedDict({key: specs.BoundedArray(lo.shape, np.float64, lo, hi,
                                                                name=key)})

    def _diverge(self, message: str, t0: float):
        self.diverged = True
        self.divergence_count += 1
        self.divergence_message = (f"physics diverged in the control step from t = {t0:.3f} s: "
                                   f"{message}")
        physics = self._physics
        with physics.reset_context():
            model = physics.model.ptr
            key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
            physics.reset(key if key >= 0 else None)
            physics.reset_suckers()
        self._reset_next_step = True
        self.reward_terms = {k: 0.0 for k in self._task.reward_terms(physics)}  # reward 0
        obs = self._task.get_observation(physics)
        if self._flat_observation:
            obs = control.flatten_observation(obs)
        return dm_env.TimeStep(dm_env.StepType.LAST, 0.0, 0.0, obs)


def load(task: str, seed=None, action_level: str = "muscle", *, n_segments: int | None = None,
         overrides=(), config=None, time_limit: float | None = None,
         control_dt: float = CONTROL_DT, flat_observation: bool = False,
         activation_time_s: float | None = ACTIVATION_TIME_S, gait=None,
         **task_kwargs) -> Environment:
    """A dm_control environment for ``task`` (one of :data:`TASKS`).

    ``seed``: an int, a ``numpy.random.RandomState`` or None, the task's random state.
    ``n_segments``: segments per arm (default: the configuration's, 20). ``overrides``:
    dotted ``KEY=VALUE`` strings or a mapping {dotted key: value} (applied after the task's
    own settings); ``config``: an optional TOML path. ``time_limit`` (s, default: the task's,
    5 for reach/fetch, 10 for swim/crawl), ``control_dt`` (s, a whole multiple of
    ``sim.timestep_s``), ``activation_time_s`` (muscle activation time constant, default
    :data:`ACTIVATION_TIME_S`; None keeps the configuration's). ``gait`` (the gait level):
    the gait to correct instead of the task's own, a scenario (name or file) or its
    ``[controller]`` table (:func:`gait_table`). Other keyword arguments go to
    the task (``joint_noise_rad``, ``bend_width``, ``sucker_threshold``; the gait level's
    ``correction_bound``, each arm's correction within +-bound, default 1) or its objective
    (e.g. ``direction_deg``, ``target_speed_m_s``, ``control_cost``, ``target_radius_m``,
    ``deliver_radius_m``; swim and crawl: ``clock_period_s``, a phase observation, "gait"
    at the gait level: the gait's own period).
    """
    spec = env_task(task)
    task = spec.name  # the name in its own case
    _check_seed(seed)
    cfg = task_config(task, n_segments, overrides, config, activation_time_s, action_level)
    check_substeps("control_dt", control_dt, cfg.sim.timestep_s, argument=True)
    physics = make_physics(spec, cfg)
    own = {k: task_kwargs.pop(k) for k in _TASK_KWARGS if k in task_kwargs}
    gait = task_gait(task, action_level, gait)
    objective = make_objective(spec.env, gait_clock(task_kwargs, gait), also=_TASK_KWARGS)
    task_obj = OctoTask(objective, action_level=action_level, random=seed, gait=gait, **own)
    limit = spec.env.time_limit_s if time_limit is None else \
        check_number("time_limit", time_limit, gt=0.0, argument=True)
    task_obj.action_spec(physics)  # binds the action map (task.actions) to this model
    return Environment(physics, task_obj, cfg, task, time_limit=limit,
                       control_timestep=control_dt, flat_observation=flat_observation)


def gait_tasks() -> list[str]:
    """The tasks whose scripted gait the ``gait`` action level corrects."""
    return [t for t in TASKS if env_task(t).env.gait is not None]


def task_gait(task: str, action_level: str, gait=None):
    """The scripted gait that the ``gait`` action level corrects (:func:`gait_table`'s,
    aimed each step at the episode's direction); None at other levels."""
    if action_level != "gait":
        if gait is not None:
            raise ConfigError("gait", gait, "a gait to correct at action_level "
                              f"'gait' only (this environment's: {action_level!r})",
                              argument=True)
        return None
    from ..controllers.cns import from_spec

    return from_spec(gait_table(task, gait)).gait


def gait_clock(kwargs: dict, gait) -> dict:
    """The objective's arguments with ``clock_period_s = "gait"`` made the period of the
    gait corrected (``gait``, from :func:`task_gait`): the clock follows the stroke whichever
    gait lies underneath."""
    if kwargs.get("clock_period_s") != "gait":
        return kwargs
    if gait is None:
        raise ConfigError("clock_period_s", "gait", "the gait's period: at action_level "
                          "'gait' only (else a number of seconds, 0: no clock)", argument=True)
    return {**kwargs, "clock_period_s": float(gait.period_s)}


def gait_table(task: str, gait=None) -> dict:
    """The ``[controller]`` table of the gait that ``task``'s gait level corrects: the task's
    scenario's (``gait`` None), another scenario's (a name or a file: its controller only,
    the environment keeps its own robot and water) or a table itself; of the task's gait
    type, without ``direction_deg`` (each episode's own)."""
    name = env_task(task).env.gait
    if name is None:
        raise ConfigError("action_level", "gait", f"a scripted gait to correct: task "
                          f"{task!r} has none (the gait level exists for "
                          f"{', '.join(gait_tasks())})", argument=True)
    from collections.abc import Mapping
    from os import PathLike

    from ..scenarios import load_scenario

    own = dict(load_scenario(name).controller)
    if gait is None:
        table = own
    elif isinstance(gait, (str, PathLike)):
        table = dict(load_scenario(gait).controller)
    elif isinstance(gait, Mapping):
        table = dict(gait)
    else:
        raise ConfigError("gait", gait, "a scenario name or file, or a [controller] "
                          "table", argument=True)
    if table.get("type") != own["type"]:
        raise ConfigError("gait", gait, f"expected a {own['type']!r} controller, the kind "
                          f"of gait task {task!r} corrects (this one's type: "
                          f"{table.get('type')!r})", argument=True)
    table.pop("direction_deg", None)
    return table


def _check_seed(seed) -> None:
    """None, an integer in [0, 2**32) or a numpy RandomState (dm_control's ``random``)."""
    if not isinstance(seed, np.random.RandomState):
        check_seed("seed", seed, none=True)


def steps_per_second(task: str, n_steps: int = 200, seed: int = 0, **kwargs) -> float:
    """Environment steps (control steps) per wall-clock second under a uniform random policy.

    Build and the first reset are not timed; episode ends inside the run are (they reset)."""
    n_steps = check_integer("n_steps", n_steps, ge=1)
    env = load(task, seed=seed, **kwargs)
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    actions = rng.uniform(spec.minimum, spec.maximum, size=(n_steps,) + spec.shape)
    env.reset()
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    return n_steps / (time.perf_counter() - t0)
