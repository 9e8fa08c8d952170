"""The central nervous system: schedules stereotyped commands for each arm's PNS and runs the
eight-arm gaits (paper §7, Fig. 9; §8.2).

The CNS sends each PNS only what to do and when (command type, region, direction, start and
completion time); the PNS turns that into muscle activations. Gaits are CNS programs that
issue such commands periodically for several arms: crawling (§8.2.1) and swimming (§8.2.2).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import naming as nm
from ..arrays import clamp, clip
from ..errors import ConfigError
from ..kinematics import count_arms, count_segments
from ..suckers import SuckerCommand
from ..validation import build, check_choice, check_number, setting
from .base import Action, Idle, Observation
from .closed_loop import CLOSED_LOOP
from .pns import (MUSCLE_COMMANDS, PNS, SEGMENTS, SUCKER_COMMANDS, ArmMuscles, Grasp,
                  RING, direction_weights, smoothstep)


def _sucker_gains(events, n: int, t: float) -> np.ndarray | None:
    """Gain per segment implied by the latest grasp/release events up to t (None: untouched)."""
    gains = np.full(n, np.nan)
    for ev in events:
        if ev.start_s > t:
            break
        lo, hi = ev.segments
        gains[lo - 1:hi] = ev.gain if isinstance(ev, Grasp) else 0.0
    return None if np.isnan(gains).all() else gains


def _commands_for(gains: np.ndarray | None, arm: int) -> list[SuckerCommand]:
    if gains is None:
        return []
    out = []
    for value in np.unique(gains[~np.isnan(gains)]):
        segs = tuple(int(j) + 1 for j in np.nonzero(gains == value)[0])
        out.append(SuckerCommand(arm, segs, float(value)))
    return out


class Schedule:
    """Open-loop CNS: a fixed list of commands per arm (the paper's controller, Fig. 9)."""

    def __init__(self, commands: dict[int, list]):
        self.plan = {arm: list(cmds) for arm, cmds in commands.items()}
        self.pns: list[PNS] = []

    def reset(self, model: mujoco.MjModel, rng: np.random.Generator) -> None:
        n_arms = count_arms(model)
        for arm in self.plan:
            if not 1 <= arm <= n_arms:
                raise ValueError(f"controller arm = {arm}: expected 1..{n_arms}")
        self.nu = model.nu
        self.pns = [PNS(arm, cmds) for arm, cmds in sorted(self.plan.items())]
        for p in self.pns:
            p.bind(model)

    def __call__(self, t: float, obs: Observation) -> Action:
        ctrl = np.zeros(self.nu)
        suckers: list[SuckerCommand] = []
        for p in self.pns:
            p.write(ctrl, t, obs)
            suckers += _commands_for(_sucker_gains(p.sucker_events, p.muscles.n, t), p.arm)
        return Action(ctrl, tuple(suckers))


# ------------------------------------------------------------------------------- gaits


# (2, 4): the unit directions (cos, sin) of the four longitudinal muscles on the ring
_RING_DIRECTIONS = np.array([np.cos(np.radians(RING)), np.sin(np.radians(RING))])


def _arm_frames(model: mujoco.MjModel) -> np.ndarray:
    """(n_arms, 3, 3): each arm base rotation in the body frame (columns x_a, y_a, z_a)."""
    out = []
    for m in range(1, count_arms(model) + 1):
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, model.body(nm.arm_base(m)).quat)
        out.append(mat.reshape(3, 3))
    return np.array(out)


def _body_rotation(obs: Observation) -> np.ndarray | None:
    """The body's rotation (body -> world) from an observation's ``body_quat``, or None."""
    quat = obs.get("body_quat") if obs is not None else None
    if quat is None:
        return None
    mat = np.zeros(9)
    mujoco.mju_quat2Mat(mat, np.asarray(quat, dtype=float))
    return mat.reshape(3, 3)


PUSH_CUTOFF = 0.3  # arms more than acos(0.3) = 72.5 deg off the rear direction do not push


def _heading(direction_deg: float) -> np.ndarray:
    a = math.radians(direction_deg)
    return np.array([math.cos(a), math.sin(a), 0.0])


@dataclass(frozen=True)
class SwimGait:
    """All eight arms bend and return repeatedly (§8.2.2): a fast power stroke that sweeps each
    arm against the travel direction, and a slower recovery. With drag quadratic in speed,
    the fast stroke pushes more water than the slow one: net thrust along ``direction_deg``
    (world frame, horizontal)."""

    direction_deg: float = 0.0
    period_s: float = setting(1.0, gt=0.0)
    power_fraction: float = setting(0.3, gt=0.0, lt=1.0)
    level: float = setting(0.6, ge=0.0, le=1.0)  # a muscle activation: at most 1
    start_s: float = 0.0
    stop_s: float = setting(math.inf, inf=True)  # inf: for ever
    # the stroke bends the proximal third of each arm (a paddle hinged at the shoulder);
    # bending the whole arm curls it and pushes far less water backwards
    segments: tuple[int, int] | None = setting((1, 6), expected=SEGMENTS)
    radial_level: float = setting(0.2, ge=0.0, le=1.0)
    # attitude feedback: arms on the side the body's up axis leans towards stroke harder by
    # this much per unit of tilt (sin of the tilt angle), those opposite less; 0 = open loop
    # (the stroke's thrust acts below the centre of mass and the open-loop body tumbles)
    righting_gain: float = 6.0
    # depth feedback: the stroke direction tilts towards the world's up (down) by this much
    # per metre that the body is above (below) its starting height, so that the arms push
    # water up (down) and the body back to its depth (clipped at 1); 0 = no depth hold
    depth_gain: float = 0.0

    def stroke(self, t: float) -> float:
        """Bend amount 0..1 over one period: fast rise (power), slow return (recovery)."""
        if t < self.start_s or t > self.stop_s:
            return 0.0
        phase = ((t - self.start_s) / self.period_s) % 1.0
        p = self.power_fraction
        if phase < p:
            return float(smoothstep(phase / p))
        return float(1.0 - smoothstep((phase - p) / (1.0 - p)))


@dataclass(frozen=True)
class CrawlGait:
    """The three arms at the rear bend, attach suckers 17-19 to the ground, and straighten to
    push the body forward (§8.2.1); then they release and bend again. The bend is a
    contraction of the longitudinal muscles (shortening, biased to the ventral side so the
    tip presses on the ground); straightening relaxes them and contracts the radial muscles,
    so the anchored arm lengthens as it straightens. The suckers are armed
    only once the arm is curled, so that curling never drags the body back. Direction (world frame,
    horizontal), speed (through the period) and distance (through the number of cycles)
    are set here."""

    direction_deg: float = 0.0
    period_s: float = setting(2.0, gt=0.0)
    cycles: int = 1000
    start_s: float = 0.0
    bend_level: float = setting(0.8, ge=0.0, le=1.0)  # muscle activations: at most 1
    ventral_bias: float = setting(0.1, ge=0.0, le=1.0)
    push_level: float = setting(1.0, ge=0.0, le=1.0)
    sucker_segments: tuple[int, int] = setting((17, 19), expected=SEGMENTS)
    bend_segments: tuple[int, int] = setting((1, 20), expected=SEGMENTS)
    # the radial muscles that lengthen the arm in the push; None: those proximal to the
    # suckers. Lengthening the held segments too drives their struts against the fixed
    # spacing of their sucker points: the anchored tip buckles into a zig-zag
    push_segments: tuple[int, int] | None = setting(None, expected=SEGMENTS)
    # from this segment to the tip the curl is held while the suckers hold, and relaxed as
    # they let go: relaxing it under the suckers lengthens struts whose ends are pinned, the
    # same buckling; None: the whole bend region straightens
    hold_from: int | None = 17
    # phase boundaries within a cycle: bend (and arm the suckers) / straighten / release
    bend_until: float = setting(0.35, gt=0.0, lt=1.0)
    push_until: float = setting(0.85, gt=0.0, le=1.0)


class Gait:
    """CNS program running a gait on every arm (closed over the body heading if observed)."""

    def __init__(self, gait):
        self.gait = gait
        self._stroke_idx = None

    def reset(self, model: mujoco.MjModel, rng: np.random.Generator) -> None:
        self.nu = model.nu
        self.frames = _arm_frames(model)
        # (3, n_arms * 2): each arm's x_a, y_a as columns, so one product gives (px, py)
        self._plane = np.ascontiguousarray(self.frames[:, :, :2].transpose(1, 0, 2)
                                           .reshape(3, -1))
        self.arms = [ArmMuscles(model, m) for m in range(1, len(self.frames) + 1)]
        self._start_height: float | None = None  # the body's height at the first call
        self._stroke_idx = None
        if not self.arms:
            raise ValueError("a gait needs the eight-arm robot (robot = 'octopus')")

    def __call__(self, t: float, obs: Observation) -> Action:
        ctrl = np.zeros(self.nu)
        rot = _body_rotation(obs)  # body -> world, or None
        world_heading = _heading(self.gait.direction_deg)
        heading = world_heading if rot is None else rot.T @ world_heading
        if isinstance(self.gait, SwimGait):
            up = None if rot is None else rot[2].copy()  # the world's up in the body frame
            rise = 0.0
            if "body_pos" in obs:
                z = float(obs["body_pos"][2])
                if self._start_height is None:
                    self._start_height = z
                rise = z - self._start_height
            return Action(self._swim(ctrl, t, heading, up, rise))
        return self._crawl(ctrl, t, heading)

    def _swim(self, ctrl, t, heading, up=None, rise: float = 0.0) -> np.ndarray:
        g = self.gait
        s = g.stroke(t)
        back = -heading
        if up is not None and g.depth_gain:
            back = back + clamp(float(g.depth_gain * rise), -1.0, 1.0) * up
        # every arm at once: (n_arms,) righting factors and stroke weights; an arm pulls
        # with each muscle i in proportion to max(0, cos(ring_i - phi)) |p| = max(0, p . e_i),
        # p the backward direction's projection (px, py) on its base plane
        if up is None:
            righting = 1.0
        else:
            lean = up[0] * self.frames[:, 0, 2] + up[1] * self.frames[:, 1, 2]
            righting = clip(1.0 + g.righting_gain * lean, 0.0, 2.0)
        pxy = back @ self._plane  # (n_arms * 2,): px, py of each arm
        pulls = np.maximum(0.0, pxy.reshape(-1, 2) @ _RING_DIRECTIONS)  # (n_arms, 4)
        # |p| (two of the four are zero); the row sums run left to right, as written out
        weight = np.sqrt((pulls * pulls).sum(axis=1))
        rests = weight < 1e-6  # an arm along the heading rests
        long_idx, radial_idx = self._stroke_actuators()
        level = (g.level * s) * righting
        long = (level[:, None] if up is not None else level) * pulls
        clip(long, 0.0, 1.0, out=long)
        if rests.any():
            long[rests] = 0.0
            weight[rests] = 0.0
        ctrl[long_idx] = long[:, None, :]
        ctrl[radial_idx] = ((g.radial_level * s) * weight)[:, None]
        return ctrl

    def _stroke_actuators(self) -> tuple[np.ndarray, np.ndarray]:
        """Actuator ids of the stroke's segments: longitudinal (n_arms, rows, 4), radial
        (n_arms, rows); computed once."""
        if self._stroke_idx is None:
            n = self.arms[0].n
            lo, hi = self.gait.segments or (1, n)
            rows = slice(lo - 1, min(hi, n))
            self._stroke_idx = (np.array([a.long[rows] for a in self.arms]),
                                np.array([a.radial[rows] for a in self.arms]))
        return self._stroke_idx

    def push_weights(self, heading: np.ndarray) -> np.ndarray:
        """(n_arms,) how strongly each arm pushes: 1 for an arm pointing straight against the
        heading, falling to 0 at 72.5 deg off it; symmetric about the heading, so the rear
        three arms push (the middle one hardest) when the heading lies along an arm."""
        along = self.frames[:, :, 2] @ heading
        return np.clip((-along - PUSH_CUTOFF) / (1.0 - PUSH_CUTOFF), 0.0, 1.0)

    def _crawl(self, ctrl, t, heading) -> Action:
        g = self.gait
        suckers: list[SuckerCommand] = []
        if t < g.start_s or t >= g.start_s + g.cycles * g.period_s:
            for m in range(1, len(self.arms) + 1):
                suckers.append(SuckerCommand(m, tuple(range(1, self.arms[m - 1].n + 1)), 0.0))
            return Action(ctrl, tuple(suckers))
        phase = ((t - g.start_s) / g.period_s) % 1.0
        lo, hi = g.sucker_segments
        weights = self.push_weights(heading)
        for k, muscles in enumerate(self.arms):
            all_segs = tuple(range(1, muscles.n + 1))
            w = float(weights[k])
            if w <= 0.0:
                suckers.append(SuckerCommand(k + 1, all_segs, 0.0))
                continue
            n = muscles.n
            blo, bhi = g.bend_segments
            region = slice(max(blo, 1) - 1, min(bhi, n))
            if phase < g.bend_until:  # curl down and under (suckers off: no pulling back)
                bend = hold = smoothstep(phase / g.bend_until)
                push = 0.0
                gain = 0.0
            elif phase < g.push_until:  # attach, straighten and lengthen: push the body
                x = (phase - g.bend_until) / (g.push_until - g.bend_until)
                bend = 1.0 - smoothstep(x)
                hold = 1.0
                push = smoothstep(x)
                gain = 1.0
            else:  # let go gradually: K_c fades before the suckers release, since a
                # held sucker switched off at once snaps its light segment (a transient
                # volume error of ~20%)
                x = (phase - g.push_until) / (1.0 - g.push_until)
                bend, push = 0.0, 1.0 - smoothstep(x)
                hold = 1.0 - smoothstep(x)
                gain = max(0.0, 1.0 - x / 0.6) if x < 0.6 else 0.0
            # contract: shorten (all four muscles) with a ventral bias that presses the tip down
            pattern = (1.0 - g.ventral_bias) + g.ventral_bias * direction_weights(270.0)
            ctrl[muscles.long[region]] = w * g.bend_level * bend * pattern
            if g.hold_from is not None:  # the anchored part keeps its shape until let go
                held = slice(max(g.hold_from, blo) - 1, min(bhi, n))
                ctrl[muscles.long[held]] = w * g.bend_level * hold * pattern
            plo, phi = g.push_segments or (1, lo - 1)
            ctrl[muscles.radial[max(plo, 1) - 1:min(phi, n)]] = w * g.push_level * push
            suckers.append(SuckerCommand(k + 1, tuple(range(lo, min(hi, n) + 1)), gain))
            others = tuple(j for j in all_segs if not lo <= j <= hi)
            if others:
                suckers.append(SuckerCommand(k + 1, others, 0.0))
        return Action(ctrl, tuple(suckers))


class Phases:
    """CNS program that hands control to one program after another: ``[(start_s, program)]``.

    Each program sees time from its own start, so a gait can be redirected mid-run:
    ``Phases([(0.0, Gait(CrawlGait(direction_deg=22.5))), (5.0, Gait(CrawlGait(...)))])``.
    """

    def __init__(self, phases):
        self.phases = sorted(phases, key=lambda p: p[0])
        if not self.phases:
            raise ValueError("phases: expected at least one (start_s, controller) pair")

    def reset(self, model: mujoco.MjModel, rng: np.random.Generator) -> None:
        for _, program in self.phases:
            program.reset(model, rng)

    def __call__(self, t: float, obs: Observation) -> Action:
        start, program = self.phases[0]
        for s, p in self.phases:
            if t >= s:
                start, program = s, p
        return program(t - start, obs)


# ----------------------------------------------------------------------- from a scenario


COMMANDS = {**MUSCLE_COMMANDS, **SUCKER_COMMANDS}
GAITS = {"swim": SwimGait, "crawl": CrawlGait}
#: the controller types of a scenario's [controller] table
TYPES = ("idle", "schedule", *GAITS, *CLOSED_LOOP)


@dataclass(frozen=True)
class ScheduleTable:
    """A ``type = "schedule"`` table: ``[[controller.commands]]``, each with ``arm`` (default
    1), ``kind`` (a key of :data:`COMMANDS`) and the fields of that command."""

    commands: tuple[dict, ...] = ()


def _schedule(spec: dict) -> list[tuple[str, int, object]]:
    """(where, arm, command) of each entry of a schedule table, checked."""
    table = build(ScheduleTable, spec, "controller.",
                  unknown="unknown key for a schedule; allowed")
    out = []
    for i, entry in enumerate(table.commands):
        where = f"controller.commands[{i}]"
        entry = dict(entry)
        arm = check_number(f"{where}.arm", entry.pop("arm", 1), ge=1, le=8, integer=True)
        kind = check_choice(f"{where}.kind", entry.pop("kind", None), sorted(COMMANDS))
        command = build(COMMANDS[kind], entry, where + ".",
                        unknown=f"unknown key for {kind}; allowed")
        out.append((where, arm, command))
    return out


def _check_arm(key: str, arm: int, n_arms: int) -> None:
    if not 1 <= arm <= n_arms:
        raise ConfigError(key, arm, f"expected 1..{n_arms}")


def from_spec(spec, model: mujoco.MjModel | None = None, cfg=None):
    """A controller from a scenario's ``[controller]`` table; ConfigError naming the key for
    a bad one.

    ``type = "schedule"`` (the default) with ``[[controller.commands]]`` entries (``arm``,
    ``kind`` = elongate | shorten | bend | reach | grasp | release, and the command's fields),
    ``type = "swim"`` / ``"crawl"`` with the gait's fields, a closed-loop type
    (:data:`octomj.controllers.closed_loop.CLOSED_LOOP`) with its fields, or ``"idle"``.
    Every field is checked against its dataclass as the table is read; with a ``model``
    (and ``cfg``, whose ``arm.n_segments`` the segment ranges are checked against) also that
    the arms and segments the table names exist in the robot.
    """
    spec = dict(spec)
    kind = check_choice("controller.type", spec.pop("type", "schedule"), TYPES)
    if kind == "idle":
        if spec:
            key = next(iter(spec))
            raise ConfigError(f"controller.{key}", spec[key],
                              "unknown key for controller type 'idle'")
        return Idle()
    unknown = f"unknown key for {kind}; allowed"
    if kind in GAITS:
        return Gait(build(GAITS[kind], spec, "controller.", unknown=unknown))
    if kind in CLOSED_LOOP:
        controller = build(CLOSED_LOOP[kind], spec, "controller.", unknown=unknown)
        if model is not None and hasattr(controller, "arm"):
            _check_arm("controller.arm", controller.arm, count_arms(model))
        return controller
    entries = _schedule(spec)
    if model is not None:
        n_arms = count_arms(model)
        n = cfg.arm.n_segments if cfg is not None else count_segments(model, 1)
        for where, arm, command in entries:
            seg = getattr(command, "segments", None)
            if seg is not None and not 1 <= seg[0] <= seg[1] <= n:
                raise ConfigError(f"{where}.segments", list(seg),
                                  f"expected [first, last] with 1 <= first <= last <= "
                                  f"arm.n_segments ({n})")
            _check_arm(f"{where}.arm", arm, n_arms)
    plan: dict[int, list] = {}
    for _, arm, command in entries:
        plan.setdefault(arm, []).append(command)
    return Schedule(plan)
