"""assets/: the default robots as ready MJCF, kept in step with the builder."""

import subprocess
import sys
from pathlib import Path

import pytest

from octomj.assets import ROBOTS, asset_files
from octomj.plugins import library_path

ASSETS = Path(__file__).resolve().parent.parent / "assets"


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_assets_match_the_builder(robot):
    """Regenerated from the default configuration, every file equals the committed one
    (if this fails after an intended change: `octomj assets`)."""
    for name, text in asset_files(robot).items():
        assert (ASSETS / robot / name).read_text() == text, f"assets/{robot}/{name} drifted"


@pytest.mark.parametrize("robot", sorted(ROBOTS))
def test_scene_loads_in_a_fresh_interpreter(robot):
    """A host that knows nothing of octomj but the plugin library loads the scene and steps
    it from the home keyframe."""
    scene = ASSETS / robot / "scene.xml"
    code = (f"import mujoco; mujoco.mj_loadPluginLibrary({str(library_path())!r}); "
            f"m = mujoco.MjModel.from_xml_path({str(scene)!r}); d = mujoco.MjData(m); "
            "mujoco.mj_resetDataKeyframe(m, d, m.key('home').id); mujoco.mj_step(m, d); "
            "print(m.nv, m.ncam, m.geom('floor').id >= 0)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=120)
    assert out.returncode == 0, out.stderr
    nv, ncam, floor = out.stdout.split()
    assert int(nv) == {"octopus": 486, "arm": 60}[robot] and int(ncam) == 2 and floor == "True"
