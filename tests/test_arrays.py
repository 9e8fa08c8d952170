"""octomj.arrays: the control steps' helpers give numpy's own results."""

import numpy as np

from octomj.arrays import clamp, clip


def test_clip_is_np_clip_bit_for_bit_nan_and_out_included():
    rng = np.random.default_rng(0)
    x = np.concatenate([rng.normal(scale=2.0, size=1000), [np.nan, -0.0, 0.0, 1.0, np.inf,
                                                           -np.inf]])
    lo, hi = rng.uniform(-1.0, 0.0, x.size), rng.uniform(0.0, 1.0, x.size)
    for a, b in ((0.0, 1.0), (lo, hi)):
        want = np.clip(x, a, b)
        np.testing.assert_array_equal(clip(x, a, b), want)  # NaN where np.clip has NaN
        out = np.empty_like(x)
        assert clip(x, a, b, out=out) is out
        np.testing.assert_array_equal(out, want)
    y = x.copy()
    clip(y, 0.0, 1.0, out=y)  # in place
    np.testing.assert_array_equal(y, np.clip(x, 0.0, 1.0))


def test_clamp_is_np_clip_of_one_number():
    for x in (-2.0, -0.0, 0.0, 0.3, 1.0, 7.5, np.inf, -np.inf):
        assert clamp(x, 0.0, 1.0) == np.clip(x, 0.0, 1.0)
    assert np.isnan(clamp(float("nan"), 0.0, 1.0))
