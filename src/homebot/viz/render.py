"""Static pictures of a run: the map, rooms, doors, furniture, objects, the robot's path.

:func:`render_world` draws (matplotlib, Agg backend, no display needed) the
occupancy grid in grey, room outlines and names, doors coloured by state,
furniture rectangles and object dots with labels, people, the trajectory
coloured by plan step with failed steps marked by a red cross, and the last
laser scan. The PNG is written atomically (temporary file in the same folder,
then renamed). The figure is returned too, so that tests can look at its text
artists.
"""

from __future__ import annotations

import io
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from homebot.maps.grid import OccupancyGrid  # noqa: E402
from homebot.maps.rosmap import write_atomic  # noqa: E402
from homebot.sim.laser import LaserScan  # noqa: E402
from homebot.viz.runs import RunPaths, ScanRecord, read_run  # noqa: E402
from homebot.world.model import DoorState, World  # noqa: E402

__all__ = [
    "render_world",
    "render_trace",
    "trace_segments",
    "draw_world",
    "save_figure",
    "Segment",
    "NO_POSES",
]

NO_POSES = "this trace carries no robot poses (e.g. the symbolic backend): map only"
"""The note drawn on a picture of a trace without poses."""

Segment = tuple[str, Sequence[Sequence[float]]]
"""A labelled piece of trajectory: ``(label, [(t, x, y, yaw), ...])``."""

_DOOR_COLOURS = {
    DoorState.OPEN: "#2ca02c",
    DoorState.CLOSED: "#d62728",
    DoorState.LOCKED: "#7f0000",
}


def draw_world(
    ax: Any,
    world: World,
    grid: OccupancyGrid | None = None,
    *,
    labels: bool = True,
) -> None:
    """Draw the static scene (grid, rooms, doors, furniture, objects, people) on ``ax``.

    Without ``grid``, a world that keeps its map draws that map underneath.
    """
    if grid is None and world.grid_map is not None:
        grid = world.grid_map.grid
    if grid is not None:
        b = grid.bounds
        img = np.where(grid.occupied, 0.25, 1.0)
        if grid.unknown is not None:
            img = np.where(grid.unknown, 0.7, img)
        ax.imshow(
            img,
            cmap="gray",
            vmin=0.0,
            vmax=1.0,
            origin="lower",
            extent=(b.x1, b.x2, b.y1, b.y2),
            interpolation="nearest",
            zorder=0,
        )
    for room in world.rooms:
        r = room.rect
        if room.polygon:
            from matplotlib.patches import Polygon

            ax.add_patch(Polygon(room.polygon, fill=False, lw=1.0, ec="#555555", zorder=1))
        else:
            ax.add_patch(
                Rectangle(
                    (r.x1, r.y1), r.width, r.depth, fill=False, lw=1.0, ec="#555555", zorder=1
                )
            )
        if labels:
            ax.text(
                r.x1 + 0.1,
                r.y2 - 0.1,
                room.name,
                fontsize=7,
                va="top",
                ha="left",
                color="#333333",
                zorder=5,
            )
    for door in world.doors:
        r = door.rect
        ax.add_patch(
            Rectangle(
                (r.x1, r.y1), r.width, r.depth, color=_DOOR_COLOURS[door.state], alpha=0.8, zorder=2
            )
        )
        if labels:
            cx, cy = r.center
            ax.text(
                cx,
                cy,
                door.name,
                fontsize=4.5,
                ha="center",
                va="center",
                color="#1a4d1a",
                rotation=90 if r.depth > r.width else 0,
                zorder=5,
            )
    for loc in world.locations:
        r = loc.rect
        ax.add_patch(
            Rectangle((r.x1, r.y1), r.width, r.depth, color="#c8a165", alpha=0.9, zorder=2)
        )
        if labels:
            cx, cy = r.center
            ax.text(cx, cy, loc.name, fontsize=5, ha="center", va="center", zorder=5)
    for obj in world.objects:
        try:
            loc = world.location(obj.location)
        except Exception:  # noqa: BLE001 - an object on an unknown location is not drawn
            continue
        cx, cy = loc.rect.center
        x, y = cx + obj.offset[0], cy + obj.offset[1]
        ax.plot([x], [y], "o", ms=3, color="#1f77b4", zorder=6)
        if labels:
            ax.text(
                x, y - 0.12, obj.name, fontsize=4, ha="center", va="top", color="#1f77b4", zorder=6
            )
    for person in world.people:
        p = person.pose
        ax.add_patch(Circle((p.x, p.y), 0.25, color="#9467bd", alpha=0.8, zorder=6))
        ax.plot(
            [p.x, p.x + 0.35 * math.cos(p.yaw)],
            [p.y, p.y + 0.35 * math.sin(p.yaw)],
            color="#9467bd",
            lw=1.0,
            zorder=6,
        )
        if labels:
            ax.text(
                p.x, p.y + 0.32, person.name, fontsize=6, ha="center", color="#5b2c83", zorder=6
            )


def _draw_robot(ax: Any, x: float, y: float, yaw: float, size: float = 0.5) -> None:
    c, s = math.cos(yaw), math.sin(yaw)
    h = size / 2.0
    corners = np.array([[h, h], [-h, h], [-h, -h], [h, -h], [h, h]])
    xs = x + c * corners[:, 0] - s * corners[:, 1]
    ys = y + s * corners[:, 0] + c * corners[:, 1]
    ax.plot(xs, ys, color="black", lw=1.0, zorder=8)
    ax.plot([x, x + h * c], [y, y + h * s], color="black", lw=1.2, zorder=8)


def save_figure(fig: Figure, out: str | Path, dpi: int = 150) -> Path:
    """Write ``fig`` as a PNG atomically and return the path."""
    path = Path(out)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    write_atomic(path, buf.getvalue())
    return path


def render_world(
    world: World,
    grid: OccupancyGrid | None = None,
    *,
    trajectory_segments: Sequence[Segment] | None = None,
    failed: Sequence[str] | None = None,
    scan: LaserScan | ScanRecord | None = None,
    robot: tuple[float, float, float] | None = None,
    title: str = "",
    note: str = "",
    out: str | Path | None = None,
    size: tuple[float, float] = (10.0, 6.5),
    dpi: int = 150,
) -> Figure:
    """Draw a world and a run, and write it as a PNG when ``out`` is given.

    Args:
        world: the world (its truth, or what a belief says).
        grid: an occupancy grid to draw underneath, or ``None``.
        trajectory_segments: the robot's path, one ``(label, samples)`` per plan step
            (samples are ``(t, x, y, yaw)``), each in its own colour with its label
            in the legend.
        failed: labels of the steps that failed (a red cross at their end).
        scan: a laser scan to draw (hit points and rays), live or from a trace.
        robot: the robot's pose ``(x, y, yaw)`` to draw; default: the end of the last
            segment, or the world's start pose.
        title: a title.
        note: a remark written in the lower left corner of the map.
        out: PNG path, written atomically.
        size: figure size in inches.
        dpi: resolution.

    Returns:
        The matplotlib figure (close it with ``matplotlib.pyplot.close``).
    """
    fig, ax = plt.subplots(figsize=size)
    draw_world(ax, world, grid)
    segs = list(trajectory_segments or [])
    failed_set = set(failed or [])
    cmap = plt.get_cmap("tab10")
    for i, (label, samples) in enumerate(segs):
        pts = np.asarray(samples, dtype=np.float64)
        if pts.size == 0:
            continue
        colour = cmap(i % 10)
        style = "-" if pts.shape[0] > 1 else "o"
        ax.plot(pts[:, 1], pts[:, 2], style, ms=4, lw=1.6, color=colour, label=label, zorder=7)
        if label in failed_set:
            ax.plot([pts[-1, 1]], [pts[-1, 2]], "x", ms=12, mew=2.5, color="red", zorder=9)
            ax.text(
                pts[-1, 1],
                pts[-1, 2] + 0.2,
                f"failed: {label}",
                fontsize=6,
                color="red",
                ha="center",
                zorder=9,
            )
    if scan is not None:
        hits = scan.hits()
        if hits.shape[0]:
            step = max(1, hits.shape[0] // 120)
            for hx, hy in hits[::step]:
                ax.plot(
                    [scan.pose.x, hx],
                    [scan.pose.y, hy],
                    color="#ff7f0e",
                    lw=0.2,
                    alpha=0.4,
                    zorder=3,
                )
            ax.plot(hits[:, 0], hits[:, 1], ".", ms=1.5, color="#ff7f0e", zorder=4, label="laser")
    if robot is None:
        if segs and len(segs[-1][1]):
            last = segs[-1][1][-1]
            robot = (float(last[1]), float(last[2]), float(last[3]))
        else:
            robot = (world.robot_pose.x, world.robot_pose.y, world.robot_pose.yaw)
    _draw_robot(ax, *robot)
    if note:
        ax.text(
            0.01,
            0.01,
            note,
            transform=ax.transAxes,
            fontsize=7,
            ha="left",
            va="bottom",
            color="#7f0000",
            bbox={"fc": "white", "ec": "#7f0000", "alpha": 0.85},
            zorder=10,
        )
    b = world.bounds
    ax.set_xlim(b.x1 - 0.3, b.x2 + 0.3)
    ax.set_ylim(b.y1 - 0.3, b.y2 + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title or world.name)
    if segs or scan is not None:
        # below the map, in columns: action strings are long, and the map keeps its width
        n = len(segs) + (scan is not None)
        rows = math.ceil(n / 3)
        fig.legend(loc="lower center", ncol=3, fontsize=6, framealpha=0.8)
        fig.tight_layout(rect=(0.0, min(0.45, 0.03 + 0.032 * rows), 1.0, 1.0))
    else:
        fig.tight_layout()
    if out is not None:
        save_figure(fig, out, dpi)
    return fig


def trace_segments(run: RunPaths) -> tuple[list[Segment], list[str]]:
    """The trajectory segments (one per step, labelled) and the labels of failed steps.

    A step without poses is drawn only when it failed: as a point where the robot
    was, so that the failure can be marked.
    """
    segs: list[Segment] = []
    failed: list[str] = []
    last: tuple[float, float, float, float] | None = None
    for step in run.steps:
        samples: Sequence[Sequence[float]] = step.samples
        if not samples and step.failed and last is not None:
            samples = [last]
        if step.samples:
            last = step.samples[-1]
        if not samples:
            continue
        segs.append((step.label, samples))
        if step.failed:
            failed.append(step.label)
    return segs, failed


def render_trace(
    world: World,
    trace: dict[str, Any],
    out: str | Path,
    *,
    grid: OccupancyGrid | None = None,
    size: tuple[float, float] = (10.0, 6.5),
    dpi: int = 150,
) -> Path:
    """Draw a run from its JSON trace as a PNG (``homebot run ... --render run.png``).

    The map (rooms, doors, furniture and objects labelled), the robot's path
    coloured by plan step (from the ``action_end`` events' poses, see
    :func:`homebot.viz.runs.read_run`), failed steps marked with a red cross, and
    the last laser scan the trace carries. A trace without poses (the symbolic
    backend) gives the map with a note saying so.

    Args:
        world: the world the run started in.
        trace: the trace dict (``Trace.to_json()``, the CLI's ``--json``).
        out: PNG path, written atomically.
        grid: an occupancy grid to draw underneath (default: none, the world's shapes).
        size: figure size in inches.
        dpi: resolution.

    Returns:
        The path written.

    Raises:
        InputError: the trace is malformed (names the event and key).
    """
    run = read_run(trace)
    segs, failed = trace_segments(run)
    fig = render_world(
        world,
        grid,
        trajectory_segments=segs,
        failed=failed,
        scan=run.scan,
        title=run.title,
        note="" if run.has_poses else NO_POSES,
        size=size,
        dpi=dpi,
    )
    try:
        save_figure(fig, out, dpi)
    finally:
        plt.close(fig)
    return Path(out)
