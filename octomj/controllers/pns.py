"""The peripheral nervous system: stereotyped commands -> time-based muscle activations.

One PNS per arm turns the commands of Table 1 into activations of its 4n longitudinal and n
radial muscles (each in [0, 1]):

========  ===============================================  ===============================
command   longitudinal muscles                             radial muscles
========  ===============================================  ===============================
elongate  all relaxed                                      all contracted
shorten   all contracted                                   all relaxed
bend      in the region, those on the side of the bend     in the region, contracted
          direction contracted (cosine weighting)
reach     a bend near the base, then stiffening that propagates from the shoulder outwards
========  ===============================================  ===============================

Each command carries its start time and completion time (``start_s``, ``start_s +
duration_s``): activation rises smoothly over the duration and is then held until
``end_s`` (default: for ever), after which it relaxes over ``relax_s``. Concurrent commands
add, clipped to [0, 1]. Directions are angles about the arm axis in the arm's own frame:
0 deg = muscle 1 (+x), 90 deg = muscle 2 (+y, dorsal), 270 deg = muscle 4 (-y, the ventral,
sucker side).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from .. import naming as nm
from ..arrays import clamp, clip
from ..kinematics import ArmIndex, count_segments
from ..validation import check_fields, setting

RING = np.array([0.0, 90.0, 180.0, 270.0])


def smoothstep(x):
    """0 -> 1 with zero slope at both ends (3x^2 - 2x^3)."""
    if isinstance(x, float):  # the controllers' one number per call, without numpy's overhead
        x = clamp(x, 0.0, 1.0)
        return x * x * (3.0 - 2.0 * x)
    x = clip(np.asarray(x, dtype=float), 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def minimum_jerk(x):
    """0 -> 1 with the bell-shaped speed of point-to-point movements (10x^3 - 15x^4 + 6x^5)."""
    x = np.clip(x, 0.0, 1.0)
    return x**3 * (10.0 - 15.0 * x + 6.0 * x * x)


def direction_weights(direction_deg: float) -> np.ndarray:
    """(4,) how much each longitudinal muscle pulls to bend towards ``direction_deg``."""
    return np.maximum(0.0, np.cos(np.radians(RING - direction_deg)))


# "[first, last]" segment ranges of the commands and gaits (1-based, inclusive)
SEGMENTS = "[first, last] segment numbers (integers)"


@dataclass(frozen=True)
class Command:
    """Common timing of all stereotyped commands (seconds)."""

    start_s: float = setting(0.0, ge=0.0)
    duration_s: float = setting(0.5, ge=0.0)
    end_s: float = setting(math.inf, inf=True)  # inf: held for ever
    relax_s: float = setting(0.2, ge=0.0)
    level: float = setting(1.0, ge=0.0, le=1.0)

    def envelope(self, t: float) -> float:
        """Activation scale at time t: smooth rise to ``level``, hold, smooth relaxation."""
        if t < self.start_s:
            return 0.0
        rise = smoothstep((t - self.start_s) / max(self.duration_s, 1e-9))
        if t > self.end_s:
            rise *= 1.0 - smoothstep((t - self.end_s) / max(self.relax_s, 1e-9))
        return self.level * float(rise)

    def validate(self, n: int) -> None:
        """The bounds of the fields (for a command made in Python; a scenario's commands are
        checked as they are read); ConfigError (a ValueError) naming the field."""
        check_fields(self, type(self).__name__.lower() + ".")


def _region(segments, n: int) -> np.ndarray:
    """Boolean mask (n,) of a 1-based inclusive segment range (None = the whole arm)."""
    mask = np.zeros(n, dtype=bool)
    if segments is None:
        mask[:] = True
        return mask
    lo, hi = segments
    if not (1 <= lo <= hi <= n):
        raise ValueError(f"segments = [{lo}, {hi}]: expected 1 <= first <= last <= {n}")
    mask[lo - 1:hi] = True
    return mask


@dataclass(frozen=True)
class Elongate(Command):
    """Longitudinal relaxed, radial contracted: the arm thins and lengthens (Fig. 12, left)."""

    segments: tuple[int, int] | None = setting(None, expected=SEGMENTS)

    def activations(self, t, n, obs=None):
        e = self.envelope(t)
        mask = _region(self.segments, n)
        return np.zeros((n, 4)), e * mask


@dataclass(frozen=True)
class Shorten(Command):
    """Longitudinal contracted, radial relaxed: the arm thickens and shortens (Fig. 12, right)."""

    segments: tuple[int, int] | None = setting(None, expected=SEGMENTS)

    def activations(self, t, n, obs=None):
        e = self.envelope(t)
        mask = _region(self.segments, n)
        return e * mask[:, None] * np.ones((n, 4)), np.zeros(n)


@dataclass(frozen=True)
class Bend(Command):
    """In the region, the muscles on the side of ``direction_deg`` contract (with the radial
    muscles at ``radial_fraction`` of the level, Table 1): the region curves that way."""

    segments: tuple[int, int] | None = setting(None, expected=SEGMENTS)
    direction_deg: float = 270.0
    radial_fraction: float = 0.3

    def activations(self, t, n, obs=None):
        e = self.envelope(t)
        mask = _region(self.segments, n).astype(float)
        long = e * mask[:, None] * direction_weights(self.direction_deg)[None, :]
        return long, e * self.radial_fraction * mask


@dataclass(frozen=True)
class Reach(Command):
    """Reaching (Fig. 10; Gutfreund et al. 1996): a bend near the base aims the arm, the rest of
    the arm starts curled; then a stiffening front travels from the shoulder to the tip with a
    bell-shaped speed profile (minimum jerk over ``duration_s``). Behind the front the arm is
    straightened and stiffened (radial contraction); just ahead of it the curl is strongest,
    so the bend point rides on the front and the arm unrolls towards the target.

    ``prepare_s`` before ``start_s`` the aim bend and the curl are set up (the starting
    position); ``start_s`` is when the front leaves the shoulder.
    """

    direction_deg: float = 90.0
    aim_segments: int = 3
    aim_level: float = 0.5
    curl_direction_deg: float = 270.0
    curl_level: float = 0.8
    curl_decay_segments: float = 4.0
    stiffen_level: float = 0.6
    prepare_s: float = 0.5
    # the front's width (smooth step, in segments) and where it stops, in segments before
    # the tip (the bend point rides ~half a segment ahead of the front)
    front_width_segments: float = setting(2.0, gt=0.0)
    end_segments: float = setting(3.5, ge=0.0)

    def front(self, t: float, n: int) -> float:
        """Position of the stiffening front, in segments from the base: from aim_segments to
        ``end_segments`` before the tip with minimum-jerk timing, so that the bend point, which
        rides on the front, leaves the base and stops at the tip with zero speed (a bell-shaped
        speed profile, peak at start_s + duration_s / 2)."""
        x = (t - self.start_s) / max(self.duration_s, 1e-9)
        end = n - self.end_segments
        return self.aim_segments + (end - self.aim_segments) * float(minimum_jerk(x))

    def envelope(self, t: float) -> float:
        prep = smoothstep((t - (self.start_s - self.prepare_s)) / max(self.prepare_s, 1e-9))
        if t > self.end_s:
            prep *= 1.0 - smoothstep((t - self.end_s) / max(self.relax_s, 1e-9))
        return self.level * float(prep)

    def ahead(self, t: float, n: int) -> np.ndarray:
        """(n,) 0..1: how far each segment is still ahead of the front (curled) rather than
        behind it (stiffened); a smooth step ``front_width_segments`` wide, so that the front
        moves continuously in arc length and no segment switches at once."""
        centre = np.arange(1, n + 1, dtype=float) - 0.5
        width = max(self.front_width_segments, 1e-9)
        return smoothstep((centre - self.front(t, n)) / width + 0.5)

    def activations(self, t, n, obs=None):
        e = self.envelope(t)
        long = np.zeros((n, 4))
        radial = np.zeros(n)
        if e == 0.0:
            return long, radial
        k = min(self.aim_segments, n)
        f = self.front(t, n)
        j = np.arange(1, n + 1, dtype=float)  # segment centres at j - 0.5
        ahead = self.ahead(t, n)
        ahead[:k] = 0.0
        curl = self.curl_level * np.exp(-np.maximum(j - 0.5 - f, 0.0) / self.curl_decay_segments)
        if obs is not None and "bend_scale" in obs:  # equal curvature, not equal activation
            curl = curl * obs["bend_scale"]
        long[:] = (ahead * curl)[:, None] * direction_weights(self.curl_direction_deg)[None, :]
        long[:k] = self.aim_level * direction_weights(self.direction_deg)
        radial[:] = (1.0 - ahead) * self.stiffen_level
        radial[:k] = 0.5 * self.stiffen_level
        return e * long, e * radial


@dataclass(frozen=True)
class Grasp:
    """Arm the suckers of a segment range (K_c = gain) from ``start_s`` on."""

    start_s: float = 0.0
    segments: tuple[int, int] = setting((15, 20), expected=SEGMENTS)
    gain: float = 1.0


@dataclass(frozen=True)
class Release:
    """Set K_c = 0 on a segment range at ``start_s``: the suckers let go."""

    start_s: float = 0.0
    segments: tuple[int, int] = setting((1, 20), expected=SEGMENTS)


MUSCLE_COMMANDS = {"elongate": Elongate, "shorten": Shorten, "bend": Bend, "reach": Reach}
SUCKER_COMMANDS = {"grasp": Grasp, "release": Release}


class ArmMuscles:
    """Actuator indices of one arm: ``long`` (n, 4) and ``radial`` (n,)."""

    def __init__(self, model: mujoco.MjModel, arm: int):
        self.arm = arm
        self.n = count_segments(model, arm)
        self.long = np.array([[model.actuator(nm.longitudinal(arm, j, i)).id
                               for i in nm.LONGITUDINAL] for j in range(1, self.n + 1)])
        self.radial = np.array([model.actuator(nm.radial(arm, j)).id
                                for j in range(1, self.n + 1)])
        # A muscle at radius r bends a segment of length h by ~ a F_max / (2 k r) with
        # F_max ~ r^2 and k ~ r^2 / h: by a * h / r. bend_scale (n,) is the activation that
        # gives each segment the curvature that activation 1 gives the first one.
        h = np.array([model.qpos0[model.jnt_qposadr[model.joint(nm.strut(arm, j)).id]]
                      for j in range(1, self.n + 1)])
        r = ArmIndex.from_model(model, arm).nominal_radii[1:]
        ratio = (h / r)
        self.bend_scale = ratio[0] / ratio


class PNS:
    """The peripheral controller of one arm: sums its active commands into activations."""

    def __init__(self, arm: int, commands=()):
        self.arm = arm
        self.commands = tuple(c for c in commands if not isinstance(c, (Grasp, Release)))
        self.sucker_events = tuple(sorted((c for c in commands if isinstance(c, (Grasp, Release))),
                                          key=lambda c: c.start_s))
        self.muscles: ArmMuscles | None = None

    def bind(self, model: mujoco.MjModel) -> None:
        self.muscles = ArmMuscles(model, self.arm)
        for c in self.commands:
            c.validate(self.muscles.n)

    def activations(self, t: float, obs=None) -> tuple[np.ndarray, np.ndarray]:
        n = self.muscles.n
        long, radial = np.zeros((n, 4)), np.zeros(n)
        local = {"bend_scale": self.muscles.bend_scale}
        for c in self.commands:
            dl, dr = c.activations(t, n, local)
            long += dl
            radial += dr
        return clip(long, 0.0, 1.0, out=long), clip(radial, 0.0, 1.0, out=radial)

    def write(self, ctrl: np.ndarray, t: float, obs=None) -> None:
        long, radial = self.activations(t, obs)
        ctrl[self.muscles.long] = long
        ctrl[self.muscles.radial] = radial
