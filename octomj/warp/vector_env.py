"""Batched environments on MuJoCo Warp: ``WarpVectorEnv``, a ``gymnasium.vector.VectorEnv``.

``WarpVectorEnv(task="swim", num_envs=4, n_segments=None, device=None, seed=None,
control_dt=CONTROL_DT, time_limit=None, overrides=(), config=None,
activation_time_s=ACTIVATION_TIME_S, action_level="muscle", joint_noise_rad=0.03,
bend_width=0.3, sucker_decisions="batch", observation_keys=None, **objective_kwargs)``:
``num_envs`` worlds of one :class:`BatchSim`, one environment each, of a task defined in
:mod:`octomj.tasks` (reach, swim, crawl and fetch: :data:`octomj.warp.world.WARP_TASKS`).
``octomj.batched.make_vector_env(task, num_envs, backend="warp")`` picks this
(``backend="mujoco"`` gives Gymnasium's SyncVectorEnv over the MuJoCo C environments).

Everything the task defines comes from its definition, as for the Gymnasium environment
:class:`octomj.env.gym.OctoGymEnv` of the same arguments: the configuration
(:func:`octomj.warp.world.warp_task_config`: :func:`octomj.env.task_config`, PGS replaced
by Newton, which MuJoCo Warp has), time limit, action map and spaces, initial conditions
(home pose, bend jitter, the objective's ``randomize``), observations in the same flat
float32 layout with the same bounds (``observation_keys``: the same cut to the named
entries), reward terms (``info["reward_<term>"]``, summing to the reward) and the divergence
rule (a non-finite state or an observation outside its bounds ends the episode:
``terminated``, reward 0). Each world has its own
:class:`octomj.env.OctoTask` (objective, random state), which draws its initial conditions on
world ``i``'s state through :class:`octomj.warp.world.WorldPhysics` at a reset. Every
control step is computed for all worlds at once in array operations: the actions' controls
(muscle, CNS or gait level, :meth:`octomj.env.actions.ActionMap.controls`; the gait level's
law on every world's time, body pose and direction, each world with its own depth-hold
start), one batched kinematics pass on the device, then the observations, their bounds and
the reward terms of the same objective code over a world axis (:mod:`octomj.env.batch`, the
objectives' episode state stacked), and the sucker decisions below.

Suckers (crawl: the floor; fetch: the object or the floor, :mod:`octomj.warp.suckers`): the
action's sucker values arm and release them by the rules of the Gymnasium environment
(``Suckers.command`` and ``Suckers.update`` on the state before the control step), and the
worlds whose suckers changed get their equality rows written into the batch before it
steps (onto the Warp model's connect of the target held). ``sucker_decisions="batch"`` (the
default) decides for every world at once from one batched kinematics pass;
``sucker_decisions="host"`` runs each world's own :class:`octomj.sim.suckers.Suckers` on its
float64 host copy, one world after another (the reference, bit for bit MuJoCo C's).

Seeding: ``seed`` (constructor) or ``reset(seed=s)`` gives world ``i`` the random state
``RandomState(s + i)``, as Gymnasium's SyncVectorEnv seeds its sub-environments, so world
``i`` starts the episode of ``OctoGymEnv(task).reset(seed=s + i)``; ``reset(seed=[...])``
takes one seed per world. ``reset(options={"reset_mask": mask})`` resets chosen worlds only.

Autoreset (``metadata["autoreset_mode"] = NEXT_STEP``, Gymnasium's default): a world that
ended is reset at the next ``step``: its action is ignored, it returns its first
observation with reward 0 and neither flag, the other worlds step on untouched.
"""

from __future__ import annotations

import collections

import gymnasium  # optional dependency: the gym extra
import numpy as np
from gymnasium import spaces
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space

from ..env import ACTIVATION_TIME_S, CONTROL_DT, OctoTask
from ..env.actions import GaitState
from ..env.batch import (BatchPhysics, BatchState, batch_observation, batch_out_of_bounds,
                         batch_reward_terms, free_pose)
from ..env.environment import gait_clock, task_gait
from ..env.gym import OctoGymEnv, select_keys
from ..env.task import flat_bounds, observation_slices
from ..tasks.base import make_objective
from ..validation import check_integer, check_number, check_seed, check_substeps
from .batch import BatchSim, quiet_warp
from .suckers import BatchSuckers
from .world import (WARP_TASKS, WorldPhysics, needs_suckers, warp_task, warp_task_config,
                    warp_task_models)

REWARD_PREFIX = "reward_"


def constraint_capacity(model) -> tuple[int, int]:
    """(nconmax, njmax) per world for a model with suckers on the floor: two contacts per
    colliding geom, 4 rows each (pyramidal cone, condim 3), 3 rows per connect equality,
    one limit row per joint (at least BatchSim's defaults, 64 and 256). A colliding geom has
    collision bits or is in an explicit contact pair (the robot's, ``sim.contacts = "pairs"``)."""
    colliding = (model.geom_contype != 0) | (model.geom_conaffinity != 0)
    colliding[model.pair_geom1] = True
    colliding[model.pair_geom2] = True
    ncol = int(np.count_nonzero(colliding))
    nconmax = max(64, 2 * ncol)
    return nconmax, max(256, 3 * model.neq + model.njnt + 4 * nconmax)


class WarpVectorEnv(VectorEnv):
    """N worlds of one task on MuJoCo Warp (module docstring)."""

    metadata = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, task: str = "swim", num_envs: int = 4, n_segments: int | None = None,
                 device=None, seed=None, control_dt: float = CONTROL_DT,
                 time_limit: float | None = None, overrides=(), config=None,
                 activation_time_s: float | None = ACTIVATION_TIME_S,
                 action_level: str = "muscle", joint_noise_rad: float = 0.03,
                 bend_width: float = 0.3, sucker_decisions: str = "batch",
                 nconmax: int | None = None, njmax: int | None = None,
                 observation_keys=None, gait=None, **objective_kwargs):
        spec = warp_task(task).env
        gait = task_gait(task, action_level, gait)  # None below the gait level
        num_envs = check_integer("num_envs", num_envs, ge=1)
        seed = check_seed("seed", seed, none=True, upper=2**31)  # world i gets seed + i
        quiet_warp()  # before the models are built: building them starts Warp
        self.task, self.num_envs = task, int(num_envs)
        self.cfg = warp_task_config(task, n_segments, overrides, config, activation_time_s,
                                    action_level)
        self.models = warp_task_models(task, self.cfg)
        self.uses_suckers = needs_suckers(task)
        need = (constraint_capacity(self.models.bare) if self.uses_suckers else (None, None))
        nconmax = need[0] if nconmax is None else check_integer("nconmax", nconmax, ge=1)
        njmax = need[1] if njmax is None else check_integer("njmax", njmax, ge=1)
        self.sim = BatchSim(models=self.models, nworld=self.num_envs, device=device,
                            nconmax=nconmax, njmax=njmax)
        self.world = WorldPhysics(self.models)
        self.suckers = (BatchSuckers(self.sim, self.world, sucker_decisions)
                        if self.uses_suckers else None)
        physics = self.world.physics
        objective_kwargs = gait_clock(objective_kwargs, gait)
        self.tasks = [OctoTask(make_objective(spec, objective_kwargs), action_level=action_level,
                               random=None if seed is None else int(seed) + i,
                               joint_noise_rad=joint_noise_rad, bend_width=bend_width,
                               gait=gait)
                      for i in range(self.num_envs)]
        self.tasks[0].action_spec(physics)  # binds the action map to the model
        actions = self.tasks[0].actions
        actions.bind_worlds(self.num_envs)  # the gait level's depth holds, one per world
        for i, t in enumerate(self.tasks):  # one action map for all, each task its world
            t.actions, t.world_index = actions, i
        self.substeps = check_substeps("control_dt", control_dt, self.sim.dt, argument=True)
        self.control_dt = self.substeps * self.sim.dt
        limit = spec.time_limit_s if time_limit is None else \
            check_number("time_limit", time_limit, gt=0.0, argument=True)
        self.time_limit = limit
        self._step_limit = limit / self.control_dt  # dm_control's rule: steps >= limit / dt

        self._load(self.world.read(self.sim), 0)
        obs_spec = self.tasks[0].observation_spec(physics)
        if observation_keys is not None:  # a subset, in the environment's order
            obs_spec = collections.OrderedDict(
                (k, obs_spec[k]) for k in select_keys(observation_keys, list(obs_spec)))
        self.obs_spec = obs_spec  # one world's dm_env specs, in observation order
        self.obs_keys = list(obs_spec)
        self.observation_slices = observation_slices(obs_spec)
        low, high = flat_bounds(obs_spec)
        self.single_observation_space = spaces.Box(low, high, dtype=np.float32)
        self.single_action_space = spaces.Box(actions.minimum.astype(np.float32),
                                              actions.maximum.astype(np.float32),
                                              dtype=np.float32)
        self.action_names = list(actions.labels)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.reward_names = list(self.tasks[0].reward_terms(physics))
        self._obs = np.zeros((self.num_envs, low.size), np.float64)  # float32 when returned
        self._terms = np.zeros((self.num_envs, len(self.reward_names)))
        self._t = np.zeros(self.num_envs, int)
        self._ended = np.zeros(self.num_envs, bool)
        # every world's objective in one, its episode state stacked (rows refreshed on reset)
        objectives = [t.objective for t in self.tasks]
        self.objective = type(objectives[0]).stacked(objectives)

    @property
    def solver(self) -> str:
        """The constraint solver the batch runs (the task's, or its Warp substitute)."""
        return self.cfg.sim.solver

    # ------------------------------------------------------------------ per world
    def _load(self, state: dict, i: int) -> None:
        """World ``i`` of ``state`` into ``self.world``, with its suckers."""
        self.world.load(state, i)
        if self.suckers is not None:
            self.suckers.select(i)

    def _host(self, name: str, rows=slice(None)) -> np.ndarray:
        """A Data field of the ``rows`` worlds as a float64 host array."""
        return self.sim.get(name)[rows].astype(np.float64)

    def batch_physics(self, rows=slice(None)) -> BatchPhysics:
        """The current state of the ``rows`` worlds (a mask or indices; default all) as a
        :class:`octomj.env.batch.BatchPhysics` (host copies; the poses from one batched
        kinematics pass)."""
        self.sim.kinematics()
        state = BatchState(qpos=self._host("qpos", rows), qvel=self._host("qvel", rows),
                           ctrl=self._host("ctrl", rows), xpos=self._host("xpos", rows),
                           site_xpos=self._host("site_xpos", rows),
                           act=self._host("act", rows) if self.world.data.act.size else None,
                           time=self.sim.time()[rows].astype(np.float64))
        if self.suckers is not None:
            gain, target = self.suckers.state_arrays()
            state.sucker_gain, state.sucker_target = gain[rows], target[rows]
        return BatchPhysics(self.world.physics, state)

    def gait_state(self) -> GaitState:
        """What the gait level's law reads of every world before a control step: time, body
        pose and the episode's commanded direction. The pose is the free joint's qpos, so
        only qpos travels to the host: no kinematics pass, no copies of the bodies' and
        sites' positions in the step."""
        pos, quat = free_pose(self.world.physics.observer, self._host("qpos"))
        return GaitState.of(self.sim.time(), pos, quat, self.objective.direction)

    def poses(self, rows=slice(None)) -> dict[str, np.ndarray]:
        """The poses of the ``rows`` worlds' current state (one batched kinematics pass, so
        that a state written into the batch since is seen; float64 host copies), for the
        batched sucker decisions."""
        self.sim.kinematics()
        out = {k: self._host(k, rows)
               for k in ("site_xpos", "geom_xpos", "geom_xmat", "xpos", "xmat")}
        out["time"] = self.sim.time()[rows].astype(np.float64)
        return out

    def _observe_all(self, rows: np.ndarray) -> np.ndarray:
        """Observations and reward terms of the ``rows`` worlds (bool mask) into the buffers,
        all of them at once; returns (N,) each world's divergence message ("" if none or
        not observed)."""
        messages = np.full(self.num_envs, "", dtype=object)
        if not rows.any():
            return messages
        physics = self.batch_physics(rows)
        objective = self.objective.subset(rows)
        task = self.tasks[0]
        with np.errstate(all="ignore"):
            finite = physics.state_is_finite()
            obs = batch_observation(task, objective, physics)
            terms = batch_reward_terms(objective, physics, self.reward_names)
        flat = np.concatenate([obs[k].reshape(physics.n_worlds, -1) for k in self.obs_keys],
                              axis=1)
        self._obs[rows] = np.nan_to_num(flat, nan=0.0, posinf=0.0, neginf=0.0)
        self._terms[rows] = terms
        outside = batch_out_of_bounds(task, self.world.physics, obs)
        messages[rows] = [("" if out is None else f"physics diverged: {out}") if ok
                          else "physics diverged: non-finite state"
                          for ok, out in zip(finite, outside)]
        return messages

    def _reset_worlds(self, mask: np.ndarray) -> None:
        """Home state in the worlds of ``mask``, then each task's initial conditions (drawn
        on the world's Physics, as ``OctoTask.initialize_episode`` does for the dm_control
        environment) written back into the batch."""
        self.sim.reset(mask)
        if self.suckers is not None:  # all free, K_c = 0, as initialize_episode leaves them
            self.suckers.sync(mask)
        rows = {}
        for i in np.flatnonzero(mask):
            self.tasks[i].initialize_episode(self.world.physics)
            rows[int(i)] = self.world.state()
        self.world.write(self.sim, rows)
        self.objective.restack([t.objective for t in self.tasks], rows)
        self._observe_all(mask)
        self._t[mask] = 0
        self._ended[mask] = False

    def _info(self, diverged: np.ndarray, messages: list) -> dict:
        info = {REWARD_PREFIX + k: self._terms[:, j].copy()
                for j, k in enumerate(self.reward_names)}
        info["time"] = self.sim.time().astype(np.float64)
        info["diverged"] = diverged
        info["divergence_message"] = np.array(messages, dtype=object)
        return info

    # ------------------------------------------------------------------ gymnasium API
    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed if isinstance(seed, int) or seed is None else None)
        mask = np.ones(self.num_envs, bool)
        if options and options.get("reset_mask") is not None:
            mask = np.asarray(options["reset_mask"], bool).reshape(self.num_envs)
        if seed is not None:
            seeds = ([int(seed) + i for i in range(self.num_envs)] if np.ndim(seed) == 0
                     else list(seed))
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} worlds")
            for task, s in zip(self.tasks, seeds):
                if s is not None:
                    task._random = np.random.RandomState(int(s))
        self._reset_worlds(mask)
        return self._obs.astype(np.float32), self._info(np.zeros(self.num_envs, bool),
                                                        [""] * self.num_envs)

    def step(self, actions):
        a = np.asarray(actions, np.float64)
        want = (self.num_envs,) + self.single_action_space.shape
        if a.shape != want:
            raise ValueError(f"actions of shape {a.shape}: expected {want} (num_envs, action "
                             "size)")
        restart = self._ended.copy()
        live = ~restart
        physics = self.world.physics
        ctrl = np.array(self.sim.get("ctrl"))
        actions_map = self.tasks[0].actions
        if actions_map.gait is not None:  # the gait's law on every world's state at once
            ctrl_all, suck_all = actions_map.controls(a, self.gait_state())
            ctrl[live], suck = ctrl_all[live], suck_all[live]
        elif live.any():  # every live world's controls at once (the ended ones' are ignored)
            ctrl[live], suck = actions_map.controls(a[live])
        if self.suckers is not None and live.any():
            if self.suckers.batched:  # every world's suckers at once, from the batch's poses
                poses = self.poses(live)
                gains = actions_map.sucker_gains(suck, self.world.physics.suckers.cfg.gain)
                self.suckers.decide(np.flatnonzero(live), gains, poses)
            else:  # each world's Suckers on its float64 host copy
                before = self.world.read(self.sim)
                for k, i in enumerate(np.flatnonzero(live)):
                    self._load(before, i)
                    actions_map.apply_suckers(suck[k], physics)
                    self.suckers.collect(i)
        if self.suckers is not None:
            self.suckers.flush()
        self.sim.set_ctrl(ctrl)
        self.sim.step(self.substeps)
        self.sim.check_capacity()  # rows MuJoCo Warp dropped would make the step wrong
        messages = self._observe_all(live)
        terminated = messages != ""
        self._terms[terminated] = 0.0
        messages = list(messages)
        if restart.any():  # NEXT_STEP: the ended worlds start over, their step discarded
            self._reset_worlds(restart)
            self._terms[restart] = 0.0
        self._t[~restart] += 1
        truncated = (self._t >= self._step_limit) & ~terminated & ~restart
        reward = self._terms.sum(axis=1)
        self._ended = terminated | truncated
        return (self._obs.astype(np.float32), reward, terminated, truncated,
                self._info(terminated.copy(), messages))

    def observation_dict(self) -> dict[str, np.ndarray]:
        """The last observations as the dm_control environment names them: {key: (N, ...)}
        float64 (the flat Gymnasium observation is their float32 concatenation)."""
        return {k: self._obs[:, sl].reshape((self.num_envs,) + self.obs_spec[k].shape)
                for k, sl in self.observation_slices.items()}


__all__ = ["WarpVectorEnv", "WARP_TASKS"]
