"""N octopuses stepped together on MuJoCo Warp: :class:`BatchSim`.

``BatchSim(cfg=None, nworld=1, device=None)`` builds the model of ``cfg`` without engine
plugins (:mod:`octomj.warp.model`), puts it on the Warp device with the plugins' forces as
its passive callback (:mod:`octomj.warp.forces`) and ``nworld`` copies of the home state.

* per-world controls: :meth:`set_ctrl` takes an (nworld, nu) array (or (nu,) for all);
  :meth:`set_worlds` writes any Data field in chosen worlds;
* :meth:`step` advances every world by ``n`` physics steps (``mujoco_warp.step``);
* :meth:`reset` puts the worlds of a mask back to the home state (the others untouched,
  bit for bit); :meth:`diverged` flags worlds whose state is not finite or runs away;
* per-world welds (the suckers' equalities): :meth:`set_weld` switches equality ``eq`` on
  or off in chosen worlds and writes its ``eq_data`` (anchors) for those worlds only;
  ``eq_data`` and ``eq_solref`` are batched per world (:data:`PER_WORLD_MODEL`; MuJoCo
  Warp shares ``eq_obj1id``/``eq_obj2id`` across worlds), read and written per world by
  :meth:`get_model` and :meth:`set_model_worlds` (:mod:`octomj.warp.suckers` drives them);
* recording: :meth:`run` steps under a control function and records ``qpos`` of chosen
  worlds every ``record_every`` steps.

Arrays cross to the host only where a method returns them; everything else stays on the
device (a GPU with ``device="cuda"``).
"""

from __future__ import annotations

from typing import Callable, Sequence

import mujoco
import numpy as np
import mujoco_warp as mjw  # optional dependency: the `warp` extra
import warp as wp  # optional dependency: the `warp` extra

from .. import naming as nm
from ..config import Config
from .forces import PassiveForces
from .model import Models, build, force_params, topology

#: |qvel| beyond this (m/s or rad/s) counts as divergence
QVEL_RUNAWAY = 1.0e4
#: the Model fields held once per world (MuJoCo Warp's ``batch_sizes``): the suckers' anchors
#: and their stiffness (K_c differs between worlds)
PER_WORLD_MODEL = ("eq_data", "eq_solref")


def quiet_warp() -> None:
    """Keep Warp's information lines (its start banner, a line per kernel module loaded) off
    stdout: they are not the user's output. Warp 1.20 has ``config.log_level`` (earlier
    versions ``config.quiet``); warnings and errors still show."""
    if hasattr(wp.config, "log_level"):
        wp.config.log_level = max(wp.config.log_level, wp.LOG_WARNING)
    else:
        wp.config.quiet = True


#: the overflows that drop constraint rows or contacts (the solver's iteration limits are not)
CAPACITY_OVERFLOWS = (mjw.OverflowType.NEFC | mjw.OverflowType.NJMAX_NNZ
                      | mjw.OverflowType.BROADPHASE | mjw.OverflowType.NARROWPHASE
                      | mjw.OverflowType.CCD)


class CapacityError(RuntimeError):
    """A world of a batch needed more constraint rows or contacts than were allocated."""

    def __init__(self, sim: "BatchSim", worlds, bits: int):
        names = [f.name.lower() for f in mjw.OverflowType
                 if f.name not in ("NONE", "ALL") and f & bits and f.bit_count() == 1]
        self.worlds, self.bits = [int(w) for w in worlds], bits
        which = ", ".join(map(str, self.worlds[:8])) + (" ..." if len(self.worlds) > 8 else "")
        super().__init__(
            f"MuJoCo Warp ran out of room in world(s) {which}: {', '.join(names)} overflow "
            f"(njmax = {sim.njmax} constraint rows, nconmax = {sim.nconmax} contacts per "
            "world); rows beyond them are dropped, so the step is wrong: pass larger njmax / "
            "nconmax")


class BatchSim:
    """``nworld`` copies of the model of ``cfg`` on MuJoCo Warp (module docstring)."""

    def __init__(self, cfg: Config | None = None, nworld: int = 1, device=None,
                 models: Models | None = None, nconmax: int | None = None,
                 njmax: int | None = None, quiet: bool = True):
        if quiet:
            quiet_warp()
        wp.init()
        try:
            dev = wp.get_device(device)
        except (ValueError, RuntimeError) as err:
            here = ", ".join(str(d) for d in wp.get_devices())
            raise ValueError(f"device = {device!r}: not available here ({err}); Warp's "
                             f"devices: {here}") from None
        self.models = models or build(cfg, with_c=False)
        self.cfg = self.models.cfg
        mjm = self.mjm = self.models.bare
        self.nworld, self.device = int(nworld), dev
        self.topo = topology(mjm)
        self.params = force_params(mjm, self.models.configs, self.topo)
        with wp.ScopedDevice(self.device):
            batch = {f: self.nworld for f in PER_WORLD_MODEL} if mjm.neq else None
            self.m = mjw.put_model(mjm, batch_sizes=batch)
            self.forces = PassiveForces(mjm, self.topo, self.params, self.device)
            self.m.callback.passive = self.forces
            d0 = mujoco.MjData(mjm)
            key = mujoco.mj_name2id(mjm, mujoco.mjtObj.mjOBJ_KEY, nm.HOME_KEY)
            if key >= 0:
                mujoco.mj_resetDataKeyframe(mjm, d0, key)
            mujoco.mj_forward(mjm, d0)
            self.d0 = d0
            self.nconmax = int(nconmax) if nconmax is not None else 64
            self.njmax = int(njmax) if njmax is not None else 256
            self.d = mjw.put_data(mjm, d0, nworld=self.nworld, nconmax=self.nconmax,
                                  njmax=self.njmax)
        self._init = {k: getattr(self.d, k).numpy()[0].copy()
                      for k in ("qpos", "qvel", "act", "ctrl", "eq_active")}
        self._model0 = ({f: getattr(self.m, f).numpy()[0].copy() for f in PER_WORLD_MODEL}
                        if mjm.neq else {})
        self.dt = float(mjm.opt.timestep)
        self.steps = 0
        self._kinematics_fresh = False  # poses of the current state (see kinematics)

    # ------------------------------------------------------------------ controls, state
    def set_ctrl(self, ctrl) -> None:
        """Controls of every world: (nworld, nu), or (nu,) for all worlds alike."""
        c = np.broadcast_to(np.asarray(ctrl, np.float32), (self.nworld, self.mjm.nu))
        self.d.ctrl.assign(np.ascontiguousarray(c))

    def step(self, n: int = 1) -> None:
        self._kinematics_fresh = False
        with wp.ScopedDevice(self.device):
            for _ in range(int(n)):
                mjw.step(self.m, self.d)
        self.steps += int(n)

    def kinematics(self, force: bool = False) -> None:
        """Body and site poses (xpos, xmat, site_xpos, ...) of every world's current qpos:
        after :meth:`step` they are those of the state before the last update. Skipped when
        they are already those of the current state (nothing stepped, reset or written by
        :meth:`set_worlds` since the last pass; ``force`` after writing ``d`` directly)."""
        if self._kinematics_fresh and not force:
            return
        with wp.ScopedDevice(self.device):
            mjw.kinematics(self.m, self.d)
        self._kinematics_fresh = True

    def get(self, name: str, worlds=None) -> np.ndarray:
        """A Data field as a numpy array (nworld, ...), or only the chosen worlds."""
        a = getattr(self.d, name).numpy()
        return a if worlds is None else a[np.asarray(worlds)]

    def set_worlds(self, name: str, rows: dict) -> None:
        """Write a Data field in chosen worlds only: ``rows`` = {world: value}."""
        if not rows:
            return
        self._kinematics_fresh = False
        arr = getattr(self.d, name)
        a = arr.numpy().copy()
        for w, v in rows.items():
            a[w] = v
        arr.assign(a)

    def overflowed(self) -> np.ndarray:
        """(nworld,) MuJoCo Warp's overflow bits since the last :meth:`check_capacity`:
        capacity overflows only (constraint rows beyond njmax, contacts beyond nconmax,
        the collision buffers), not the solver's iteration limit."""
        bits = self.d.overflow.numpy().astype(np.int64)
        return bits & int(CAPACITY_OVERFLOWS)

    def check_capacity(self) -> None:
        """Raise :class:`CapacityError` naming the worlds and the capacity to raise if any
        world overflowed one (MuJoCo Warp then drops rows silently); clears the bits."""
        bits = self.overflowed()
        self.d.overflow.zero_()
        if bits.any():
            worlds = np.flatnonzero(bits)
            raise CapacityError(self, worlds, int(np.bitwise_or.reduce(bits[worlds])))

    def time(self) -> np.ndarray:
        return self.d.time.numpy()

    def diverged(self) -> np.ndarray:
        """(nworld,) bool: state not finite, or some |qvel| > QVEL_RUNAWAY."""
        q, v = self.get("qpos"), self.get("qvel")
        return ~(np.isfinite(q).all(1) & np.isfinite(v).all(1)) | (
            np.abs(np.nan_to_num(v, nan=np.inf)) > QVEL_RUNAWAY).any(1)

    def _mask(self, worlds) -> np.ndarray:
        mask = np.zeros(self.nworld, bool)
        if worlds is None:
            mask[:] = True
        else:
            w = np.asarray(worlds)
            mask[w] = True  # bool mask or indices
        return mask

    def reset(self, worlds=None) -> None:
        """Home state (and home controls, welds off) in the chosen worlds only."""
        mask = self._mask(worlds)
        self._kinematics_fresh = False
        with wp.ScopedDevice(self.device):
            mjw.reset_data(self.m, self.d, reset=wp.array(mask, dtype=bool))
        for k, v in self._init.items():  # the home keyframe (reset_data gives qpos0)
            a = getattr(self.d, k).numpy()
            if a.size:
                a[mask] = v
                getattr(self.d, k).assign(a)
        for f, v in self._model0.items():  # the model's anchors and solref
            e = getattr(self.m, f).numpy()
            e[mask] = v
            getattr(self.m, f).assign(e)

    def get_model(self, name: str) -> np.ndarray:
        """A per-world Model field (:data:`PER_WORLD_MODEL`) as (nworld, ...) numpy."""
        if name not in self._model0:
            raise ValueError(f"{name!r} is not a per-world Model field: "
                             + ", ".join(self._model0))
        return getattr(self.m, name).numpy()

    def set_model_worlds(self, name: str, rows: dict) -> None:
        """Write a per-world Model field in chosen worlds only: ``rows`` = {world: value}."""
        if not rows:
            return
        a = self.get_model(name).copy()
        for w, v in rows.items():
            a[w] = v
        getattr(self.m, name).assign(a)

    def set_weld(self, worlds, eq: int, active: bool, data: Sequence[float] | None = None) -> None:
        """Switch equality ``eq`` on/off in the chosen worlds, writing its eq_data there."""
        mask = self._mask(worlds)
        a = self.d.eq_active.numpy()
        a[mask, eq] = bool(active)
        self.d.eq_active.assign(a)
        if data is not None:
            e = self.m.eq_data.numpy()
            row = e[mask, eq]
            row[:, :len(data)] = np.asarray(data, np.float32)
            e[mask, eq] = row
            self.m.eq_data.assign(e)

    # ------------------------------------------------------------------ recording
    def run(self, n_steps: int, control: Callable[[int, "BatchSim"], np.ndarray] | None = None,
            record: Sequence[int] = (0,), record_every: int = 1,
            control_every: int = 1) -> dict[str, np.ndarray]:
        """Step ``n_steps`` times; ``control(k, sim)`` gives the (nworld, nu) controls every
        ``control_every`` steps; returns ``{"time": (K,), "qpos": (K, len(record), nq)}``
        sampled before each recorded step and after the last."""
        rec = np.asarray(record, int)
        times, qs = [], []
        for k in range(int(n_steps)):
            if control is not None and k % control_every == 0:
                self.set_ctrl(control(k, self))
            if k % record_every == 0:
                times.append(k * self.dt)
                qs.append(self.get("qpos")[rec])
            self.step()
        times.append(n_steps * self.dt)
        qs.append(self.get("qpos")[rec])
        return {"time": np.asarray(times), "qpos": np.asarray(qs)}
