"""The eight-arm gaits (paper §8.2): swimming and crawling as CNS programs, their law
written once over a leading world axis.

:class:`GaitArrays` computes a gait for N robots in one call, each with its own time, body
orientation and height; :class:`Gait` is the CNS program of one robot, a batch of one. Each
world's row depends on that world only (no product mixes worlds), so
world i of a batch equals a batch of one on world i's input bit for bit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import naming as nm
from ..arrays import clip
from ..kinematics import count_arms
from ..validation import setting
from .base import Action, Observation
from .pns import RING, SEGMENTS, ArmMuscles, direction_weights, smoothstep

# (2, 4): the unit directions (cos, sin) of the four longitudinal muscles on the ring
_RING_DIRECTIONS = np.array([np.cos(np.radians(RING)), np.sin(np.radians(RING))])
PUSH_CUTOFF = 0.3  # arms more than acos(0.3) = 72.5 deg off the rear direction do not push


def arm_frames(model: mujoco.MjModel) -> np.ndarray:
    """(n_arms, 3, 3): each arm base rotation in the body frame (columns x_a, y_a, z_a)."""
    out = []
    for m in range(1, count_arms(model) + 1):
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, model.body(nm.arm_base(m)).quat)
        out.append(mat.reshape(3, 3))
    return np.array(out)


def body_rotations(quat) -> np.ndarray:
    """(N, 3, 3) body -> world rotations of (N, 4) quaternions (MuJoCo's own conversion)."""
    quat = np.asarray(quat, dtype=float)
    out = np.zeros((len(quat), 9))
    for i, q in enumerate(quat):
        mujoco.mju_quat2Mat(out[i], q)
    return out.reshape(-1, 3, 3)


def heading(direction_deg: float) -> np.ndarray:
    """The unit vector of a horizontal direction in the world frame."""
    a = math.radians(direction_deg)
    return np.array([math.cos(a), math.sin(a), 0.0])


def _matvec(mat: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """(N, a) = mat (N or 1, a, b) times vec (N, b), world by world."""
    return np.matmul(mat, vec[:, :, None])[:, :, 0]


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


class GaitArrays:
    """A gait's law for N worlds: ``reset(model, n_worlds)``, then ``ctrl, gains = law(t,
    body_quat, body_pos)`` with ``t`` (N,) simulated times, ``body_quat`` (N, 4) and
    ``body_pos`` (N, 3) (None: no feedback). ``ctrl`` is (N, nu); ``gains`` (N, n_arms, n)
    every sucker's K_c (the crawl; zeros for the swim)."""

    def __init__(self, gait: SwimGait | CrawlGait):
        if not isinstance(gait, (SwimGait, CrawlGait)):
            raise TypeError(f"gait: expected SwimGait or CrawlGait, got {type(gait).__name__}")
        self.gait = gait

    def reset(self, model: mujoco.MjModel, n_worlds: int) -> None:
        self.nu = model.nu
        self.frames = arm_frames(model)
        self.arms = [ArmMuscles(model, m) for m in range(1, len(self.frames) + 1)]
        if not self.arms:
            raise ValueError("a gait needs the eight-arm robot (robot = 'octopus')")
        # (3, n_arms * 2): each arm's x_a, y_a as columns, so one product gives (px, py)
        self._plane = np.ascontiguousarray(self.frames[:, :, :2].transpose(1, 0, 2)
                                           .reshape(3, -1))
        self.n_worlds = int(n_worlds)
        self.n_arms, self.n = len(self.arms), self.arms[0].n
        self.start_height = np.full(self.n_worlds, np.nan)  # each world's first height
        self._stroke_idx = None
        self._crawl_idx = None
        # per-call constants: the commanded heading, each arm's base axis (x, y) for the
        # righting lean, and the base planes as one matrix
        self._heading = heading(self.gait.direction_deg)
        self._axis_x = np.ascontiguousarray(self.frames[:, 0, 2])
        self._axis_y = np.ascontiguousarray(self.frames[:, 1, 2])
        self._plane_t = self._plane.T[None]  # a view: the product sums as it always has
        if isinstance(self.gait, CrawlGait):  # the curl's muscles: all four, biased ventrally
            b = self.gait.ventral_bias
            self._pattern = (1.0 - b) + b * direction_weights(270.0)

    def reset_worlds(self, mask) -> None:
        """Forget the starting height of the worlds in ``mask`` (their episodes restart)."""
        self.start_height[np.asarray(mask, bool)] = np.nan

    def __call__(self, t, body_quat=None, body_pos=None, heading=None,
                 correction=None) -> tuple[np.ndarray, np.ndarray]:
        """``heading`` (N, 3): each world's own commanded direction (world frame, unit),
        instead of the gait's ``direction_deg``; ``correction`` (N, n_arms): a policy's
        change of the gait per arm (the ``gait`` action level of the environments), each
        sum clipped to [0, 1]: the swim adds it to the arm's stroke drive (``level`` x the
        stroke, an activation) before the righting factor; the crawl to the arm's push
        weight (how much of the cycle's bend, push and hold the arm takes part in), its
        suckers' K_c scaled by the part left of the gait's (an arm the gait leaves out: by
        its corrected part)."""
        t = np.asarray(t, dtype=float)
        if t.shape != (self.n_worlds,):
            t = np.broadcast_to(t, (self.n_worlds,))
        if correction is not None:
            correction = np.asarray(correction, dtype=float)
            if correction.shape != (self.n_worlds, self.n_arms):
                raise ValueError(f"correction of shape {correction.shape}: expected "
                                 f"({self.n_worlds}, {self.n_arms})")
        rot = None if body_quat is None else body_rotations(body_quat)
        if heading is None:  # the gait's own direction, one vector for every world
            head = (np.tile(self._heading, (self.n_worlds, 1)) if rot is None
                    else np.matmul(rot.transpose(0, 2, 1), self._heading))  # rot^T @ heading
        else:
            heading = np.asarray(heading, dtype=float).reshape(self.n_worlds, 3)
            head = heading.copy() if rot is None else _matvec(rot.transpose(0, 2, 1), heading)
        ctrl = np.zeros((self.n_worlds, self.nu))
        gains = np.zeros((self.n_worlds, self.n_arms, self.n))
        if isinstance(self.gait, SwimGait):
            rise = np.zeros(self.n_worlds)
            if body_pos is not None:
                z = np.asarray(body_pos, dtype=float)[:, 2]
                new = np.isnan(self.start_height)
                self.start_height[new] = z[new]
                rise = z - self.start_height
            up = None if rot is None else rot[:, 2, :]  # the world's up in the body frame
            self._swim(ctrl, t, head, up, rise, correction)
        else:
            self._crawl(ctrl, gains, t, head, correction)
        return ctrl, gains

    def stroke(self, t: np.ndarray) -> np.ndarray:
        """(N,) the swim's bend amount 0..1: fast rise (power), slow return (recovery)."""
        g = self.gait
        phase = ((t - g.start_s) / g.period_s) % 1.0
        p = g.power_fraction
        power = phase < p
        # the rise and the fall within the stroke: 0..1 by construction wherever t >= start_s
        # (smoothstep's clip would change nothing there, and the rest is masked below)
        x = np.where(power, phase / p, (phase - p) / (1.0 - p))
        s = x * x * (3.0 - 2.0 * x)
        s = np.where(power, s, 1.0 - s)
        return np.where((t < g.start_s) | (t > g.stop_s), 0.0, s)

    def stroke_actuators(self) -> tuple[np.ndarray, np.ndarray]:
        """Actuator ids of the stroke's segments: longitudinal (n_arms, rows, 4), radial
        (n_arms, rows); computed once."""
        if self._stroke_idx is None:
            lo, hi = self.gait.segments or (1, self.n)
            rows = slice(lo - 1, min(hi, self.n))
            self._stroke_idx = (np.array([a.long[rows] for a in self.arms]),
                                np.array([a.radial[rows] for a in self.arms]))
        return self._stroke_idx

    def _swim(self, ctrl, t, head, up, rise, offset=None) -> None:
        g = self.gait
        s = self.stroke(t)
        back = -head
        if up is not None and g.depth_gain:
            back = back + clip(g.depth_gain * rise, -1.0, 1.0)[:, None] * up
        # every arm at once: righting factors and stroke weights; an arm pulls with each
        # muscle i in proportion to max(0, cos(ring_i - phi)) |p| = max(0, p . e_i), p the
        # backward direction's projection (px, py) on its base plane
        if up is None:
            righting = np.ones((self.n_worlds, 1))
        else:
            lean = up[:, 0:1] * self._axis_x + up[:, 1:2] * self._axis_y
            righting = clip(1.0 + g.righting_gain * lean, 0.0, 2.0)  # (N, arms)
        pxy = _matvec(self._plane_t, back)  # (N, arms * 2): px, py of each arm
        pulls = np.maximum(0.0, np.matmul(pxy.reshape(self.n_worlds, -1, 2), _RING_DIRECTIONS))
        # |p| (two of the four are zero); the row sums run left to right, as written out
        weight = np.sqrt((pulls * pulls).sum(axis=2))  # (N, arms)
        rests = weight < 1e-6  # an arm along the heading rests
        long_idx, radial_idx = self.stroke_actuators()
        if offset is None:
            level = (g.level * s)[:, None] * righting
        else:  # each arm's drive corrected, kept an activation
            level = clip((g.level * s)[:, None] + offset, 0.0, 1.0) * righting
        long = level[:, :, None] * pulls
        clip(long, 0.0, 1.0, out=long)
        if rests.any():
            long[rests] = 0.0
            weight[rests] = 0.0
        ctrl[:, long_idx] = long[:, :, None, :]
        ctrl[:, radial_idx] = ((g.radial_level * s)[:, None] * weight)[:, :, None]

    def push_weights(self, head: np.ndarray) -> np.ndarray:
        """(N, n_arms) how strongly each arm pushes: 1 for an arm pointing straight against
        the heading, falling to 0 at 72.5 deg off it; symmetric about the heading, so the
        rear three arms push (the middle one hardest) when the heading lies along an arm."""
        f = self.frames  # z_a . heading, summed left to right
        along = head[:, 0:1] * f[:, 0, 2] + head[:, 1:2] * f[:, 1, 2] + head[:, 2:3] * f[:, 2, 2]
        return clip((-along - PUSH_CUTOFF) / (1.0 - PUSH_CUTOFF), 0.0, 1.0)

    def _crawl(self, ctrl, gains, t, head, correction=None) -> None:
        g = self.gait
        on = (t >= g.start_s) & (t < g.start_s + g.cycles * g.period_s)
        phase = ((t - g.start_s) / g.period_s) % 1.0
        push = own = self.push_weights(head)
        if correction is not None:  # each arm's part corrected, kept in [0, 1]
            push = clip(own + correction, 0.0, 1.0)
        # the suckers' share of the hold, continuous in the correction: an arm of the gait's
        # holds in proportion to what is left of its part (all of it if raised; exactly 1
        # uncorrected), an arm the gait leaves out by its corrected part alone, so that a
        # small correction does not anchor it to the floor (K_c under the environment's
        # threshold: random corrections of +0.1 held the resting arms at full K_c and slowed
        # the crawl from 0.031 to 0.006 m/s)
        share = np.where(own > 0.0, np.minimum(1.0, push / np.where(own > 0.0, own, 1.0)), push)
        weights = np.where(on[:, None], push, 0.0)
        x_push = (phase - g.bend_until) / (g.push_until - g.bend_until)
        x_let = (phase - g.push_until) / (1.0 - g.push_until)
        bending, pushing = phase < g.bend_until, (phase >= g.bend_until) & (phase < g.push_until)
        # bend: curl down and under (suckers off: no pulling back); push: attach, straighten
        # and lengthen; then let go gradually: K_c fades before the suckers release, since a
        # held sucker switched off at once snaps its light segment (a transient volume
        # error of ~20%)
        curl, straighten, let = smoothstep(np.stack((phase / g.bend_until, x_push, x_let)))
        let = 1.0 - let
        bend = np.where(bending, curl, np.where(pushing, 1.0 - straighten, 0.0))
        hold = np.where(bending, curl, np.where(pushing, 1.0, let))
        push = np.where(bending, 0.0, np.where(pushing, straighten, let))
        gain = np.where(bending, 0.0, np.where(
            pushing, 1.0, np.where(x_let < 0.6, np.maximum(0.0, 1.0 - x_let / 0.6), 0.0)))
        # contract: shorten (all four muscles) with a ventral bias that presses the tip down
        region, held, radial, suckers = self.crawl_actuators()
        pattern = self._pattern
        wb = weights * g.bend_level
        ctrl[:, region] = (wb * bend[:, None])[:, :, None, None] * pattern
        if held is not None:  # the anchored part keeps its shape until let go
            ctrl[:, held] = (wb * hold[:, None])[:, :, None, None] * pattern
        ctrl[:, radial] = (weights * g.push_level * push[:, None])[:, :, None]
        gains[:, :, suckers] = np.where(weights > 0.0, share * gain[:, None], 0.0)[:, :, None]

    def crawl_actuators(self):
        """Every arm's crawl actuators at once, computed once: the bent rows of longitudinal
        muscles (n_arms, rows, 4), the held ones (None without ``hold_from``), the pushing
        radial muscles (n_arms, rows) and the sucker slice."""
        if self._crawl_idx is None:
            g, n = self.gait, self.n
            blo, bhi = g.bend_segments
            lo, hi = g.sucker_segments
            plo, phi = g.push_segments or (1, lo - 1)
            region = np.array([a.long[max(blo, 1) - 1:min(bhi, n)] for a in self.arms])
            held = None
            if g.hold_from is not None:
                held = np.array([a.long[max(g.hold_from, blo) - 1:min(bhi, n)]
                                 for a in self.arms])
            radial = np.array([a.radial[max(plo, 1) - 1:min(phi, n)] for a in self.arms])
            self._crawl_idx = (region, held, radial, slice(lo - 1, min(hi, n)))
        return self._crawl_idx

class Gait:
    """CNS program running a gait on every arm of one robot (closed over the body heading
    if observed): :class:`GaitArrays` on a batch of one."""

    def __init__(self, gait):
        self.gait = gait
        self.law = GaitArrays(gait)

    def reset(self, model: mujoco.MjModel, rng: np.random.Generator) -> None:
        self.law.reset(model, 1)
        self.arms = self.law.arms
        self.frames = self.law.frames

    def __call__(self, t: float, obs: Observation) -> Action:
        quat = obs.get("body_quat") if obs is not None else None
        pos = obs.get("body_pos") if obs is not None else None
        ctrl, gains = self.law(np.array([t], dtype=float),
                               None if quat is None else np.asarray(quat, dtype=float)[None],
                               None if pos is None else np.asarray(pos, dtype=float)[None])
        if isinstance(self.gait, SwimGait):
            return Action(ctrl[0])
        return Action(ctrl[0], sucker_gains=gains[0])
