"""Propose rooms and doors from an occupancy grid alone.

The method is morphological, in three steps (scipy and scikit-image do the
image work):

1. **Seeds by erosion.** The free space's distance transform ``D`` (metres to
   the nearest blocked cell) is thresholded at rising radii ``r`` up to half
   the widest door, ``door_max_width / 2``. Raising ``r`` erodes the free
   space; a component that falls apart into two or more substantial pieces
   has just lost a narrow passage (a door), and each piece is followed on
   its own. A piece that vanishes before the top radius (a corridor narrower
   than the widest door) keeps the last core it had. The cores are the seeds.
2. **Regions by watershed** of ``-D`` from the seeds, within the free space,
   so region borders fall on the passages' narrowest points.
3. **Merging.** A region smaller than ``min_room_area`` joins the neighbour
   it is most widely connected to; two regions joined by a passage wider
   than ``door_max_width`` are one room; so are two regions whose passages
   all stay narrow for longer than ``max_door_depth`` across (a corridor
   narrowed by clutter or scan noise, a gap beside furniture: a door is a
   short gap in a thin wall). Every remaining passage between two regions (a
   connected piece of their common border) is a door, centred on the passage.

Free-standing furniture (thick blocked islands) and clutter (tiny ones) are
removed before all this, so a table does not split its room.

Rooms get provisional names ``room_1, room_2, ...`` (ordered left to right,
then bottom to top) and doors ``door_1, ...``; furniture cannot be named
from a grid and is left to the editor.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

from homebot.errors import InputError
from homebot.maps.grid import OccupancyGrid
from homebot.maps.semantic import MapDoor, MapRoom, SemanticMap, door_side
from homebot.world.model import Rect

__all__ = [
    "SegmentParams",
    "ProposedRoom",
    "ProposedDoor",
    "Segmentation",
    "segment_rooms",
    "propose_semantic_map",
]


@dataclass(frozen=True)
class SegmentParams:
    """Knobs of :func:`segment_rooms`.

    Attributes:
        door_max_width: the widest passage (m) that may be a door; wider openings
            join one room.
        min_room_area: regions smaller than this (m²) are merged into a neighbour.
        min_seed_area: an eroded piece smaller than this (m²) is not a seed.
        min_door_width: a common border shorter than this (m) is no passage.
        door_depth: thickness (m) across the wall of a proposed door rectangle.
        wall_max_thickness: free-standing obstacles at least this thick (m) are
            furniture, not walls, and are ignored.
        max_door_depth: a passage that stays narrow for longer than this (m) across
            its line is a corridor's narrowing or a gap by furniture, not a door in
            a wall; the regions on its two sides are merged.
    """

    door_max_width: float = 1.3
    min_room_area: float = 2.0
    min_seed_area: float = 0.1
    min_door_width: float = 0.3
    door_depth: float = 0.25
    wall_max_thickness: float = 0.3
    max_door_depth: float = 0.6

    def check(self) -> None:
        """Raise :class:`InputError` when a knob is not a positive number."""
        for name in (
            "door_max_width",
            "min_room_area",
            "min_seed_area",
            "min_door_width",
            "door_depth",
            "wall_max_thickness",
        ):
            v = getattr(self, name)
            if not (isinstance(v, int | float) and math.isfinite(v) and v > 0):
                raise InputError(f"SegmentParams.{name}", f"must be a positive number, got {v!r}")


@dataclass(frozen=True)
class ProposedRoom:
    """A room found in the grid: its label in :attr:`Segmentation.labels`, box and area."""

    label: int
    name: str
    rect: Rect
    area: float
    centroid: tuple[float, float]


@dataclass(frozen=True)
class ProposedDoor:
    """A door found in the grid: a narrow passage between two rooms.

    Attributes:
        name: provisional name.
        rooms: the names of the two rooms.
        center: the passage's centre (m).
        width: the passage's length along the wall (m).
        rect: a rectangle of ``width`` × ``door_depth`` across the wall.
    """

    name: str
    rooms: tuple[str, str]
    center: tuple[float, float]
    width: float
    rect: Rect


@dataclass(frozen=True, eq=False)
class Segmentation:
    """The result of :func:`segment_rooms`.

    Attributes:
        grid: the grid segmented.
        labels: int array like the grid: 0 outside free space, else ``room.label``.
        rooms: the rooms found.
        doors: the doors found.
    """

    grid: OccupancyGrid
    labels: np.ndarray
    rooms: tuple[ProposedRoom, ...]
    doors: tuple[ProposedDoor, ...]

    def to_semantic_map(self) -> SemanticMap:
        """The proposal as a semantic map (rooms and doors; no furniture or ways)."""
        rects = {r.name: r.rect for r in self.rooms}
        return SemanticMap(
            rooms=tuple(MapRoom(r.name, r.rect) for r in self.rooms),
            doors=tuple(
                MapDoor(d.name, d.rect, d.rooms, door_side(d.rect, rects[d.rooms[0]]))
                for d in self.doors
            ),
        )


# ---- step 0: free-standing furniture out --------------------------------


def _declutter(grid: OccupancyGrid, p: SegmentParams) -> np.ndarray:
    """The grid's blocked cells without islands: free-standing furniture and clutter.

    An island is an 8-connected blocked piece that does not touch the grid's
    edge (walls do, through the house's outer walls and the outside) and holds
    no unknown cell. Thick islands (tables, beds) and tiny ones (table legs)
    are removed; thin long ones (a loose piece of wall) stay.
    """
    res = grid.resolution
    blocked = np.asarray(grid.blocked, dtype=bool)
    comps, n = ndimage.label(blocked, structure=np.ones((3, 3), dtype=bool))
    if n == 0:
        return blocked
    keep = np.zeros(n + 1, dtype=bool)
    keep[np.concatenate([comps[0], comps[-1], comps[:, 0], comps[:, -1]])] = True
    if grid.unknown is not None:
        keep[np.unique(comps[grid.unknown])] = True
    inner = ndimage.distance_transform_edt(np.pad(blocked, 1))[1:-1, 1:-1] * res
    thickness = 2.0 * np.asarray(
        ndimage.maximum(inner, labels=comps, index=np.arange(1, n + 1)), dtype=float
    )
    sizes = np.bincount(comps.ravel(), minlength=n + 1)[1:] * res * res
    remove = np.zeros(n + 1, dtype=bool)
    remove[1:] = (thickness >= p.wall_max_thickness) | (sizes < p.min_seed_area)
    remove &= ~keep
    out: np.ndarray = blocked & ~remove[comps]
    return out


# ---- step 1: seeds -------------------------------------------------------


def _seeds(dist: np.ndarray, res: float, p: SegmentParams) -> np.ndarray:
    """Seed labels by rising erosion (see the module doc)."""
    min_cells = max(1, int(p.min_seed_area / (res * res)))
    top = max(1, math.ceil(p.door_max_width / 2.0 / res))
    seeds = np.zeros(dist.shape, dtype=np.int32)
    n_seeds = 0
    active, n_active = ndimage.label(dist > 0)
    sizes = np.bincount(active.ravel(), minlength=n_active + 1)
    keep = sizes >= min_cells
    keep[0] = False
    active = np.where(keep[active], active, 0)
    for k in range(1, top + 1):
        level, n = ndimage.label(dist > k * res)
        if n == 0:
            break
        sizes = np.bincount(level.ravel(), minlength=n + 1)
        parent_of = np.zeros(n + 1, dtype=np.int64)
        # a component at this level lies inside exactly one component of the level below
        idx = ndimage.maximum(active, labels=level, index=np.arange(1, n + 1))
        parent_of[1:] = np.asarray(idx, dtype=np.int64)
        significant = (sizes >= min_cells) & (parent_of > 0)
        significant[0] = False
        parents_with_child = set(parent_of[significant].tolist())
        for parent in np.unique(active[active > 0]).tolist():
            if parent not in parents_with_child:  # vanished: its last core is a seed
                n_seeds += 1
                seeds[active == parent] = n_seeds
        active = np.where(significant[level], level, 0)
    for label in np.unique(active[active > 0]).tolist():
        n_seeds += 1
        seeds[active == label] = n_seeds
    return seeds


# ---- step 3: merging -----------------------------------------------------


def _pairs(labels: np.ndarray, dist: np.ndarray) -> dict[tuple[int, int], float]:
    """For each pair of 4-adjacent regions, the widest clearance on their border."""
    out: dict[tuple[int, int], float] = {}
    for a_lab, b_lab, a_d, b_d in (
        (labels[:, :-1], labels[:, 1:], dist[:, :-1], dist[:, 1:]),
        (labels[:-1, :], labels[1:, :], dist[:-1, :], dist[1:, :]),
    ):
        m = (a_lab > 0) & (b_lab > 0) & (a_lab != b_lab)
        if not m.any():
            continue
        lo = np.minimum(a_lab[m], b_lab[m])
        hi = np.maximum(a_lab[m], b_lab[m])
        clear = np.minimum(a_d[m], b_d[m])
        for x, y, c in zip(lo.tolist(), hi.tolist(), clear.tolist(), strict=True):
            if c > out.get((x, y), -1.0):
                out[(x, y)] = c
    return out


def _merge(
    labels: np.ndarray, dist: np.ndarray, free: np.ndarray, grid: OccupancyGrid, p: SegmentParams
) -> np.ndarray:
    res = grid.resolution
    labels = labels.copy()
    min_cells = p.min_room_area / (res * res)
    while True:
        sizes = np.bincount(labels.ravel())
        pairs = _pairs(labels, dist)
        present = [i for i in range(1, len(sizes)) if sizes[i] > 0]
        small = sorted((sizes[i], i) for i in present if sizes[i] < min_cells)
        if small:
            _, victim = small[0]
            links = [
                (c, b if a == victim else a) for (a, b), c in pairs.items() if victim in (a, b)
            ]
            if links:
                labels[labels == victim] = max(links)[1]
            else:
                labels[labels == victim] = 0
            continue
        wide = [(c, ab) for ab, c in pairs.items() if 2.0 * c > p.door_max_width + res]
        if wide:
            _, (a, b) = max(wide)
            labels[labels == b] = a
            continue
        shallowest: dict[tuple[int, int], float] = {}
        for a, b, x1, y1, x2, y2 in _passages(labels, grid, p):
            d = _passage_depth(free, grid, x1, y1, x2, y2, p)
            shallowest[(a, b)] = min(d, shallowest.get((a, b), math.inf))
        deep = [(d, ab) for ab, d in shallowest.items() if d > p.max_door_depth]
        if deep:
            _, (a, b) = max(deep)
            labels[labels == b] = a
            continue
        return labels


def _longest_run(line: np.ndarray) -> int:
    if line.size == 0 or not line.any():
        return 0
    padded = np.concatenate([[0], line.astype(np.int8), [0]])
    edges = np.flatnonzero(np.diff(padded))
    return int((edges[1::2] - edges[0::2]).max())


def _passage_depth(
    free: np.ndarray,
    grid: OccupancyGrid,
    x1: float,
    y1: float,
    x2: float,
    y2: float,
    p: SegmentParams,
) -> float:
    """How far (m) a passage stays narrow across its own line: a door in a wall is shallow.

    Lines parallel to the passage are probed at rising offsets on both sides;
    the passage ends where such a line has a free run half again as long as the
    passage is wide (the room opens up). A narrowing of a corridor, or a gap
    between furniture, stays narrow for much longer than a wall is thick.
    """
    res = grid.resolution
    along_y = (y2 - y1) >= (x2 - x1)
    width = int(round(max(x2 - x1, y2 - y1) / res)) + 1
    half = int(math.ceil(width * 1.5 / 2.0)) + 1
    need = int(math.ceil(width * 1.5))
    r0, c0 = grid.world_to_cell((x1 + x2) / 2.0, (y1 + y2) / 2.0)
    limit = int(math.ceil(p.max_door_depth / res)) + 1
    rows, cols = free.shape

    def narrow(k: int) -> bool:
        if along_y:
            c = c0 + k
            if not 0 <= c < cols:
                return False
            line = free[max(0, r0 - half) : r0 + half + 1, c]
        else:
            r = r0 + k
            if not 0 <= r < rows:
                return False
            line = free[r, max(0, c0 - half) : c0 + half + 1]
        return _longest_run(line) < need

    steps = 1
    for direction in (1, -1):
        k = direction
        while abs(k) <= limit and narrow(k):
            steps += 1
            k += direction
    return steps * res


# ---- doors ---------------------------------------------------------------


def _passages(
    labels: np.ndarray, grid: OccupancyGrid, p: SegmentParams
) -> list[tuple[int, int, float, float, float, float]]:
    """Each passage between two regions: ``(a, b, x1, y1, x2, y2)``.

    A passage is a connected band of the cells on either side of the two
    regions' common border; the box spans the band's cell centres.
    """
    res = grid.resolution
    ox, oy, _ = grid.origin
    bands: dict[tuple[int, int], np.ndarray] = {}
    for dr, dc in ((0, 1), (1, 0)):
        a_lab = labels[: labels.shape[0] - dr, : labels.shape[1] - dc]
        b_lab = labels[dr:, dc:]
        m = (a_lab > 0) & (b_lab > 0) & (a_lab != b_lab)
        rr, cc = np.nonzero(m)
        lo = np.minimum(a_lab[m], b_lab[m])
        hi = np.maximum(a_lab[m], b_lab[m])
        for x, y, r, c in zip(lo.tolist(), hi.tolist(), rr.tolist(), cc.tolist(), strict=True):
            img = bands.setdefault((x, y), np.zeros(labels.shape, dtype=bool))
            img[r, c] = True
            img[r + dr, c + dc] = True
    out: list[tuple[int, int, float, float, float, float]] = []
    eight = np.ones((3, 3), dtype=bool)
    for (a, b), img in sorted(bands.items()):
        comps, _ = ndimage.label(img, structure=eight)
        for sl in ndimage.find_objects(comps):
            if sl is None:
                continue
            x1 = ox + (sl[1].start + 0.5) * res
            x2 = ox + (sl[1].stop - 0.5) * res
            y1 = oy + (sl[0].start + 0.5) * res
            y2 = oy + (sl[0].stop - 0.5) * res
            if max(x2 - x1, y2 - y1) + res < p.min_door_width:
                continue
            out.append((a, b, x1, y1, x2, y2))
    return out


# ---- the whole -----------------------------------------------------------


def segment_rooms(grid: OccupancyGrid, params: SegmentParams | None = None) -> Segmentation:
    """Segment the free space of ``grid`` into rooms and find the doors between them.

    Args:
        grid: an occupancy grid (unknown cells count as blocked); origin yaw 0.
        params: the knobs, defaults when ``None``.

    Raises:
        InputError: bad parameters, or a rotated grid.
    """
    p = params or SegmentParams()
    p.check()
    if abs(grid.origin[2]) > 1e-9:
        raise InputError("grid.origin", "segmentation needs a map with origin yaw 0")
    res = grid.resolution
    free = ~_declutter(grid, p)
    padded = np.pad(free, 1, constant_values=False)
    dist = ndimage.distance_transform_edt(padded)[1:-1, 1:-1] * res
    seeds = _seeds(dist, res, p)
    from skimage.segmentation import watershed

    regions = watershed(-dist, seeds, mask=free)  # type: ignore[no-untyped-call]
    merged = _merge(np.asarray(regions, dtype=np.int32), dist, free, grid, p)
    return _describe(grid, merged, p)


def _describe(grid: OccupancyGrid, merged: np.ndarray, p: SegmentParams) -> Segmentation:
    res = grid.resolution
    ox, oy, _ = grid.origin
    ids = [int(i) for i in np.unique(merged) if i > 0]
    infos = []
    for i in ids:
        rr, cc = np.nonzero(merged == i)
        rect = _rect(
            ox + cc.min() * res,
            oy + rr.min() * res,
            ox + (cc.max() + 1) * res,
            oy + (rr.max() + 1) * res,
        )
        centroid = (ox + (cc.mean() + 0.5) * res, oy + (rr.mean() + 0.5) * res)
        infos.append(
            (
                round(float(centroid[0]), 3),
                round(float(centroid[1]), 3),
                i,
                rect,
                float(rr.size * res * res),
            )
        )
    infos.sort()
    labels = np.zeros_like(merged)
    rooms: list[ProposedRoom] = []
    new_id = {}
    for n, (cx, cy, old, rect, area) in enumerate(infos, start=1):
        labels[merged == old] = n
        new_id[old] = n
        rooms.append(ProposedRoom(n, f"room_{n}", rect, area, (cx, cy)))
    doors: list[ProposedDoor] = []
    for a, b, x1, y1, x2, y2 in _passages(merged, grid, p):
        ra, rb = sorted((new_id[a], new_id[b]))
        cx, cy = (x1 + x2) / 2.0, (y1 + y2) / 2.0
        half = p.door_depth / 2.0
        if (y2 - y1) >= (x2 - x1):  # a passage running along y: a door in a vertical wall
            width = y2 - y1 + res
            rect = _rect(cx - half, cy - width / 2.0, cx + half, cy + width / 2.0)
        else:
            width = x2 - x1 + res
            rect = _rect(cx - width / 2.0, cy - half, cx + width / 2.0, cy + half)
        centre = (round(float(cx), 3), round(float(cy), 3))
        doors.append(
            ProposedDoor("", (f"room_{ra}", f"room_{rb}"), centre, round(float(width), 3), rect)
        )
    doors.sort(key=lambda d: (d.rooms, d.center))
    doors = [
        ProposedDoor(f"door_{k}", d.rooms, d.center, d.width, d.rect)
        for k, d in enumerate(doors, start=1)
    ]
    return Segmentation(grid, labels, tuple(_snap(rooms, doors)), tuple(doors))


def _snap(rooms: list[ProposedRoom], doors: list[ProposedDoor]) -> list[ProposedRoom]:
    """Move the facing sides of two rooms joined by a door onto the door's wall line.

    Regions stop half a wall short of the wall; snapping makes the rooms share
    the wall, as a world file wants (see :func:`homebot.world.check.check_world`).
    """
    rects = {r.name: r.rect for r in rooms}
    for d in doors:
        a, b = (rects[n] for n in d.rooms)
        cx, cy = d.center
        if d.rect.depth >= d.rect.width:  # vertical wall at x = cx
            lo, hi = (d.rooms[0], d.rooms[1]) if a.center[0] < b.center[0] else d.rooms[::-1]
            rects[lo] = replace(rects[lo], x2=cx)
            rects[hi] = replace(rects[hi], x1=cx)
        else:
            lo, hi = (d.rooms[0], d.rooms[1]) if a.center[1] < b.center[1] else d.rooms[::-1]
            rects[lo] = replace(rects[lo], y2=cy)
            rects[hi] = replace(rects[hi], y1=cy)
    return [replace(r, rect=rects[r.name]) for r in rooms]


def _rect(x1: float, y1: float, x2: float, y2: float) -> Rect:
    """A rectangle of plain floats rounded to the millimetre (as the text format keeps)."""
    return Rect(*(round(float(v), 3) for v in (x1, y1, x2, y2)))


def propose_semantic_map(grid: OccupancyGrid, params: SegmentParams | None = None) -> SemanticMap:
    """Rooms and doors proposed from a grid, as a semantic map for the editor."""
    return segment_rooms(grid, params).to_semantic_map()
