"""Small models for the plugin tests."""

from __future__ import annotations

import math
from dataclasses import replace

import mujoco
import numpy as np
import pytest

import octomj.plugins as plugins
from octomj.config import Config


@pytest.fixture(scope="session", autouse=True)
def _load_plugins():
    plugins.load()


def small_config(**changes) -> Config:
    """2 arms x 3 segments (octopus) unless changed; every plugin on."""
    cfg = Config()
    cfg = replace(
        cfg,
        arm=replace(cfg.arm, n_segments=3),
        arms=replace(cfg.arms, count=2),
        muscles=replace(
            cfg.muscles,
            longitudinal=replace(cfg.muscles.longitudinal, activation_time_s=0.02),
        ),
        water=replace(cfg.water, current_m_s=(0.03, -0.02, 0.01)),
        volume=replace(cfg.volume, mode="penalty"),
        # the penalty form (radius joints) is stable to ~2 ms: step it at 1 ms
        sim=replace(cfg.sim, timestep_s=0.001),
    )
    return replace(cfg, **changes) if changes else cfg


def plugin_part(d: mujoco.MjData) -> np.ndarray:
    """qfrc_passive less MuJoCo's own passive forces: what the plugins added."""
    return d.qfrc_passive - d.qfrc_spring - d.qfrc_damper - d.qfrc_fluid - d.qfrc_gravcomp


def randomize(m: mujoco.MjModel, d: mujoco.MjData, rng: np.random.Generator,
              scale: float = 1.0) -> None:
    """Random configuration near qpos0 (struts/radii +-20%), velocities, controls, act."""
    mujoco.mj_resetData(m, d)
    dq = rng.normal(size=m.nv) * 0.3 * scale
    for j in range(m.njnt):
        if m.jnt_type[j] in (mujoco.mjtJoint.mjJNT_SLIDE,):
            dq[m.jnt_dofadr[j]] = 0.0
    qpos = m.qpos0.copy()
    mujoco.mj_integratePos(m, qpos, dq, 1.0)
    for j in range(m.njnt):
        if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:
            a = m.jnt_qposadr[j]
            if m.qpos0[a] > 0:
                qpos[a] = m.qpos0[a] * (1.0 + 0.2 * scale * rng.uniform(-1, 1))
    d.qpos[:] = qpos
    d.qvel[:] = rng.normal(size=m.nv) * 0.2 * scale
    d.ctrl[:] = rng.uniform(-0.2, 1.2, size=m.nu)
    if m.na:
        d.act[:] = rng.uniform(0, 1, size=m.na)


def rel_err(a, b) -> float:
    a, b = np.asarray(a), np.asarray(b)
    return float(np.max(np.abs(a - b)) / max(np.max(np.abs(b)), 1e-300))


def falling_arm_xml(n: int = 3, h: float = 0.05, r0: float = 0.012, r1: float = 0.006,
                    rho_o: float = 1500.0, base_mass: float = 1e-3,
                    ring_mass: float = 1e-4) -> tuple[str, dict]:
    """A rigid straight arm lying along x whose base slides freely along z (no hinges)."""
    radii = np.linspace(r0, r1, n + 1)
    vols, masses = [], []
    body = ""
    close = ""
    for j in range(1, n + 1):
        rb, rt = radii[j - 1], radii[j]
        v = math.pi * h * (rt * rt + rt * rb + rb * rb) / 3
        vols.append(v)
        masses.append(rho_o * v)
        name = f"arm1_seg{j:02d}"
        body += f"""
      <body name="{name}" pos="0 0 {h}">
        <joint name="{name}_strut" type="slide" axis="0 0 1" ref="{h}"/>
        <inertial pos="0 0 {-h / 2}" mass="{rho_o * v}" diaginertia="1e-5 1e-5 1e-5"/>
        <body name="{name}_ring">
          <joint name="{name}_radius" type="slide" axis="0 1 0" ref="{rt}"/>
          <inertial pos="0 0 0" mass="{ring_mass}" diaginertia="1e-8 1e-8 1e-8"/>
        </body>"""
        close += "\n      </body>"
    xml = f"""
<mujoco>
  <option timestep="0.001" integrator="RK4" gravity="0 0 -9.81"/>
  <custom><numeric name="arm1_base_radius" data="{r0}"/></custom>
  <worldbody>
    <body name="arm1_base" pos="0 0 1" euler="0 90 0">
      <joint name="drop" type="slide" axis="1 0 0"/>
      <inertial pos="0 0 0" mass="{base_mass}" diaginertia="1e-6 1e-6 1e-6"/>{body}{close}
    </body>
  </worldbody>
</mujoco>"""
    total_mass = base_mass + sum(masses) + n * ring_mass
    areas = [(radii[j] + radii[j + 1]) * h for j in range(n)]
    return xml, dict(volumes=vols, areas=areas, total_mass=total_mass)
