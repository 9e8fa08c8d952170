"""Shared fixtures: small configurations that build fast."""

import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")

from octomj.config import load_config  # noqa: E402


@pytest.fixture
def small_cfg():
    """Two arms of three segments: the golden-XML configuration."""
    return load_config(overrides=["arms.count=2", "arm.n_segments=3"])


@pytest.fixture
def arm_cfg():
    """A single arm on a fixed base, the paper's Figs. 10-13 setting."""
    return load_config(overrides=["robot='arm'"])
