"""The reach's bend point (Gutfreund et al. 1996): position and speed against time beside
the arm's backbones, written as ``bend_point.png`` by :func:`octomj.plots.save_all`."""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np
from matplotlib import colormaps
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

from .. import naming as nm
from ..arm_shape import bend_point_profile
from ..io import atomic_write_bytes
from ..kinematics import count_segments


def reach_bend_point_plot(sim, path, title: str = "") -> Path | None:
    """Backbones (side view, x-z) at eight times of the front's travel with the bend point
    marked, and the bend point's arc length and speed against time (peak marked); None for
    a run stopped before the front set off (nothing to plot)."""
    model, ctrl = sim.model, sim.controller
    arm = int(getattr(ctrl, "arm", 1))
    start, duration = float(getattr(ctrl, "start_s", 0.5)), float(getattr(ctrl, "duration_s", 1.0))
    traj = sim.trajectory()
    t, q = traj["time"], traj["qpos"]
    if len(t) < 3 or t[-1] < start:
        return None
    prof = bend_point_profile(model, t, q, arm, start, duration,
                              first_segment=int(getattr(ctrl, "aim_segments", 0)) + 1)
    fig = Figure(figsize=(12, 4))
    ax0, ax1, ax2 = fig.subplots(1, 3)
    data = mujoco.MjData(model)
    n = count_segments(model, arm)
    bodies = [model.body(nm.arm_base(arm)).id] + [model.body(nm.segment(arm, j)).id
                                                 for j in range(1, n + 1)]
    cmap = colormaps["viridis"]
    for c, tt in enumerate(np.linspace(start, start + duration, 8)):
        i = int(np.argmin(np.abs(t - tt)))
        data.qpos[:] = q[i]
        mujoco.mj_kinematics(model, data)
        pts = data.xpos[bodies]
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
        colour = cmap(c / 7)
        ax0.plot(pts[:, 0], pts[:, 2], "-", color=colour, label=f"{t[i]:.2f} s")
        b = prof["bend_point_m"][i]
        ax0.plot(np.interp(b, arc, pts[:, 0]), np.interp(b, arc, pts[:, 2]), "o", color=colour)
    ax0.set_aspect("equal")
    ax0.set_xlabel("x (m)")
    ax0.set_ylabel("z (m)")
    ax0.set_title("backbones, bend point (dots)")
    ax0.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0,
               title="time", title_fontsize=6)
    w = (t >= start - 0.2) & (t <= start + duration + 0.2)
    ax1.plot(t[w], 100 * prof["bend_point_m"][w])
    ax1.set_xlabel("time (s)")
    ax1.set_ylabel("bend point, arc length from base (cm)")
    ax2.plot(t[w], prof["speed_m_s"][w])
    ax2.axvline(prof["peak_time_s"], ls="--", color="k")
    ax2.set_xlabel("time (s)")
    ax2.set_ylabel("bend point speed (m/s)")
    ax2.set_title(f"peak {prof['peak_speed_m_s']:.2f} m/s at {prof['peak_time_s']:.2f} s\n"
                  f"({100 * prof['peak_fraction']:.0f} % of the front's travel)", fontsize=9)
    for ax in (ax1, ax2):
        ax.axvspan(start, start + duration, color="0.9", label="the front travels")
    ax1.legend(fontsize=7, loc="upper left")
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    FigureCanvasAgg(fig)
    return atomic_write_bytes(path, lambda f: fig.savefig(f, format="png", dpi=100))
