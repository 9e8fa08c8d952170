"""Per-segment physical parameters derived from a Config.

The paper does not print its parameter values, so the defaults come from tissue properties
(DESIGN §3) through small-strain elasticity of a tapered tube:

- segment j spans radii R_{j-1} (base) to R_j (platform) over length h_j = L/n;
- axial stiffness E*A/h is shared half by the strut and half by the four longitudinal
  muscles; four muscles of E*A/(8h) at radius r give a bending stiffness 2*(E*A/(8h))*r^2
  = E*pi*r^4/(4h) = E*I/h, that of the tissue;
- radial stiffness of the platform ring: a tenth of the hoop stiffness E*pi*h (relaxed
  transverse muscle is compliant; the full hoop value makes the radial mode ~5x faster
  than any other and forces steps below 0.5 ms);
- damping = stiffness * tissue.damping_time_s (Kelvin-Voigt);
- piston masses: longitudinal and strut 5% of the segment mass; radial piston the segment
  mass (a uniformly expanding cylinder stores m*Rdot^2/4; the surrounding water it pushes,
  its added mass, roughly doubles that).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .config import Config, PerSegment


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
    lk = _per_segment(mus.longitudinal.stiffness_n_per_m, k_axial / 8.0)
    sk = _per_segment(mus.strut.stiffness_n_per_m, k_axial / 2.0)
    rk = _per_segment(mus.radial.stiffness_n_per_m, 0.1 * E * math.pi * h0)
    return SegmentParams(
        n=n,
        h0=h0,
        radii=radii,
        volume0=v0,
        mass=mass,
        long_rest=_per_segment(mus.longitudinal.rest_length_m, long_rest_d),
        long_stiffness=lk,
        long_damping=_per_segment(mus.longitudinal.damping_n_s_per_m, lk * tau),
        long_mass=_per_segment(mus.longitudinal.mass_kg, 0.05 * mass),
        # each longitudinal muscle pulls over a quarter of the mean cross-section
        long_max_force=mus.longitudinal.max_stress_pa * area / 4.0,
        strut_rest=_per_segment(mus.strut.rest_length_m, h0),
        strut_stiffness=sk,
        strut_damping=_per_segment(mus.strut.damping_n_s_per_m, sk * tau),
        strut_mass=_per_segment(mus.strut.mass_kg, 0.05 * mass),
        radial_rest=_per_segment(mus.radial.rest_length_m, r_top.copy()),
        radial_stiffness=rk,
        radial_damping=_per_segment(mus.radial.damping_n_s_per_m, rk * tau),
        radial_mass=_per_segment(mus.radial.mass_kg, 1.0 * mass),
        # radial muscles act over the longitudinal section 2 R h of the segment
        radial_max_force=mus.radial.max_stress_pa * 2.0 * r_top * h0,
    )
