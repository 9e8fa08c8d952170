"""octomj: an octopus-inspired robot with eight continuum arms, simulated in MuJoCo.

Importing the package registers its MuJoCo engine plugins, so that
``mujoco.MjModel.from_xml_path`` loads any model octomj wrote.
"""

from .config import Config, ConfigError, load_config

__version__ = "0.1.0"


def _register_plugins() -> None:
    try:
        from .plugins import load
    except ImportError:  # plugin package not present in this checkout
        return
    load()


_register_plugins()

__all__ = ["Config", "ConfigError", "load_config", "__version__"]
