"""Suckers per world on a MuJoCo Warp batch: :class:`BatchSuckers`.

Two ways to decide. ``decisions="batch"`` (the vector environments' default): every world
at once in array operations (:class:`octomj.sim.suckers.SuckerArrays`, the rules of
:class:`octomj.sim.suckers.Suckers` from the batch's poses; the same decisions as ``Suckers``
on the same state, tested, with anchors from float32 poses). ``decisions="host"``, the
reference: every world keeps its own :class:`octomj.sim.suckers.Suckers` (gains K_c, which
target each sucker holds), and the attach / release / pull-off decisions are that class's
own code, run on the world's state: :class:`~octomj.warp.world.WorldPhysics` holds a float64 host copy of
world ``i`` (its kinematics recomputed), :meth:`BatchSuckers.select` installs world ``i``'s
``Suckers`` in that Physics (``physics.suckers``, what the action map and the observations
use) together with the world's sucker equality rows (``eq_active`` into the host data,
``eq_data`` and ``eq_solref`` into the host model, which all worlds' ``Suckers`` share),
then ``Suckers.command`` / ``Suckers.update`` run exactly as on MuJoCo C, and
:meth:`BatchSuckers.collect` reads the rows back. :meth:`BatchSuckers.flush` writes the rows
of the worlds that changed into the batch (``eq_active`` of the Data, ``eq_data`` and
``eq_solref`` of the Model, both batched per world in :class:`~octomj.warp.batch.BatchSim`);
the other worlds' arrays are written back with the very values they held (bit for bit).

Targets. In MuJoCo C a segment has one sucker connect, and ``Suckers.attach`` sets its
second body (``eq_obj2id``) to the target: the world body for the ground, an object's body.
MuJoCo Warp keeps one ``eq_obj2id`` for all worlds (and sizes the sparse constraint
Jacobian from it in ``put_model``), so the Warp model has one connect per segment and target
(:func:`octomj.warp.model.add_target_connects`: the original, on the world body, and
``…_sucker@{object}`` per object). The host copy still runs MuJoCo C's bookkeeping on the
original equality (its rows per world: ``eq_active``, ``eq_data``, ``eq_solref`` and the
second body ``eq_obj2id``), and :meth:`BatchSuckers.flush` maps them onto the batch: the row
goes to the equality of the segment whose second body is that target, every other equality
of the segment is switched off (their ``eq_data``, ``eq_solref`` left as they were, unused
while off). So one world may hold the object while another holds the floor or nothing. A
target without such a connect in the model (a model not built by
:func:`octomj.warp.model.build`) is refused at construction (ValueError).
"""

from __future__ import annotations

import mujoco
import numpy as np

from ..sim.suckers import SuckerArrays, Suckers
from ..validation import check_choice
from .model import target_equality
from .world import WorldPhysics


DECISIONS = ("batch", "host")


class BatchSuckers:
    """The suckers of every world of ``sim`` (module docstring); ``decisions``: "batch"
    (every world at once, :class:`octomj.sim.suckers.SuckerArrays`) or "host" (one
    :class:`~octomj.sim.suckers.Suckers` per world, run world by world on its host copy)."""

    def __init__(self, sim, world: WorldPhysics, decisions: str = "batch"):
        check_choice("sucker_decisions", decisions, DECISIONS, argument=True)
        self.sim, self.world = sim, world
        cfg = world.physics.cfg
        model = world.model
        if model.neq != sim.mjm.neq:
            raise ValueError("BatchSuckers: the host model and the batch differ in equalities")
        self.batched = decisions == "batch"
        self.arrays = SuckerArrays(model, cfg, sim.nworld) if self.batched else None
        self._worlds = None if self.batched else [Suckers(model, cfg) for _ in range(sim.nworld)]
        self._host = s0 = Suckers(model, cfg)  # world i's, from the arrays, in batch mode
        self.eq = s0.eq.ravel().copy()  # the sucker equalities (MuJoCo C's), arm by arm
        self.bodies, self.target_eq = target_equalities(s0, self.eq)
        self._lookup = np.full(model.nbody, -1, dtype=int)  # body id -> target column
        self._lookup[self.bodies] = np.arange(len(self.bodies))
        self.active = np.zeros((sim.nworld, self.eq.size), bool)
        self.data = np.zeros((sim.nworld, self.eq.size, model.eq_data.shape[1]))
        self.solref = np.zeros((sim.nworld, self.eq.size, model.eq_solref.shape[1]))
        self.obj2 = np.zeros((sim.nworld, self.eq.size), int)  # second body (eq_obj2id)
        self._dirty: set[int] = set()
        self.sync()

    # ------------------------------------------------------------------ state
    @property
    def suckers(self) -> list[Suckers]:
        """Each world's Suckers (with batch decisions: snapshots made from the arrays)."""
        if not self.batched:
            return self._worlds
        return [self._from_arrays(Suckers(self.world.model, self.world.physics.cfg), i)
                for i in range(self.sim.nworld)]

    def _from_arrays(self, s: Suckers, i: int) -> Suckers:
        a, r = self.arrays, s.arrays
        s.gain[:], s.attached_to[:] = a.gain[i], a.target[i]
        r.release_gain[0], r.release_t0[0] = a.release_gain[i], a.release_t0[i]
        r.eq_data[0], r.eq_solref[0], r.eq_obj2[0] = a.eq_data[i], a.eq_solref[i], a.eq_obj2[i]
        return s

    def state_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """(gain, target body or -1), each (nworld, arms, n), of every world's suckers."""
        if self.batched:
            return self.arrays.gain.copy(), self.arrays.target.copy()
        return (np.stack([w.gain for w in self._worlds]),
                np.stack([w.attached_to for w in self._worlds]))

    def decide(self, worlds, gains: np.ndarray, poses: dict) -> None:
        """Batch decisions: K_c per world and arm (len(worlds), arms) commanded, then every
        world's pull-offs and attachments from its poses (arrays (len(worlds), ...) of
        ``site_xpos``, ``geom_xpos``, ``geom_xmat``, ``xpos``, ``xmat`` and ``time``); the
        worlds whose rows changed are written into the batch by the next :meth:`flush`."""
        worlds = np.asarray(worlds, dtype=int)
        self.arrays.command(worlds, np.asarray(gains)[:, :, None], time=poses["time"])
        self.arrays.update(worlds, poses)
        active, data, solref, obj2 = self.arrays.rows(worlds)
        changed = ((active != self.active[worlds]).any(axis=1)
                   | (data != self.data[worlds]).any(axis=(1, 2))
                   | (solref != self.solref[worlds]).any(axis=(1, 2))
                   | (obj2 != self.obj2[worlds]).any(axis=1))
        w = worlds[changed]
        self.active[w], self.data[w] = active[changed], data[changed]
        self.solref[w], self.obj2[w] = solref[changed], obj2[changed]
        self._dirty.update(int(i) for i in w)

    # ------------------------------------------------------------------ per world, host side
    def select(self, i: int) -> Suckers:
        """World ``i``'s Suckers and equality rows into the host Physics (after
        ``world.load(state, i)``, which copies the world's state but not its equalities)."""
        physics, model = self.world.physics, self.world.model
        physics.data.ptr.eq_active[self.eq] = self.active[i]
        model.eq_data[self.eq] = self.data[i]
        model.eq_solref[self.eq] = self.solref[i]
        model.eq_obj2id[self.eq] = self.obj2[i]
        if self.batched:
            s = self._from_arrays(self._host, i)
        else:
            s = self._worlds[i]
            s.read_rows()
        physics._octo_suckers = s
        return s

    def collect(self, i: int) -> bool:
        """World ``i``'s rows back from the host Physics (after the task's code ran on it:
        ``Suckers.command``, ``update``, or ``Physics.reset_suckers``); True if they
        changed, and the world is then written into the batch by the next :meth:`flush`."""
        physics, model = self.world.physics, self.world.model
        active = physics.data.ptr.eq_active[self.eq].astype(bool)
        data, solref = model.eq_data[self.eq], model.eq_solref[self.eq]
        obj2 = model.eq_obj2id[self.eq]
        s = physics.suckers  # reset_suckers makes a fresh one
        if self.batched:
            a = self.arrays
            a.gain[i], a.target[i] = s.gain, s.attached_to
            a.release_gain[i], a.release_t0[i] = s.releasing()
            shape = a.gain.shape[1:]
            a.eq_data[i] = data.reshape(shape + (-1,))
            a.eq_solref[i], a.eq_obj2[i] = solref.reshape(shape + (2,)), obj2.reshape(shape)
        else:
            self._worlds[i] = s
        changed = not (np.array_equal(active, self.active[i])
                       and np.array_equal(data, self.data[i])
                       and np.array_equal(solref, self.solref[i])
                       and np.array_equal(obj2, self.obj2[i]))
        if changed:
            self.active[i], self.data[i], self.solref[i] = active, data, solref
            self.obj2[i] = obj2
            self._dirty.add(int(i))
        return changed

    def apply(self, i: int, commands=(), update: bool = True) -> list[tuple[int, int, str]]:
        """On world ``i`` (loaded in ``world``): the SuckerCommands, then ``Suckers.update``
        unless ``update`` is False; returns its new attachments."""
        s = self.select(i)
        data = self.world.data
        for cmd in commands:
            s.command(data, cmd)
        events = s.update(data) if update else []
        self.collect(i)
        return events

    # ------------------------------------------------------------------ batch side
    def batch_equalities(self, i) -> np.ndarray:
        """(n suckers,) the Warp equality of each sucker's target in world ``i`` (the
        original one where the target is the world body, or for a sucker with no target);
        (len(i), n suckers) for an array of worlds."""
        worlds = np.atleast_1d(np.asarray(i, dtype=int))
        col = self._lookup[self.obj2[worlds]]
        missing = (col < 0) & self.active[worlds]
        if missing.any():
            w, k = (int(x[0]) for x in np.nonzero(missing))
            raise ValueError(f"world {int(worlds[w])}: sucker equality {self.eq[k]} holds body "
                             f"{self.obj2[worlds[w], k]}, which has no connect in the Warp "
                             "model")
        eq = self.target_eq[np.arange(self.eq.size), np.maximum(col, 0)]
        return eq if np.ndim(i) else eq[0]

    def flush(self) -> list[int]:
        """The changed worlds' rows into the batch (all of them in one write per field);
        returns those worlds."""
        worlds = sorted(self._dirty)
        if not worlds:
            return worlds
        w = np.asarray(worlds)
        eq = self.batch_equalities(w)  # (W, n suckers)
        a = self.sim.get("eq_active")[w].copy()
        d, r = self.sim.get_model("eq_data")[w].copy(), self.sim.get_model("eq_solref")[w].copy()
        a[:, self.target_eq.ravel()] = False  # every target of every sucker off, then the held
        rows = np.arange(len(w))[:, None]
        a[rows, eq] = self.active[w]
        d[rows, eq] = self.data[w]
        r[rows, eq] = self.solref[w]
        self.sim.set_worlds("eq_active", dict(zip(worlds, a)))
        self.sim.set_model_worlds("eq_data", dict(zip(worlds, d)))
        self.sim.set_model_worlds("eq_solref", dict(zip(worlds, r)))
        self._dirty.clear()
        return worlds

    def sync(self, worlds=None) -> None:
        """The rows of ``worlds`` (default all) read from the batch (for each sucker, its
        active target's equality, else the original one), with fresh Suckers (all free,
        K_c = 0): after ``sim.reset(worlds)``."""
        idx = np.arange(self.sim.nworld) if worlds is None else np.asarray(worlds)
        if idx.dtype == bool:
            idx = np.flatnonzero(idx)
        a = self.sim.get("eq_active")
        d, r = self.sim.get_model("eq_data"), self.sim.get_model("eq_solref")
        rows = np.arange(self.eq.size)
        for w in idx:
            col = np.argmax(a[w][self.target_eq], axis=1)  # the first active, else 0
            eq = self.target_eq[rows, col]
            self.active[w] = a[w, eq]
            self.data[w], self.solref[w] = d[w, eq], r[w, eq]
            self.obj2[w] = self.sim.mjm.eq_obj2id[eq]
            if self.batched:
                arr = self.arrays
                arr.reset([w])
                shape = arr.gain.shape[1:]
                arr.eq_data[w] = self.data[w].reshape(shape + (-1,))
                arr.eq_solref[w] = self.solref[w].reshape(shape + (2,))
                arr.eq_obj2[w] = self.obj2[w].reshape(shape)
            else:
                self._worlds[w] = Suckers(self.world.model, self.world.physics.cfg)
            self._dirty.discard(int(w))

    def holding(self, i: int) -> dict[tuple[int, int], str]:
        """World ``i``'s attached suckers, {(arm, segment): target} (1-based)."""
        if self.batched:
            t = self.arrays.target[i]
            names = self._host._by_body
            return {(int(a) + 1, int(j) + 1): names[int(t[a, j])]
                    for a, j in zip(*np.nonzero(t >= 0))}
        return self._worlds[i].holding()


def target_equalities(s: Suckers, eq: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(bodies, target_eq)``: the second bodies of the sucker equalities ``eq`` of ``s``'s
    model (the world body first) and then its targets' bodies, and (len(eq), len(bodies))
    the connect of each sucker for each (module docstring). ValueError where the
    model lacks one (MuJoCo Warp shares ``eq_obj2id`` across worlds)."""
    m = s.model
    first = np.unique(m.eq_obj2id[eq])
    if first.size > 1:
        raise ValueError("octomj.warp: the sucker equalities are built on different "
                                  f"second bodies {first.tolist()}; expected the world body")
    bodies = [int(first[0])] + sorted({t.body for t in s.targets.values()} - {int(first[0])})
    table = np.full((eq.size, len(bodies)), -1, int)
    table[:, 0] = eq
    for c, b in enumerate(bodies[1:], start=1):
        for k, e in enumerate(eq):
            name = target_equality(m.equality(int(e)).name, m.body(b).name)
            e2 = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_EQUALITY, name)
            if e2 < 0 or m.eq_obj1id[e2] != m.eq_obj1id[e] or m.eq_obj2id[e2] != b \
                    or m.eq_type[e2] != m.eq_type[e]:
                raise ValueError(
                    f"per-world suckers on MuJoCo Warp: the model has no connect {name!r} "
                    f"for target body {m.body(b).name!r}. MuJoCo Warp shares eq_obj2id "
                    "across all worlds (sizing the constraint Jacobian from it), so each "
                    "target needs a connect of its own: build the model with "
                    "octomj.warp.model.build (add_target_connects)")
            table[k, c] = e2
    return np.asarray(bodies), table
