"""Draw the topological graph (the paper's figure 4) over the rooms, to a PNG or SVG.

Rooms are drawn as pale rectangles with a node at their centre; each door is
an edge from room centre through the door's centre to the other room's
centre, labelled with the door's name; approach points are small dots.
Closed doors are dashed, locked ones dotted. An occupancy grid, when given, is
drawn underneath in grey.

Uses matplotlib's object API with the Agg canvas (no pyplot state), and
writes the file atomically.
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np

from homebot.errors import InputError
from homebot.fileio import atomic_write_bytes
from homebot.maps.grid import OccupancyGrid, rasterise
from homebot.maps.topo import TopoMap, topology_from_world
from homebot.world.model import DoorState, World

__all__ = ["draw_topology", "draw_world_topology"]

_STYLE = {DoorState.OPEN: "-", DoorState.CLOSED: "--", DoorState.LOCKED: ":"}


def draw_topology(
    topo: TopoMap,
    out: str | Path,
    *,
    grid: OccupancyGrid | None = None,
    title: str = "",
    dpi: int = 120,
) -> Path:
    """Draw ``topo`` to ``out`` (format from the suffix: ``.png``, ``.svg``, ``.pdf``).

    Args:
        topo: the topological map.
        out: the file to write; its folder must exist.
        grid: an occupancy grid drawn underneath, or ``None``.
        title: a title above the figure.
        dpi: resolution of raster output.

    Returns:
        The path written.

    Raises:
        InputError: when the folder does not exist or the suffix is not a known format.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Rectangle

    path = Path(out)
    fmt = path.suffix.lower().lstrip(".")
    if fmt not in ("png", "svg", "pdf"):
        raise InputError(
            str(path), f"unknown image format {path.suffix!r}", "use .png, .svg or .pdf"
        )
    if not path.parent.exists():
        raise InputError(str(path), "folder does not exist")

    fig = Figure(figsize=(8, 6))
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    if grid is not None:
        gb = grid.bounds
        shade = np.where(grid.occupied, 0.25, 1.0)
        if grid.unknown is not None:
            shade = np.where(grid.unknown, 0.7, shade)
        ax.imshow(
            shade,
            cmap="gray",
            vmin=0,
            vmax=1,
            origin="lower",
            extent=(gb.x1, gb.x2, gb.y1, gb.y2),
            interpolation="nearest",
        )
    for n in topo.nodes:
        r = n.rect
        ax.add_patch(
            Rectangle(
                (r.x1, r.y1),
                r.width,
                r.depth,
                facecolor="#dbe9f6",
                edgecolor="#6b8fb3",
                alpha=0.5 if grid is not None else 1.0,
            )
        )
    centres = {n.room: n.center for n in topo.nodes}
    for e in topo.edges:
        a, b = e.rooms
        xs = [centres[a][0], e.center[0], centres[b][0]]
        ys = [centres[a][1], e.center[1], centres[b][1]]
        ax.plot(xs, ys, _STYLE[e.state], color="#c0392b", linewidth=2, zorder=3)
        ax.plot(
            [p[0] for _, p in e.approach],
            [p[1] for _, p in e.approach],
            "o",
            color="#c0392b",
            markersize=3,
            zorder=4,
        )
        ax.annotate(
            e.door,
            e.center,
            fontsize=7,
            color="#7b241c",
            ha="center",
            va="bottom",
            xytext=(0, 4),
            textcoords="offset points",
            zorder=5,
        )
    for n in topo.nodes:
        ax.plot(*n.center, "o", markersize=12, color="#2e86c1", zorder=6)
        ax.annotate(
            n.room,
            n.center,
            fontsize=8,
            ha="center",
            va="top",
            weight="bold",
            zorder=7,
            xytext=(0, -9),
            textcoords="offset points",
            bbox={"boxstyle": "round,pad=0.2", "facecolor": "white", "edgecolor": "#2e86c1"},
        )
    ax.set_aspect("equal")
    ax.autoscale_view()
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title)
    fig.tight_layout()

    buf = io.BytesIO()
    fig.savefig(buf, format=fmt, dpi=dpi)
    atomic_write_bytes(path, buf.getvalue())
    return path


def draw_world_topology(
    world: World, out: str | Path, *, with_grid: bool = True, resolution: float = 0.05
) -> Path:
    """Figure 4 for a world: its topological map over its rasterised grid.

    This is what ``homebot map topo WORLD --out graph.png`` draws.
    """
    grid = rasterise(world, resolution) if with_grid else None
    return draw_topology(topology_from_world(world), out, grid=grid, title=world.name)
