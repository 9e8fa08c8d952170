"""The robot's contacts with its surroundings: explicit pairs (octomj's builds, the default)
against MuJoCo's broad phase (``sim.contacts = "dynamic"``, and any spec from
``build_spec``)."""

import mujoco
import numpy as np
import pytest

from octomj import env as envs
from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import build_model, build_spec
from octomj.model.scene import add_robot_contacts

# two short arms, the body resting in the floor: body and arm geoms touch it
LOW = ["arms.count=2", "arm.n_segments=3", "body.height_m=0.01"]
BALL = ("objects=[{name='ball', shape='sphere', size_m=[0.01], pos_m=[0.1, 0.0, 0.01], "
        "mass_kg=0.005}]")


def _robot_geoms(model):
    return [g for g in range(model.ngeom) if model.geom(g).name.endswith("_collision")]


def _pairs(model):
    return [frozenset(p) for p in zip(model.pair_geom1.tolist(), model.pair_geom2.tolist())]


def _contacts(model) -> dict:
    """{(geom, geom): (dim, friction, solref, solimp, includemargin, dist)} at the home pose."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    out = {}
    for c in data.contact[:data.ncon]:
        key = tuple(sorted((model.geom(c.geom1).name, model.geom(c.geom2).name)))
        out[key] = (c.dim, *c.friction, *c.solref, *c.solimp, c.includemargin, c.dist)
    return out, data.qacc.copy()


def test_the_model_pairs_every_robot_collision_geom_with_the_floor_and_each_object():
    model = build_model(load_config(overrides=["arms.count=2", "arm.n_segments=3", BALL]))
    robot = _robot_geoms(model)
    assert len(robot) == 2 * 3 + 1  # the segments and the body
    world = [model.geom(nm.FLOOR).id, model.geom("ball_geom").id]
    pairs = _pairs(model)
    assert len(pairs) == len(set(pairs))
    assert set(pairs) == {frozenset((r, w)) for r in robot for w in world}
    # the robot's geoms have no bits: MuJoCo's broad phase leaves them out
    assert not model.geom_contype[robot].any() and not model.geom_conaffinity[robot].any()


def test_pairs_make_the_contacts_of_the_broad_phase_with_the_geoms_own_values():
    """The floor made slippery, soft and with a margin, a rock of higher priority, more
    friction dimensions and some adhesion, all set on the spec after the build: the listed
    pairs give the contacts the broad phase gives, parameter for parameter."""
    def spec():
        s = build_spec(load_config(overrides=LOW))
        floor = s.geom(nm.FLOOR)
        floor.friction = [2.0, 0.01, 0.001]
        floor.solref = [0.05, 1.0]
        floor.solimp = [0.8, 0.9, 0.002, 0.5, 2.0]
        floor.margin = 0.002
        floor.adhesion = 0.1
        # a static rock around the first segments of arm 1
        s.worldbody.add_geom(name="rock", type=mujoco.mjtGeom.mjGEOM_BOX,
                             size=[0.02, 0.02, 0.02], pos=[0.06, 0.0, 0.01], priority=1,
                             condim=6, friction=[0.3, 0.02, 0.002])
        return s

    dynamic = spec().compile()
    listed = spec()
    n = add_robot_contacts(listed)
    assert n == (2 * 3 + 1) * 2  # the floor and the rock
    assert add_robot_contacts(listed) == 0  # listed once
    paired = listed.compile()
    assert paired.npair == n and dynamic.npair == 0
    (a, qacc_a), (b, qacc_b) = _contacts(dynamic), _contacts(paired)
    assert any("rock" in k for k in a) and any(nm.FLOOR in k for k in a)
    assert a.keys() == b.keys()
    for key in a:  # to rounding: the compiler mixes solref and solimp as the broad phase does
        assert a[key] == pytest.approx(b[key], rel=1e-12, abs=1e-15), key
    # the same forces, adhesion included (the contacts may come in another order)
    np.testing.assert_allclose(qacc_b, qacc_a, rtol=1e-7, atol=1e-7 * np.abs(qacc_a).max())


def test_a_spec_from_build_spec_collides_by_bits_so_an_added_geom_touches_the_robot():
    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=4"])

    def rock_contacts(pair: bool) -> int:
        spec = build_spec(cfg)
        # a static box around the arm's base: it overlaps the first segment's capsule
        spec.worldbody.add_geom(name="rock", type=mujoco.mjtGeom.mjGEOM_BOX,
                                size=[0.02, 0.02, 0.02], pos=list(cfg.single_arm.base_pos_m))
        if pair:
            add_robot_contacts(spec)
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        rock = model.geom("rock").id
        return sum(rock in (c.geom1, c.geom2) for c in data.contact[:data.ncon])

    assert rock_contacts(pair=False) >= 1
    assert rock_contacts(pair=True) == rock_contacts(pair=False)


@pytest.mark.parametrize("task", ["crawl", "fetch"])
def test_pairs_and_broad_phase_give_the_same_trajectory_bit_for_bit(task):
    """Arms on the floor with suckers attaching (crawl), an object handled (fetch): the
    contacts come in the same order with the same parameters, so the states are equal."""
    paired = envs.load(task, seed=0)
    dynamic = envs.load(task, seed=0, overrides=["sim.contacts='dynamic'"])
    assert paired.physics.model.npair > 0 and dynamic.physics.model.npair == 0
    spec = paired.action_spec()
    rng = np.random.default_rng(3)
    paired.reset()
    dynamic.reset()
    touched = 0
    for _ in range(40):
        a = rng.uniform(spec.minimum, spec.maximum, size=spec.shape)
        paired.step(a)
        dynamic.step(a)
        touched += paired.physics.data.ncon
        np.testing.assert_array_equal(paired.physics.data.qpos, dynamic.physics.data.qpos)
        np.testing.assert_array_equal(paired.physics.data.qvel, dynamic.physics.data.qvel)
    assert touched > 0  # the runs had contacts to compare


def test_no_pair_where_the_broad_phase_drops_the_body_pair():
    """A geom with MuJoCo's default bits on a robot segment: the broad phase never pairs it
    with its own body's or its parent's geoms, so the listed pairs do not either."""
    spec = build_spec(load_config(overrides=["arms.count=1", "arm.n_segments=3"]))
    spec.body(nm.segment(1, 2)).add_geom(name="tag", size=[0.002, 0, 0])
    add_robot_contacts(spec)
    model = spec.compile()
    tag = model.geom("tag").id
    partners = {model.geom(int(g)).name for p in zip(model.pair_geom1, model.pair_geom2)
                if tag in p for g in p if g != tag}
    # not its own segment, nor segments 1 and 3 next to it (parent, child)
    assert partners == {"body_collision"}


def test_an_unnamed_geom_that_takes_robot_contacts_is_refused_by_name():
    """A pair names its geoms; '' would pick whichever unnamed geom comes first."""
    spec = build_spec(load_config(overrides=["robot='arm'", "arm.n_segments=3"]))
    spec.worldbody.add_geom(type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.02, 0.02, 0.02])
    with pytest.raises(ValueError, match="geom = '' \\(a box on body 'world'\\).*no name"):
        add_robot_contacts(spec)
