"""Per-segment physical parameters derived from a Config.

The paper does not print its parameter values, so the defaults come from published tissue
properties (sources in config.py) through small-strain elasticity of a tapered tube:

- segment j spans radii R_{j-1} (base) to R_j (platform) over length h_j = L/n;
- axial stiffness E*A/h is shared half by the strut and half by the four longitudinal
  muscles; four muscles of E*A/(8h) at radius r give a bending stiffness 2*(E*A/(8h))*r^2
  = E*pi*r^4/(4h) = E*I/h, that of the tissue;
- radial stiffness of the platform ring: the hoop stiffness E*pi*h. Besides the tissue, it
  is what holds the radius profile smooth: Eq. 20 on a chain leaves an alternating radius
  mode (R_j = R + (-1)^j e) free to first order;
- damping = stiffness * tissue.damping_time_s (Kelvin-Voigt), capped at critical damping
  2 sqrt(k m) with m the segment mass: the fastest modes (radial, strut) would otherwise be
  overdamped by factors of 10-20, which changes nothing at implicit steps but makes
  explicit integrators (RK4, the paper's) unstable at millisecond steps;
- piston masses: longitudinal and strut 5% of the segment mass; radial piston the segment
  mass (a uniformly expanding cylinder stores m*Rdot^2/4; the surrounding water it pushes,
  its added mass, roughly doubles that);
- with radius joints (``volume.mode`` other than ``exact``) the first segment's radial
  muscles pull against the rigid base ring, which halves how
  strongly its volume couples radius to strut length; their force is scaled so that full
  activation strains its radius as much as the second segment's (linear statics along the
  volume constraint: radial strain = F / (K_axial g^2 + K_radial), g = dh/dR_t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..config import Config, PerSegment


@dataclass(frozen=True)
class SegmentParams:
    """Arrays of length n (segment j at index j-1) unless noted."""

    n: int
    h0: np.ndarray  # nominal strut length (m)
    radii: np.ndarray  # (n+1,) nominal radii, radii[0] = arm base R_b
    volume0: np.ndarray  # nominal segment volume, Eq. 20 (m^3)
    mass: np.ndarray  # tissue mass of the segment (kg)
    long_rest: np.ndarray  # L_o of the longitudinal muscles (m)
    long_stiffness: np.ndarray
    long_damping: np.ndarray
    long_mass: np.ndarray
    long_max_force: np.ndarray  # per muscle (N)
    strut_rest: np.ndarray
    strut_stiffness: np.ndarray
    strut_damping: np.ndarray
    strut_mass: np.ndarray
    radial_rest: np.ndarray  # R_o (m)
    radial_stiffness: np.ndarray
    radial_damping: np.ndarray
    radial_mass: np.ndarray
    radial_max_force: np.ndarray  # all four radial muscles together (N)


def frustum_volume(h, r_top, r_base):
    """Eq. 20: V = pi h (R_t^2 + R_t R_b + R_b^2) / 3."""
    return np.pi * h * (r_top**2 + r_top * r_base + r_base**2) / 3.0


def _per_segment(value: PerSegment, derived: np.ndarray) -> np.ndarray:
    if value is None:
        return derived.copy()
    if isinstance(value, tuple):
        return np.asarray(value, dtype=float)
    return np.full_like(derived, float(value))


def segment_params(cfg: Config) -> SegmentParams:
    a, t, mus = cfg.arm, cfg.tissue, cfg.muscles
    n = a.n_segments
    h0 = np.full(n, a.length_m / n)
    radii = a.base_radius_m + (a.tip_radius_m - a.base_radius_m) * np.arange(n + 1) / n
    r_top, r_base = radii[1:], radii[:-1]
    v0 = frustum_volume(h0, r_top, r_base)
    mass = t.density_kg_m3 * v0
    area = v0 / h0  # mean cross-section
    k_axial = t.youngs_modulus_pa * area / h0
    E, tau = t.youngs_modulus_pa, t.damping_time_s

    long_rest_d = np.sqrt(h0**2 + (r_top - r_base) ** 2)
    radial_force = mus.radial.max_stress_pa * 2.0 * r_top * h0
    def damping(k):
        return np.minimum(k * tau, 2.0 * np.sqrt(k * mass))

    lk = _per_segment(mus.longitudinal.stiffness_n_per_m, k_axial / 8.0)
    sk = _per_segment(mus.strut.stiffness_n_per_m, k_axial / 2.0)
    rk = _per_segment(mus.radial.stiffness_n_per_m, E * math.pi * h0)
    return SegmentParams(
        n=n,
        h0=h0,
        radii=radii,
        volume0=v0,
        mass=mass,
        long_rest=_per_segment(mus.longitudinal.rest_length_m, long_rest_d),
        long_stiffness=lk,
        long_damping=_per_segment(mus.longitudinal.damping_n_s_per_m, damping(lk)),
        long_mass=_per_segment(mus.longitudinal.mass_kg, 0.05 * mass),
        # each longitudinal muscle pulls over a quarter of the mean cross-section
        long_max_force=mus.longitudinal.max_stress_pa * area / 4.0,
        strut_rest=_per_segment(mus.strut.rest_length_m, h0),
        strut_stiffness=sk,
        strut_damping=_per_segment(mus.strut.damping_n_s_per_m, damping(sk)),
        strut_mass=_per_segment(mus.strut.mass_kg, 0.05 * mass),
        radial_rest=_per_segment(mus.radial.rest_length_m, r_top.copy()),
        radial_stiffness=rk,
        radial_damping=_per_segment(mus.radial.damping_n_s_per_m, damping(rk)),
        radial_mass=_per_segment(mus.radial.mass_kg, 1.0 * mass),
        # radial muscles act over the longitudinal section 2 R h of the segment; with radius
        # joints the first segment's are scaled (see the module docstring), the reduced
        # arm scales both radii of every segment alike and needs no scaling
        radial_max_force=(_base_radial_scaled(radial_force, h0, radii, lk, sk, rk)
                          if cfg.radius_joints else radial_force),
    )


def _base_radial_scaled(force, h0, radii, lk, sk, rk, strain=-0.1) -> np.ndarray:
    """Radial muscle forces with the first segment's scaled to strain like the second's.

    The force holding radius strain ``strain`` in equilibrium along the volume constraint,
    F = K_axial (h(R) - h0) |dh/dR| + K_radial |R - R0|, is evaluated for segments 1 and 2
    (h(R) from Eq. 20: the base ring fixed for segment 1, the nominal taper ratio for 2).
    """
    force = force.copy()
    if len(force) < 2:
        return force
    k_axial = sk + 4.0 * lk

    def holding(k, r0, rb0, fixed_base):
        v0 = frustum_volume(h0[k], r0, rb0)

        def h_of(r):
            rb = rb0 if fixed_base else r * rb0 / r0
            return v0 / frustum_volume(1.0, r, rb)

        r = (1.0 + strain) * r0
        dh = (h_of(r * (1 + 1e-6)) - h_of(r * (1 - 1e-6))) / (2e-6 * r)
        return k_axial[k] * (h_of(r) - h0[k]) * abs(dh) + rk[k] * abs(r - r0)

    f1 = holding(0, radii[1], radii[0], True)
    f2 = holding(1, radii[2], radii[1], False)
    force[0] = force[1] * f1 / f2
    return force


def radius_gradient0(sp: SegmentParams, k: int) -> float:
    """dR_t/dh of the reduced arm at the nominal pose: R_t = R_t0 sqrt(h0/h) gives -R_t0/(2 h0)."""
    return -0.5 * float(sp.radii[k + 1]) / float(sp.h0[k])


def added_rotational_inertia(cfg: Config, radius: float, length: float) -> float:
    """The water's added moment of inertia of a slice of arm (radius, length) turning about
    a transverse axis through its centre, C_a rho_w pi R^2 L^3 / 12 (kg m^2), with the
    hydrodynamics on; 0 in air. (A cylinder has no added inertia about its own axis.)"""
    h = cfg.hydrodynamics
    if not h.enabled:
        return 0.0
    return h.added_inertia_coefficient * cfg.water.density_kg_m3 * math.pi * radius**2 \
        * length**3 / 12.0


def hinge_armature(cfg: Config, sp: SegmentParams, k: int, radius: float,
                   slice_inertia: float) -> float:
    """Armature of platform k + 1's bend hinges with ``arm.hinge_inertia = "segment"``:
    what segment k's tissue (mass m, length h) and its added water need beyond the
    platform's own ``slice_inertia`` to turn as a rod about the platform, m h^2 / 3 +
    4 x the water's added inertia about the rod's centre (kg m^2); 0 with "platform"."""
    if cfg.arm.hinge_inertia == "platform":
        return 0.0
    h = float(sp.h0[k])
    rod = float(sp.mass[k]) * h**2 / 3.0 + 4.0 * added_rotational_inertia(cfg, radius, h)
    return max(0.0, rod - slice_inertia)


def added_mass(cfg: Config, radius: float, length: float) -> float:
    """The water's added mass of a slice of arm (radius, length) moving across its axis,
    C_a rho_w pi R^2 L (kg), with the hydrodynamics on; 0 in air. It is lumped on the
    platform as mass whose weight MuJoCo's gravity compensation cancels (the water has no
    weight in water): isotropic, where a slender body's added mass along its axis is
    small."""
    h = cfg.hydrodynamics
    if not h.enabled:
        return 0.0
    return h.added_mass_coefficient * cfg.water.density_kg_m3 * math.pi * radius**2 * length


def bend_damping_floor(sp: SegmentParams, k: int, j: int,
                       max_curvature_rate: float) -> float:
    """Damping a bend hinge of platform j needs beyond the muscles' own 2 C_l R^2 so that one
    fully active longitudinal muscle (moment F_max R) bends it at most at
    ``max_curvature_rate`` * h0 rad/s (0: no bound, the paper's form):
    max(0, F_max R / (rate h0) - 2 C_l R^2) (N m s/rad)."""
    if max_curvature_rate <= 0.0:
        return 0.0
    r = float(sp.radii[j])
    own = 2.0 * r * r * float(sp.long_damping[k])
    rate = max_curvature_rate * float(sp.h0[k])
    return max(0.0, float(sp.long_max_force[k]) * r / rate - own)
