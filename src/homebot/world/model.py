"""The frozen world model: rooms, doors, furniture locations, objects, people.

A :class:`World` is a value. It describes one home as it truly is (for the
simulator) or as a file says it is; the robot's *beliefs* about it live in
:mod:`homebot.knowledge` and are made from a world by a belief policy.

Coordinates are metres in the map frame; angles are radians.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field, replace
from enum import StrEnum
from typing import TYPE_CHECKING, TypeVar

from homebot.errors import UnknownNameError

if TYPE_CHECKING:
    from homebot.world.gridmap import WorldMap

__all__ = [
    "Rect",
    "DoorState",
    "Room",
    "Door",
    "Location",
    "Object",
    "Person",
    "Pose",
    "Category",
    "CategoryTree",
    "World",
]


@dataclass(frozen=True, order=True)
class Rect:
    """An axis-aligned rectangle ``[x1, x2] × [y1, y2]`` with ``x1 <= x2`` and ``y1 <= y2``."""

    x1: float
    y1: float
    x2: float
    y2: float

    @property
    def width(self) -> float:
        """Extent along x."""
        return self.x2 - self.x1

    @property
    def depth(self) -> float:
        """Extent along y."""
        return self.y2 - self.y1

    @property
    def center(self) -> tuple[float, float]:
        """The centre point."""
        return ((self.x1 + self.x2) / 2.0, (self.y1 + self.y2) / 2.0)

    @property
    def area(self) -> float:
        """Width times depth."""
        return self.width * self.depth

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """True when ``(x, y)`` lies inside the rectangle grown by ``margin``."""
        return (
            self.x1 - margin <= x <= self.x2 + margin and self.y1 - margin <= y <= self.y2 + margin
        )

    def intersects(self, other: Rect, margin: float = 0.0) -> bool:
        """True when the two rectangles overlap (touching counts when ``margin > 0``)."""
        return not (
            other.x1 > self.x2 + margin
            or other.x2 < self.x1 - margin
            or other.y1 > self.y2 + margin
            or other.y2 < self.y1 - margin
        )

    def inside(self, other: Rect, tol: float = 1e-6) -> bool:
        """True when this rectangle lies within ``other``."""
        return (
            self.x1 >= other.x1 - tol
            and self.y1 >= other.y1 - tol
            and self.x2 <= other.x2 + tol
            and self.y2 <= other.y2 + tol
        )

    def as_tuple(self) -> tuple[float, float, float, float]:
        """``(x1, y1, x2, y2)``."""
        return (self.x1, self.y1, self.x2, self.y2)


@dataclass(frozen=True)
class Pose:
    """A planar pose: position and heading."""

    x: float
    y: float
    yaw: float = 0.0

    def distance(self, other: Pose) -> float:
        """Euclidean distance between the two positions."""
        return math.hypot(self.x - other.x, self.y - other.y)


class DoorState(StrEnum):
    """Whether a door can be passed."""

    OPEN = "open"
    CLOSED = "closed"
    LOCKED = "locked"


@dataclass(frozen=True)
class Room:
    """A room: a named rectangle, or a polygon (traced from a real map) inside ``rect``.

    Attributes:
        name: the room's name.
        rect: the room, or the bounding box of its polygon.
        polygon: the room's outline (counter-clockwise, three corners or more), or
            ``()`` when the rectangle is the room (see :mod:`homebot.world.shapes`).
    """

    name: str
    rect: Rect
    polygon: tuple[tuple[float, float], ...] = ()

    def contains(self, x: float, y: float, margin: float = 0.0) -> bool:
        """Whether the point lies in the room."""
        from homebot.world.shapes import contains

        return contains(self.rect, self.polygon, x, y, margin)


@dataclass(frozen=True)
class Door:
    """A door: a rectangle spanning the wall between two rooms."""

    name: str
    rect: Rect
    rooms: tuple[str, str]
    state: DoorState = DoorState.OPEN

    def other(self, room: str) -> str:
        """The room on the other side of ``room``."""
        a, b = self.rooms
        return b if room == a else a


@dataclass(frozen=True)
class Location:
    """A piece of furniture: a navigation beacon and maybe a placement surface.

    Attributes:
        name: instance name (``kitchen_table``).
        kind: furniture type (``table``, ``cupboard``, ...).
        room: the room it stands in.
        rect: its footprint.
        height: height of its top surface in metres.
        placement: whether objects may be put on it.
        beacon: whether the robot may navigate to it.
    """

    name: str
    kind: str
    room: str
    rect: Rect
    height: float
    placement: bool = True
    beacon: bool = True


@dataclass(frozen=True)
class Object:
    """A manipulable object standing on a location.

    Attributes:
        name: instance name (``beer1``).
        category: leaf category (``beer``).
        location: the location it stands on.
        size: ``(width, depth, height)`` in metres.
        offset: position relative to the location's centre, in metres.
    """

    name: str
    category: str
    location: str
    size: tuple[float, float, float] = (0.07, 0.07, 0.12)
    offset: tuple[float, float] = (0.0, 0.0)


@dataclass(frozen=True)
class Person:
    """A person, standing in a room."""

    name: str
    room: str
    pose: Pose


@dataclass(frozen=True)
class Category:
    """A node of the category tree.

    Attributes:
        name: the category (``beer``).
        parent: the parent category, ``None`` only for the root ``object``.
        graspable: whether the gripper can hold things of this category.
        priors: locations where such things are likely, most likely first.
    """

    name: str
    parent: str | None
    graspable: bool = True
    priors: tuple[str, ...] = ()


@dataclass(frozen=True)
class CategoryTree:
    """The category catalogue: ``beer ⊂ drink ⊂ object``."""

    categories: tuple[Category, ...]
    _by_name: Mapping[str, Category] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_by_name", {c.name: c for c in self.categories})

    def __contains__(self, name: object) -> bool:
        return name in self._by_name

    def __iter__(self) -> Iterator[Category]:
        return iter(self.categories)

    @property
    def names(self) -> tuple[str, ...]:
        """Every category name."""
        return tuple(c.name for c in self.categories)

    def get(self, name: str) -> Category:
        """The category called ``name``; raises :class:`UnknownNameError`."""
        try:
            return self._by_name[name]
        except KeyError:
            raise UnknownNameError("", "category", name, self._by_name) from None

    def ancestors(self, name: str) -> tuple[str, ...]:
        """``name`` and its ancestors, nearest first: ``beer, drink, object``."""
        chain: list[str] = []
        cur: str | None = name
        while cur is not None and cur not in chain:
            chain.append(cur)
            cur = self.get(cur).parent
        return tuple(chain)

    def is_a(self, name: str, ancestor: str) -> bool:
        """True when ``name`` is ``ancestor`` or below it."""
        return ancestor in self.ancestors(name)

    def graspable(self, name: str) -> bool:
        """Whether things of category ``name`` can be grasped (inherits upwards)."""
        return all(self.get(c).graspable for c in self.ancestors(name))

    def priors(self, name: str) -> tuple[str, ...]:
        """Likely locations for ``name``: its own list, then its ancestors', no repeats."""
        out: list[str] = []
        for c in self.ancestors(name):
            for loc in self.get(c).priors:
                if loc not in out:
                    out.append(loc)
        return tuple(out)

    def leaves_under(self, name: str) -> tuple[str, ...]:
        """Every category at or below ``name``."""
        return tuple(c.name for c in self.categories if self.is_a(c.name, name))


@dataclass(frozen=True)
class World:
    """One home: geometry, furniture, objects, people, the robot's start.

    The world is immutable; changing it (``with_object_on``, ...) returns a
    new world. Look-ups by name raise :class:`UnknownNameError` with a
    "did you mean".
    """

    name: str
    rooms: tuple[Room, ...]
    doors: tuple[Door, ...]
    locations: tuple[Location, ...]
    objects: tuple[Object, ...]
    people: tuple[Person, ...]
    robot_room: str
    robot_pose: Pose
    categories: CategoryTree
    speaker: str = ""
    grid_map: WorldMap | None = None
    """The occupancy map the world keeps (the truth of walls), or ``None``."""

    # ---- look-ups -------------------------------------------------------
    def room(self, name: str) -> Room:
        """The room called ``name``."""
        return _find(self.rooms, name, "room")

    def door(self, name: str) -> Door:
        """The door called ``name``."""
        return _find(self.doors, name, "door")

    def location(self, name: str) -> Location:
        """The location (furniture) called ``name``."""
        return _find(self.locations, name, "location")

    def object(self, name: str) -> Object:
        """The object called ``name``."""
        return _find(self.objects, name, "object")

    def person(self, name: str) -> Person:
        """The person called ``name``."""
        return _find(self.people, name, "person")

    def room_at(self, x: float, y: float) -> str | None:
        """The room containing the point, or ``None``."""
        for r in self.rooms:
            if r.contains(x, y):
                return r.name
        return None

    def doors_of(self, room: str) -> tuple[Door, ...]:
        """The doors that join ``room`` to another room."""
        return tuple(d for d in self.doors if room in d.rooms)

    def locations_in(self, room: str) -> tuple[Location, ...]:
        """The locations standing in ``room``."""
        return tuple(loc for loc in self.locations if loc.room == room)

    def objects_on(self, location: str) -> tuple[Object, ...]:
        """The objects standing on ``location``."""
        return tuple(o for o in self.objects if o.location == location)

    def object_room(self, name: str) -> str:
        """The room of the location an object stands on."""
        return self.location(self.object(name).location).room

    @property
    def names(self) -> frozenset[str]:
        """Every instance name in the world."""
        return frozenset(
            [r.name for r in self.rooms]
            + [d.name for d in self.doors]
            + [loc.name for loc in self.locations]
            + [o.name for o in self.objects]
            + [p.name for p in self.people]
        )

    @property
    def bounds(self) -> Rect:
        """The bounding rectangle of all rooms."""
        return Rect(
            min(r.rect.x1 for r in self.rooms),
            min(r.rect.y1 for r in self.rooms),
            max(r.rect.x2 for r in self.rooms),
            max(r.rect.y2 for r in self.rooms),
        )

    # ---- functional updates -------------------------------------------
    def with_object_on(self, name: str, location: str) -> World:
        """A copy in which object ``name`` stands on ``location``."""
        self.location(location)
        objs = tuple(
            replace(o, location=location, offset=(0.0, 0.0)) if o.name == name else o
            for o in self.objects
        )
        return replace(self, objects=objs)

    def without_object(self, name: str) -> World:
        """A copy without object ``name``."""
        self.object(name)
        return replace(self, objects=tuple(o for o in self.objects if o.name != name))

    def with_door_state(self, name: str, state: DoorState) -> World:
        """A copy in which door ``name`` is in ``state``."""
        self.door(name)
        doors = tuple(replace(d, state=state) if d.name == name else d for d in self.doors)
        return replace(self, doors=doors)


_T = TypeVar("_T", Room, Door, Location, Object, Person)


def _find(items: tuple[_T, ...], name: str, kind: str) -> _T:
    for it in items:
        if it.name == name:
            return it
    raise UnknownNameError("", kind, name, [i.name for i in items])
