"""The one validator of arguments: numbers, integers, seeds, the substep rule, choices; every
failure a ConfigError naming the key, the value and what is allowed."""

import numpy as np
import pytest

from octomj.errors import ConfigError
from octomj.validation import (check_choice, check_integer, check_number, check_seed,
                               check_substeps)


def test_integers_take_numpy_and_whole_floats_and_refuse_the_rest():
    assert check_integer("n", np.int64(3), ge=1) == 3 and check_integer("n", 4.0) == 4
    for bad, words in ((0, "n = 0: expected an integer >= 1"), (1.5, "n = 1.5"),
                       (True, "n = True"), ("2", "n = '2'"), (np.nan, "n = nan")):
        with pytest.raises(ConfigError, match=words):
            check_integer("n", bad, ge=1)


def test_an_argument_is_called_one_and_a_configuration_key_too():
    with pytest.raises(ConfigError, match="^invalid argument: num_envs = 0"):
        check_integer("num_envs", 0, ge=1)
    with pytest.raises(ConfigError, match="^invalid configuration: arm.length_m = -1.0"):
        check_number("arm.length_m", -1.0, gt=0.0)


def test_seeds():
    assert check_seed("seed", 0) == 0 and check_seed("seed", None, none=True) is None
    assert check_seed("seed", np.uint32(2**32 - 1)) == 2**32 - 1
    for bad in (-1, 2**32, 1.0, True, None):
        with pytest.raises(ConfigError, match=r"seed = .*: expected an integer in \[0, 2\*\*32\)"):
            check_seed("seed", bad)
    with pytest.raises(ConfigError, match=r"expected None or an integer in \[0, 2\*\*31\)"):
        check_seed("seed", 2**31, none=True, upper=2**31)


def test_the_substep_rule():
    """A control step is a whole number >= 1 of physics steps, to 1e-6 of a step."""
    assert check_substeps("control_dt", 0.02, 0.0025) == 8
    assert check_substeps("control_dt", 0.0025 * (1 + 1e-10), 0.0025) == 1
    for bad in (0.021, 0.001, 0.0, -0.02, float("inf"), "0.02"):
        with pytest.raises(ConfigError, match="control_dt = "):
            check_substeps("control_dt", bad, 0.0025)


def test_choices():
    assert check_choice("backend", "warp", ("mujoco", "warp")) == "warp"
    with pytest.raises(ConfigError, match="backend = 'jax': expected one of 'mujoco', 'warp'"):
        check_choice("backend", "jax", ("mujoco", "warp"), argument=True)
