"""octomj: an octopus-inspired robot with eight continuum arms, simulated in MuJoCo.

Importing the package registers its MuJoCo engine plugins, so that
``mujoco.MjModel.from_xml_path`` loads any model octomj wrote.
"""

from .config import Config, ConfigError, load_config
from .plugins import load as _load_plugins
from .version import __version__


_load_plugins()  # the one intended import-time effect: register the engine plugins

__all__ = ["Config", "ConfigError", "load_config", "__version__"]
