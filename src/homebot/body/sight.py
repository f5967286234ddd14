"""Lines of sight through a world: walls, furniture boxes, objects as boxes.

Walls are the rooms' boundaries minus the openings of open doors (shapely),
so a closed door is a wall. Furniture is a box from the floor to its top
surface; an object is a box standing on its location's surface. A 3D sight
line is blocked when its floor projection crosses a wall, or when it passes
through any box (slab test, vectorised over all boxes with NumPy).

The wall geometry depends only on the rooms and doors and the furniture
boxes only on the locations, so both are cached per value.

>>> from homebot.world.model import Door, Rect, Room
>>> rooms = (Room("a", Rect(0, 0, 2, 2)), Room("b", Rect(2, 0, 4, 2)))
>>> door = Door("d", Rect(1.9, 0.8, 2.1, 1.2), ("a", "b"))
>>> walls = wall_geometry(rooms, (door,))
>>> bool(walls_block(walls, np.array([[1.0, 1.0]]), np.array([[3.0, 1.0]]))[0])
False
>>> bool(walls_block(walls, np.array([[1.0, 0.3]]), np.array([[3.0, 0.3]]))[0])
True
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import shapely
from numpy.typing import NDArray
from shapely.geometry.base import BaseGeometry

from homebot.errors import UnknownNameError
from homebot.world.model import Door, DoorState, Location, Room, World

__all__ = [
    "DOOR_MARGIN",
    "wall_geometry",
    "walls_block",
    "furniture_boxes",
    "world_walls",
    "object_boxes",
    "object_centres",
    "boxes_block",
    "clear_line",
    "HAND_HEIGHT",
    "surface_point",
]

DOOR_MARGIN = 0.02
"""An open door's rectangle is grown by this much before it is cut out of the walls."""

FloatArray = NDArray[np.float64]
Vec3 = tuple[float, float, float]


@lru_cache(maxsize=64)
def wall_geometry(rooms: tuple[Room, ...], doors: tuple[Door, ...]) -> BaseGeometry:
    """The walls as lines: room boundaries minus the openings of open doors.

    Args:
        rooms: the world's rooms (a tuple, so the result can be cached).
        doors: the world's doors; only ``open`` ones make openings.
    """
    boundaries = [shapely.box(*r.rect.as_tuple()).boundary for r in rooms]
    walls = shapely.union_all(boundaries)
    openings = [
        shapely.box(*d.rect.as_tuple()).buffer(DOOR_MARGIN, join_style="mitre")
        for d in doors
        if d.state is DoorState.OPEN
    ]
    if openings:
        walls = walls.difference(shapely.union_all(openings))
    shapely.prepare(walls)
    return walls


def walls_block(walls: BaseGeometry, start: FloatArray, end: FloatArray) -> NDArray[np.bool_]:
    """For each row, whether the floor segment ``start[i] → end[i]`` crosses a wall.

    Args:
        walls: from :func:`wall_geometry`.
        start: ``(N, 2+)`` start points (only x, y are used).
        end: ``(N, 2+)`` end points.
    """
    n = start.shape[0]
    if n == 0:
        return np.zeros(0, dtype=bool)
    coords = np.stack([start[:, :2], end[:, :2]], axis=1)
    lines = shapely.linestrings(coords)
    return np.asarray(shapely.intersects(walls, lines), dtype=bool)


@lru_cache(maxsize=64)
def _furniture(locations: tuple[Location, ...]) -> FloatArray:
    rows = [(*loc.rect.as_tuple(), 0.0, loc.height) for loc in locations]
    return np.array(rows, dtype=np.float64).reshape(-1, 6)


def furniture_boxes(world: World) -> FloatArray:
    """``(L, 6)`` boxes ``(x1, y1, x2, y2, z1, z2)`` of the locations, in world order."""
    key = (id(world.locations),)
    hit = _BY_TUPLES.get(key)
    if hit is not None and hit[0][0] is world.locations:
        return hit[1]  # type: ignore[return-value]
    out = _furniture(world.locations)
    _remember(key, (world.locations,), out)
    return out


def world_walls(world: World) -> BaseGeometry:
    """:func:`wall_geometry` of the world's rooms and doors."""
    key = (id(world.rooms), id(world.doors))
    hit = _BY_TUPLES.get(key)
    if hit is not None and hit[0][0] is world.rooms and hit[0][1] is world.doors:
        return hit[1]  # type: ignore[return-value]
    out = wall_geometry(world.rooms, world.doors)
    _remember(key, (world.rooms, world.doors), out)
    return out


# The value caches above hash tuples of dataclasses (~10 µs a look-up). A world's copies
# share the tuples themselves, so a tuple seen before is found by identity first:
# ids → (the tuples, kept alive so that the ids stay theirs; the value).
_BY_TUPLES: dict[tuple[int, ...], tuple[tuple[object, ...], object]] = {}


def _remember(key: tuple[int, ...], tuples: tuple[object, ...], value: object) -> None:
    if len(_BY_TUPLES) >= 64:
        _BY_TUPLES.pop(next(iter(_BY_TUPLES)))
    _BY_TUPLES[key] = (tuples, value)


def _placed(world: World) -> list[tuple[int, Location]]:
    out = []
    for i, o in enumerate(world.objects):
        try:
            out.append((i, world.location(o.location)))
        except UnknownNameError:
            continue  # held by the robot or a person: not on any surface
    return out


# (objects, locations) → (idx, centres, boxes), keyed by the tuples' identity: a world's
# copies (the kinematic backend's "world now", with people moved) share them, and
# hashing tuples of dataclasses would cost more than the look-up saves
_PLACED: dict[
    tuple[int, int], tuple[tuple[object, ...], tuple[int, ...], FloatArray, FloatArray]
] = {}


def _placed_arrays(world: World) -> tuple[tuple[int, ...], FloatArray, FloatArray]:
    """Indices, centres and boxes of the objects on a surface (read-only arrays, cached)."""
    key = (id(world.objects), id(world.locations))
    hit = _PLACED.get(key)
    if hit is not None and hit[0][0] is world.objects and hit[0][1] is world.locations:
        return hit[1], hit[2], hit[3]
    idx: list[int] = []
    rows: list[tuple[float, float, float]] = []
    for i, loc in _placed(world):
        o = world.objects[i]
        cx, cy = loc.rect.center
        idx.append(i)
        rows.append((cx + o.offset[0], cy + o.offset[1], loc.height + o.size[2] / 2.0))
    centres = np.array(rows, dtype=np.float64).reshape(-1, 3)
    boxes_rows = []
    for k, i in enumerate(idx):
        w, d, h = world.objects[i].size
        x, y, z = centres[k]
        boxes_rows.append((x - w / 2, y - d / 2, x + w / 2, y + d / 2, z - h / 2, z + h / 2))
    boxes = np.array(boxes_rows, dtype=np.float64).reshape(-1, 6)
    centres.flags.writeable = False
    boxes.flags.writeable = False
    if len(_PLACED) >= 64:
        _PLACED.pop(next(iter(_PLACED)))
    _PLACED[key] = ((world.objects, world.locations), tuple(idx), centres, boxes)
    return tuple(idx), centres, boxes


def object_centres(world: World) -> tuple[list[int], FloatArray]:
    """Indices (into ``world.objects``) of objects standing on a location, and their centres.

    The centre is the location's centre plus the object's offset, at the top
    of the surface plus half the object's height. The array is read-only
    (shared by every world with the same objects and locations).
    """
    idx, centres, _ = _placed_arrays(world)
    return list(idx), centres


def object_boxes(world: World) -> tuple[list[int], FloatArray]:
    """Indices of objects standing on a location, and their ``(N, 6)`` boxes (read-only)."""
    idx, _, boxes = _placed_arrays(world)
    return list(idx), boxes


def boxes_block(
    start: FloatArray,
    end: FloatArray,
    boxes: FloatArray,
    *,
    exclude: NDArray[np.bool_] | None = None,
    tol: float = 1e-6,
) -> NDArray[np.bool_]:
    """For each segment, whether it passes through the inside of any box.

    A slab test on all segment × box pairs. Boxes are shrunk by ``tol`` so a
    line touching a face (an object standing on a surface) is not blocked.

    Args:
        start: ``(N, 3)`` segment starts.
        end: ``(N, 3)`` segment ends.
        boxes: ``(M, 6)`` boxes ``(x1, y1, x2, y2, z1, z2)``.
        exclude: optional ``(N, M)`` mask of pairs to ignore (a target's own box).
        tol: shrink of every box, in metres.
    """
    n, m = start.shape[0], boxes.shape[0]
    if n == 0 or m == 0:
        return np.zeros(n, dtype=bool)
    lo = boxes[:, [0, 1, 4]] + tol  # (M, 3)
    hi = boxes[:, [2, 3, 5]] - tol
    d = end - start  # (N, 3)
    with np.errstate(divide="ignore", invalid="ignore"):
        inv = 1.0 / d  # inf where a component is zero
        t_lo = (lo[None, :, :] - start[:, None, :]) * inv[:, None, :]  # (N, M, 3)
        t_hi = (hi[None, :, :] - start[:, None, :]) * inv[:, None, :]
    t_near = np.minimum(t_lo, t_hi)
    t_far = np.maximum(t_lo, t_hi)
    if (d == 0.0).any():
        # A zero direction component: inside the slab ↔ start inside it (NaN from 0 * inf).
        parallel = d[:, None, :] == 0.0
        inside = (start[:, None, :] > lo[None, :, :]) & (start[:, None, :] < hi[None, :, :])
        t_near = np.where(parallel, np.where(inside, -np.inf, np.inf), t_near)
        t_far = np.where(parallel, np.where(inside, np.inf, -np.inf), t_far)
    enter = np.maximum(t_near.max(axis=2), 0.0)
    leave = np.minimum(t_far.min(axis=2), 1.0)
    hit = enter < leave
    if exclude is not None:
        hit &= ~exclude
    return np.asarray(hit.any(axis=1), dtype=bool)


HAND_HEIGHT = 1.0
"""Height (m) of the line a hand-over needs clear between the robot's hand and a person."""


def clear_line(
    world: World, a: tuple[float, float], b: tuple[float, float], z: float = HAND_HEIGHT
) -> bool:
    """Whether the level line at height ``z`` from ``a`` to ``b`` crosses no wall (closed
    doors included) and no furniture taller than ``z`` (objects do not count)."""
    start = np.array([[a[0], a[1], z]], dtype=np.float64)
    end = np.array([[b[0], b[1], z]], dtype=np.float64)
    if walls_block(world_walls(world), start, end)[0]:
        return False
    return not bool(boxes_block(start, end, furniture_boxes(world))[0])


def surface_point(location: Location, lift: float = 0.02) -> Vec3:
    """The centre of a location's top, ``lift`` above it (where to look to search it)."""
    cx, cy = location.rect.center
    return (cx, cy, location.height + lift)
