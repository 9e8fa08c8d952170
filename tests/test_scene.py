"""The robot's contacts with its surroundings: explicit pairs (the default) against MuJoCo's
broad phase (``sim.contacts = "dynamic"``)."""

import mujoco
import numpy as np
import pytest

from octomj import env as envs
from octomj import naming as nm
from octomj.config import load_config
from octomj.mjcf_builder import add_robot_contacts, build_spec


def _robot_geoms(model):
    return [g for g in range(model.ngeom) if model.geom(g).name.endswith("_collision")]


def test_every_robot_collision_geom_is_paired_with_the_floor_and_each_object():
    cfg = load_config(overrides=["arms.count=2", "arm.n_segments=3",
                                 "objects=[{name='ball', shape='sphere', size_m=[0.01], "
                                 "pos_m=[0.1, 0.0, 0.01], mass_kg=0.005}]"])
    model = build_spec(cfg).compile()
    robot = _robot_geoms(model)
    assert len(robot) == 2 * 3 + 1  # the segments and the body
    world = [model.geom(nm.FLOOR).id, model.geom("ball_geom").id]
    pairs = [frozenset(p) for p in zip(model.pair_geom1.tolist(), model.pair_geom2.tolist())]
    assert len(pairs) == len(set(pairs))
    assert set(pairs) == {frozenset((r, w)) for r in robot for w in world}
    # the pairs take the geoms' own contact parameters (MuJoCo's mixing: the larger condim
    # and friction)
    floor = model.geom(nm.FLOOR)
    seg = model.geom(nm.collision(1, 1))
    i = pairs.index(frozenset((seg.id, floor.id)))
    assert model.pair_dim[i] == max(seg.condim[0], floor.condim[0])
    assert model.pair_friction[i][0] == max(seg.friction[0], floor.friction[0])


def test_a_geom_added_after_the_build_collides_with_the_robot_once_paired():
    cfg = load_config(overrides=["robot='arm'", "arm.n_segments=4"])

    def rock_contacts(pair: bool) -> int:
        spec = build_spec(cfg)
        # a static box around the arm's base: it overlaps the first segment's capsule
        spec.worldbody.add_geom(name="rock", type=mujoco.mjtGeom.mjGEOM_BOX,
                                size=[0.02, 0.02, 0.02], pos=list(cfg.single_arm.base_pos_m))
        if pair:
            assert add_robot_contacts(spec, ["rock"]) == 4
        model = spec.compile()
        data = mujoco.MjData(model)
        mujoco.mj_forward(model, data)
        rock = model.geom("rock").id
        return sum(rock in (c.geom1, c.geom2) for c in data.contact[:data.ncon])

    assert rock_contacts(pair=False) == 0
    assert rock_contacts(pair=True) >= 1


def test_pairing_an_unknown_or_robot_geom_is_refused_by_name():
    spec = build_spec(load_config(overrides=["robot='arm'", "arm.n_segments=2"]))
    with pytest.raises(ValueError, match="geom = 'nope'"):
        add_robot_contacts(spec, ["nope"])
    with pytest.raises(ValueError, match=nm.collision(1, 1)):
        add_robot_contacts(spec, [nm.collision(1, 1)])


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
