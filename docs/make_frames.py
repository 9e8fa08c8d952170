"""Render one PNG frame of each scenario into docs/frames/ (the pictures in the README).

    .venv/bin/python docs/make_frames.py [NAME ...]

Each scenario runs as ``octomj run`` would; the frame is taken at the fraction of its
duration given below, where the motion is most telling.
"""

import sys
from pathlib import Path

import octomj  # noqa: F401
from octomj.render import Renderer, save_png
from octomj.scenarios import available, load_scenario

AT = {"reach": 0.5, "fetch": 0.9, "elongate": 1.0, "shorten": 1.0, "pick_throw": 0.44,
      "crawl": 0.45, "swim": 0.5}
OUT = Path(__file__).parent / "frames"


def frame(name: str) -> Path:
    scenario = load_scenario(name)
    sim = scenario.simulation(seed=0)
    sim.run(AT.get(name, 1.0) * scenario.duration_s)
    with Renderer(sim.model, 640, 480, camera=scenario.camera) as renderer:
        image = renderer.render(sim.data)
    OUT.mkdir(exist_ok=True)
    path = OUT / f"{name}.png"
    save_png(path, image)
    return path


if __name__ == "__main__":
    for name in sys.argv[1:] or available():
        print(frame(name))
