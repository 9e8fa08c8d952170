"""Controllers made with octomj: reinforcement learning on the environments
(:mod:`~octomj.learning.train`, Stable-Baselines3, the ``rl`` extra), trained policies
replayed and evaluated (:mod:`~octomj.learning.policy`), and black-box optimisation of a
scenario's controller and configuration values (:mod:`~octomj.learning.optimize`, optuna's
CMA-ES). Nothing here is imported by ``import octomj``."""
