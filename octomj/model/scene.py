"""What surrounds the robot: the floor, sky, lights and cameras, and graspable objects (free
bodies with their buoyant volume and drag area). The robot itself is :mod:`octomj.mjcf_builder`."""

from __future__ import annotations

import math

import mujoco
import numpy as np

from .. import naming as nm
from ..config import Config

# Collision bits: world things (floor, objects) and the robot. Robot geoms never collide
# with each other, only with the world.
WORLD_BIT, ROBOT_BIT = 1, 2
# the default class of the robot's collision geoms
ROBOT_COLLISION_CLASS = "collision"


def _takes_robot(geom: mujoco.MjsGeom) -> bool:
    """Whether a geom's bits give it contacts with a robot geom (contype ROBOT_BIT,
    conaffinity WORLD_BIT), by MuJoCo's rule."""
    return bool((ROBOT_BIT & geom.conaffinity) or (geom.contype & WORLD_BIT))


def _pair_condim_adhesion(a: mujoco.MjsGeom, b: mujoco.MjsGeom) -> tuple[int, float]:
    """The condim and adhesion MuJoCo's broad phase gives a contact of geoms a and b: the
    higher priority's, else the larger condim and the two adhesions summed."""
    if a.priority != b.priority:
        g = a if a.priority > b.priority else b
        return int(g.condim), float(g.adhesion)
    return max(int(a.condim), int(b.condim)), float(a.adhesion) + float(b.adhesion)


def _weld(spec: mujoco.MjSpec, body: mujoco.MjsBody) -> mujoco.MjsBody:
    """The body that ``body`` moves with: itself if it has joints, else its parent's weld
    (the world for a static one), as MuJoCo's ``body_weldid``."""
    while body != spec.worldbody and not body.joints:
        body = body.parent
    return body


def _filtered(spec: mujoco.MjSpec, a: mujoco.MjsGeom, b: mujoco.MjsGeom) -> bool:
    """Whether MuJoCo's broad phase drops the body pair of geoms a and b: one weld, both
    static, or parent and child (neither the world)."""
    world = spec.worldbody
    wa, wb = _weld(spec, a.parent), _weld(spec, b.parent)
    if wa == wb or (wa == world and wb == world):
        return True
    if wa == world or wb == world:
        return False
    return wa == _weld(spec, wb.parent) or wb == _weld(spec, wa.parent)


def add_robot_contacts(spec: mujoco.MjSpec) -> int:
    """List the robot's contacts as explicit pairs: every robot collision geom (class
    ``collision``) with every geom whose collision bits take robot contacts (the floor, the
    objects, a geom added with MuJoCo's default bits) that the broad phase would not drop
    (the same or a parent's body, both static), then clear the robot geoms' bits, so
    that MuJoCo's broad phase leaves the robot out. Call it once the spec holds every geom,
    before compiling; pairs already listed are kept, not repeated. Returns how many pairs
    it added.

    Each pair's friction, solref, solimp, margin and gap are left for MuJoCo's compiler to
    take from its two geoms, and its condim and adhesion are set here, by the rules of the
    broad phase: the contacts are those the broad phase would make, with the geoms' values
    at compile time. A compiled model's contacts then read the pairs (``pair_friction``,
    ``pair_solref``, ...), not ``geom_friction``."""
    robot = [g for g in spec.geoms if g.classname.name == ROBOT_COLLISION_CLASS]
    names = {g.name for g in robot}
    others = [g for g in spec.geoms if g.name not in names and _takes_robot(g)]
    for g in others:
        if not g.name:  # a pair names its geoms: '' would pick whichever unnamed geom
            shape = mujoco.mjtGeom(g.type).name.removeprefix("mjGEOM_").lower()
            raise ValueError(f"geom = '' (a {shape} on body "
                             f"{g.parent.name or '(unnamed)'!r}) takes robot contacts but has "
                             "no name: name it to pair it with the robot, or build with "
                             "sim.contacts = 'dynamic'")
    listed = {frozenset((p.geomname1, p.geomname2)) for p in spec.pairs}
    added = 0
    for other in others:
        for g in robot:
            if frozenset((g.name, other.name)) in listed or _filtered(spec, g, other):
                continue
            pair = spec.add_pair(geomname1=g.name, geomname2=other.name)
            pair.condim, pair.adhesion = _pair_condim_adhesion(g, other)
            # undefined (NaN): the compiler takes them from the geoms
            pair.friction = [math.nan] * 5
            pair.solref = [math.nan] * 2
            pair.solimp = [math.nan] * 5
            pair.margin = pair.gap = math.nan
            added += 1
    for g in robot:
        g.contype = g.conaffinity = 0
    default = spec.find_default(ROBOT_COLLISION_CLASS)
    if default is not None:  # the class too, so that the written geoms need no attributes
        default.geom.contype = default.geom.conaffinity = 0
    return added


def add_scene(spec: mujoco.MjSpec, cfg: Config) -> None:
    """Floor, sky, lights and cameras: what surrounds the robot."""
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
                     rgb1=[0.25, 0.45, 0.65], rgb2=[0.02, 0.08, 0.16], width=256, height=256)
    spec.add_texture(name="sand", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                     rgb1=[0.76, 0.70, 0.55], rgb2=[0.68, 0.62, 0.48], width=300, height=300)
    mat = spec.add_material(name="sand", texrepeat=[8, 8], reflectance=0.0)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "sand"
    world = spec.worldbody
    world.add_geom(name=nm.FLOOR, type=mujoco.mjtGeom.mjGEOM_PLANE, size=[5, 5, 0.05],
                   material="sand", contype=WORLD_BIT, conaffinity=ROBOT_BIT | WORLD_BIT,
                   group=0)
    world.add_light(name="sun", pos=[0, 0, 3], dir=[0, 0, -1], diffuse=[0.8, 0.8, 0.8],
                    castshadow=False)
    world.add_light(name="fill", pos=[1, -1, 2], dir=[-1, 1, -2], diffuse=[0.3, 0.3, 0.35],
                    castshadow=False)
    reach = cfg.arm.length_m
    if cfg.robot == "octopus":
        world.add_camera(name="overview", pos=[0, -4.0 * reach, 3.0 * reach + cfg.body.height_m],
                         xyaxes=[1, 0, 0, 0, 0.6, 0.8])
        world.add_camera(name="top", pos=[0, 0, cfg.body.height_m + 5 * reach],
                         xyaxes=[1, 0, 0, 0, 1, 0])
    else:
        base = np.asarray(cfg.single_arm.base_pos_m)
        world.add_camera(name="side", pos=(base + [0.5 * reach, -2.2 * reach, 0.0]).tolist(),
                         xyaxes=[1, 0, 0, 0, 0, 1])
        world.add_camera(name="overview", pos=(base + [0.5 * reach, -2 * reach, 1.2 * reach]).tolist(),
                         xyaxes=[1, 0, 0, 0, 0.5, 0.866])


_SHAPES = {"sphere": mujoco.mjtGeom.mjGEOM_SPHERE, "box": mujoco.mjtGeom.mjGEOM_BOX,
           "cylinder": mujoco.mjtGeom.mjGEOM_CYLINDER}


def object_volume(shape: str, size) -> float:
    if shape == "sphere":
        return 4.0 / 3.0 * math.pi * size[0] ** 3
    if shape == "box":
        return 8.0 * size[0] * size[1] * size[2]
    return 2.0 * math.pi * size[0] ** 2 * size[1]


OBJECT_DRAG_COEFFICIENT = {"sphere": 0.47, "box": 1.05, "cylinder": 0.9}


def object_drag_area(shape: str, size, drag_coefficient: float | None = None) -> float:
    """C_d A (m^2) of a graspable object: A = its orientation-averaged projected area, a
    quarter of its surface (Cauchy's formula for a convex body; pi r^2 for a sphere)."""
    if shape == "sphere":
        area = 4.0 * math.pi * size[0] ** 2
    elif shape == "box":
        a, b, c = size[:3]
        area = 8.0 * (a * b + b * c + c * a)
    else:
        r, h = size[:2]
        area = 2.0 * math.pi * r * r + 4.0 * math.pi * r * h
    cd = OBJECT_DRAG_COEFFICIENT[shape] if drag_coefficient is None else drag_coefficient
    return cd * area / 4.0


def add_objects(spec: mujoco.MjSpec, cfg: Config) -> dict[str, float]:
    """Graspable free bodies (paper §8.1.3); returns their volumes for buoyancy (their drag
    areas come from :func:`object_drag_area`)."""
    volumes = {}
    for obj in cfg.objects:
        body = spec.worldbody.add_body(name=obj.name, pos=list(obj.pos_m))
        body.add_freejoint(name=f"{obj.name}_free")
        body.add_geom(name=f"{obj.name}_geom", type=_SHAPES[obj.shape],
                      size=list(obj.size_m) + [0.0] * (3 - len(obj.size_m)),
                      mass=obj.mass_kg, rgba=list(obj.rgba), contype=WORLD_BIT,
                      conaffinity=WORLD_BIT | ROBOT_BIT, condim=3, group=0)
        volumes[obj.name] = object_volume(obj.shape, obj.size_m)
    return volumes
