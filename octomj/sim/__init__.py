"""The simulation loop (:mod:`~octomj.sim.simulation`) and what it runs each step: the
observations given to controllers, the suckers' rules, the divergence checks."""
