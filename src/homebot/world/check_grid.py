"""Where a world's semantic map and its occupancy grid disagree (worlds that keep a map).

:func:`grid_problems` lists, with coordinates, every disagreement that would
make the simulated robot live in another house than the one drawn: a door on
a solid wall of the map (or narrower there than the robot can pass), a room
with no free cell, furniture standing in free space (no obstacle of the map
within two cells of its footprint), the robot or a person on an occupied cell.
:func:`homebot.world.check.check_world` includes them.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np

from homebot.world.check import Problem
from homebot.world.model import Door, Rect, World

__all__ = ["grid_problems", "door_clear_width", "PASSABLE_WIDTH"]


def _passable() -> float:
    from homebot.robot.spec import DEFAULT_SPEC

    return round(2.0 * (DEFAULT_SPEC.base.circumscribed_radius + 0.025), 2)


#: Clear width (m) the Kejia base needs through a door: its circumscribed radius plus
#: half a cell of costmap inflation, on both sides.
PASSABLE_WIDTH = _passable()


def door_clear_width(free: np.ndarray, grid: object, door: Door) -> tuple[float, float]:
    """``(clear width, fraction of blocked cells)`` along a door's line on the grid.

    The door's line runs through its rectangle's centre along its long side; the
    clear width is the free run through the centre (0 when the centre is blocked).
    """
    from homebot.maps.grid import OccupancyGrid

    assert isinstance(grid, OccupancyGrid)
    r = door.rect
    cx, cy = r.center
    along_y = r.depth >= r.width
    half = (r.depth if along_y else r.width) / 2.0
    res = grid.resolution
    n = max(1, int(math.ceil(half / res)))
    s = np.arange(-n, n + 1) * res
    reach = int(math.ceil(3 * half / res)) + 2
    t = np.arange(-reach, reach + 1) * res
    xs = np.full(t.shape, cx) if along_y else cx + t
    ys = cy + t if along_y else np.full(t.shape, cy)
    rows, cols = grid.world_to_cells(xs, ys)
    inside = (rows >= 0) & (cols >= 0) & (rows < grid.rows) & (cols < grid.cols)
    line = np.zeros(t.shape, dtype=bool)
    line[inside] = free[rows[inside], cols[inside]]
    blocked_fraction = 1.0 - float(line[reach - n + 0 : reach + n + 1].mean()) if s.size else 0.0
    if not line[reach]:
        return 0.0, blocked_fraction
    left = np.cumprod(line[:reach][::-1]).sum()
    right = np.cumprod(line[reach + 1 :]).sum()
    return float((left + right + 1) * res), blocked_fraction


def _cells(grid: object, rect: Rect) -> tuple[slice, slice]:
    from homebot.maps.grid import OccupancyGrid

    assert isinstance(grid, OccupancyGrid)
    return grid.rect_slices(rect)


def grid_problems(world: World) -> list[Problem]:
    """Every disagreement between ``world``'s semantic map and its grid (``[]`` without one)."""
    if world.grid_map is None:
        return []
    return list(_problems(world))


def _problems(world: World) -> Iterator[Problem]:
    assert world.grid_map is not None
    grid = world.grid_map.grid
    res = grid.resolution
    free = ~np.asarray(grid.blocked, dtype=bool)
    occupied = np.asarray(grid.occupied, dtype=bool)
    for door in world.doors:
        cx, cy = door.rect.center
        width, blocked = door_clear_width(free, grid, door)
        at = f"at ({cx:.2f}, {cy:.2f})"
        if blocked > 0.5:
            yield Problem(
                f"door {door.name}",
                f"lies on a wall of the map {at}: {blocked:.0%} of its line is occupied",
            )
        elif width + 1e-9 < PASSABLE_WIDTH:
            yield Problem(
                f"door {door.name}",
                f"is {width:.2f} m clear on the map {at}; the robot needs {PASSABLE_WIDTH:.2f} m",
            )
    for room in world.rooms:
        rs, cs = _cells(grid, room.rect)
        cells = free[rs, cs]
        if room.polygon and cells.any():
            rr, cc = np.nonzero(cells)
            pts = [grid.cell_to_world(float(r + rs.start), float(c + cs.start))
                   for r, c in zip(rr[:: max(1, rr.size // 400)], cc[:: max(1, cc.size // 400)],
                                   strict=True)]  # fmt: skip
            has_free = any(room.contains(x, y) for x, y in pts)
        else:
            has_free = bool(cells.any())
        if not has_free:
            r = room.rect
            yield Problem(
                f"room {room.name}",
                f"has no free cell on the map ({r.x1:.2f}, {r.y1:.2f}, {r.x2:.2f}, {r.y2:.2f})",
            )
    grow = 2 * res
    for loc in world.locations:
        r = loc.rect
        rs, cs = _cells(grid, Rect(r.x1 - grow, r.y1 - grow, r.x2 + grow, r.y2 + grow))
        if not occupied[rs, cs].any():
            yield Problem(
                f"location {loc.name}",
                f"stands in free space on the map ({r.x1:.2f}, {r.y1:.2f}, {r.x2:.2f}, {r.y2:.2f}):"
                " no obstacle within two cells of its footprint",
            )
    spots = [("robot", world.robot_pose.x, world.robot_pose.y)]
    spots += [(f"person {p.name}", p.pose.x, p.pose.y) for p in world.people]
    for where, x, y in spots:
        if not grid.is_free(x, y):
            yield Problem(where, f"stands on an occupied cell of the map at ({x:.2f}, {y:.2f})")
