"""Animated replays: a trajectory over the map, written as a GIF.

The static scene is drawn once (:func:`homebot.viz.render.draw_world`); each
frame moves the robot's square and extends the trail. Frames are sampled from
the trajectory at a fixed sim-time step (``fps × speed`` samples per second of
simulated time are not needed: ``max_frames`` caps the GIF's size). The GIF is
written with matplotlib's PillowWriter to a temporary file in the target
folder, then renamed into place.
"""

from __future__ import annotations

import math
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.animation import FuncAnimation, PillowWriter  # noqa: E402
from matplotlib.artist import Artist  # noqa: E402

from homebot.maps.grid import OccupancyGrid  # noqa: E402
from homebot.viz.render import draw_world  # noqa: E402
from homebot.world.model import World  # noqa: E402

__all__ = ["animate_run"]


def animate_run(
    world: World,
    trajectory: Sequence[Sequence[float]],
    out: str | Path,
    *,
    grid: OccupancyGrid | None = None,
    fps: int = 10,
    max_frames: int = 120,
    size: tuple[float, float] = (8.0, 5.2),
    dpi: int = 80,
    title: str = "",
) -> Path:
    """Replay ``trajectory`` (``(t, x, y, yaw)`` samples) over the world as a GIF.

    Args:
        world: the world to draw underneath.
        trajectory: the samples, in time order.
        out: the GIF path (written atomically).
        grid: an occupancy grid to draw underneath.
        fps: frames per second of the GIF.
        max_frames: at most this many frames (samples are picked evenly).
        size: figure size in inches.
        dpi: resolution.
        title: a title (the sim time is appended on each frame).

    Returns:
        The path written.
    """
    traj = np.asarray(trajectory, dtype=np.float64)
    if traj.ndim != 2 or traj.shape[0] == 0 or traj.shape[1] < 4:
        raise ValueError("trajectory must be a non-empty sequence of (t, x, y, yaw)")
    idx = np.unique(np.linspace(0, traj.shape[0] - 1, min(max_frames, traj.shape[0])).astype(int))
    fig, ax = plt.subplots(figsize=size)
    draw_world(ax, world, grid, labels=True)
    b = world.bounds
    ax.set_xlim(b.x1 - 0.3, b.x2 + 0.3)
    ax.set_ylim(b.y1 - 0.3, b.y2 + 0.3)
    ax.set_aspect("equal")
    (trail,) = ax.plot([], [], "-", color="#1f77b4", lw=1.5, zorder=7)
    (body,) = ax.plot([], [], "-", color="black", lw=1.2, zorder=8)
    heading = ax.set_title(title)
    half = 0.25
    square = np.array(
        [[half, half], [-half, half], [-half, -half], [half, -half], [half, half], [0.0, 0.0]]
    )

    def frame(k: int) -> tuple[Artist, ...]:
        i = int(idx[k])
        t, x, y, yaw = traj[i, :4]
        trail.set_data(traj[: i + 1, 1], traj[: i + 1, 2])
        c, s = math.cos(yaw), math.sin(yaw)
        pts = square.copy()
        pts[-1] = (half, 0.0)
        xs = x + c * pts[:, 0] - s * pts[:, 1]
        ys = y + s * pts[:, 0] + c * pts[:, 1]
        body.set_data(xs, ys)
        heading.set_text(f"{title}  t = {t:.1f} s" if title else f"t = {t:.1f} s")
        return trail, body, heading

    anim = FuncAnimation(fig, frame, frames=len(idx), blit=False)
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}.", suffix=".gif", dir=path.parent)
    os.close(fd)
    try:
        anim.save(tmp, writer=PillowWriter(fps=fps), dpi=dpi)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    finally:
        plt.close(fig)
    return path
