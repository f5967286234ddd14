"""The semantic map: named rectangles of rooms, doors, furniture and ways.

This is the model behind the paper's map editor (figures 4 and 5): four
entity types, each an axis-aligned rectangle in map coordinates (metres).
A door joins two rooms; a piece of furniture stands in a room and may have
a surface height; a way is a free waypoint or corridor the robot may use.

A :class:`SemanticMap` is a value. :func:`validate` lists what is wrong with
one (the editor shows these live, the importers raise on the first);
:func:`semantic_from_world` derives one from any homebot world.

>>> from homebot.world.model import Rect
>>> m = SemanticMap(rooms=(MapRoom("a", Rect(0, 0, 2, 2)), MapRoom("b", Rect(2, 0, 4, 2))),
...                 doors=(MapDoor("d", Rect(1.9, 0.5, 2.1, 1.5), ("a", "b"), "left"),))
>>> [p.message for p in validate(m)]
[]
>>> door_side(Rect(1.9, 0.5, 2.1, 1.5), Rect(0, 0, 2, 2))
'left'
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Literal

from homebot.errors import UnknownNameError
from homebot.world import shapes
from homebot.world.model import Rect, World

__all__ = [
    "ENTITY_TYPES",
    "SIDES",
    "NAME_PATTERN",
    "MapRoom",
    "MapDoor",
    "MapFurniture",
    "MapWay",
    "SemanticMap",
    "Problem",
    "validate",
    "door_side",
    "door_axis",
    "semantic_from_world",
]

EntityType = Literal["room", "door", "furniture", "way"]

#: The four entity types of the paper's map editor, in file order.
ENTITY_TYPES: tuple[EntityType, ...] = ("room", "furniture", "way", "door")

#: Where a door's first room lies relative to the door.
SIDES: tuple[str, ...] = ("left", "right", "top", "bottom")

#: Names become ASP constants in the planner: lower-case first letter, then ``[a-z0-9_]``.
NAME_PATTERN = re.compile(r"^[a-z][a-z0-9_]*$")

#: Tolerance (metres) when asking whether rectangles touch or contain each other.
TOUCH = 0.02


@dataclass(frozen=True)
class MapRoom:
    """A room: a named rectangle, or a polygon with ``rect`` its bounding box.

    Attributes:
        name: the room's name.
        rect: the room (or the polygon's bounding box).
        line: source line (text format) or 0; not part of equality.
        polygon: the room's outline (counter-clockwise), or ``()`` for a rectangle.
    """

    name: str
    rect: Rect
    line: int = field(default=0, compare=False)
    polygon: tuple[tuple[float, float], ...] = ()

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether the point lies in the room."""
        return shapes.contains(self.rect, self.polygon, x, y, margin)


@dataclass(frozen=True)
class MapDoor:
    """A door: a rectangle across the wall between two rooms.

    Attributes:
        name: the door's name.
        rect: the door's rectangle; it must touch both rooms.
        rooms: the two rooms it joins, ``(first, second)``.
        side: where ``first`` lies relative to the door (one of :data:`SIDES`), or
            ``""`` when unknown.
        line: source line (text format) or 0; not part of equality.
    """

    name: str
    rect: Rect
    rooms: tuple[str, str]
    side: str = ""
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class MapFurniture:
    """A piece of furniture: a rectangle inside a room, maybe with a surface height."""

    name: str
    rect: Rect
    height: float | None = None
    line: int = field(default=0, compare=False)


@dataclass(frozen=True)
class MapWay:
    """A way: a free waypoint or corridor the robot may use."""

    name: str
    rect: Rect
    line: int = field(default=0, compare=False)


Entity = MapRoom | MapDoor | MapFurniture | MapWay


@dataclass(frozen=True)
class Problem:
    """One thing wrong with a semantic map.

    Attributes:
        kind: the entity type (``room``, ``door``, ...).
        index: position of the entity among those of its type.
        name: the entity's name (maybe empty).
        line: the source line, or 0.
        message: what is wrong, for a person.
        hint: how to fix it, or ``""``.
    """

    kind: str
    index: int
    name: str
    line: int
    message: str
    hint: str = ""

    @property
    def where(self) -> str:
        """``line N`` when known, else ``door[2] 'name'``."""
        if self.line:
            return f"line {self.line}"
        return f"{self.kind}[{self.index}] {self.name!r}"


@dataclass(frozen=True)
class SemanticMap:
    """Rooms, doors, furniture and ways of one home, in map coordinates."""

    rooms: tuple[MapRoom, ...] = ()
    doors: tuple[MapDoor, ...] = ()
    furniture: tuple[MapFurniture, ...] = ()
    ways: tuple[MapWay, ...] = ()

    def entities(self) -> Iterator[tuple[EntityType, int, Entity]]:
        """Every entity as ``(type, index within its type, entity)``, in file order."""
        groups: tuple[tuple[EntityType, tuple[Entity, ...]], ...] = (
            ("room", self.rooms),
            ("furniture", self.furniture),
            ("way", self.ways),
            ("door", self.doors),
        )
        for kind, items in groups:
            for i, e in enumerate(items):
                yield kind, i, e

    @property
    def room_names(self) -> tuple[str, ...]:
        """The rooms' names, in order."""
        return tuple(r.name for r in self.rooms)

    def room(self, name: str) -> MapRoom:
        """The room called ``name``; raises :class:`UnknownNameError`."""
        for r in self.rooms:
            if r.name == name:
                return r
        raise UnknownNameError("", "room", name, self.room_names)

    def rooms_at(self, x: float, y: float) -> tuple[str, ...]:
        """The rooms whose rectangle contains the point."""
        return tuple(r.name for r in self.rooms if r.contains(x, y))

    def room_of(self, rect: Rect) -> str | None:
        """The room a rectangle stands in: one containing all of it, else its centre.

        Returns ``None`` when the centre lies in no room.
        """
        for r in self.rooms:
            if shapes.rect_inside(r.rect, r.polygon, rect, TOUCH):
                return r.name
        found = self.rooms_at(*rect.center)
        return found[0] if found else None

    def rooms_touching(self, rect: Rect) -> tuple[str, ...]:
        """The rooms whose rectangle overlaps ``rect`` by more than a sliver."""
        return tuple(
            r.name
            for r in self.rooms
            if _overlap(rect, r.rect) and shapes.rect_touches(r.rect, r.polygon, rect, TOUCH)
        )


def _overlap(a: Rect, b: Rect, tol: float = TOUCH) -> bool:
    """True when the rectangles overlap or touch (within ``tol``) along a segment."""
    ox = min(a.x2, b.x2) - max(a.x1, b.x1)
    oy = min(a.y2, b.y2) - max(a.y1, b.y1)
    return ox >= -tol and oy >= -tol and max(ox, oy) > tol


def door_axis(rect: Rect) -> Literal["x", "y"]:
    """The axis a door's wall runs along: the rectangle's longer side.

    A door across a vertical wall (rooms west and east) is long in ``y``.
    """
    return "y" if rect.depth >= rect.width else "x"


def door_side(door: Rect, room: Rect) -> str:
    """Where ``room`` lies relative to the door: ``left``/``right`` or ``bottom``/``top``.

    The direction is the wall's normal (across the door's short side); the sign
    comes from the room's centre against the door's centre.
    """
    dx, dy = door.center
    rx, ry = room.center
    if door_axis(door) == "y":
        return "left" if rx < dx else "right"
    return "bottom" if ry < dy else "top"


def validate(smap: SemanticMap) -> list[Problem]:
    """Every problem with ``smap``, in entity order (empty when it is usable).

    Checked: names present, well-formed and unique (over all types, as the
    world needs); rectangles with positive size; doors joining two distinct,
    existing rooms and touching both; door sides spelled right; furniture
    inside a room with a non-negative height.
    """
    problems: list[Problem] = []
    counts = Counter(e.name for _, _, e in smap.entities() if e.name)
    rooms = {r.name: r for r in smap.rooms}

    for kind, i, e in smap.entities():

        def add(message: str, hint: str = "", kind: str = kind, i: int = i, e: Entity = e) -> None:
            problems.append(Problem(kind, i, e.name, e.line, message, hint))

        if not e.name:
            add(f"unnamed {kind}", "give it a name such as kitchen or room_1")
        elif not NAME_PATTERN.match(e.name):
            add(f"bad name {e.name!r}", "use a lower-case letter, then letters, digits or _")
        elif counts[e.name] > 1:
            add(f"duplicate name {e.name!r}", "every entity needs its own name")
        r = e.rect
        if not (r.x2 > r.x1 and r.y2 > r.y1):
            add(
                f"empty or inverted rectangle ({r.x1:.3f}, {r.y1:.3f}, {r.x2:.3f}, {r.y2:.3f})",
                "x2 must exceed x1 and y2 must exceed y1",
            )
            continue
        if isinstance(e, MapDoor):
            problems.extend(_door_problems(smap, e, i, rooms))
        elif isinstance(e, MapFurniture):
            if smap.room_of(e.rect) is None:
                add(f"furniture {e.name!r} is outside every room", "move it into a room")
            if e.height is not None and e.height < 0:
                add(f"negative height {e.height:.3f}")
    return problems


def _door_problems(
    smap: SemanticMap, door: MapDoor, index: int, rooms: dict[str, MapRoom]
) -> list[Problem]:
    out: list[Problem] = []

    def add(message: str, hint: str = "") -> None:
        out.append(Problem("door", index, door.name, door.line, message, hint))

    a, b = door.rooms
    named = [n for n in (a, b) if n]
    if len(named) < 2:
        touching = [n for n in smap.rooms_touching(door.rect) if n]
        hint = "it touches " + (", ".join(touching) if touching else "no room")
        add(f"door {door.name!r} must join two rooms", hint)
        return out
    if a == b:
        add(f"door {door.name!r} joins {a!r} to itself", "name two different rooms")
        return out
    missing = False
    for n in (a, b):
        if n not in rooms:
            err = UnknownNameError("", "room", n, rooms)
            add(f"door {door.name!r} names a room that does not exist: {n!r}", err.hint)
            missing = True
    if missing:
        return out
    for n in (a, b):
        room = rooms[n]
        if not (_overlap(door.rect, room.rect)
                and shapes.rect_touches(room.rect, room.polygon, door.rect, TOUCH)):  # fmt: skip
            add(f"door {door.name!r} does not touch room {n!r}", "move the door onto their wall")
    if door.side and door.side not in SIDES:
        add(f"unknown door side {door.side!r}", "use one of " + ", ".join(SIDES))
    return out


def semantic_from_world(world: World) -> SemanticMap:
    """The semantic map of a homebot world: its rooms, doors and furniture (no ways)."""
    doors = tuple(
        MapDoor(d.name, d.rect, d.rooms, door_side(d.rect, world.room(d.rooms[0]).rect))
        for d in world.doors
    )
    return SemanticMap(
        rooms=tuple(MapRoom(r.name, r.rect, polygon=r.polygon) for r in world.rooms),
        doors=doors,
        furniture=tuple(MapFurniture(loc.name, loc.rect, loc.height) for loc in world.locations),
    )
