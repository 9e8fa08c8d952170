import dataclasses
import math

import pytest

from octomj.config import Config, ConfigError, from_dict, load_config, parse_overrides, to_dict


def test_defaults_are_valid_and_round_trip_through_a_dict():
    cfg = Config()
    assert cfg.arm.n_segments == 20 and cfg.n_arms == 8
    assert from_dict(to_dict(cfg)) == cfg


def test_toml_file_and_dotted_overrides(tmp_path):
    path = tmp_path / "c.toml"
    path.write_text('robot = "arm"\n[arm]\nn_segments = 7\n[hydrodynamics]\ncd90 = 1.1\n')
    cfg = load_config(path, ["arm.n_segments=12", "hydrodynamics.enabled=false", "gravity=0"])
    assert cfg.robot == "arm" and cfg.n_arms == 1
    assert cfg.arm.n_segments == 12  # --set wins over the file
    assert cfg.hydrodynamics.cd90 == 1.1 and cfg.hydrodynamics.enabled is False
    assert cfg.gravity == 0.0


def test_per_segment_values():
    cfg = load_config(overrides=["arm.n_segments=3", "muscles.strut.stiffness_n_per_m=[1,2,3]"])
    assert cfg.muscles.strut.stiffness_n_per_m == (1.0, 2.0, 3.0)
    cfg = load_config(overrides=["muscles.radial.mass_kg=0.001"])
    assert cfg.muscles.radial.mass_kg == 0.001


@pytest.mark.parametrize(
    "override, key, fragment",
    [
        ("arm.n_segments=0", "arm.n_segments", ">= 1"),
        ("arm.n_segments=201", "arm.n_segments", "<= 200"),
        ("arm.n_segments=2.5", "arm.n_segments", "integer"),
        ("arm.length_m=-0.1", "arm.length_m", "> 0"),
        ("gravity=nan", "gravity", "finite"),
        ("gravity=inf", "gravity", "finite"),
        ("sim.integrator='rk5'", "sim.integrator", "'rk4'"),
        ("hydrodynamics.enabled=1", "hydrodynamics.enabled", "true or false"),
        ("arm.nope=1", "arm.nope", "unknown key"),
        ("nope=1", "nope", "unknown key"),
        ("arms.yaw_deg=[1,2]", "arms.yaw_deg", "8 numbers"),
        ("muscles.strut.mass_kg=[1,2]", "muscles.strut.mass_kg", "list of arm.n_segments"),
        ("arm.tip_radius_m=0.5", "arm.tip_radius_m", "at most arm.base_radius_m"),
        ("water.density_kg_m3='salty'", "water.density_kg_m3", "number"),
    ],
)
def test_bad_values_name_key_value_and_allowed(override, key, fragment):
    with pytest.raises(ConfigError) as info:
        load_config(overrides=[override])
    msg = str(info.value)
    assert info.value.key == key
    assert key in msg and fragment in msg and "\n" not in msg


def test_malformed_override_and_file(tmp_path):
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        parse_overrides(["arm.n_segments"])
    with pytest.raises(ConfigError) as info:  # the override is the value, not its own key
        parse_overrides(["gravity"])
    assert str(info.value).startswith("invalid configuration: override = 'gravity': expected")
    # command-line arguments are called arguments, configuration keys configuration
    assert str(ConfigError("--seed", -1, "expected an integer >= 0")).startswith(
        "invalid argument: --seed = -1")
    assert str(ConfigError("SCENARIO", "walk", "no such file")).startswith("invalid argument:")
    bad = tmp_path / "bad.toml"
    bad.write_text("[arm\n")
    with pytest.raises(ConfigError, match="malformed TOML"):
        load_config(bad)
    with pytest.raises(ConfigError, match="cannot read"):
        load_config(tmp_path / "missing.toml")


def test_config_is_frozen():
    cfg = Config()
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.arm.n_segments = 3  # type: ignore[misc]
    assert math.isclose(cfg.water.density_kg_m3, 1022.0)
