"""Builds octomj's MuJoCo engine plugin library into the wheel, so that an installed octomj
needs no compiler and writes nothing into its own folder at run time.

All metadata lives in pyproject.toml; this file only adds the compile step to ``build_py``.
The compiler is ``octomj/plugins/build.py``, the same one the editable install uses.
"""

import importlib.util
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

HERE = Path(__file__).resolve().parent


class BuildPyWithPlugins(build_py):
    """``build_py`` plus the plugin library, compiled into ``<build>/octomj/plugins/_build``."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return  # an editable install compiles in the source tree on first use (Makefile)
        spec = importlib.util.spec_from_file_location(
            "_octomj_plugin_build", HERE / "octomj" / "plugins" / "build.py")
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
        out = Path(self.build_lib) / "octomj" / "plugins" / "_build"
        print(f"octomj: compiling the plugin library into {out}")
        module.build_library(force=True, out_dir=out)


setup(cmdclass={"build_py": BuildPyWithPlugins})
