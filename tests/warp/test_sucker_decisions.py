"""The batched sucker decisions of the vector environment (the default) against the per-world
host decisions (MuJoCo C's Suckers on each world's float64 copy, checked bit for bit against
MuJoCo C in test_batch_suckers.py and test_fetch.py): the same suckers held at every step,
the same equality rows up to the float32 poses they were computed from."""

import numpy as np
import pytest

pytest.importorskip("gymnasium")

from octomj.warp.vector_env import WarpVectorEnv  # noqa: E402

N = 4


@pytest.mark.parametrize("task", ["crawl", "fetch"])
def test_batched_decisions_follow_the_host_decisions(task):
    # the platforms' slice inertia: the model on which these draws attach and let go (the
    # rules compared do not depend on it)
    envs = {d: WarpVectorEnv(task, num_envs=3, n_segments=N, device="cpu", seed=0,
                             sucker_decisions=d, overrides=["arm.hinge_inertia=platform"])
            for d in ("batch", "host")}
    for env in envs.values():
        env.reset(seed=4)
    rng = np.random.default_rng(7)
    shape = envs["batch"].single_action_space.shape
    events, worst, anchor = 0, 0.0, 0.0
    for step in range(10):
        a = rng.uniform(0, 1, (3,) + shape)
        a[:, -envs["batch"].suckers.arrays.gain.shape[1]:] = rng.uniform(0.3, 1.0, (3, 1))
        out = {d: env.step(a) for d, env in envs.items()}
        b, h = envs["batch"].suckers, envs["host"].suckers
        for i in range(3):
            assert b.holding(i) == h.holding(i), (step, i)
        events += sum(len(h.holding(i)) for i in range(3))
        assert np.array_equal(b.active, h.active)
        assert np.array_equal(b.obj2[b.active], h.obj2[h.active])
        # anchors from float32 poses against float64 host kinematics, on trajectories that
        # drift apart by float32 rounding: within 10 um (measured below)
        anchor = max(anchor, float(np.abs(b.data[b.active] - h.data[h.active]).max(initial=0)))
        np.testing.assert_allclose(b.solref, h.solref, rtol=1e-12)
        # the anchors' float32-level differences move the held arms a little, and the
        # contacts let it grow: bounded by 1e-3 of the largest observation entry (a bend
        # rate; measured below)
        ob, oh = out["batch"][0], out["host"][0]
        worst = max(worst, float(np.abs(ob - oh).max() / np.abs(oh).max()))
    print(f"{task}: batched vs host sucker decisions: the same holds at every step, anchors "
          f"within {anchor:.2g} m, observations within {worst:.2g} of the largest entry")
    assert worst < 1e-3 and anchor < 1e-5
    assert events > 0, "some sucker must hold"
    for env in envs.values():
        env.close()
