"""Configuration: frozen dataclasses, the defaults with their sources, TOML and --set loading.

Every physical default lives here, next to where it comes from. Values are SI; units are
in field names. A value of ``None`` for a muscle parameter means "derived from the tissue
properties and the segment geometry" (see :mod:`octomj.model.params`); a float sets it for every
segment; a list of ``n_segments`` floats sets it per segment (base first).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field, fields, is_dataclass
from pathlib import Path

from .errors import ConfigError
from .io import read_toml
from .overrides import deep_update, parse_overrides  # noqa: F401 (part of the API)
# _f: a field with its validation rules (bounds, choices, length) as metadata
from .validation import merge, setting as _f


PerSegment = float | tuple[float, ...] | None


@dataclass(frozen=True)
class ArmConfig:
    """Geometry of one arm: a tapered chain of truncated cones (paper Fig. 2)."""

    # Paper §8: 20 segments "provide satisfactory precision" at reasonable cost.
    n_segments: int = _f(20, ge=1, le=200)
    # 0.2-0.3 m: COOMM / PyElastica octopus arm 0.2 m, gym-softrobot 0.25 m.
    length_m: float = _f(0.25, gt=0.0, le=10.0)
    # 12 mm at the base tapering to ~2 mm (PyElastica 12 -> 1.2 mm; gym-softrobot 13 -> 4.2 mm).
    base_radius_m: float = _f(0.012, gt=0.0, le=1.0)
    tip_radius_m: float = _f(0.002, gt=0.0, le=1.0)
    # The inertia of each bend hinge. Segment j's collision capsule and sucker ride on
    # platform j and swing with its hinges at up to a segment's length, while the lumped
    # mass sits at the platform as a thin slice: the 0.1 g tip's hinges had 7e-10 kg m^2
    # against contacts and sucker pulls 6 mm away. "segment": each hinge carries at least
    # segment j's tissue and, in water, its added water as a rod turning about the
    # platform (the difference as the hinge's armature); "platform": the slice alone, the
    # paper's lumped form (docs/model.md, "The hinges' inertia").
    hinge_inertia: str = _f("segment", choices=("segment", "platform"))


@dataclass(frozen=True)
class TissueConfig:
    """Passive arm tissue, from which default muscle stiffness, damping and mass derive."""

    # 1044-1050 kg/m^3 (SophT octopus swimming case: 1044).
    density_kg_m3: float = _f(1044.0, gt=0.0, le=1e5)
    # E ~ 1e4-1e5 Pa; PyElastica octopus cases use 1e4-5e4 Pa.
    youngs_modulus_pa: float = _f(3.0e4, gt=0.0, le=1e10)
    # Kelvin-Voigt time constant: damping = stiffness * damping_time_s.
    damping_time_s: float = _f(0.02, ge=0.0, le=10.0)


@dataclass(frozen=True)
class PistonConfig:
    """One piston/cylinder family of Eqs. 7, 11 and 15: M (mass), C_v (damping), K_s (stiffness),
    L_o / h_o / R_o (rest length). ``None`` derives the value from tissue and geometry."""

    mass_kg: PerSegment = _f(None, gt=0.0, le=1e4, derived=True)
    damping_n_s_per_m: PerSegment = _f(None, ge=0.0, le=1e9, derived=True)
    stiffness_n_per_m: PerSegment = _f(None, ge=0.0, le=1e12, derived=True)
    rest_length_m: PerSegment = _f(None, gt=0.0, le=10.0, derived=True)


@dataclass(frozen=True)
class ActuatedPistonConfig(PistonConfig):
    """A muscle: a piston plus a contractile force. Full activation (ctrl = 1) pulls with
    ``max_stress_pa`` over the muscle's share of the cross-section (see params.py)."""

    # Fast cephalopod muscle reaches ~1e5-3e5 Pa (Kier & Curtin 2002); the default is set so
    # that full activation of all four muscles shortens an arm by about a third.
    max_stress_pa: float = _f(2.5e4, gt=0.0, le=1e8)
    # First-order activation dynamics; 0 means force follows the command instantly.
    activation_time_s: float = _f(0.0, ge=0.0, le=10.0)


@dataclass(frozen=True)
class MusclesConfig:
    longitudinal: ActuatedPistonConfig = field(default_factory=ActuatedPistonConfig)
    strut: PistonConfig = field(default_factory=PistonConfig)
    radial: ActuatedPistonConfig = field(
        default_factory=lambda: ActuatedPistonConfig(max_stress_pa=5.5e4)
    )
    # Range of the universal joint per segment (rad), a guard against folding through itself.
    bend_limit_rad: float = _f(1.2, gt=0.0, le=math.pi)
    # Bound on how fast one fully active longitudinal muscle changes its segment's curvature
    # ((rad/m)/s): each bend hinge's damping is at least F_max R / (rate h0), so that the
    # muscle bends a segment of length h0 at most at rate * h0 rad/s (30 rad/s for the
    # default 12.5 mm segments; per length, so that a coarser arm bends as fast as a finer
    # one). The paper's pistons alone let the light distal segments whip at 70-400 rad/s
    # (tip fastest) under bang-bang commands or in air, where the step's explicit Coriolis
    # terms go unstable (docs/model.md, "Bend-rate bound"); at the bound the tip muscle
    # shortens at ~5 rest lengths/s, within the range of cephalopod muscle (squid arm ~1.5,
    # tentacle 15.4 L0/s; Kier & Curtin 2002, J. Exp. Biol. 205:1907). 0: off, the paper's
    # form.
    max_curvature_rate_rad_m_s: float = _f(2400.0, ge=0.0, le=1e8)
    # Strut length and platform radius limits, as fractions of their nominal values.
    strut_range: tuple[float, ...] = _f((0.3, 2.5), length=2, gt=0.0, le=100.0)
    radius_range: tuple[float, ...] = _f((0.7, 1.5), length=2, gt=0.0, le=100.0)


@dataclass(frozen=True)
class BodyConfig:
    """The central body of Eqs. 26-27 (mantle and head as one rigid body)."""

    # A 0.25 m arm on a body of ~4 cm radius, neutrally dense like the arms.
    radius_m: float = _f(0.04, gt=0.0, le=10.0)
    density_kg_m3: float = _f(1044.0, gt=0.0, le=1e5)
    # None: a solid sphere of the radius and density above.
    mass_kg: float | None = _f(None, gt=0.0, le=1e6, derived=True)
    inertia_kg_m2: float | None = _f(None, gt=0.0, le=1e6, derived=True)
    # C_b of Eq. 26; Eq. 27 has no angular term, a small one keeps spin bounded.
    linear_damping_n_s_per_m: float = _f(0.05, ge=0.0, le=1e6)
    angular_damping_n_m_s: float = _f(1e-3, ge=0.0, le=1e6)
    # Start height of the body centre above the floor.
    height_m: float = _f(0.3, ge=0.0, le=100.0)


@dataclass(frozen=True)
class ArmsConfig:
    """Placement of arm m on the body: yaw psi_m about z_c, pitch phi_m from the x_c-y_c plane
    (Fig. 8, Eq. 28). Negative pitch points the arm downwards. ``count`` < 8 builds only the
    first arms (small test models); the paper's robot has eight."""

    count: int = _f(8, ge=1, le=8)
    yaw_deg: tuple[float, ...] = _f(tuple(22.5 + 45.0 * k for k in range(8)), length=8,
                                    ge=-360.0, le=360.0)
    pitch_deg: tuple[float, ...] = _f((-20.0,) * 8, length=8, ge=-90.0, le=90.0)


@dataclass(frozen=True)
class SingleArmConfig:
    """A single arm on a fixed base (paper Figs. 10-13)."""

    base_pos_m: tuple[float, ...] = _f((0.0, 0.0, 0.3), length=3, ge=-100.0, le=100.0)
    yaw_deg: float = _f(0.0, ge=-360.0, le=360.0)
    pitch_deg: float = _f(0.0, ge=-90.0, le=90.0)


@dataclass(frozen=True)
class WaterConfig:
    # Sea water 1022 kg/m^3 (SophT octopus swimming case).
    density_kg_m3: float = _f(1022.0, ge=0.0, le=1e5)
    # Uniform water current (m/s) in the world frame.
    current_m_s: tuple[float, ...] = _f((0.0, 0.0, 0.0), length=3, ge=-100.0, le=100.0)


@dataclass(frozen=True)
class HydrodynamicsConfig:
    """Drag and lift of Eq. 24 with cross-flow coefficients for a cylinder at incidence theta:
    C_d = C_f + C_d90 sin^3(theta), C_l = C_d90 sin^2(theta) cos(theta)."""

    enabled: bool = True
    # Cross-flow drag of a circular cylinder, C_d90 ~ 1.1-1.2 at the arm's Reynolds numbers.
    cd90: float = _f(1.2, ge=0.0, le=100.0)
    # Skin friction; with C_d90 this gives perpendicular/tangential drag ~ 50:1 in force per
    # unit speed^2 along the arm (Yekutieli et al. 2005 use ~ 50x).
    cf: float = _f(0.024, ge=0.0, le=100.0)
    # Optional tables C_d(theta), C_l(theta) (theta in degrees, 0..90, increasing); when given
    # they replace the cross-flow formulas.
    table_theta_deg: tuple[float, ...] = _f((), ge=0.0, le=90.0)
    table_cd: tuple[float, ...] = _f((), ge=0.0, le=100.0)
    table_cl: tuple[float, ...] = _f((), ge=-100.0, le=100.0)
    # C_a of the water's added moment of inertia of each segment about its transverse axes,
    # C_a rho_w pi R^2 L^3 / 12 (1: a cylinder in potential flow), about the segment's own:
    # it keeps contact impulses from spinning the 0.1 g tip past what the step resolves
    # (docs/model.md). Only in water; 0: off, the paper's form.
    added_inertia_coefficient: float = _f(1.0, ge=0.0, le=10.0)
    # C_a of the water's added mass of each segment, C_a rho_w pi R^2 L (1: a cylinder
    # moving across its axis in potential flow), lumped on its platform and weightless
    # (MuJoCo's gravity compensation); only in water. 0 (the default, the paper's form):
    # at 1 it ran the bang-bang CNS crawls that had diverged but others diverged as
    # often, anchored arms zig-zagged and the swim slowed to 0.15 body lengths/s
    # (docs/model.md, "The water's added mass").
    added_mass_coefficient: float = _f(0.0, ge=0.0, le=10.0)


@dataclass(frozen=True)
class BuoyancyConfig:
    """Eqs. 22-23: buoyancy of every segment from its current volume, body and objects."""

    enabled: bool = True


@dataclass(frozen=True)
class VolumeConfig:
    """The isovolumetric constraint (Eqs. 18-20) and with it the arm's form.

    ``exact`` (the default, the reduced arm): there is no radius joint; each segment's radii
    follow from its strut length, R = R0 sqrt(h0 / h), so that its volume is V0 at every
    state, and the radial muscles, spring and damper act on the strut through dR/dh.
    The other modes keep the paper's radius-joint form (a radial piston per platform):
    ``penalty`` is the paper's Eqs. 18-19, forces on the strut (the four longitudinal
    muscles together) and on the radial muscles proportional to the volume error, here
    with a conservative bulk term (bulk_modulus_pa) plus the activation-scaled gains K_l and
    K_r; ``constraint`` holds the volume through MuJoCo's constraint solver; ``both`` uses
    the two; ``off`` leaves volume free. docs/model.md compares the forms."""

    # "exact" by default: 3-4x cheaper per step than the solver-held radius joints and stable
    # at several times the step (docs/performance.md).
    mode: str = _f("exact", choices=("exact", "penalty", "constraint", "both", "off"))
    bulk_modulus_pa: float = _f(3.0e4, ge=0.0, le=1e12)
    k_l: float = _f(1.0, ge=0.0, le=1e9)
    k_r: float = _f(1.0, ge=0.0, le=1e9)
    # The reduced arm's radial muscles, spring and damper on the struts: "exact" (by virtual
    # work at the current strut length, the octomj.radial plugin) or "linear" (linearised at
    # the nominal pose, plain MuJoCo joint terms: no plugin, so that a model without water
    # and buoyancy loads in any MuJoCo host; approximate at large strains, docs/model.md)
    radial_forces: str = _f("exact", choices=("exact", "linear"))
    # "both_radii": each segment's constraint follows R_t and R_b (first-order exact);
    # "own_radius": R_t only, with R_b in its nominal ratio (exact under uniform scaling).
    constraint_form: str = _f("both_radii", choices=("both_radii", "own_radius"))
    # Time constant of the soft volume constraint (solref[0]); 0 = twice the time step.
    constraint_timeconst_s: float = _f(0.0, ge=0.0, le=1.0)


@dataclass(frozen=True)
class SuckersConfig:
    """Eq. 25: sucker-object spring-damper, here as run-time connect equalities (point forces)."""

    enabled: bool = True
    # A_d: activation distance between sucker and object surface.
    activation_distance_m: float = _f(0.01, gt=0.0, le=10.0)
    # K_c: control gain; 0 releases every sucker.
    gain: float = _f(1.0, ge=0.0, le=1e6)
    # K_s, C_s of the sucker and K_o, C_o of the default object (series combination).
    stiffness_n_per_m: float = _f(2000.0, gt=0.0, le=1e9)
    damping_n_s_per_m: float = _f(30.0, gt=0.0, le=1e9)
    # s_j: sucker height above the ventral skin, as a fraction of the local radius.
    height_fraction: float = _f(0.25, ge=0.0, le=1.0)
    # Floor on the weld's time constant (solref[0]), s. 10 ms (4 steps of 2.5 ms): at 2 dt,
    # the stiffest weld MuJoCo integrates for one body, the light distal segments held by
    # several welds at once rang against the floor's contacts under bang-bang CNS commands
    # and diverged (crawl, fetch; docs/performance.md "Stability"); a floor in seconds also
    # keeps the sucker equations the same when the step is refined. 0: twice the step.
    min_timeconst_s: float = _f(0.01, ge=0.0, le=1.0)
    # A released sucker lets go over this time, s: its K_c falls linearly to 0 (decided at
    # each control step), then the weld is switched off. Letting 40 loaded welds go in one
    # step under a bang-bang CNS crawl snapped the pressed arm and diverged; 0: at once, as
    # in the paper (docs/model.md, "Sucker release").
    release_time_s: float = _f(0.04, ge=0.0, le=10.0)


@dataclass(frozen=True)
class MantleConfig:
    """The mantle cavity and its funnel: jet propulsion (docs/model.md, "The mantle's jet").

    Off by default (the paper's body: a rigid sphere). On, the cavity is a cylinder of
    fixed length inside the body whose radius the circular mantle muscles reduce (squid
    and octopus mantles contract in circumference at nearly constant length); the water
    leaves through a funnel the CNS aims with two angles and comes back through the mantle
    opening when the muscles relax and the wall recoils. Octopus only.
    """

    enabled: bool = False
    # Full cavity (m^3): a third of the default body's 268 cm^3, an octomj design value
    # (no published octopus figure found; squid expel up to about half their cavity).
    cavity_volume_m3: float = _f(9.0e-5, gt=0.0, le=10.0)
    cavity_length_m: float = _f(0.06, gt=0.0, le=10.0)
    wall_thickness_m: float = _f(0.003, gt=0.0, le=1.0)
    # Largest circumferential contraction and hyperinflation, as fractions of the rest
    # circumference: escape jets of Sepioteuthis lessoniana contract the mantle by 30-40 %
    # and hyperinflate it by 9-18 % (Thompson & Kier, Biol. Bull., on the
    # ontogeny of the squid's escape jet).
    max_contraction: float = _f(0.3, gt=0.0, lt=0.9)
    max_hyperinflation: float = _f(0.09, ge=0.0, le=1.0)
    # Peak stress of the circular muscle: 262 +- 16 kPa in a brief tetanus of squid
    # (Alloteuthis) mantle, 226 kPa in cuttlefish (Milligan, Curtin & Bone 1997,
    # J. Exp. Biol. 200:2425); full activation pulls with this over the wall's section.
    max_stress_pa: float = _f(2.62e5, gt=0.0, le=1e8)
    # First-order activation dynamics of the circular muscle, s (> 0: the mantle has the
    # activation dynamics the arm muscles may have).
    activation_time_s: float = _f(0.03, gt=0.0, le=10.0)
    # Circumferential modulus of the wall's elastic (collagen) recoil, Pa: the recoil at the
    # largest contraction is 0.06 of the muscle's peak stress, about the 0.13 P0 of passive
    # tension Milligan et al. found at the optimum length; the small-strain tangent of Sepia
    # mantle is stiffer (0.54 MPa, J. Exp. Biol. 203:869).
    wall_modulus_pa: float = _f(5.0e4, gt=0.0, le=1e10)
    # Kelvin-Voigt time of the wall (damping = stiffness x time), as the arm tissue's.
    wall_damping_time_s: float = _f(0.02, ge=0.0, le=10.0)
    wall_density_kg_m3: float = _f(1044.0, gt=0.0, le=1e5)
    # The funnel's opening (m) and discharge coefficient (jet section / opening): Loligo
    # pealei of 27 cm mantle length jet through 0.8 cm (Anderson & Grosenbaugh 2005,
    # J. Exp. Biol. 208:1125); a tapering nozzle discharges ~0.9 of its section, a sharp
    # orifice 0.62 (Britannica 1911, "Hydromechanics").
    funnel_diameter_m: float = _f(0.01, gt=0.0, le=1.0)
    # The funnel's length, m: its water column is accelerated with the jet (the unsteady
    # pressure rho l du/dt, an inertia on the wall's motion, docs/model.md).
    funnel_length_m: float = _f(0.03, gt=0.0, le=1.0)
    discharge_coefficient: float = _f(0.9, gt=0.0, le=1.0)
    # The mantle opening that refills the cavity (m^2) and its discharge coefficient.
    inlet_area_m2: float = _f(4.0e-4, gt=0.0, le=10.0)
    inlet_discharge_coefficient: float = _f(0.62, gt=0.0, le=1.0)
    # How far the CNS can turn the funnel from straight down (towards the arms) about the
    # body's x and y axes, degrees: an octopus siphon "can be moved in any direction" of its
    # lower hemisphere (no published angular range found).
    funnel_range_deg: float = _f(90.0, gt=0.0, le=90.0)
    # The funnel's aiming: stiffness (N m/rad) and damping (N m s/rad) of its two hinges.
    funnel_stiffness_n_m_per_rad: float = _f(0.5, gt=0.0, le=1e6)
    funnel_damping_n_m_s_per_rad: float = _f(0.02, ge=0.0, le=1e6)
    # Quadratic drag of the body at its current shape, C_D on the frontal area of a sphere
    # of the body's current volume (the cavity's water counted in): 0.47, a sphere at
    # Re 1e4-1e5 (Hoerner 1965); 0 leaves the body with the paper's linear damping alone.
    body_drag_coefficient: float = _f(0.47, ge=0.0, le=100.0)


@dataclass(frozen=True)
class ObjectConfig:
    """A graspable free body placed by a scenario (the paper's food item of §8.1.3)."""

    name: str = _f("object")
    shape: str = _f("sphere", choices=("sphere", "box", "cylinder"))
    # sphere: radius; box: half-sizes; cylinder: radius, half-length
    # 22 mm radius: with 0.05 kg a density of ~1120 kg/m^3, like a crab (not a stone)
    size_m: tuple[float, ...] = _f((0.022,), gt=0.0, le=10.0)
    # 0.05 kg, an estimate of an octopus' food item (paper §8.1.3)
    mass_kg: float = _f(0.05, gt=0.0, le=1e4)
    pos_m: tuple[float, ...] = _f((0.2, 0.0, 0.2), length=3, ge=-100.0, le=100.0)
    # drag coefficient on the orientation-averaged projected area (surface area / 4, Cauchy);
    # None: per shape, sphere 0.47, box 1.05, cylinder 0.9 (bluff bodies at Re 1e4-1e5,
    # Hoerner, Fluid-Dynamic Drag, 1965); 0 turns the object's drag off; applied by the
    # hydrodynamics plugin, so only with hydrodynamics.enabled
    drag_coefficient: float | None = _f(None, ge=0.0, le=100.0, derived=True)
    # K_o, C_o of Eq. 25
    stiffness_n_per_m: float = _f(2000.0, gt=0.0, le=1e9)
    damping_n_s_per_m: float = _f(30.0, gt=0.0, le=1e9)
    rgba: tuple[float, ...] = _f((0.95, 0.75, 0.1, 1.0), length=4, ge=0.0, le=1.0)


@dataclass(frozen=True)
class SimConfig:
    integrator: str = _f("implicitfast", choices=("euler", "implicit", "implicitfast", "rk4"))
    # 2.5 ms, chosen by measurement (docs/performance.md): the largest step dividing the
    # scenarios' 10 ms control period at which every scenario's headline result is within
    # 1 % (distances to a target: 1 mm) of its value at 1/8 of the step and the bench's tip
    # deviation is at most 2 % of the arm length (1.78 %; 3.6 % at 5 ms)
    timestep_s: float = _f(0.0025, gt=0.0, le=0.1)
    # Spatial tendons follow Eq. 4 exactly (at nominal radius); fixed tendons linearise it
    # about the straight pose: within 1.5% of Eq. 4's length at 0.5 rad per segment and
    # several times faster with implicit integration (docs/model.md).
    tendon_model: str = _f("fixed", choices=("spatial", "fixed"))
    # MuJoCo's constraint solver: Newton converges in one iteration and is the reference;
    # PGS costs about the same on the eight-arm model (docs/performance.md), CG several times
    # more (it needs ~55 iterations)
    solver: str = _f("newton", choices=("newton", "pgs", "cg"))
    # constraint Jacobian and Hessian storage; "auto" = dense for one arm (a single chain:
    # 16-47% faster measured, the sparse factor has nothing to skip), sparse for several
    # (about even with two arms, 2x faster with four, 7x with eight), docs/performance.md
    jacobian: str = _f("auto", choices=("auto", "dense", "sparse"))
    # How the joints' damping C is stepped implicitly. "inertia": dt*C joins each joint's
    # inertia (armature) and MuJoCo's Euler steps without its own damping pass, so the
    # step factorises the mass matrix once instead of twice (1.45x for the full model; the
    # same update (M + dt C) dv = dt f as implicitfast's for joint damping; performance.md);
    # the model is then built for its timestep. "integrator": left to `integrator`.
    # "auto": "inertia" where the damping is on joints alone (fixed tendons) and the
    # integrator is euler or implicitfast, "integrator" otherwise
    implicit_damping: str = _f("auto", choices=("auto", "inertia", "integrator"))
    # How the robot's collision geoms find their contacts. "pairs": as explicit contact pairs
    # with every geom that takes robot contacts (the floor, the objects), listed when the
    # model is compiled, so MuJoCo's broad phase skips the robot (it swept the 160 segments
    # against each other only to discard every pair: ~30 us of a 310 us step of the full
    # model, docs/performance.md); "dynamic": MuJoCo's broad phase. The same contacts and
    # trajectories either way (docs/contract.md).
    contacts: str = _f("pairs", choices=("pairs", "dynamic"))

    def damping_in_inertia(self) -> bool:
        """Whether the joints' damping is folded into their inertia (``implicit_damping``)."""
        if self.implicit_damping == "auto":
            return self.integrator in INERTIA_INTEGRATORS and self.tendon_model == "fixed"
        return self.implicit_damping == "inertia"


# integrators whose step the damping-in-inertia form reproduces: semi-implicit Euler with
# the joints' damping implicit (MuJoCo's euler, and implicitfast where joints carry all the
# velocity derivatives, as with octomj's fixed tendons and constant-gain muscles)
INERTIA_INTEGRATORS = ("euler", "implicitfast")


@dataclass(frozen=True)
class Config:
    """The whole robot, its environment and the simulation options."""

    # "octopus": eight arms on a free body; "arm": one arm on a fixed base.
    robot: str = _f("octopus", choices=("octopus", "arm"))
    # Magnitude of gravity along -z (m/s^2).
    gravity: float = _f(9.81, ge=0.0, le=1000.0)
    arm: ArmConfig = field(default_factory=ArmConfig)
    tissue: TissueConfig = field(default_factory=TissueConfig)
    muscles: MusclesConfig = field(default_factory=MusclesConfig)
    body: BodyConfig = field(default_factory=BodyConfig)
    arms: ArmsConfig = field(default_factory=ArmsConfig)
    single_arm: SingleArmConfig = field(default_factory=SingleArmConfig)
    water: WaterConfig = field(default_factory=WaterConfig)
    hydrodynamics: HydrodynamicsConfig = field(default_factory=HydrodynamicsConfig)
    buoyancy: BuoyancyConfig = field(default_factory=BuoyancyConfig)
    volume: VolumeConfig = field(default_factory=VolumeConfig)
    suckers: SuckersConfig = field(default_factory=SuckersConfig)
    mantle: MantleConfig = field(default_factory=MantleConfig)
    sim: SimConfig = field(default_factory=SimConfig)
    objects: tuple[ObjectConfig, ...] = ()

    @property
    def n_arms(self) -> int:
        return self.arms.count if self.robot == "octopus" else 1

    @property
    def radius_joints(self) -> bool:
        """Whether each platform has a radius joint (the paper's form) or the reduced arm's
        radii follow from the struts (``volume.mode = 'exact'``)."""
        return self.volume.mode != "exact"


# ----------------------------------------------------------------------------- loading


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]{0,63}")
_ROBOT_NAME = re.compile(r"(arm\d|body_|mouth|home|mantle|funnel)")
_RESERVED = {"world", "body", "floor"}


def _check_objects(objects: tuple) -> None:
    """The objects' names (distinct, not a robot part's) and sizes (as many as the shape has)."""
    names = [o.name for o in objects]
    for i, name in enumerate(names):
        if not _NAME.fullmatch(name) or name in _RESERVED or _ROBOT_NAME.match(name):
            raise ConfigError(f"objects[{i}].name", name,
                              "expected a name of letters, digits and _ (not starting with a "
                              "digit) that is not a robot part (body, floor, world, armN...)")
    if len(set(names)) != len(names):
        raise ConfigError("objects", names, "expected distinct object names")
    for i, o in enumerate(objects):
        need = {"sphere": 1, "box": 3, "cylinder": 2}[o.shape]
        if len(o.size_m) != need:
            raise ConfigError(f"objects[{i}].size_m", list(o.size_m),
                              f"expected {need} number(s) for shape {o.shape!r}")


def from_dict(data: dict, base: Config | None = None) -> Config:
    """A validated Config from a nested dict (as read from TOML)."""
    cfg = merge(base or Config(), data)
    validate(cfg)
    return cfg


def check(cfg: Config) -> Config:
    """``cfg`` checked as :func:`load_config` checks its result (a Config made or changed in
    code, with ``dataclasses.replace``, skips the checks of every field): ConfigError naming
    the key, the value and what is allowed."""
    from_dict(to_dict(cfg))
    return cfg


def load_config(path: str | Path | None = None, overrides=()) -> Config:
    """Config from an optional TOML file, then overrides: dotted ``KEY=VALUE`` strings or a
    mapping of dotted keys to values."""
    data = read_toml(path) if path else {}
    data = deep_update(data, parse_overrides(overrides))
    return from_dict(data)


# Segments in all arms together. MuJoCo's compile time grows about with the cube of the
# DOF count (measured, eight arms: 20 segments 0.6 s, 40: 0.7 s, 60: 2.1 s, 80: 5.6 s,
# 100: 10 s; one arm of 200: 1.9 s): the bound keeps every allowed model within ~2 s.
MAX_TOTAL_SEGMENTS = 480


def validate(cfg: Config) -> None:
    """Cross-field checks that single-field bounds cannot express."""
    _check_objects(cfg.objects)
    n = cfg.arm.n_segments
    if n * cfg.n_arms > MAX_TOTAL_SEGMENTS:
        raise ConfigError(
            "arm.n_segments", n,
            f"expected at most {min(200, MAX_TOTAL_SEGMENTS // cfg.n_arms)} with "
            f"{cfg.n_arms} arm(s): more than {MAX_TOTAL_SEGMENTS} segments in all take "
            "MuJoCo tens of seconds to compile (8 x 100: 10 s)")
    if cfg.arm.tip_radius_m > cfg.arm.base_radius_m:
        raise ConfigError(
            "arm.tip_radius_m", cfg.arm.tip_radius_m,
            f"expected at most arm.base_radius_m ({cfg.arm.base_radius_m:g})",
        )
    for group in ("longitudinal", "strut", "radial"):
        piston = getattr(cfg.muscles, group)
        for f in fields(PistonConfig):
            value = getattr(piston, f.name)
            if isinstance(value, tuple) and len(value) != n:
                raise ConfigError(
                    f"muscles.{group}.{f.name}", list(value),
                    f"expected one number or a list of arm.n_segments ({n}) numbers",
                )
    sim = cfg.sim
    if sim.implicit_damping == "inertia":
        if sim.integrator not in INERTIA_INTEGRATORS:
            raise ConfigError(
                "sim.implicit_damping", sim.implicit_damping,
                f"expected 'integrator' or 'auto' with sim.integrator = {sim.integrator!r} "
                "('inertia' reproduces euler and implicitfast only)")
        if sim.tendon_model != "fixed":
            raise ConfigError(
                "sim.implicit_damping", sim.implicit_damping,
                "expected 'integrator' or 'auto' with sim.tendon_model = 'spatial' (spatial "
                "tendons carry damping that is not on the joints)")
    for key in ("strut_range", "radius_range"):
        lo, hi = getattr(cfg.muscles, key)
        if not lo < 1.0 < hi:
            raise ConfigError(f"muscles.{key}", [lo, hi], "expected [lo, hi] with lo < 1 < hi")
    if cfg.mantle.enabled and cfg.robot != "octopus":
        raise ConfigError("mantle.enabled", True,
                          "expected false with robot = 'arm' (the mantle is the body's)")
    h = cfg.hydrodynamics
    nt = len(h.table_theta_deg)
    if nt or h.table_cd or h.table_cl:
        if nt < 2 or len(h.table_cd) != nt or len(h.table_cl) != nt:
            raise ConfigError(
                "hydrodynamics.table_theta_deg", list(h.table_theta_deg),
                "expected at least 2 angles and table_cd, table_cl of the same length",
            )
        if any(b <= a for a, b in zip(h.table_theta_deg, h.table_theta_deg[1:])) or not (
            0.0 <= h.table_theta_deg[0] and h.table_theta_deg[-1] <= 90.0
        ):
            raise ConfigError(
                "hydrodynamics.table_theta_deg", list(h.table_theta_deg),
                "expected increasing angles within [0, 90] degrees",
            )


def to_dict(cfg) -> dict:
    """Nested plain dict (TOML-ready: tuples as lists, None dropped)."""
    out = {}
    for f in fields(cfg):
        v = getattr(cfg, f.name)
        if f.name == "objects":
            out[f.name] = [to_dict(o) for o in v]
        elif is_dataclass(v):
            out[f.name] = to_dict(v)
        elif v is None:
            continue
        elif isinstance(v, tuple):
            out[f.name] = list(v)
        else:
            out[f.name] = v
    return out
