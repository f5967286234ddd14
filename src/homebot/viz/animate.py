"""Animated replays: a trajectory over the map, written as a GIF.

The static scene (:func:`homebot.viz.render.draw_world`: rooms, doors,
furniture, labels, the legend) is rendered **once**; each frame restores that
picture and draws only what moves (the trail, the robot's square, the time,
failure crosses, the last scan), the way matplotlib's blitting does, so a
frame costs a few milliseconds instead of a full redraw of hundreds of labels.
Frames are sampled evenly in sim time, at most ``max_frames``. The GIF is
written by Pillow to a temporary file in the target folder, then renamed into
place."""

from __future__ import annotations

import io
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.artist import Artist  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from PIL import Image  # noqa: E402

from homebot.fileio import atomic_write_bytes
from homebot.maps.grid import OccupancyGrid  # noqa: E402
from homebot.viz.render import NO_POSES, draw_world, trace_segments  # noqa: E402
from homebot.viz.runs import read_run  # noqa: E402
from homebot.world.model import World  # noqa: E402

__all__ = ["animate_run", "animate_trace"]

_SQUARE = np.array([[1, 1], [-1, 1], [-1, -1], [1, -1], [1, 1], [0, 0], [1, 0]], dtype=np.float64)
"""The robot's outline (a square with a heading tick), in half-sizes."""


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
    fig, ax = plt.subplots(figsize=size, dpi=dpi)
    draw_world(ax, world, grid, labels=True)
    b = world.bounds
    ax.set_xlim(b.x1 - 0.3, b.x2 + 0.3)
    ax.set_ylim(b.y1 - 0.3, b.y2 + 0.3)
    ax.set_aspect("equal")
    (trail,) = ax.plot([], [], "-", color="#1f77b4", lw=1.5, zorder=7)
    (body,) = ax.plot([], [], "-", color="black", lw=1.2, zorder=8)
    heading = ax.set_title(" ")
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

    return _save_gif(_frames(fig, frame, len(idx)), fig, out, fps)


def _frames(fig: Figure, frame: Callable[[int], tuple[Artist, ...]], n: int) -> list[Image.Image]:
    """Render ``n`` frames: the static figure once, then only ``frame(k)``'s artists on it."""
    try:
        moving = frame(0)
        for a in moving:
            a.set_animated(True)  # left out of the static picture
        canvas = fig.canvas
        canvas.draw()
        background = canvas.copy_from_bbox(fig.bbox)  # type: ignore[attr-defined]
        images: list[Image.Image] = []
        for k in range(n):
            canvas.restore_region(background)  # type: ignore[attr-defined]
            for a in frame(k):
                a.axes.draw_artist(a) if a.axes is not None else fig.draw_artist(a)
            rgba = np.asarray(canvas.buffer_rgba())  # type: ignore[attr-defined]
            images.append(Image.fromarray(rgba[:, :, :3].copy()))
        return images
    except BaseException:
        plt.close(fig)
        raise


def _save_gif(images: list[Image.Image], fig: Figure, out: str | Path, fps: int) -> Path:
    """Write the frames as a looping GIF atomically (temporary file in the folder, then rename)."""
    plt.close(fig)
    path = Path(out)
    path.parent.mkdir(parents=True, exist_ok=True)
    buf = io.BytesIO()
    images[0].save(
        buf,
        format="GIF",
        save_all=True,
        append_images=images[1:],
        duration=max(1, round(1000 / max(fps, 1))),
        loop=0,
    )
    atomic_write_bytes(path, buf.getvalue())
    return path


def animate_trace(
    world: World,
    trace: dict[str, Any],
    out: str | Path,
    *,
    grid: OccupancyGrid | None = None,
    fps: int = 10,
    max_frames: int = 120,
    size: tuple[float, float] = (8.0, 5.2),
    dpi: int = 80,
) -> Path:
    """Replay a run from its JSON trace as a GIF (``homebot run ... --animate run.gif``).

    Frames are evenly spaced in sim time over the poses the trace carries (at most
    ``max_frames``); the trail is coloured by plan step, the current step is in
    the title, a failed step gets a red cross once it has ended, and the trace's
    last laser scan appears on the last frame. A trace without poses gives a
    one-frame GIF of the map with a note saying so.

    Args:
        world: the world the run started in.
        trace: the trace dict (``Trace.to_json()``, the CLI's ``--json``).
        out: GIF path, written atomically.
        grid: an occupancy grid to draw underneath.
        fps: frames per second of the GIF.
        max_frames: at most this many frames.
        size: figure size in inches.
        dpi: resolution.

    Returns:
        The path written.

    Raises:
        InputError: the trace is malformed (names the event and key).
    """
    run = read_run(trace)
    segs, failed = trace_segments(run)
    fig, ax = plt.subplots(figsize=size, dpi=dpi)
    draw_world(ax, world, grid, labels=True)
    b = world.bounds
    ax.set_xlim(b.x1 - 0.3, b.x2 + 0.3)
    ax.set_ylim(b.y1 - 0.3, b.y2 + 0.3)
    ax.set_aspect("equal")
    fig.suptitle(run.title, fontsize=8)
    heading = ax.set_title(" ", fontsize=7)
    if not run.has_poses:
        ax.text(0.01, 0.01, NO_POSES, transform=ax.transAxes, fontsize=7, color="#7f0000")
        fig.tight_layout()
        return _save_gif(_frames(fig, lambda k: (), 1), fig, out, fps)
    cmap = plt.get_cmap("tab10")
    arrays = [np.asarray(pts, dtype=np.float64).reshape(-1, 4) for _, pts in segs]
    lines = [
        ax.plot([], [], "-", color=cmap(i % 10), lw=1.5, label=label, zorder=7)[0]
        for i, (label, _) in enumerate(segs)
    ]
    crosses = [
        ax.plot([], [], "x", ms=10, mew=2.0, color="red", zorder=9)[0] for _ in range(len(segs))
    ]
    fig.legend(loc="lower center", ncol=3, fontsize=5, framealpha=0.8)
    (body,) = ax.plot([], [], "-", color="black", lw=1.2, zorder=8)
    (laser,) = ax.plot([], [], ".", ms=1.5, color="#ff7f0e", zorder=4)
    allpts = run.samples()
    t0, t1 = float(allpts[0, 0]), float(allpts[-1, 0])
    n = max(1, min(max_frames, allpts.shape[0]))
    times = np.linspace(t0, t1, n)
    failed_set = set(failed)
    hits = run.scan.hits() if run.scan is not None else np.zeros((0, 2))

    def frame(k: int) -> tuple[Artist, ...]:
        now = float(times[k])
        current = ""
        for (label, _), pts, line, cross in zip(segs, arrays, lines, crosses, strict=True):
            shown = pts[pts[:, 0] <= now + 1e-9]
            line.set_data(shown[:, 1], shown[:, 2])
            if shown.shape[0]:
                current = label
            if label in failed_set and shown.shape[0] == pts.shape[0]:
                cross.set_data([pts[-1, 1]], [pts[-1, 2]])
        i = max(0, int(np.searchsorted(allpts[:, 0], now, side="right")) - 1)
        _, x, y, yaw = allpts[i]
        c, s = math.cos(yaw), math.sin(yaw)
        pts = _SQUARE * 0.25
        body.set_data(x + c * pts[:, 0] - s * pts[:, 1], y + s * pts[:, 0] + c * pts[:, 1])
        if k == n - 1 and hits.shape[0]:
            laser.set_data(hits[:, 0], hits[:, 1])
        heading.set_text(f"t = {now:.1f} s  {current}")
        return (*lines, *crosses, body, laser, heading)

    rows = math.ceil(len(segs) / 3)
    fig.tight_layout(rect=(0.0, min(0.45, 0.03 + 0.035 * rows), 1.0, 1.0))  # legend below
    return _save_gif(_frames(fig, frame, n), fig, out, fps)
