"""A headless script: load a scenario, drive the arm with your own controller, save outputs.

    .venv/bin/python examples/custom_controller.py [OUT_DIR]

The controller below is closed loop: it bends the arm towards the side where a target lies,
reading the tip position from the named observations the simulation passes it.
"""

import sys

import numpy as np

from octomj.controllers import Action, Bend, PNS
from octomj.scenarios import load_scenario


class BendTowardsTarget:
    """Bend the middle of arm 1 up or down until its tip is level with a target height."""

    def __init__(self, target_z: float, gain: float = 2.0):
        self.target_z, self.gain = target_z, gain

    def reset(self, model, rng):
        self.pns = PNS(1)
        self.pns.bind(model)
        self.nu = model.nu

    def __call__(self, t, obs):
        error = self.target_z - obs["tip_pos"][0, 2]  # tip height error (m)
        direction = 90.0 if error > 0 else 270.0  # dorsal (up) or ventral (down)
        level = float(np.clip(self.gain * abs(error), 0.0, 0.4))
        self.pns.commands = (Bend(start_s=-1.0, duration_s=1e-3, segments=(5, 15),
                                  direction_deg=direction, level=level),)
        ctrl = np.zeros(self.nu)
        self.pns.write(ctrl, t)
        return Action(ctrl)


def main(out_dir: str = "runs/example") -> None:
    scenario = load_scenario("elongate", duration=2.0)  # a single arm on a fixed base
    sim = scenario.simulation(seed=0, controller=BendTowardsTarget(target_z=0.4))
    sim.run(scenario.duration_s)
    obs = sim.observe()
    print(f"tip at {np.round(obs['tip_pos'][0], 3)} m after {sim.time:.1f} s")
    scenario.save(sim, out_dir, video=False)
    print(f"wrote {out_dir}")


if __name__ == "__main__":
    main(*sys.argv[1:])
