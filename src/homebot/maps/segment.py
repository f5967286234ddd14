"""Propose rooms and doors from an occupancy grid alone.

The label image comes from :func:`homebot.maps.seg_regions.region_labels`
(clean-up, seeds by erosion, watershed, merging; see there). This module turns
it into named rooms and doors in map coordinates:

* a room is its label region; its outline is a polygon (traced and simplified
  with scikit-image), and it is proposed as a plain rectangle only when the
  region fills its bounding box (then the paper's text format holds it as it
  always did);
* a door is each passage left between two rooms, at its narrowest point,
  with its clear width and its direction (doors of a rotated building are
  rotated too); its rectangle spans the wall;
* :attr:`Segmentation.decisions` says what a person must decide: a door
  narrower than the robot can pass (``passable_width``: the Kejia base's
  circumscribed radius plus half a cell of inflation, on both sides).

Rooms get provisional names ``room_1, room_2, ...`` (ordered by centroid:
left to right, then bottom to top) and doors ``door_1, ...``; furniture
cannot be named from a grid and is left to the editor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace

import numpy as np

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid
from homebot.maps.seg_regions import RegionParams, Regions, door_line, region_labels
from homebot.maps.semantic import MapDoor, MapRoom, SemanticMap, door_side
from homebot.world.model import Rect

__all__ = [
    "SegmentParams",
    "ProposedRoom",
    "ProposedDoor",
    "Segmentation",
    "segment_rooms",
    "propose_semantic_map",
    "DEFAULT_PASSABLE_WIDTH",
]


def _passable_width() -> float:
    from homebot.robot.spec import DEFAULT_SPEC

    return round(2.0 * (DEFAULT_SPEC.base.circumscribed_radius + 0.025), 2)


#: The narrowest door (m) the Kejia base passes with its costmap inflation (0.76 m).
DEFAULT_PASSABLE_WIDTH = _passable_width()


@dataclass(frozen=True)
class SegmentParams:
    """Knobs of :func:`segment_rooms`.

    Attributes:
        door_max_width: the widest passage (m) that may be a door; wider openings
            join one room.
        min_room_area: regions smaller than this (m²) are merged into a neighbour.
        min_seed_area: an eroded piece smaller than this (m²) is not a seed.
        min_door_width: a passage narrower than this (m) is no door (a crack).
        door_depth: least thickness (m) across the wall of a proposed door rectangle.
        max_door_depth: a passage that stays narrow for longer than this (m) across
            its line is a corridor's narrowing or a gap by furniture, not a door in
            a wall; the regions on its two sides are merged.
        narrow_ratio: a passage whose half width is at least this fraction of the
            smaller region's largest clearance is no narrowing: the regions merge.
        clutter_area: free-standing blocked specks smaller than this (m²) ...
        clutter_size: ... and at most this long (m) are ignored (chair legs, noise).
        work_resolution: maps finer than this (m) are segmented on cells about
            this size (walls kept), then the labels carried back.
        passable_width: doors narrower than this (m) are flagged for a person.
        rectangle_fill: a region filling at least this fraction of its bounding box
            is proposed as a rectangle, else as a polygon.
    """

    door_max_width: float = 1.5
    min_room_area: float = 1.5
    min_seed_area: float = 0.1
    min_door_width: float = 0.3
    door_depth: float = 0.25
    max_door_depth: float = 0.8
    narrow_ratio: float = 0.8
    clutter_area: float = 0.1
    clutter_size: float = 0.45
    work_resolution: float = 0.1
    passable_width: float = field(default=DEFAULT_PASSABLE_WIDTH)
    rectangle_fill: float = 0.9

    def check(self) -> None:
        """Raise :class:`InputError` when a knob is not a positive number."""
        for name in self.__dataclass_fields__:
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InputError(f"SegmentParams.{name}", f"must be a positive number, got {v!r}")

    def regions(self) -> RegionParams:
        """The knobs of the label image."""
        return RegionParams(
            door_max_width=self.door_max_width,
            min_room_area=self.min_room_area,
            min_seed_area=self.min_seed_area,
            max_door_depth=self.max_door_depth,
            narrow_ratio=self.narrow_ratio,
            clutter_area=self.clutter_area,
            clutter_size=self.clutter_size,
            work_resolution=self.work_resolution,
        )


Point = tuple[float, float]


@dataclass(frozen=True)
class ProposedRoom:
    """A room found in the grid.

    Attributes:
        label: its value in :attr:`Segmentation.labels`.
        name: provisional name.
        rect: its bounding box in the map frame.
        area: free area (m²).
        centroid: centre of its free cells.
        polygon: its outline (map frame, counter-clockwise), or ``()`` when ``rect``
            is the room.
    """

    label: int
    name: str
    rect: Rect
    area: float
    centroid: Point
    polygon: tuple[Point, ...] = ()


@dataclass(frozen=True)
class ProposedDoor:
    """A door found in the grid: a narrow passage between two rooms.

    Attributes:
        name: provisional name.
        rooms: the names of the two rooms.
        center: the passage's narrowest point (m).
        width: the passage's clear width along the wall (m).
        rect: a rectangle across the wall, covering the door's line.
        ends: the two ends of the door's line (on the jambs).
        passable: whether the robot fits through (``width >= passable_width``).
    """

    name: str
    rooms: tuple[str, str]
    center: Point
    width: float
    rect: Rect
    ends: tuple[Point, Point] = ((0.0, 0.0), (0.0, 0.0))
    passable: bool = True


@dataclass(frozen=True, eq=False)
class Segmentation:
    """The result of :func:`segment_rooms`.

    Attributes:
        grid: the grid segmented.
        labels: int array like the grid: 0 outside free space, else ``room.label``.
        rooms: the rooms found.
        doors: the doors found.
        decisions: what a person must decide before the proposal is a home the
            robot can use (one sentence each, with coordinates).
    """

    grid: OccupancyGrid
    labels: np.ndarray
    rooms: tuple[ProposedRoom, ...]
    doors: tuple[ProposedDoor, ...]
    decisions: tuple[str, ...] = ()

    def to_semantic_map(self) -> SemanticMap:
        """The proposal as a semantic map (rooms and doors; no furniture or ways)."""
        rooms = tuple(MapRoom(r.name, r.rect, polygon=r.polygon) for r in self.rooms)
        by_name = {r.name: r for r in rooms}
        return SemanticMap(
            rooms=rooms,
            doors=tuple(
                MapDoor(d.name, d.rect, d.rooms, door_side(d.rect, by_name[d.rooms[0]].rect))
                for d in self.doors
            ),
        )


# ---- the whole -----------------------------------------------------------


def segment_rooms(grid: OccupancyGrid, params: SegmentParams | None = None) -> Segmentation:
    """Segment the free space of ``grid`` into rooms and find the doors between them.

    Args:
        grid: an occupancy grid (unknown cells count as blocked); any origin, rotated too.
        params: the knobs, defaults when ``None``.

    Raises:
        InputError: bad parameters.
    """
    p = params or SegmentParams()
    p.check()
    regions = region_labels(grid.blocked, grid.resolution, p.regions(), grid.unknown)
    rooms = _rooms(grid, regions, p)
    doors = _doors(grid, regions, rooms, p)
    decisions = tuple(
        f"{d.name} ({', '.join(d.rooms)}) at ({d.center[0]:.2f}, {d.center[1]:.2f}) is "
        f"{d.width:.2f} m wide: the robot needs {p.passable_width:.2f} m; widen it on the map, "
        "or keep it as a door the robot cannot use"
        for d in doors
        if not d.passable
    )
    return Segmentation(grid, regions.labels, rooms, doors, decisions)


def _fine(f: int, r: float, c: float) -> tuple[float, float]:
    """A working cell's (centre-based) coordinates as the grid's cell coordinates."""
    return ((r + 0.5) * f - 0.5, (c + 0.5) * f - 0.5)


def _rooms(grid: OccupancyGrid, regions: Regions, p: SegmentParams) -> tuple[ProposedRoom, ...]:
    """The rooms, numbered by centroid (the label images keep their numbers: 1..n by centroid)."""
    from scipy import ndimage

    res = grid.resolution
    coarse, f = regions.coarse, regions.factor
    n = int(coarse.max())
    if n == 0:
        return ()
    counts = np.bincount(regions.labels.ravel(), minlength=n + 1)
    objs = ndimage.find_objects(coarse)
    rooms: list[ProposedRoom] = []
    for label in range(1, n + 1):
        sl = objs[label - 1]
        assert sl is not None  # every label 1..n is present
        mask = coarse[sl] == label
        rr, cc = np.nonzero(mask)
        cx, cy = grid.cell_to_world(*_fine(f, rr.mean() + sl[0].start, cc.mean() + sl[1].start))
        outline = _outline(mask, sl, grid, f)
        xs, ys = [q[0] for q in outline], [q[1] for q in outline]
        rect = _rect(min(xs), min(ys), max(xs), max(ys))
        area = float(counts[label] * res * res)
        polygon: tuple[Point, ...] = outline
        if abs(grid.origin[2]) < 1e-9 and area >= p.rectangle_fill * rect.area:
            polygon = ()
        rooms.append(
            ProposedRoom(label, "", rect, round(area, 3), (round(cx, 3), round(cy, 3)), polygon)
        )
    rooms.sort(key=lambda r: (r.centroid[0], r.centroid[1]))
    lut = np.zeros(n + 1, dtype=np.int32)
    named = []
    for new, r in enumerate(rooms, start=1):
        lut[r.label] = new
        named.append(ProposedRoom(new, f"room_{new}", r.rect, r.area, r.centroid, r.polygon))
    object.__setattr__(regions, "labels", lut[regions.labels])
    object.__setattr__(regions, "coarse", lut[coarse])
    object.__setattr__(
        regions,
        "passages",
        tuple(
            replace(q, a=int(min(lut[q.a], lut[q.b])), b=int(max(lut[q.a], lut[q.b])))
            for q in regions.passages
        ),
    )
    return tuple(named)


def _outline(
    mask: np.ndarray, sl: tuple[slice, slice], grid: OccupancyGrid, f: int
) -> tuple[Point, ...]:
    """The outer boundary of a region (cell edges), simplified, in map coordinates."""
    from skimage.measure import approximate_polygon, find_contours

    padded = np.pad(mask, 1).astype(float)
    contours = find_contours(padded, 0.5)  # type: ignore[no-untyped-call]
    ring = max(contours, key=len)
    ring = approximate_polygon(ring, tolerance=0.75)  # type: ignore[no-untyped-call]
    r0, c0 = sl[0].start - 1, sl[1].start - 1
    pts = []
    for r, c in ring[:-1] if len(ring) > 3 else ring:
        # contour coordinates count cell centres: level 0.5 runs along the cells' edges
        x, y = grid.cell_to_world(*_fine(f, float(r + r0), float(c + c0)))
        pts.append((round(float(x), 3), round(float(y), 3)))
    if _signed_area(pts) < 0:
        pts.reverse()
    return tuple(pts)


def _signed_area(pts: list[Point]) -> float:
    s = 0.0
    for (x1, y1), (x2, y2) in zip(pts, pts[1:] + pts[:1], strict=True):
        s += x1 * y2 - x2 * y1
    return s / 2.0


def _doors(
    grid: OccupancyGrid, regions: Regions, rooms: tuple[ProposedRoom, ...], p: SegmentParams
) -> tuple[ProposedDoor, ...]:
    res = grid.resolution
    f = regions.factor
    # the width is measured again on the grid's own cells: the clear opening, walls as walls
    open_cells = ~np.asarray(grid.blocked, dtype=bool)
    yaw = grid.origin[2]
    cos, sin = math.cos(yaw), math.sin(yaw)
    found: list[ProposedDoor] = []
    for q in regions.passages:
        fine_width, (r, c), _ = door_line(
            open_cells, _fine(f, *q.center), q.direction, q.width * f / 2.0 + f
        )
        width = max(fine_width, q.width * f) * res
        if width < p.min_door_width:
            continue
        cx, cy = grid.cell_to_world(r, c)
        # (drow, dcol) in cells → map frame: columns run along the grid's x axis
        gx, gy = q.direction[1], q.direction[0]
        ux, uy = cos * gx - sin * gy, sin * gx + cos * gy
        half = width / 2.0
        ends = (
            (round(cx - ux * half, 3), round(cy - uy * half, 3)),
            (round(cx + ux * half, 3), round(cy + uy * half, 3)),
        )
        across = max(p.door_depth, (q.depth + 2) * f * res) / 2.0  # the wall's thickness
        nx, ny = -uy, ux
        xs = [e[0] + s * nx * across for e in ends for s in (-1, 1)]
        ys = [e[1] + s * ny * across for e in ends for s in (-1, 1)]
        rect = _rect(min(xs), min(ys), max(xs), max(ys))
        found.append(
            ProposedDoor(
                "",
                (rooms[q.a - 1].name, rooms[q.b - 1].name),
                (round(float(cx), 3), round(float(cy), 3)),
                round(float(width), 3),
                rect,
                ends,
                width + 1e-9 >= p.passable_width,
            )
        )
    found.sort(key=lambda d: (int(d.rooms[0][5:]), int(d.rooms[1][5:]), d.center))
    return tuple(
        ProposedDoor(f"door_{k}", d.rooms, d.center, d.width, d.rect, d.ends, d.passable)
        for k, d in enumerate(found, start=1)
    )


def _rect(x1: float, y1: float, x2: float, y2: float) -> Rect:
    """A rectangle of plain floats rounded to the millimetre (as the text format keeps)."""
    return Rect(*(round(float(v), 3) for v in (x1, y1, x2, y2)))


def propose_semantic_map(grid: OccupancyGrid, params: SegmentParams | None = None) -> SemanticMap:
    """Rooms and doors proposed from a grid, as a semantic map for the editor."""
    return segment_rooms(grid, params).to_semantic_map()
