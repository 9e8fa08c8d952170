"""Property tests (hypothesis, derandomized so CI is reproducible).

(a) random valid configurations build and run 100 steps: the state stays finite, or the run
    is reported as diverged (never NaN silently);
(b) random invalid values (out of range, NaN/Inf, wrong types, unknown keys, bad choices,
    wrong list lengths) give a one-line ConfigError naming the key, and exit 2 through
    ``octomj build``;
(c) random command sequences on the eight-arm robot stay finite over 10 s.

Default runs are small; ``-m slow`` runs more examples.
"""

import math
import typing
from dataclasses import fields, is_dataclass

import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from octomj import cli
from octomj.config import Config, ConfigError, ObjectConfig, load_config
from octomj.controllers import Bend, Elongate, Grasp, Reach, Release, Schedule, Shorten
from octomj.sim.simulation import Simulation

FAST = dict(deadline=None, derandomize=True, database=None,
            suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


# ----------------------------------------------------------------------------- (a) valid


@st.composite
def valid_overrides(draw):
    robot = draw(st.sampled_from(["octopus", "octopus", "arm"]))
    base = draw(st.floats(0.004, 0.03))
    integrator = draw(st.sampled_from(["implicitfast", "euler"]))
    # explicit Euler only with small steps; implicitfast up to 2 ms
    dt = draw(st.floats(0.0005, 0.001 if integrator == "euler" else 0.002))
    ov = {
        "robot": repr(robot),
        "arms.count": draw(st.integers(1, 8)),
        "arm.n_segments": draw(st.integers(1, 8)),
        "arm.length_m": draw(st.floats(0.05, 0.5)),
        "arm.base_radius_m": base,
        "arm.tip_radius_m": base * draw(st.floats(0.1, 1.0)),
        "tissue.density_kg_m3": draw(st.floats(900.0, 1200.0)),
        "tissue.youngs_modulus_pa": draw(st.floats(5e3, 2e5)),
        "tissue.damping_time_s": draw(st.floats(0.005, 0.1)),
        "sim.timestep_s": dt,
        "sim.integrator": repr(integrator),
        "sim.tendon_model": repr(draw(st.sampled_from(["fixed", "spatial"]))),
        "hydrodynamics.enabled": draw(st.booleans()),
        "buoyancy.enabled": draw(st.booleans()),
        "volume.mode": repr(draw(st.sampled_from(["constraint", "penalty", "both", "off"]))),
        "gravity": draw(st.sampled_from([0.0, 9.81])),
    }
    return [f"{k}={str(v).lower() if isinstance(v, bool) else v}" for k, v in ov.items()]


def _run_valid(overrides):
    cfg = load_config(overrides=overrides)
    sim = Simulation.from_config(cfg)
    sim.run(100 * sim.dt)
    finite = bool(np.isfinite(sim.data.qpos).all() and np.isfinite(sim.data.qvel).all())
    event("diverged (reported)" if sim.diverged else "finite")
    assert finite or sim.diverged, "non-finite state not reported as diverged"
    if sim.diverged:
        assert sim.divergence_message.startswith("simulation diverged at t = ")
        assert "likely cause" in sim.divergence_message
    else:
        assert sim.n_steps == 100
    traj = sim.trajectory()
    for key in ("qpos", "qvel", "ctrl"):
        assert np.isfinite(traj[key]).all()  # what was recorded is always finite


@settings(max_examples=40, **FAST)
@given(valid_overrides())
def test_valid_configurations_run_100_steps_finite_or_reported(overrides):
    _run_valid(overrides)


@pytest.mark.slow
@settings(max_examples=150, **FAST)
@given(valid_overrides())
def test_valid_configurations_many(overrides):
    _run_valid(overrides)


# ----------------------------------------------------------------------------- (b) invalid


def _leaves(cls, prefix=""):
    """(dotted key, type, metadata) of every scalar/list field of the configuration."""
    hints = typing.get_type_hints(cls)
    for f in fields(cls):
        tp = hints[f.name]
        if f.name == "objects":
            continue
        if is_dataclass(tp):
            yield from _leaves(tp, prefix + f.name + ".")
        else:
            yield prefix + f.name, tp, f.metadata


LEAVES = list(_leaves(Config))
OBJECT_LEAVES = list(_leaves(ObjectConfig))


def _kind(tp):
    if tp is bool:
        return "bool"
    if tp is int:
        return "int"
    if tp is float:
        return "float"
    if tp is str:
        return "str"
    if typing.get_origin(tp) is tuple:
        return "list"
    return "number_or_list"  # PerSegment / optional numbers


NUMERIC = [(k, tp, m) for k, tp, m in LEAVES + OBJECT_LEAVES
           if _kind(tp) in ("int", "float", "number_or_list", "list")]
BOUNDED = [(k, tp, m) for k, tp, m in NUMERIC
           if any(m.get(b) is not None for b in ("gt", "ge", "le", "lt"))]
CHOICES = [(k, tp, m) for k, tp, m in LEAVES + OBJECT_LEAVES if m.get("choices")]
SIZED = [(k, tp, m) for k, tp, m in LEAVES + OBJECT_LEAVES if m.get("length")]
BOOLS = [(k, tp, m) for k, tp, m in LEAVES if tp is bool]
OBJECT_KEYS = {k for k, _, _ in OBJECT_LEAVES}
SECTIONS = sorted({k.rsplit(".", 1)[0] for k, _, _ in LEAVES if "." in k}) + [""]


def test_every_numeric_field_is_bounded():
    """The audit: every number (list entries included) has a lower and an upper bound."""
    def bounded(m):
        return (m.get("gt") is not None or m.get("ge") is not None) and \
            (m.get("lt") is not None or m.get("le") is not None)

    assert not [k for k, _, m in NUMERIC if not bounded(m)]


def _lit(v):
    if isinstance(v, bool):
        return str(v).lower()
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return repr(v)
    if isinstance(v, list):
        return "[" + ", ".join(_lit(x) for x in v) + "]"
    return str(v)


def _as_override(key, value):
    """(override text, key the error must name)."""
    if key in OBJECT_KEYS:
        return f"objects=[{{{key} = {_lit(value)}}}]", f"objects[0].{key}"
    return f"{key}={_lit(value)}", key


def _out_of_range(draw, meta, integer):
    sides = []
    lo = meta.get("gt") if meta.get("gt") is not None else meta.get("ge")
    hi = meta.get("lt") if meta.get("lt") is not None else meta.get("le")
    if lo is not None:
        below = (st.just(lo) if meta.get("gt") is not None else st.nothing()) | \
            st.floats(lo - 1e6, lo, exclude_max=True).filter(lambda x: x < lo)
        sides.append(below)
    if hi is not None:
        above = st.floats(hi, hi * 10 + 1e3, exclude_min=True).filter(lambda x: x > hi)
        sides.append(above)
    v = draw(st.one_of(*sides))
    if integer:
        v = math.floor(v) if lo is not None and v <= lo else math.ceil(v)
        if lo is not None and meta.get("ge") is not None and v >= lo and (hi is None or v <= hi):
            v = int(lo) - 1
    return v


@st.composite
def invalid_override(draw):
    category = draw(st.sampled_from(
        ["range", "nonfinite", "type", "unknown", "choice", "length", "bool"]))
    event(category)
    if category == "range":
        key, tp, meta = draw(st.sampled_from(BOUNDED))
        value = _out_of_range(draw, meta, _kind(tp) == "int")
        if _kind(tp) == "list":
            n = meta.get("length") or 2
            good = [min(max(meta.get("ge") or meta.get("gt") or 0.5, 0.5), 1.0)] * n
            good[draw(st.integers(0, n - 1))] = value
            value = good
        return _as_override(key, value)
    if category == "nonfinite":
        key, tp, meta = draw(st.sampled_from(NUMERIC))
        value = draw(st.sampled_from([math.nan, math.inf, -math.inf]))
        if _kind(tp) == "list":
            value = [value] * (meta.get("length") or 1)
        return _as_override(key, value)
    if category == "type":
        key, tp, meta = draw(st.sampled_from(NUMERIC + CHOICES))
        if _kind(tp) == "str":
            value = draw(st.sampled_from([3, 1.5, True, [1]]))
        else:
            value = draw(st.sampled_from(["abc", True, "1e3x"]))
        return _as_override(key, value)
    if category == "bool":
        key, _, _ = draw(st.sampled_from(BOOLS))
        return _as_override(key, draw(st.sampled_from([0, 1, "yes", 2.5])))
    if category == "unknown":
        section = draw(st.sampled_from(SECTIONS))
        name = "zz_" + draw(st.text("abcdefgh_", min_size=1, max_size=8))
        key = f"{section}.{name}" if section else name
        return f"{key}={draw(st.integers(-5, 5))}", key
    if category == "choice":
        key, _, meta = draw(st.sampled_from(CHOICES))
        value = draw(st.text("abcdefghijklmnopqrstuvwxyz", min_size=1, max_size=10)
                     .filter(lambda s: s not in meta["choices"]))
        return _as_override(key, value)
    key, _, meta = draw(st.sampled_from(SIZED))  # wrong list length
    n = meta["length"]
    m = draw(st.integers(0, n + 3).filter(lambda m: m != n))
    return _as_override(key, [0.5] * m)


def _check_invalid(item, tmp_path, capsys):
    override, key = item
    with pytest.raises(ConfigError) as info:
        load_config(overrides=[override])
    msg = str(info.value)
    assert "\n" not in msg and key in msg, (override, msg)
    out = tmp_path / "m.xml"
    capsys.readouterr()
    code = cli.main(["build", "--set", override, "-o", str(out)])
    captured = capsys.readouterr()
    assert code == 2, (override, captured)
    assert "Traceback" not in captured.err
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and key in lines[0], (override, captured.err)
    assert not out.exists()


@settings(max_examples=200, **FAST)
@given(item=invalid_override())
def test_invalid_configurations_one_line_error(item, tmp_path, capsys):
    _check_invalid(item, tmp_path, capsys)


@pytest.mark.slow
@settings(max_examples=600, **FAST)
@given(item=invalid_override())
def test_invalid_configurations_many(item, tmp_path, capsys):
    _check_invalid(item, tmp_path, capsys)


# ----------------------------------------------------------------------------- (c) commands

N_SEG = 4
DURATION = 10.0


@st.composite
def segment_range(draw):
    lo = draw(st.integers(1, N_SEG))
    return lo, draw(st.integers(lo, N_SEG))


@st.composite
def command(draw):
    kind = draw(st.sampled_from(["elongate", "shorten", "bend", "reach", "grasp", "release"]))
    start = draw(st.floats(0.0, 8.0))
    if kind == "grasp":
        # gains below ~0.1 make welds so soft that the eight-arm robot diverges at 2 ms
        # (see test_tiny_sucker_gain_divergence_is_reported); the sequences use real grips
        gain = draw(st.one_of(st.just(0.0), st.floats(0.1, 1.0)))
        return Grasp(start_s=start, segments=draw(segment_range()), gain=gain)
    if kind == "release":
        return Release(start_s=start, segments=draw(segment_range()))
    timing = dict(start_s=start, duration_s=draw(st.floats(0.05, 2.0)),
                  end_s=draw(st.one_of(st.just(math.inf), st.floats(start, DURATION))),
                  relax_s=draw(st.floats(0.05, 1.0)), level=draw(st.floats(0.0, 1.0)))
    if kind == "reach":
        return Reach(direction_deg=draw(st.floats(0, 360)), aim_segments=draw(st.integers(1, 3)),
                     aim_level=draw(st.floats(0, 1)), prepare_s=draw(st.floats(0.05, 1.0)),
                     **timing)
    if kind == "bend":
        return Bend(segments=draw(segment_range()), direction_deg=draw(st.floats(0, 360)),
                    **timing)
    cls = Elongate if kind == "elongate" else Shorten
    return cls(segments=draw(st.one_of(st.none(), segment_range())), **timing)


plans = st.dictionaries(st.integers(1, 8), st.lists(command(), min_size=1, max_size=4),
                        min_size=1, max_size=8)


@pytest.fixture(scope="module")
def octopus_cfg():
    return load_config(overrides=[f"arm.n_segments={N_SEG}", "sim.timestep_s=0.002"])


def _run_plan(cfg, plan):
    sim = Simulation.from_config(cfg, Schedule(plan), record_hz=20)
    sim.run(DURATION)
    event(f"{sum(len(v) for v in plan.values())} commands")
    assert not sim.diverged, (sim.divergence_message, plan)
    assert np.isfinite(sim.data.qpos).all() and np.isfinite(sim.data.qvel).all()
    traj = sim.trajectory()
    assert len(traj["time"]) == int(DURATION * 20) + 1
    assert np.isfinite(traj["qpos"]).all()


@settings(max_examples=6, **FAST)
@given(plan=plans)
def test_random_command_sequences_stay_finite(octopus_cfg, plan):
    _run_plan(octopus_cfg, plan)


@pytest.mark.slow
@settings(max_examples=40, **FAST)
@given(plan=plans)
def test_random_command_sequences_many(octopus_cfg, plan):
    _run_plan(octopus_cfg, plan)


def test_tiny_sucker_gain_divergence_is_reported(octopus_cfg):
    """Found by the property test: a grasp with a gain of ~1e-3 or less attaches a weld so
    soft that the robot diverges a second or so after the suckers touch the ground
    (2 ms step; gain 0.5 and 1 run through, and so does a 1 ms step). It must be reported,
    never NaN silently."""
    plan = {4: [Grasp(start_s=0.0, segments=(1, 2), gain=1e-3),
                Shorten(start_s=0.0, duration_s=0.58, relax_s=0.37, level=0.48)],
            3: [Elongate(start_s=0.0, duration_s=0.96, relax_s=0.05, level=0.7),
                Elongate(start_s=1.1, duration_s=0.58, level=0.48),
                Grasp(start_s=4.77, segments=(4, 4), gain=1e-3)],
            1: [Shorten(start_s=5.09, duration_s=0.94, relax_s=0.84, level=0.71)]}
    sim = Simulation.from_config(octopus_cfg, Schedule(plan), record_hz=20)
    sim.run(DURATION)
    assert sim.events  # the suckers did attach
    if sim.diverged:
        assert sim.divergence_message.startswith("simulation diverged at t = ")
    else:
        assert np.isfinite(sim.data.qpos).all() and np.isfinite(sim.data.qvel).all()
    assert np.isfinite(sim.trajectory()["qpos"]).all()
