"""Suckers per world on a MuJoCo Warp batch: :class:`BatchSuckers`.

Every world keeps its own :class:`octomj.suckers.Suckers` (gains K_c, which target each
sucker holds), and the attach / release / pull-off decisions are that class's own code, run
on the world's state: :class:`~octomj.warp.world.WorldPhysics` holds a float64 host copy of
world ``i`` (its kinematics recomputed), :meth:`BatchSuckers.select` installs world ``i``'s
``Suckers`` in that Physics (``physics.suckers``, what the action map and the observations
use) together with the world's sucker equality rows (``eq_active`` into the host data,
``eq_data`` and ``eq_solref`` into the host model, which all worlds' ``Suckers`` share),
then ``Suckers.command`` / ``Suckers.update`` run exactly as on MuJoCo C, and
:meth:`BatchSuckers.collect` reads the rows back. :meth:`BatchSuckers.flush` writes the rows
of the worlds that changed into the batch (``eq_active`` of the Data, ``eq_data`` and
``eq_solref`` of the Model, both batched per world in :class:`~octomj.warp.batch.BatchSim`);
the other worlds' arrays are written back with the very values they held (bit for bit).

What MuJoCo Warp shares across worlds: the equality's bodies (``eq_obj1id``, ``eq_obj2id``,
one array for all worlds, and the sparse constraint Jacobian is sized from them by
``put_model``). A sucker's connect is built with the world body as its second body, so a
sucker that holds the **ground** (the floor, attached to the world body) needs no change
there and every world may hold or not independently: the crawl. A target on another body
(an object: fetch, pick and throw) would need the sucker's ``eq_obj2id`` to be the object
in one world and the world body in another, which one shared array cannot say: a model
whose suckers can reach such a target is refused at construction (NotImplementedError).
"""

from __future__ import annotations

import numpy as np

from ..suckers import Suckers
from .world import WorldPhysics


class BatchSuckers:
    """One :class:`~octomj.suckers.Suckers` per world of ``sim`` (module docstring)."""

    def __init__(self, sim, world: WorldPhysics):
        self.sim, self.world = sim, world
        cfg = world.physics.cfg
        model = world.model
        self.suckers = [Suckers(model, cfg) for _ in range(sim.nworld)]
        s0 = self.suckers[0]
        self.eq = s0.eq.ravel().copy()  # the sucker equalities, arm by arm
        refuse_shared_targets(s0, self.eq)
        self.active = np.zeros((sim.nworld, self.eq.size), bool)
        self.data = np.zeros((sim.nworld, self.eq.size, model.eq_data.shape[1]))
        self.solref = np.zeros((sim.nworld, self.eq.size, model.eq_solref.shape[1]))
        self._dirty: set[int] = set()
        self.sync()

    # ------------------------------------------------------------------ per world, host side
    def select(self, i: int) -> Suckers:
        """World ``i``'s Suckers and equality rows into the host Physics (after
        ``world.load(state, i)``, which copies the world's state but not its equalities)."""
        physics, model = self.world.physics, self.world.model
        physics._octo_suckers = s = self.suckers[i]
        physics.data.ptr.eq_active[self.eq] = self.active[i]
        model.eq_data[self.eq] = self.data[i]
        model.eq_solref[self.eq] = self.solref[i]
        return s

    def collect(self, i: int) -> bool:
        """World ``i``'s rows back from the host Physics (after the task's code ran on it:
        ``Suckers.command``, ``update``, or ``Physics.reset_suckers``); True if they
        changed, and the world is then written into the batch by the next :meth:`flush`."""
        physics, model = self.world.physics, self.world.model
        self.suckers[i] = physics.suckers  # reset_suckers makes a fresh one
        active = physics.data.ptr.eq_active[self.eq].astype(bool)
        data, solref = model.eq_data[self.eq], model.eq_solref[self.eq]
        changed = not (np.array_equal(active, self.active[i])
                       and np.array_equal(data, self.data[i])
                       and np.array_equal(solref, self.solref[i]))
        if changed:
            self.active[i], self.data[i], self.solref[i] = active, data, solref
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
    def flush(self) -> list[int]:
        """The changed worlds' rows into the batch; returns those worlds."""
        worlds = sorted(self._dirty)
        if not worlds:
            return worlds
        eq = self.eq
        a = self.sim.get("eq_active")
        d, r = self.sim.get_model("eq_data"), self.sim.get_model("eq_solref")
        rows_a, rows_d, rows_r = {}, {}, {}
        for w in worlds:
            ra, rd, rr = a[w].copy(), d[w].copy(), r[w].copy()
            ra[eq] = self.active[w]
            rd[eq] = self.data[w]
            rr[eq] = self.solref[w]
            rows_a[w], rows_d[w], rows_r[w] = ra, rd, rr
        self.sim.set_worlds("eq_active", rows_a)
        self.sim.set_model_worlds("eq_data", rows_d)
        self.sim.set_model_worlds("eq_solref", rows_r)
        self._dirty.clear()
        return worlds

    def sync(self, worlds=None) -> None:
        """The rows of ``worlds`` (default all) read from the batch, with fresh Suckers
        (all free, K_c = 0): after ``sim.reset(worlds)``."""
        idx = np.arange(self.sim.nworld) if worlds is None else np.asarray(worlds)
        if idx.dtype == bool:
            idx = np.flatnonzero(idx)
        a = self.sim.get("eq_active")
        d, r = self.sim.get_model("eq_data"), self.sim.get_model("eq_solref")
        for w in idx:
            self.active[w] = a[w, self.eq]
            self.data[w], self.solref[w] = d[w, self.eq], r[w, self.eq]
            self.suckers[w] = Suckers(self.world.model, self.world.physics.cfg)
            self._dirty.discard(int(w))

    def holding(self, i: int) -> dict[tuple[int, int], str]:
        """World ``i``'s attached suckers, {(arm, segment): target} (1-based)."""
        return self.suckers[i].holding()


def refuse_shared_targets(s: Suckers, eq: np.ndarray) -> None:
    """NotImplementedError if a target of ``s`` is not the suckers' second body in the model
    (MuJoCo Warp shares ``eq_obj2id`` across worlds: module docstring)."""
    body2 = s.model.eq_obj2id[eq]
    other = sorted(name for name, t in s.targets.items() if (body2 != t.body).any())
    if other:
        raise NotImplementedError(
            "per-world suckers on MuJoCo Warp hold the ground only: "
            f"target(s) {', '.join(repr(n) for n in other)} are not the body the sucker "
            "equalities are built on (the world body), and MuJoCo Warp shares eq_obj2id "
            "across all worlds (sizing the constraint Jacobian from it), so a sucker cannot "
            "hold the object in one world and the ground, or nothing of it, in another")
