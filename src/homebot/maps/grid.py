"""The occupancy grid: rasterised from a world, read from and written to ROS map_server files.

Row 0 of :attr:`OccupancyGrid.occupied` is the *lowest* y, so ``occupied[row, col]``
reads like a map with y up; the PGM image (top row = highest y) is flipped on
load and save, as ROS map_server does. ``origin`` is the map-frame pose of the
lower-left corner of cell ``(0, 0)``.

>>> from homebot.world.model import Rect, Room, World, Pose, CategoryTree, Category
>>> w = World("box", (Room("r", Rect(0, 0, 2, 1)),), (), (), (), (), "r", Pose(1, 0.5),
...           CategoryTree((Category("object", None),)))
>>> g = rasterise(w, 0.1)
>>> g.occupied[g.world_to_cell(1.0, 0.5)], g.occupied[g.world_to_cell(0.0, 0.5)]
(np.False_, np.True_)
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from homebot.errors import InputError
from homebot.limits import check_grid_cells
from homebot.maps.rosmap import MapMeta, pgm_bytes, read_image, read_map_yaml, write_atomic
from homebot.world.model import Door, DoorState, Rect, World

__all__ = [
    "OccupancyGrid",
    "rasterise",
    "draw_grid",
    "door_opening",
    "resample",
    "load_map",
    "save_map",
    "FREE_PIXEL",
    "OCCUPIED_PIXEL",
    "UNKNOWN_PIXEL",
]

FREE_PIXEL = 254
"""PGM value of a free cell (as map_saver writes it)."""
OCCUPIED_PIXEL = 0
"""PGM value of an occupied cell."""
UNKNOWN_PIXEL = 205
"""PGM value of an unknown cell."""


@dataclass(frozen=True, eq=False)
class OccupancyGrid:
    """A 2D occupancy grid in the map frame.

    The arrays are copied and made read-only, so a grid is a value; derive a
    changed one with :meth:`with_occupied`.

    Attributes:
        occupied: bool array ``(rows, cols)``; row 0 is the lowest y.
        resolution: metres per cell.
        origin: ``(x, y, yaw)`` of the lower-left corner of cell ``(0, 0)``.
        unknown: bool mask of unknown cells, or ``None`` when everything is known.
    """

    occupied: np.ndarray
    resolution: float
    origin: tuple[float, float, float] = (0.0, 0.0, 0.0)
    unknown: np.ndarray | None = None
    _cos: float = field(init=False, repr=False)
    _sin: float = field(init=False, repr=False)

    def __post_init__(self) -> None:
        occ = np.array(self.occupied, dtype=bool)
        if occ.ndim != 2 or occ.size == 0:
            raise InputError(
                "OccupancyGrid.occupied", f"expected a non-empty 2D array, got shape {occ.shape}"
            )
        if not (math.isfinite(self.resolution) and self.resolution > 0):
            raise InputError("OccupancyGrid.resolution", f"must be positive, got {self.resolution}")
        occ.flags.writeable = False
        object.__setattr__(self, "occupied", occ)
        if self.unknown is not None:
            unk = np.array(self.unknown, dtype=bool)
            if unk.shape != occ.shape:
                raise InputError(
                    "OccupancyGrid.unknown", f"shape {unk.shape} differs from occupied {occ.shape}"
                )
            unk.flags.writeable = False
            object.__setattr__(self, "unknown", unk)
        ox, oy, oyaw = (float(v) for v in self.origin)
        object.__setattr__(self, "origin", (ox, oy, oyaw))
        object.__setattr__(self, "_cos", math.cos(oyaw))
        object.__setattr__(self, "_sin", math.sin(oyaw))

    # ---- geometry -------------------------------------------------------
    @property
    def rows(self) -> int:
        """Number of rows (cells along y)."""
        return int(self.occupied.shape[0])

    @property
    def cols(self) -> int:
        """Number of columns (cells along x)."""
        return int(self.occupied.shape[1])

    @property
    def bounds(self) -> Rect:
        """The map-frame rectangle covered by the grid (axis-aligned when origin yaw is 0)."""
        ox, oy, _ = self.origin
        return Rect(ox, oy, ox + self.cols * self.resolution, oy + self.rows * self.resolution)

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """The ``(row, col)`` of the cell containing map point ``(x, y)`` (may be out of range)."""
        dx, dy = x - self.origin[0], y - self.origin[1]
        gx = self._cos * dx + self._sin * dy
        gy = -self._sin * dx + self._cos * dy
        return (math.floor(gy / self.resolution), math.floor(gx / self.resolution))

    def world_to_cells(self, xs: np.ndarray, ys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Vectorised :meth:`world_to_cell`: integer arrays ``(rows, cols)``."""
        dx = np.asarray(xs, dtype=np.float64) - self.origin[0]
        dy = np.asarray(ys, dtype=np.float64) - self.origin[1]
        gx = self._cos * dx + self._sin * dy
        gy = -self._sin * dx + self._cos * dy
        inv = 1.0 / self.resolution
        return (np.floor(gy * inv).astype(np.intp), np.floor(gx * inv).astype(np.intp))

    def cell_to_world(self, row: float, col: float) -> tuple[float, float]:
        """The map-frame centre of cell ``(row, col)`` (fractional cells give points between)."""
        gx, gy = (col + 0.5) * self.resolution, (row + 0.5) * self.resolution
        return (
            self.origin[0] + self._cos * gx - self._sin * gy,
            self.origin[1] + self._sin * gx + self._cos * gy,
        )

    def in_bounds(self, row: int, col: int) -> bool:
        """True when ``(row, col)`` is a cell of the grid."""
        return 0 <= row < self.rows and 0 <= col < self.cols

    def is_free(self, x: float, y: float) -> bool:
        """True when the point lies in a known, unoccupied cell (outside the grid is not free)."""
        r, c = self.world_to_cell(x, y)
        if not self.in_bounds(r, c):
            return False
        if self.unknown is not None and self.unknown[r, c]:
            return False
        return not bool(self.occupied[r, c])

    @property
    def blocked(self) -> np.ndarray:
        """Cells a robot may not enter: occupied or unknown."""
        if self.unknown is None:
            return self.occupied
        out: np.ndarray = self.occupied | self.unknown
        return out

    def with_occupied(self, occupied: np.ndarray) -> OccupancyGrid:
        """A grid with the same geometry and unknown mask but other occupancy."""
        return OccupancyGrid(occupied, self.resolution, self.origin, self.unknown)

    def rect_slices(self, rect: Rect) -> tuple[slice, slice]:
        """Row and column slices of the cells whose centres lie in ``rect`` (origin yaw 0)."""
        ox, oy, _ = self.origin
        res = self.resolution
        r0 = max(0, math.ceil((rect.y1 - oy) / res - 0.5 - 1e-9))
        r1 = min(self.rows - 1, math.floor((rect.y2 - oy) / res - 0.5 + 1e-9))
        c0 = max(0, math.ceil((rect.x1 - ox) / res - 0.5 - 1e-9))
        c1 = min(self.cols - 1, math.floor((rect.x2 - ox) / res - 0.5 + 1e-9))
        return slice(r0, max(r0, r1 + 1)), slice(c0, max(c0, c1 + 1))


# ---- rasterising a world ------------------------------------------------


def door_opening(door: Door, wall_thickness: float = 0.1, margin: float = 0.05) -> Rect:
    """The rectangle a door occupies in the wall: its rect grown across the wall.

    The long side of the door rect runs along the wall; the short side is grown
    to at least the wall thickness plus ``2 * margin``, so that an open door cuts
    cleanly through the wall band whatever thickness the door rect was drawn
    with (use ``margin=0`` for the leaf of a closed door).
    """
    r = door.rect
    half = wall_thickness / 2.0 + margin
    cx, cy = r.center
    if r.width >= r.depth:  # wall runs along x
        return Rect(r.x1, min(r.y1, cy - half), r.x2, max(r.y2, cy + half))
    return Rect(min(r.x1, cx - half), r.y1, max(r.x2, cx + half), r.y2)


_RASTER_CACHE: OrderedDict[tuple[World, float, float, bool], OccupancyGrid] = OrderedDict()
_RASTER_CACHE_SIZE = 16


def rasterise(
    world: World,
    resolution: float = 0.05,
    *,
    wall_thickness: float = 0.1,
    include_furniture: bool = True,
) -> OccupancyGrid:
    """Draw a world as an occupancy grid (remembered for the last few worlds).

    A grid is a value (read-only arrays) and a function of the world's value, so
    the last :data:`_RASTER_CACHE_SIZE` results are kept, keyed by the world (by
    value: an equal world from another file or episode hits too). Batch runs
    build a body per episode on the same few worlds; this saves them drawing the
    same walls again (~1.4 ms a grid). See :func:`draw_grid` for the drawing.
    """
    try:
        key = (world, float(resolution), float(wall_thickness), bool(include_furniture))
        hit = _RASTER_CACHE.get(key)
    except TypeError:  # an unhashable world (never built by homebot's loaders): no cache
        return draw_grid(world, resolution, wall_thickness=wall_thickness,
                         include_furniture=include_furniture)  # fmt: skip
    if hit is not None:
        _RASTER_CACHE.move_to_end(key)
        return hit
    grid = draw_grid(
        world, resolution, wall_thickness=wall_thickness, include_furniture=include_furniture
    )
    _RASTER_CACHE[key] = grid
    if len(_RASTER_CACHE) > _RASTER_CACHE_SIZE:
        _RASTER_CACHE.popitem(last=False)
    return grid


def draw_grid(
    world: World,
    resolution: float = 0.05,
    *,
    wall_thickness: float = 0.1,
    include_furniture: bool = True,
) -> OccupancyGrid:
    """Draw a world as an occupancy grid.

    Every room rectangle's boundary is a wall band of ``wall_thickness`` centred on
    the boundary (never thinner than one cell), except where a door crosses it; a
    closed or locked door is drawn occupied; furniture footprints are occupied when
    ``include_furniture``; everything outside all rooms is occupied. People are not
    drawn (they move; see the dynamic layer of :mod:`homebot.nav.costmap`).

    Args:
        world: the world.
        resolution: metres per cell.
        wall_thickness: thickness of the walls.
        include_furniture: whether furniture is drawn.

    Returns:
        A grid covering the world's bounds plus a margin of one wall thickness and a cell.
    """
    if not (math.isfinite(resolution) and resolution > 0):
        raise InputError("rasterise: resolution", f"must be positive, got {resolution}")
    if world.grid_map is not None:
        return _draw_on_map(world, resolution, wall_thickness, include_furniture)
    if not world.rooms:
        raise InputError(
            f"world {world.name!r}: rooms", "a world with no rooms cannot be rasterised"
        )
    b = world.bounds
    pad = wall_thickness + resolution
    check_grid_cells(
        (b.depth + 2 * pad) / resolution + 2,
        (b.width + 2 * pad) / resolution + 2,
        f"world {world.name!r} at resolution {resolution:g}",
    )
    ox = math.floor((b.x1 - pad) / resolution) * resolution
    oy = math.floor((b.y1 - pad) / resolution) * resolution
    cols = math.ceil((b.x2 + pad - ox) / resolution)
    rows = math.ceil((b.y2 + pad - oy) / resolution)
    xs = ox + (np.arange(cols) + 0.5) * resolution
    ys = oy + (np.arange(rows) + 0.5) * resolution
    occ = np.ones((rows, cols), dtype=bool)
    geo = OccupancyGrid(occ, resolution, (ox, oy, 0.0))
    half = max(wall_thickness, resolution) / 2.0 + 1e-9

    for room in world.rooms:
        rs, cs = geo.rect_slices(room.rect)
        occ[rs, cs] = False
    wall = np.zeros_like(occ)
    for room in world.rooms:
        r = room.rect
        in_x = (xs >= r.x1 - half) & (xs <= r.x2 + half)
        in_y = (ys >= r.y1 - half) & (ys <= r.y2 + half)
        for yw in (r.y1, r.y2):
            wall[np.ix_(np.abs(ys - yw) <= half, in_x)] = True
        for xw in (r.x1, r.x2):
            wall[np.ix_(in_y, np.abs(xs - xw) <= half)] = True
    thick = max(wall_thickness, resolution)
    for door in world.doors:
        if door.state is DoorState.OPEN:
            rs, cs = geo.rect_slices(door_opening(door, thick))
            wall[rs, cs] = False
            occ[rs, cs] = False
    for door in world.doors:  # closed leaves last, so an open neighbour cannot clear them
        if door.state is not DoorState.OPEN:
            rs, cs = geo.rect_slices(door_opening(door, thick, margin=0.0))
            wall[rs, cs] = True
    occ |= wall
    if include_furniture:
        for loc in world.locations:
            rs, cs = geo.rect_slices(loc.rect)
            occ[rs, cs] = True
    return OccupancyGrid(occ, resolution, (ox, oy, 0.0))


def resample(grid: OccupancyGrid, resolution: float) -> OccupancyGrid:
    """``grid`` on cells of ``resolution`` (nearest cell; the same grid when equal)."""
    if abs(grid.resolution - resolution) < 1e-9:
        return grid
    ox, oy, yaw = grid.origin
    cols = max(1, int(round(grid.cols * grid.resolution / resolution)))
    rows = max(1, int(round(grid.rows * grid.resolution / resolution)))
    rr = np.minimum(
        ((np.arange(rows) + 0.5) * resolution / grid.resolution).astype(int), grid.rows - 1
    )
    cc = np.minimum(
        ((np.arange(cols) + 0.5) * resolution / grid.resolution).astype(int), grid.cols - 1
    )
    unk = None if grid.unknown is None else grid.unknown[np.ix_(rr, cc)]
    return OccupancyGrid(grid.occupied[np.ix_(rr, cc)], resolution, (ox, oy, yaw), unk)


def _draw_on_map(
    world: World, resolution: float, wall_thickness: float, include_furniture: bool
) -> OccupancyGrid:
    """A world that keeps a map: the map's blocked cells, closed door leaves and furniture on top.

    The map is the truth of walls and of what nobody drew: no wall is drawn from
    the rooms and an open door cuts nothing (a door drawn on a solid wall stays
    shut; :func:`homebot.world.check_grid.grid_problems` reports it).
    """
    assert world.grid_map is not None
    base = resample(world.grid_map.grid, resolution)
    occ = np.array(base.blocked, dtype=bool)
    thick = max(wall_thickness, resolution)
    for door in world.doors:
        if door.state is not DoorState.OPEN:
            rs, cs = base.rect_slices(door_opening(door, thick, margin=0.0))
            occ[rs, cs] = True
    if include_furniture:
        for loc in world.locations:
            rs, cs = base.rect_slices(loc.rect)
            occ[rs, cs] = True
    return OccupancyGrid(occ, resolution, base.origin)


# ---- ROS map_server files ---------------------------------------------------


def _grid_from_pixels(meta: MapMeta, pixels: np.ndarray) -> OccupancyGrid:
    prob = pixels / 255.0 if meta.negate else (255.0 - pixels) / 255.0
    if meta.mode == "raw":
        occupied = pixels >= 100  # raw: the value is the occupancy percentage
        unknown = pixels > 100
        occupied &= ~unknown
    else:
        occupied = prob > meta.occupied_thresh
        unknown = ~occupied & ~(prob < meta.free_thresh)
    occupied, unknown = occupied[::-1], unknown[::-1]
    return OccupancyGrid(occupied, meta.resolution, meta.origin, unknown if unknown.any() else None)


def load_map(yaml_path: str | Path) -> OccupancyGrid:
    """Load a ROS map_server map (YAML + PGM/PNG), as saved by gmapping or slam_toolbox.

    Honours ``negate``, ``occupied_thresh`` and ``free_thresh``: with
    ``p = (255 - v) / 255`` (or ``v / 255`` when negated) a pixel is occupied when
    ``p > occupied_thresh``, free when ``p < free_thresh``, unknown otherwise.
    ``scale`` mode is read as trinary (a grid has no partial occupancy).

    Raises:
        InputError: naming the YAML file and field, or the image and header part.
    """
    meta = read_map_yaml(yaml_path)
    pixels = read_image(meta.image)
    return _grid_from_pixels(meta, pixels)


def save_map(grid: OccupancyGrid, yaml_path: str | Path) -> None:
    """Write ``grid`` as ROS map_server files: ``NAME.yaml`` and ``NAME.pgm`` beside it.

    Free cells are 254, occupied 0, unknown 205 (map_saver's values); the YAML says
    ``mode: trinary``, ``negate: 0``, ``occupied_thresh: 0.65``, ``free_thresh: 0.196``.
    Both files are written atomically (temporary file, then rename).
    """
    yp = Path(yaml_path)
    pgm = yp.with_suffix(".pgm")
    pixels = np.full(grid.occupied.shape, FREE_PIXEL, dtype=np.uint8)
    if grid.unknown is not None:
        pixels[grid.unknown] = UNKNOWN_PIXEL
    pixels[grid.occupied] = OCCUPIED_PIXEL
    meta = {
        "image": pgm.name,
        "mode": "trinary",
        "resolution": float(grid.resolution),
        "origin": [float(v) for v in grid.origin],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    write_atomic(pgm, pgm_bytes(pixels[::-1]))
    write_atomic(yp, yaml.safe_dump(meta, sort_keys=False).encode("utf-8"))
