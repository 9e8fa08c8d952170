"""The model's parts that the builder (:mod:`octomj.mjcf_builder`) assembles: per-segment
parameters, the muscles' tendons and actuators, the skins, the joints' damping in the inertia,
the scene (floor, objects, contact pairs)."""
