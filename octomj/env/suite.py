"""dm_control tasks on the octomj robot: reach, fetch, swim and crawl.

``load(task, seed=None, action_level="muscle", **kwargs)`` returns a
``dm_control.rl.control.Environment`` built in the manner of ``dm_control/suite``: a
:class:`Physics` subclass with named state queries, a ``base.Task`` subclass per task that
owns the random state (``task.random``), and one control step of ``control_dt`` seconds
(default 0.02 s, i.e. ``control_dt / sim.timestep_s`` physics steps).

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
    ``"cns"``     per arm six stereotyped-command parameters, run through the PNS command
                  classes of :mod:`octomj.controllers.pns` each control step:
                  ``[elongate level, shorten level, bend level, bend cos, bend sin,
                  bend centre]`` (levels and centre in [0, 1], cos/sin in [-1, 1]). The bend
                  direction is atan2(sin, cos) in the arm frame (0 deg = muscle 1, 270 deg =
                  the sucker side), its level is scaled by min(1, hypot(cos, sin)) so that the
                  map is continuous through (0, 0); the bent region is ``bend_width`` (a
                  fraction of the arm, default 0.3) centred at ``centre`` (0 = base,
                  1 = tip). Fetch and crawl add one sucker value per arm, in arm order, after
                  all the arms' command parameters.
    Sucker value s in [0, 1] (both levels): below ``sucker_threshold`` (0.5) the arm's
    suckers are disarmed and release (K_c = 0); at or above it every sucker of the arm is
    armed with K_c = s * suckers.gain and attaches when within A_d of the object or floor
    (``Suckers.command`` + ``Suckers.update`` before each control step).

Observations
    An ordered dict of float64 arrays (see ``Task.get_observation`` of each task):
    ``h, alpha, beta, radius`` and their ``*_dot`` rates, (n_arms, n); ``tip_pos``
    (n_arms, 3); ``activation`` (nu,), the muscles' activation states (the tasks use 30 ms
    first-order activation dynamics, :data:`ACTIVATION_TIME_S`); per task the target, object, mouth, body pose and velocity, commanded
    direction and sucker states. Reward terms are reported as scalar observations named
    ``reward_<term>``; the reward is their sum (dm_env has no ``info``).

Divergence
    A step whose physics raises MuJoCo's instability warnings (or leaves a non-finite state)
    ends the episode: the TimeStep is LAST with reward 0 and discount 0, the physics is reset
    to the home pose, and ``env.diverged`` is True until the next reset.
"""

from __future__ import annotations

import abc
import collections
import math
import time

import mujoco
import numpy as np

# before dm_control picks its OpenGL backend: headless EGL unless the user chose one
from .. import render as _render  # noqa: F401  isort: skip
from dm_control import mujoco as dm_mujoco
from dm_control.rl import control
from dm_control.suite import base
from dm_control.utils import rewards
from dm_env import specs

import octomj  # noqa: F401  (registers the MuJoCo engine plugins)

from .. import naming as nm
from ..config import Config, load_config
from ..controllers.pns import PNS, Bend, Elongate, Shorten
from ..kinematics import count_arms
from ..mjcf_builder import arm_base_frame, build_spec, spec_xml
from ..simulation import Observer
from ..suckers import SuckerCommand, Suckers

TASKS = ("reach", "fetch", "swim", "crawl")
ACTION_LEVELS = ("muscle", "cns")
CNS_PARAMS = ("elongate", "shorten", "bend", "bend_cos", "bend_sin", "bend_centre")

_DEFAULT_TIME_LIMIT = {"reach": 5.0, "fetch": 5.0, "swim": 10.0, "crawl": 10.0}
CONTROL_DT = 0.02
# First-order muscle activation dynamics of the environments (s). The simulator's default is
# 0 (force follows the command at once); under a random or bang-bang policy that whips the
# distal segments to their bend limits at several hundred rad/s, and crawling with suckers on
# the floor then diverges. 30 ms is within measured muscle activation times (tens of ms).
ACTIVATION_TIME_S = 0.03
TARGET_NAME = "target"
FETCH_OBJECT = "object"

# Per-task configuration on top of the defaults (overrides given by the caller come after).
_BASE_OVERRIDES = {
    "reach": ["robot='arm'"],
    # The arm lies 8 cm above the floor; the object rests on the floor in front of it.
    "fetch": ["robot='arm'", "single_arm.base_pos_m=[0.0, 0.0, 0.08]"],
    # Open water: the body starts high so that it does not reach the floor in an episode (idle,
    # the 2 % denser-than-water octopus sinks at ~9 cm/s, its terminal speed in arm drag).
    # PGS: random strokes drive a few bend joints into their limits; Newton's solve of those
    # few rows factors the whole 486-dof Hessian (swim 137 -> 210 steps/s measured; with
    # crawl's hundreds of contact and sucker rows Newton is the faster, 92 against 40)
    "swim": ["body.height_m=1.5", "sim.solver='pgs'"],
    # On the floor: the body resting just above the sand, the arms sloping down 7 deg so that
    # their distal halves lie within the suckers' reach of the sand.
    "crawl": ["arms.pitch_deg=[-7.0, -7.0, -7.0, -7.0, -7.0, -7.0, -7.0, -7.0]",
              "body.height_m=0.042"],
}


# ----------------------------------------------------------------------------- physics


class Physics(dm_mujoco.Physics):
    """MuJoCo physics of an octomj model with named state queries.

    Arm quantities are (n_arms, n) arrays, segment 1 at the base; a single arm has
    n_arms = 1. ``cfg`` (the :class:`octomj.config.Config` the model was built from) is set
    by :func:`make_physics`.
    """

    cfg: Config | None = None

    # -- bookkeeping shared with octomj.simulation (one source of truth for the indices)

    @property
    def observer(self) -> Observer:
        ptr = self.model.ptr
        obs = getattr(self, "_octo_observer", None)
        if obs is None or obs.model is not ptr:
            names = tuple(o.name for o in self.cfg.objects) if self.cfg is not None else ()
            obs = Observer(ptr, names)
            self._octo_observer = obs
        return obs

    @property
    def suckers(self) -> Suckers:
        s = getattr(self, "_octo_suckers", None)
        if s is None or s.model is not self.model.ptr:
            s = self.reset_suckers()
        return s

    def reset_suckers(self) -> Suckers:
        """Fresh sucker bookkeeping (all free, K_c = 0); call after a physics reset."""
        data = self.data.ptr
        data.eq_active[:] = self.model.ptr.eq_active0
        s = Suckers(self.model.ptr, self.cfg if self.cfg is not None else Config())
        self._octo_suckers = s
        return s

    @property
    def n_arms(self) -> int:
        return self.observer.n_arms

    @property
    def n_segments(self) -> int:
        return self.observer.n

    # -- segment state

    def _q(self, key):
        return self.data.qpos[self.observer.q[key]].copy()

    def _v(self, key):
        return self.data.qvel[self.observer.v[key]].copy()

    def h(self) -> np.ndarray:
        """Strut lengths h (m), (n_arms, n)."""
        return self._q("h")

    def alpha(self) -> np.ndarray:
        """Bend about the platform's v axis (rad), (n_arms, n)."""
        return self._q("alpha")

    def beta(self) -> np.ndarray:
        """Bend about the platform's u axis (rad), (n_arms, n)."""
        return self._q("beta")

    def radius(self) -> np.ndarray:
        """Platform radii R_t (m), (n_arms, n), in either arm form."""
        return self.observer.radii(self.data.qpos, self.data.qvel)[0].copy()

    def h_dot(self) -> np.ndarray:
        return self._v("h_dot")

    def alpha_dot(self) -> np.ndarray:
        return self._v("alpha_dot")

    def beta_dot(self) -> np.ndarray:
        return self._v("beta_dot")

    def radius_dot(self) -> np.ndarray:
        return self.observer.radii(self.data.qpos, self.data.qvel)[1].copy()

    def tip_positions(self) -> np.ndarray:
        """World position of each arm's last segment body, (n_arms, 3)."""
        return self.data.xpos[self.observer.tip_bodies].copy()

    def sucker_positions(self) -> np.ndarray:
        """World positions of every sucker site, (n_arms, n, 3)."""
        s = self.suckers
        return self.data.site_xpos[s.site.ravel()].reshape(s.site.shape + (3,)).copy()

    def sucker_attached(self) -> np.ndarray:
        """(n_arms, n) 1.0 where a sucker is attached, else 0.0."""
        return self.suckers.active_mask().astype(float)

    def sucker_gain(self) -> np.ndarray:
        """(n_arms, n) K_c of each sucker."""
        return self.suckers.gain.copy()

    # -- body

    def has_body(self) -> bool:
        return self.observer.body_free is not None

    def body_position(self) -> np.ndarray:
        qa, _ = self.observer.body_free
        return self.data.qpos[qa:qa + 3].copy()

    def body_quaternion(self) -> np.ndarray:
        qa, _ = self.observer.body_free
        return self.data.qpos[qa + 3:qa + 7].copy()

    def body_velocity(self) -> np.ndarray:
        """(6,): linear velocity (world frame), angular velocity (body frame)."""
        _, da = self.observer.body_free
        return self.data.qvel[da:da + 6].copy()

    def body_rotation(self) -> np.ndarray:
        return self.data.xmat[self.observer.body_id].reshape(3, 3).copy()

    # -- objects and mouth

    def object_position(self, name: str = FETCH_OBJECT) -> np.ndarray:
        return self.data.xpos[self.model.ptr.body(name).id].copy()

    def object_velocity(self, name: str = FETCH_OBJECT) -> np.ndarray:
        b, free = self.observer.objects[name]
        _, da = free
        return self.data.qvel[da:da + 6].copy()

    def mouth_position(self) -> np.ndarray:
        sid = self.observer.mouth
        if sid < 0:
            raise ValueError("the model has no mouth site")
        return self.data.site_xpos[sid].copy()

    def control_effort(self) -> float:
        """Mean squared activation of all actuators."""
        ctrl = self.data.ctrl
        return float(np.mean(np.square(ctrl))) if ctrl.size else 0.0

    def state_is_finite(self) -> bool:
        d = self.data
        return bool(np.isfinite(d.qpos).all() and np.isfinite(d.qvel).all()
                    and np.isfinite(d.act).all())


def task_config(task: str, n_segments: int | None = None, overrides=(), config=None,
                activation_time_s: float | None = ACTIVATION_TIME_S) -> Config:
    """The configuration a task uses: the task's base settings, the muscle activation time
    constant (None: the configuration's own), then ``n_segments``, then ``overrides``
    (dotted KEY=VALUE strings, as ``load_config`` takes), from ``config`` (a TOML path) if
    given."""
    if task not in TASKS:
        raise ValueError(f"task = {task!r}: expected one of {', '.join(TASKS)}")
    items = list(_BASE_OVERRIDES[task])
    if activation_time_s is not None:
        items += [f"muscles.longitudinal.activation_time_s={float(activation_time_s)!r}",
                  f"muscles.radial.activation_time_s={float(activation_time_s)!r}"]
    if n_segments is not None:
        items.append(f"arm.n_segments={int(n_segments)}")
    if task == "fetch":
        items.append("objects=[{name='object', pos_m=[0.15, 0.0, 0.022]}]")
    items += list(overrides)
    cfg = load_config(config, items)
    if task in ("swim", "crawl") and cfg.robot != "octopus":
        raise ValueError(f"task {task!r} needs robot = 'octopus'")
    if task in ("reach", "fetch") and cfg.robot != "arm":
        raise ValueError(f"task {task!r} needs robot = 'arm'")
    if task == "fetch" and not any(o.name == FETCH_OBJECT for o in cfg.objects):
        raise ValueError("task 'fetch' needs an object named 'object'")
    return cfg


def single_arm_mouth(cfg: Config) -> np.ndarray:
    """Where the body's mouth would be for a single arm mounted as arm 1 of the octopus."""
    a = cfg.single_arm
    rot = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))
    return np.asarray(a.base_pos_m) - cfg.body.radius_m * (rot[:, 2] + np.array([0, 0, 1.0]))


def make_xml(task: str, cfg: Config) -> str:
    """The task's MJCF: the octomj model plus task markers (target mocap body, world mouth)."""
    spec = build_spec(cfg)
    world = spec.worldbody
    if task == "reach":
        body = world.add_body(name=TARGET_NAME, mocap=True, pos=[0.2, 0.0, 0.3])
        body.add_geom(name=TARGET_NAME, type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[0.008, 0, 0],
                      contype=0, conaffinity=0, group=0, rgba=[0.2, 0.9, 0.3, 0.6])
    if task == "fetch":
        world.add_site(name=nm.MOUTH_SITE, pos=single_arm_mouth(cfg).tolist(),
                       size=[0.006, 0, 0], group=0, rgba=[0.2, 0.1, 0.1, 1])
    spec.compile()
    return spec_xml(spec)


def make_physics(task: str, cfg: Config) -> Physics:
    physics = Physics.from_xml_string(make_xml(task, cfg))
    physics.cfg = cfg
    return physics


# ----------------------------------------------------------------------------- actions


class ActionMap:
    """Turns a flat action vector into actuator activations and per-arm sucker gains."""

    def __init__(self, physics: Physics, level: str, suckers: bool, bend_width: float = 0.3,
                 sucker_threshold: float = 0.5):
        if level not in ACTION_LEVELS:
            raise ValueError(f"action_level = {level!r}: expected one of "
                             + ", ".join(ACTION_LEVELS))
        if not 0.0 < bend_width <= 1.0:
            raise ValueError(f"bend_width = {bend_width!r}: expected a number in (0, 1]")
        if not 0.0 <= sucker_threshold <= 1.0:
            raise ValueError(f"sucker_threshold = {sucker_threshold!r}: expected a number "
                             "in [0, 1]")
        model = physics.model.ptr
        self.level, self.suckers = level, suckers
        self.bend_width, self.sucker_threshold = bend_width, sucker_threshold
        self.nu = model.nu
        self.n_arms = count_arms(model)
        self.pns = [PNS(m) for m in range(1, self.n_arms + 1)]
        for p in self.pns:
            p.bind(model)
        self.n = self.pns[0].muscles.n
        n_main = self.nu if level == "muscle" else len(CNS_PARAMS) * self.n_arms
        self.n_main = n_main
        self.size = n_main + (self.n_arms if suckers else 0)
        lo = np.zeros(self.size)
        hi = np.ones(self.size)
        if level == "muscle":
            lim = model.actuator_ctrllimited.astype(bool)
            lo[:n_main] = np.where(lim, model.actuator_ctrlrange[:, 0], 0.0)
            hi[:n_main] = np.where(lim, model.actuator_ctrlrange[:, 1], 1.0)
        else:
            per = np.array([[0, 1], [0, 1], [0, 1], [-1, 1], [-1, 1], [0, 1]], dtype=float)
            lo[:n_main] = np.tile(per[:, 0], self.n_arms)
            hi[:n_main] = np.tile(per[:, 1], self.n_arms)
        self.minimum, self.maximum = lo, hi

    def spec(self) -> specs.BoundedArray:
        return specs.BoundedArray((self.size,), np.float64, self.minimum, self.maximum,
                                  name="action")

    def names(self, model: mujoco.MjModel) -> list[str]:
        """A label for every action entry."""
        if self.level == "muscle":
            out = [model.actuator(i).name for i in range(self.nu)]
        else:
            out = [f"arm{m}_{p}" for m in range(1, self.n_arms + 1) for p in CNS_PARAMS]
        if self.suckers:
            out += [f"arm{m}_sucker" for m in range(1, self.n_arms + 1)]
        return out

    def bend_region(self, centre: float) -> tuple[int, int]:
        """1-based inclusive segment range of width ``bend_width`` centred at ``centre``."""
        n = self.n
        w = max(1, int(round(self.bend_width * n)))
        jc = 1 + int(round(float(np.clip(centre, 0.0, 1.0)) * (n - 1)))
        lo = max(1, jc - (w - 1) // 2)
        hi = min(n, lo + w - 1)
        lo = max(1, hi - w + 1)
        return lo, hi

    def cns_commands(self, p: np.ndarray) -> tuple:
        """The PNS commands of one arm's six parameters, fully on (level = parameter)."""
        elong, short, bend, c, s, centre = (float(x) for x in p)
        on = dict(start_s=0.0, duration_s=1e-9)
        mag = min(1.0, math.hypot(c, s))
        cmds = [Elongate(level=elong, **on), Shorten(level=short, **on)]
        if bend * mag > 0.0:
            direction = math.degrees(math.atan2(s, c)) % 360.0
            cmds.append(Bend(level=bend * mag, direction_deg=direction,
                             segments=self.bend_region(centre), **on))
        return tuple(cmds)

    def apply(self, action, physics: Physics) -> None:
        a = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != (self.size,):
            raise ValueError(f"action of shape {a.shape}: expected ({self.size},)")
        if not np.isfinite(a).all():
            raise ValueError("action has non-finite entries")
        a = np.clip(a, self.minimum, self.maximum)
        ctrl = physics.data.ctrl
        if self.level == "muscle":
            ctrl[:] = a[:self.nu]
        else:
            ctrl[:] = 0.0
            params = a[:self.n_main].reshape(self.n_arms, len(CNS_PARAMS))
            for pns, p in zip(self.pns, params):
                pns.commands = self.cns_commands(p)
                pns.write(ctrl, 1.0)
        if self.suckers:
            s = physics.suckers
            data = physics.data.ptr
            gain0 = s.cfg.gain
            segs = tuple(range(1, self.n + 1))
            for m, v in enumerate(a[self.n_main:], start=1):
                gain = float(v) * gain0 if v >= self.sucker_threshold else 0.0
                s.command(data, SuckerCommand(m, segs, gain))
            s.update(data)


# ----------------------------------------------------------------------------- tasks


class OctoTask(base.Task):
    """Common parts: action mapping, initial randomisation, reward terms as observations."""

    uses_suckers = False

    def __init__(self, action_level: str = "muscle", random=None, joint_noise_rad: float = 0.03,
                 control_cost: float = 0.01, bend_width: float = 0.3,
                 sucker_threshold: float = 0.5):
        super().__init__(random=random)
        if action_level not in ACTION_LEVELS:
            raise ValueError(f"action_level = {action_level!r}: expected one of "
                             + ", ".join(ACTION_LEVELS))
        self.action_level = action_level
        self.joint_noise_rad = float(joint_noise_rad)
        self.control_cost = float(control_cost)
        self._bend_width, self._sucker_threshold = bend_width, sucker_threshold
        self.actions: ActionMap | None = None
        self._terms: collections.OrderedDict | None = None  # this state's reward terms

    def _actions(self, physics: Physics) -> ActionMap:
        if self.actions is None:
            self.actions = ActionMap(physics, self.action_level, self.uses_suckers,
                                     self._bend_width, self._sucker_threshold)
        return self.actions

    def action_spec(self, physics):
        return self._actions(physics).spec()

    def initialize_episode(self, physics: Physics) -> None:
        model = physics.model.ptr
        key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
        physics.reset(key if key >= 0 else None)
        physics.reset_suckers()
        obs = physics.observer
        bends = np.concatenate([obs.q["alpha"].ravel(), obs.q["beta"].ravel()])
        physics.data.qpos[bends] += self.random.uniform(
            -self.joint_noise_rad, self.joint_noise_rad, size=bends.size)
        self.randomize(physics)
        self._terms = None
        super().initialize_episode(physics)

    def randomize(self, physics: Physics) -> None:
        """Task-specific initial conditions (positions before the first forward pass)."""

    def before_step(self, action, physics):
        self._terms = None
        self._actions(physics).apply(action, physics)

    def after_step(self, physics):
        self._terms = None  # a new state: the reward terms are computed once for it
        super().after_step(physics)

    def _reward_terms_now(self, physics: Physics) -> collections.OrderedDict:
        """:meth:`reward_terms` of the current state, computed once per step (the reward and
        the observation both report them)."""
        if self._terms is None:
            self._terms = self.reward_terms(physics)
        return self._terms

    # -- observations and rewards

    def arm_observations(self, physics: Physics) -> collections.OrderedDict:
        obs = collections.OrderedDict()
        for key in ("h", "alpha", "beta", "radius"):
            obs[key] = getattr(physics, key)()
        for key in ("h_dot", "alpha_dot", "beta_dot", "radius_dot"):
            obs[key] = getattr(physics, key)()
        obs["tip_pos"] = physics.tip_positions()
        if physics.model.ptr.na:
            obs["activation"] = physics.data.act.copy()
        if self.uses_suckers:
            obs["sucker_attached"] = physics.sucker_attached()
            obs["sucker_gain"] = physics.sucker_gain()
        return obs

    def task_observations(self, physics: Physics) -> collections.OrderedDict:
        return collections.OrderedDict()

    @abc.abstractmethod
    def reward_terms(self, physics: Physics) -> collections.OrderedDict:
        """Named reward terms (already weighted); the reward is their sum."""

    def _control_term(self, physics: Physics) -> float:
        return -self.control_cost * physics.control_effort()

    def get_observation(self, physics):
        obs = self.arm_observations(physics)
        obs.update(self.task_observations(physics))
        for k, v in self._reward_terms_now(physics).items():
            obs[f"reward_{k}"] = np.array(v, dtype=np.float64)
        for k, v in obs.items():
            obs[k] = np.asarray(v, dtype=np.float64)
        return obs

    def get_reward(self, physics):
        return float(sum(self._reward_terms_now(physics).values()))


class Reach(OctoTask):
    """Tip of the single arm to a target point.

    Reward terms: ``reach`` = tolerance(|tip - target|, bounds (0, target_radius), margin =
    arm length / 2, gaussian) in [0, 1]; ``control`` = -control_cost * mean(ctrl^2).
    """

    def __init__(self, target_radius_m: float = 0.01, **kwargs):
        super().__init__(**kwargs)
        self.target_radius_m = float(target_radius_m)
        self.target = np.zeros(3)

    def randomize(self, physics):
        cfg = physics.cfg
        length = cfg.arm.length_m
        a = cfg.single_arm
        rot = arm_base_frame(math.radians(a.yaw_deg), math.radians(a.pitch_deg))
        r = self.random.uniform(0.4, 0.9) * length
        theta = math.radians(self.random.uniform(0.0, 60.0))
        phi = self.random.uniform(0.0, 2 * math.pi)
        local = r * np.array([math.sin(theta) * math.cos(phi),
                              math.sin(theta) * math.sin(phi), math.cos(theta)])
        target = np.asarray(a.base_pos_m) + rot @ local
        target[2] = max(target[2], 0.02)
        self.target = target
        physics.data.mocap_pos[0] = target

    def task_observations(self, physics):
        tip = physics.tip_positions()[0]
        obs = collections.OrderedDict()
        obs["target"] = self.target.copy()
        obs["tip_to_target"] = self.target - tip
        return obs

    def reward_terms(self, physics):
        d = float(np.linalg.norm(physics.tip_positions()[0] - self.target))
        margin = 0.5 * physics.cfg.arm.length_m
        return collections.OrderedDict(
            reach=float(rewards.tolerance(d, bounds=(0.0, self.target_radius_m), margin=margin)),
            control=self._control_term(physics))


class Fetch(OctoTask):
    """Bring the 0.05 kg object to the mouth with the single arm and its suckers.

    Reward terms: ``approach`` = 0.2 tolerance(nearest sucker-object surface distance,
    (0, A_d), margin = arm length / 2); ``grasp`` = 0.3 if any sucker holds the object;
    ``deliver`` = tolerance(|object - mouth|, (0, deliver_radius), margin = arm length,
    gaussian); ``control`` = -control_cost * mean(ctrl^2).
    """

    uses_suckers = True

    def __init__(self, deliver_radius_m: float = 0.03, **kwargs):
        super().__init__(**kwargs)
        self.deliver_radius_m = float(deliver_radius_m)

    def randomize(self, physics):
        cfg = physics.cfg
        obj = next(o for o in cfg.objects if o.name == FETCH_OBJECT)
        _, free = physics.observer.objects[FETCH_OBJECT]
        qa, _ = free
        pos = np.asarray(obj.pos_m, dtype=float).copy()
        pos[0] += self.random.uniform(-0.03, 0.03)
        pos[1] += self.random.uniform(-0.02, 0.02)
        physics.data.qpos[qa:qa + 3] = pos

    def _object_radius(self, physics) -> float:
        obj = next(o for o in physics.cfg.objects if o.name == FETCH_OBJECT)
        return float(obj.size_m[0]) if obj.shape != "box" else float(min(obj.size_m))

    def task_observations(self, physics):
        p = physics.object_position()
        mouth = physics.mouth_position()
        obs = collections.OrderedDict()
        obs["object_pos"] = p
        obs["object_vel"] = physics.object_velocity()
        obs["mouth_pos"] = mouth
        obs["object_to_mouth"] = mouth - p
        obs["tip_to_object"] = p - physics.tip_positions()[0]
        return obs

    def reward_terms(self, physics):
        cfg = physics.cfg
        p = physics.object_position()
        suck = physics.sucker_positions().reshape(-1, 3)
        gap = float(np.min(np.linalg.norm(suck - p, axis=1))) - self._object_radius(physics)
        held = bool(physics.suckers.holders_of(FETCH_OBJECT))
        d = float(np.linalg.norm(physics.mouth_position() - p))
        L = cfg.arm.length_m
        return collections.OrderedDict(
            approach=0.2 * float(rewards.tolerance(
                max(gap, 0.0), bounds=(0.0, cfg.suckers.activation_distance_m), margin=0.5 * L)),
            grasp=0.3 if held else 0.0,
            deliver=float(rewards.tolerance(d, bounds=(0.0, self.deliver_radius_m), margin=L)),
            control=self._control_term(physics))


class _Locomotion(OctoTask):
    """Body speed along a commanded horizontal direction (world frame).

    Reward terms: ``speed`` = tolerance(v, bounds (target_speed, inf), margin = target_speed,
    linear) in [0, 1], v = horizontal body velocity . direction; ``control`` =
    -control_cost * mean(ctrl^2).
    """

    def __init__(self, direction_deg: float | None = None, target_speed_m_s: float = 0.1,
                 yaw_noise_rad: float = 0.1, **kwargs):
        super().__init__(**kwargs)
        self.direction_deg = direction_deg
        self.target_speed_m_s = float(target_speed_m_s)
        self.yaw_noise_rad = float(yaw_noise_rad)
        self.direction = np.array([1.0, 0.0])
        self.start_xy = np.zeros(2)

    def randomize(self, physics):
        deg = (self.random.uniform(0.0, 360.0) if self.direction_deg is None
               else float(self.direction_deg))
        a = math.radians(deg)
        self.direction = np.array([math.cos(a), math.sin(a)])
        qa, _ = physics.observer.body_free
        yaw = self.random.uniform(-self.yaw_noise_rad, self.yaw_noise_rad)
        physics.data.qpos[qa + 3:qa + 7] = [math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]
        self.start_xy = physics.data.qpos[qa:qa + 2].copy()

    def forward_speed(self, physics) -> float:
        return float(physics.body_velocity()[:2] @ self.direction)

    def progress(self, physics) -> float:
        """Displacement of the body along the direction since the episode start (m)."""
        return float((physics.body_position()[:2] - self.start_xy) @ self.direction)

    def task_observations(self, physics):
        rot = physics.body_rotation()
        heading = np.array([self.direction[0], self.direction[1], 0.0])
        obs = collections.OrderedDict()
        obs["body_height"] = np.array([physics.body_position()[2]])
        obs["body_quat"] = physics.body_quaternion()
        obs["body_vel"] = physics.body_velocity()
        obs["direction"] = self.direction.copy()
        obs["direction_body"] = rot.T @ heading
        obs["forward_speed"] = np.array([self.forward_speed(physics)])
        return obs

    def reward_terms(self, physics):
        v = self.forward_speed(physics)
        t = self.target_speed_m_s
        return collections.OrderedDict(
            speed=float(rewards.tolerance(v, bounds=(t, float("inf")), margin=t,
                                          value_at_margin=0.0, sigmoid="linear")),
            control=self._control_term(physics))


class Swim(_Locomotion):
    __doc__ = "The octopus in open water. " + _Locomotion.__doc__


class Crawl(_Locomotion):
    __doc__ = ("The octopus on the floor, suckers available (one value per arm). "
               + _Locomotion.__doc__)
    uses_suckers = True


_TASK_CLASSES = {"reach": Reach, "fetch": Fetch, "swim": Swim, "crawl": Crawl}


# ----------------------------------------------------------------------------- environment


class Environment(control.Environment):
    """``control.Environment`` that ends an episode cleanly when the physics diverges."""

    diverged = False
    divergence_message = ""

    def reset(self):
        self.diverged = False
        self.divergence_message = ""
        return super().reset()

    def step(self, action):
        if self._reset_next_step:
            return self.reset()
        physics = self._physics
        t0 = physics.data.time
        try:
            ts = super().step(action)
        except control.PhysicsError as exc:
            return self._diverge(str(exc), t0)
        if not physics.state_is_finite():
            return self._diverge("non-finite state", t0)
        return ts

    def _diverge(self, message: str, t0: float):
        import dm_env

        self.diverged = True
        self.divergence_message = (f"physics diverged in the control step from t = {t0:.3f} s: "
                                   f"{message}")
        physics = self._physics
        with physics.reset_context():
            model = physics.model.ptr
            key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
            physics.reset(key if key >= 0 else None)
            physics.reset_suckers()
        self._reset_next_step = True
        obs = self._task.get_observation(physics)
        if self._flat_observation:
            obs = control.flatten_observation(obs)
        return dm_env.TimeStep(dm_env.StepType.LAST, 0.0, 0.0, obs)


def load(task: str, seed=None, action_level: str = "muscle", *, n_segments: int | None = None,
         overrides=(), config=None, time_limit: float | None = None,
         control_dt: float = CONTROL_DT, flat_observation: bool = False,
         activation_time_s: float | None = ACTIVATION_TIME_S, **task_kwargs) -> Environment:
    """A dm_control environment for ``task`` (one of :data:`TASKS`).

    ``seed``: an int, a ``numpy.random.RandomState`` or None, the task's random state.
    ``n_segments``: segments per arm (default: the configuration's, 20). ``overrides``:
    dotted ``KEY=VALUE`` strings for :func:`octomj.config.load_config` (applied after the
    task's own settings); ``config``: an optional TOML path. ``time_limit`` (s, default 5
    for reach/fetch, 10 for swim/crawl), ``control_dt`` (s, a whole multiple of
    ``sim.timestep_s``), ``activation_time_s`` (muscle activation time constant, default
    :data:`ACTIVATION_TIME_S`; None keeps the configuration's). Other keyword arguments go to the task class (e.g.
    ``direction_deg``, ``target_speed_m_s``, ``control_cost``, ``joint_noise_rad``,
    ``bend_width``, ``sucker_threshold``, ``target_radius_m``, ``deliver_radius_m``).
    """
    cfg = task_config(task, n_segments, overrides, config, activation_time_s)
    physics = make_physics(task, cfg)
    task_obj = _TASK_CLASSES[task](action_level=action_level, random=seed, **task_kwargs)
    limit = _DEFAULT_TIME_LIMIT[task] if time_limit is None else float(time_limit)
    if not (math.isfinite(limit) and limit > 0):
        raise ValueError(f"time_limit = {time_limit!r}: expected a positive number")
    task_obj.action_spec(physics)  # binds the action map (task.actions) to this model
    env = Environment(physics, task_obj, time_limit=limit, control_timestep=control_dt,
                      flat_observation=flat_observation)
    env.cfg = cfg
    env.task_name = task
    return env


def steps_per_second(task: str, n_steps: int = 200, seed: int = 0, **kwargs) -> float:
    """Environment steps (control steps) per wall-clock second under a uniform random policy.

    Build and the first reset are not timed; episode ends inside the run are (they reset)."""
    if n_steps < 1:
        raise ValueError(f"n_steps = {n_steps!r}: expected a positive integer")
    env = load(task, seed=seed, **kwargs)
    spec = env.action_spec()
    rng = np.random.default_rng(seed)
    actions = rng.uniform(spec.minimum, spec.maximum, size=(n_steps,) + spec.shape)
    env.reset()
    t0 = time.perf_counter()
    for a in actions:
        env.step(a)
    return n_steps / (time.perf_counter() - t0)
