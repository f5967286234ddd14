"""The text format written by the paper's map editor: one entity a line.

Each line is ``type.name[:roomA,roomB,side]``, a tab, then the rectangle's
min and max corner ``x1 y1 x2 y2`` in metres (three decimals) and, for
furniture only, an optional surface height::

    room.kitchen	   -8.500   -1.300   -5.500    4.350
    furniture.cupboard	   -8.450    2.950   -7.750    4.100
    door.living_room_kitchen:kitchen,living_room,left	   -5.550    0.800   -5.300    2.050

**Polygon rooms** (homebot's extension, for rooms traced from real maps that
no rectangle fits): ``room.NAME:polygon``, a tab, then the corners
``x1 y1 x2 y2 x3 y3 ...`` (three corners or more, in order, not closed)::

    room.hall:polygon	    0.000    0.000    6.000    0.000    6.000    2.000    2.000    5.000

A polygon room's rectangle is its bounding box; rectangle rooms are written
exactly as before, so files without polygons read the same everywhere.

Blank lines and lines starting with ``#`` are ignored. Reading is strict:
every problem is an :class:`~homebot.errors.InputError` naming ``file:line``
(an unknown type, a door naming a room that does not exist, ``x2 < x1``, a
furniture outside every room, ...). Writing is atomic.

>>> m = parse_map_text("room.a\\t0 0 2 2\\nroom.b\\t2 0 4 2\\ndoor.d:a,b\\t1.9 0.5 2.1 1.5\\n")
>>> m.doors[0].side
'left'
>>> format_map_text(m).splitlines()[2].split("\\t")
['door.d:a,b,left', '    1.900    0.500    2.100    1.500']
"""

from __future__ import annotations

import math
from dataclasses import replace
from pathlib import Path

from homebot.errors import InputError
from homebot.fileio import atomic_write_text
from homebot.limits import MAX_COORD, read_input_text
from homebot.maps.semantic import (
    ENTITY_TYPES,
    SIDES,
    MapDoor,
    MapFurniture,
    MapRoom,
    MapWay,
    SemanticMap,
    door_side,
    validate,
)
from homebot.world import shapes
from homebot.world.model import Rect

__all__ = [
    "parse_map_text",
    "format_map_text",
    "read_map_text",
    "write_map_text",
    "atomic_write_text",
]

_SIDE_ALIASES = {"up": "top", "down": "bottom"}


def parse_map_text(text: str, source: str = "<map>") -> SemanticMap:
    """Parse the map-editor text format into a checked :class:`SemanticMap`.

    Args:
        text: the file's contents.
        source: the file name used in error messages.

    Raises:
        InputError: naming ``source:line`` for the first problem found.
    """
    rooms: list[MapRoom] = []
    doors: list[MapDoor] = []
    furniture: list[MapFurniture] = []
    ways: list[MapWay] = []
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        where = f"{source}:{lineno}"
        head, numbers = _split(line, where)
        kind, _, rest = head.partition(".")
        if kind not in ENTITY_TYPES:
            raise InputError(
                where, f"unknown entity type {kind!r}", "use one of " + ", ".join(ENTITY_TYPES)
            )
        name, colon, extra = rest.partition(":")
        if not name:
            raise InputError(where, f"{kind} without a name", f"write {kind}.NAME")
        values = [_number(v, where, i) for i, v in enumerate(numbers)]
        if kind == "room" and colon:
            if extra != "polygon":
                raise InputError(
                    where,
                    f"only doors take ':rooms' (got {head!r})",
                    "a polygon room is room.NAME:polygon",
                )
            rect, corners = _polygon(values, where)
            rooms.append(MapRoom(name, rect, lineno, corners))
            continue
        if colon and kind != "door":
            raise InputError(where, f"only doors take ':rooms' (got {head!r})")
        max_values = 5 if kind == "furniture" else 4
        if not 4 <= len(values) <= max_values:
            raise InputError(
                where,
                f"{kind} needs {'4 or 5' if kind == 'furniture' else '4'} numbers, "
                f"got {len(values)}",
                "x1 y1 x2 y2" + (" [height]" if kind == "furniture" else ""),
            )
        x1, y1, x2, y2 = values[:4]
        if x2 < x1 or y2 < y1:
            axis = "x2 < x1" if x2 < x1 else "y2 < y1"
            raise InputError(where, f"inverted rectangle ({axis})", "write the min corner first")
        rect = Rect(x1, y1, x2, y2)
        if kind == "room":
            rooms.append(MapRoom(name, rect, lineno))
        elif kind == "way":
            ways.append(MapWay(name, rect, lineno))
        elif kind == "furniture":
            height = values[4] if len(values) == 5 else None
            furniture.append(MapFurniture(name, rect, height, lineno))
        else:
            if not colon:
                raise InputError(where, f"door {name!r} needs ':roomA,roomB[,side]'")
            doors.append(_door(name, extra, rect, lineno, where))
    smap = SemanticMap(tuple(rooms), tuple(doors), tuple(furniture), tuple(ways))
    smap = _fill_sides(smap)
    problems = validate(smap)
    if problems:
        p = problems[0]
        raise InputError(f"{source}:{p.line}" if p.line else source, p.message, p.hint)
    return smap


def _polygon(values: list[float], where: str) -> tuple[Rect, tuple[tuple[float, float], ...]]:
    """The bounding box and corners of a polygon room's numbers."""
    if len(values) < 6 or len(values) % 2:
        raise InputError(
            where,
            f"a polygon room needs x y pairs of three corners or more, got {len(values)} numbers",
            "x1 y1 x2 y2 x3 y3 ...",
        )
    pts = tuple((values[i], values[i + 1]) for i in range(0, len(values), 2))
    area = shapes.polygon_area(pts)
    if abs(area) < 1e-6:
        raise InputError(where, "the polygon has no area", "list the corners in order")
    import shapely

    if not shapely.Polygon(pts).is_valid:
        raise InputError(where, "the polygon crosses itself", "list the corners in order")
    if area < 0:
        pts = pts[::-1]
    return shapes.bounding_rect(pts), pts


def _split(line: str, where: str) -> tuple[str, list[str]]:
    if "\t" in line:
        head, _, tail = line.partition("\t")
        return head.strip(), tail.split()
    parts = line.split()
    if len(parts) < 2:
        raise InputError(where, "expected 'type.name' then x1 y1 x2 y2", "separate with a tab")
    return parts[0], parts[1:]


def _number(text: str, where: str, index: int) -> float:
    try:
        v = float(text)
    except ValueError:
        raise InputError(where, f"number {index + 1} is not a number: {text!r}") from None
    if not math.isfinite(v):
        raise InputError(where, f"number {index + 1} is not finite: {text!r}")
    if abs(v) > MAX_COORD:
        raise InputError(where, f"number {index + 1} is out of range", f"at most {MAX_COORD:g}")
    return v


def _door(name: str, extra: str, rect: Rect, lineno: int, where: str) -> MapDoor:
    parts = [p.strip() for p in extra.split(",")]
    if len(parts) not in (2, 3) or not all(parts[:2]):
        raise InputError(where, f"door {name!r}: expected ':roomA,roomB[,side]', got {extra!r}")
    side = _SIDE_ALIASES.get(parts[2], parts[2]) if len(parts) == 3 else ""
    if side and side not in SIDES:
        raise InputError(where, f"unknown door side {side!r}", "use one of " + ", ".join(SIDES))
    return MapDoor(name, rect, (parts[0], parts[1]), side, lineno)


def _fill_sides(smap: SemanticMap) -> SemanticMap:
    """Give every door without a side the side computed from the geometry."""
    rooms = {r.name: r.rect for r in smap.rooms}
    doors = tuple(
        replace(d, side=door_side(d.rect, rooms[d.rooms[0]]))
        if not d.side and d.rooms[0] in rooms
        else d
        for d in smap.doors
    )
    return replace(smap, doors=doors)


def _fmt(rect: Rect) -> str:
    return "".join(f"{v:9.3f}" for v in rect.as_tuple())


def format_map_text(smap: SemanticMap) -> str:
    """The text format of ``smap``: rooms, furniture, ways, then doors, one a line."""
    lines: list[str] = []
    for kind, _, e in smap.entities():
        head = f"{kind}.{e.name}"
        tail = _fmt(e.rect)
        if isinstance(e, MapRoom) and e.polygon:
            head += ":polygon"
            tail = "".join(f"{x:9.3f}{y:9.3f}" for x, y in e.polygon)
        elif isinstance(e, MapDoor):
            head += f":{e.rooms[0]},{e.rooms[1]}" + (f",{e.side}" if e.side else "")
        elif isinstance(e, MapFurniture) and e.height is not None:
            tail += f"{e.height:9.3f}"
        lines.append(f"{head}\t{tail}")
    return "\n".join(lines) + ("\n" if lines else "")


def read_map_text(path: str | Path) -> SemanticMap:
    """Read and check a map-editor text file; errors name ``path:line``."""
    p = Path(path)
    text = read_input_text(p, "map text file", missing="cannot read: no such file")
    return parse_map_text(text, str(p))


def write_map_text(smap: SemanticMap, path: str | Path) -> None:
    """Check ``smap`` and write it atomically in the text format.

    Raises:
        InputError: when the map has a problem (nothing is written then).
    """
    problems = validate(smap)
    if problems:
        p = problems[0]
        raise InputError(f"{path}: {p.where}", p.message, p.hint)
    atomic_write_text(path, format_map_text(smap))
