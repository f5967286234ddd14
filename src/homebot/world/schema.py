"""The world file schema: plain YAML data ⇄ the frozen :class:`~homebot.world.model.World`.

A world file has two layers, as pyrobosim's do: a *category catalogue* (the
tree ``beer ⊂ drink ⊂ object`` with graspability and default-location
priors) and the *instance layout* (rooms, doors, furniture locations,
objects, people, the robot's start). The top-level keys are::

    name: kejia_home            # required
    speaker: jamie              # optional: the person who says "me"
    categories: [{name, parent?, graspable?, priors?}, ...]
    rooms:      [{name, rect: [x1, y1, x2, y2]}, ...]
    doors:      [{name, rooms: [a, b], rect, state?: open|closed|locked}, ...]
    locations:  [{name, kind, room, rect, height, placement?, beacon?}, ...]
    objects:    [{name, category, location, size?: [w, d, h], offset?: [dx, dy]}, ...]
    people:     [{name, room, pose: [x, y, yaw?]}, ...]
    robot:      {room, pose: [x, y, yaw?]}
    map:        home.yaml      # optional: a ROS map_server map, relative to the world file

A room may be a polygon instead (``{name, polygon: [[x, y], ...]}``, three
corners or more); its rect is then the polygon's bounding box.

Validation is by hand, not by passing keys blindly into constructors: every
unknown key (with a "did you mean"), missing key, wrong type, empty rect,
dangling reference or duplicate name is an :class:`~homebot.errors.InputError`
whose ``where`` names the file, the line and the key path, e.g.
``kejia_home.yaml:12: rooms[2].name``. Geometric plausibility (is the door on
the wall, is every room reachable) is :func:`homebot.world.check.check_world`'s
job, so that a file with a misplaced sofa still loads and can be inspected.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any

from homebot.errors import InputError, did_you_mean
from homebot.limits import MAX_COORD, MAX_EXTENT, MAX_SIZE

if TYPE_CHECKING:
    from homebot.world.gridmap import WorldMap
from homebot.world.model import (
    Category,
    CategoryTree,
    Door,
    DoorState,
    Location,
    Object,
    Person,
    Pose,
    Rect,
    Room,
    World,
)

__all__ = [
    "KeyPath",
    "SourceMap",
    "format_path",
    "world_from_data",
    "world_to_data",
    "NAME_PATTERN",
]

#: One step of a key path: a mapping key or a sequence index.
KeyPath = tuple[str | int, ...]

#: Names become ASP constants, so they must look like one.
NAME_PATTERN = re.compile(r"^[a-z][a-z0-9_]*$")

_NAME_HINT = "names are lowercase letters, digits and '_', starting with a letter"

_PLURALS = {"category": "categories", "person": "people"}

_TOP_REQUIRED = ("name", "categories", "rooms", "locations", "robot")
_TOP_OPTIONAL = ("speaker", "doors", "objects", "people", "map")


@dataclass(frozen=True)
class SourceMap:
    """Where the values of a parsed document came from.

    Attributes:
        source: the file name (or ``"<string>"``) used in error messages.
        lines: key path → 1-based line of that key (or sequence item).
    """

    source: str = "<data>"
    lines: Mapping[KeyPath, int] = field(default_factory=dict)

    def line(self, path: KeyPath) -> int | None:
        """The line of ``path``, or of its nearest ancestor that has one."""
        for n in range(len(path), -1, -1):
            found = self.lines.get(path[:n])
            if found is not None:
                return found
        return None

    def where(self, path: KeyPath) -> str:
        """``file:LINE: key.path[2].name`` for an error message."""
        line = self.line(path)
        head = f"{self.source}:{line}" if line is not None else self.source
        dotted = format_path(path)
        return f"{head}: {dotted}" if dotted else head


def format_path(path: KeyPath) -> str:
    """Render a key path the way a person reads it: ``rooms[2].name``.

    >>> format_path(("rooms", 2, "name"))
    'rooms[2].name'
    """
    out = ""
    for step in path:
        if isinstance(step, int):
            out += f"[{step}]"
        else:
            out += f".{step}" if out else step
    return out


def _kind_of(value: object) -> str:
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"a boolean ({value})"
    if isinstance(value, Mapping):
        return "a mapping"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, str):
        return f"the text {value!r}"
    return f"{type(value).__name__} {value!r}"


class _Reader:
    """Typed accessors that raise :class:`InputError` naming file, line and key path."""

    def __init__(self, smap: SourceMap) -> None:
        self.smap = smap

    def error(self, path: KeyPath, problem: str, hint: str = "") -> InputError:
        return InputError(self.smap.where(path), problem, hint)

    def mapping(
        self,
        value: object,
        path: KeyPath,
        required: Sequence[str],
        optional: Sequence[str] = (),
    ) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            raise self.error(
                path,
                f"expected a mapping with keys {', '.join(required)}, got {_kind_of(value)}",
            )
        allowed = tuple(required) + tuple(optional)
        for key in value:
            if not isinstance(key, str):
                raise self.error(path, f"key {key!r} is not text")
            if key not in allowed:
                hint = did_you_mean(key, allowed) or "allowed keys: " + ", ".join(allowed)
                raise self.error(path + (key,), f"unknown key {key!r}", hint)
        for key in required:
            if key not in value:
                raise self.error(path, f"missing key {key!r}", f"add '{key}: ...'")
        return dict(value)

    def seq(self, value: object, path: KeyPath, *, nonempty: bool = False) -> list[Any]:
        if not isinstance(value, list):
            raise self.error(path, f"expected a list, got {_kind_of(value)}")
        if nonempty and not value:
            raise self.error(path, "the list is empty", "give at least one entry")
        return value

    def text(self, value: object, path: KeyPath) -> str:
        if not isinstance(value, str) or not value:
            raise self.error(path, f"expected a non-empty text, got {_kind_of(value)}")
        return value

    def name(self, value: object, path: KeyPath) -> str:
        text = self.text(value, path)
        if not NAME_PATTERN.match(text):
            raise self.error(path, f"bad name {text!r}", _NAME_HINT)
        return text

    def number(self, value: object, path: KeyPath, limit: float = MAX_COORD) -> float:
        """A finite number of at most ``limit`` in size (coordinates: metres from the origin)."""
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(path, f"expected a number, got {_kind_of(value)}")
        try:
            out = float(value)
        except OverflowError:  # an integer of hundreds of digits
            out = math.inf
        if not math.isfinite(out):
            raise self.error(path, "expected a finite number", f"at most {limit:g} in size")
        if abs(out) > limit:
            raise self.error(path, f"{out:g} is out of range", f"at most {limit:g} in size")
        return out

    def boolean(self, value: object, path: KeyPath) -> bool:
        if not isinstance(value, bool):
            raise self.error(path, f"expected true or false, got {_kind_of(value)}")
        return value

    def vector(
        self,
        value: object,
        path: KeyPath,
        sizes: Sequence[int],
        what: str,
        limit: float = MAX_COORD,
    ) -> list[float]:
        if not isinstance(value, list) or len(value) not in sizes:
            want = " or ".join(str(n) for n in sizes)
            raise self.error(path, f"expected {what} ({want} numbers), got {_kind_of(value)}")
        return [self.number(v, path + (i,), limit) for i, v in enumerate(value)]

    def rect(self, value: object, path: KeyPath) -> Rect:
        x1, y1, x2, y2 = self.vector(value, path, (4,), "a rect [x1, y1, x2, y2]")
        if not x1 < x2:
            raise self.error(path, f"rect has x2 ({x2}) <= x1 ({x1})", "write [x1, y1, x2, y2]")
        if not y1 < y2:
            raise self.error(path, f"rect has y2 ({y2}) <= y1 ({y1})", "write [x1, y1, x2, y2]")
        return Rect(x1, y1, x2, y2)

    def pose(self, value: object, path: KeyPath) -> Pose:
        nums = self.vector(value, path, (2, 3), "a pose [x, y, yaw]")
        return Pose(nums[0], nums[1], nums[2] if len(nums) == 3 else 0.0)

    def ref(self, value: object, path: KeyPath, kind: str, known: Mapping[str, Any]) -> str:
        name = self.text(value, path)
        if name not in known:
            plural = _PLURALS.get(kind, kind + "s")
            hint = did_you_mean(name, known) or f"known {plural}: " + ", ".join(sorted(known))
            raise self.error(path, f"unknown {kind} {name!r}", hint)
        return name


class _Names:
    """Instance names seen so far, to report duplicates across all kinds."""

    def __init__(self, reader: _Reader) -> None:
        self.reader = reader
        self.seen: dict[str, tuple[str, KeyPath]] = {}

    def add(self, name: str, kind: str, path: KeyPath) -> None:
        if name in self.seen:
            other_kind, other_path = self.seen[name]
            line = self.reader.smap.line(other_path)
            at = f" at line {line}" if line is not None else ""
            raise self.reader.error(
                path + ("name",),
                f"duplicate name {name!r} (already a {other_kind}{at})",
                "every room, door, location, object and person needs its own name",
            )
        self.seen[name] = (kind, path)


def _categories(r: _Reader, raw: object) -> tuple[list[Category], list[KeyPath]]:
    cats: list[Category] = []
    paths: list[KeyPath] = []
    seen: dict[str, int] = {}
    for i, item in enumerate(r.seq(raw, ("categories",), nonempty=True)):
        path: KeyPath = ("categories", i)
        d = r.mapping(item, path, ("name",), ("parent", "graspable", "priors"))
        name = r.name(d["name"], path + ("name",))
        if name in seen:
            raise r.error(path + ("name",), f"duplicate category {name!r}", "merge the two entries")
        seen[name] = i
        parent_raw = d.get("parent")
        parent = None if parent_raw is None else r.name(parent_raw, path + ("parent",))
        graspable = r.boolean(d.get("graspable", True), path + ("graspable",))
        priors = tuple(
            r.name(p, path + ("priors", j))
            for j, p in enumerate(r.seq(d.get("priors", []), path + ("priors",)))
        )
        cats.append(Category(name, parent, graspable, priors))
        paths.append(path)
    by_name = {c.name: c for c in cats}
    for cat, path in zip(cats, paths, strict=True):
        if cat.parent is not None:
            r.ref(cat.parent, path + ("parent",), "category", by_name)
        chain = [cat.name]
        cur = cat.parent
        while cur is not None:
            if cur in chain:
                loop = " → ".join(chain + [cur])
                hint = "the root category has no parent"
                raise r.error(path + ("parent",), f"category cycle {loop}", hint)
            chain.append(cur)
            cur = by_name[cur].parent
    return cats, paths


def _check_extent(r: _Reader, rooms: Mapping[str, Room]) -> None:
    """A world's rooms span at most :data:`~homebot.limits.MAX_EXTENT` metres a side.

    The occupancy grid covers the rooms' bounding box; bounding it here means
    every world that loads can be rasterised, driven in and exported.
    """
    if not rooms:
        return
    rects = [room.rect for room in rooms.values()]
    for axis, lo, hi in (
        ("x", min(q.x1 for q in rects), max(q.x2 for q in rects)),
        ("y", min(q.y1 for q in rects), max(q.y2 for q in rects)),
    ):
        if hi - lo > MAX_EXTENT:
            raise r.error(
                ("rooms",),
                f"the rooms span {hi - lo:g} m along {axis}, more than {MAX_EXTENT:g} m",
                "a home fits in a grid of that size; are the coordinates in metres?",
            )


def world_from_data(data: object, smap: SourceMap | None = None) -> World:
    """Validate parsed YAML data and build the frozen :class:`World`.

    Args:
        data: what ``yaml.safe_load`` returned for a world file.
        smap: where the values came from (for line numbers in errors).

    Raises:
        InputError: on the first problem, naming file, line and key path.
    """
    r = _Reader(smap or SourceMap())
    top = r.mapping(data, (), _TOP_REQUIRED, _TOP_OPTIONAL)
    world_name = r.name(top["name"], ("name",))
    cats, cat_paths = _categories(r, top["categories"])
    cat_names = {c.name: c for c in cats}
    names = _Names(r)

    rooms: dict[str, Room] = {}
    for i, item in enumerate(r.seq(top["rooms"], ("rooms",), nonempty=True)):
        path: KeyPath = ("rooms", i)
        d = r.mapping(item, path, ("name",), ("rect", "polygon"))
        name = r.name(d["name"], path + ("name",))
        names.add(name, "room", path)
        rooms[name] = _room(r, d, name, path)

    _check_extent(r, rooms)

    doors: list[Door] = []
    for i, item in enumerate(r.seq(top.get("doors", []), ("doors",))):
        path = ("doors", i)
        d = r.mapping(item, path, ("name", "rooms", "rect"), ("state",))
        name = r.name(d["name"], path + ("name",))
        names.add(name, "door", path)
        pair = d["rooms"]
        if not isinstance(pair, list) or len(pair) != 2:
            raise r.error(path + ("rooms",), f"expected two rooms [a, b], got {_kind_of(pair)}")
        a = r.ref(pair[0], path + ("rooms", 0), "room", rooms)
        b = r.ref(pair[1], path + ("rooms", 1), "room", rooms)
        if a == b:
            raise r.error(path + ("rooms",), f"a door must join two rooms, got {a!r} twice")
        state_raw = r.text(d.get("state", "open"), path + ("state",))
        states = [s.value for s in DoorState]
        if state_raw not in states:
            hint = did_you_mean(state_raw, states) or "one of " + ", ".join(states)
            raise r.error(path + ("state",), f"unknown door state {state_raw!r}", hint)
        doors.append(Door(name, r.rect(d["rect"], path + ("rect",)), (a, b), DoorState(state_raw)))

    locations: dict[str, Location] = {}
    for i, item in enumerate(r.seq(top["locations"], ("locations",))):
        path = ("locations", i)
        d = r.mapping(
            item, path, ("name", "kind", "room", "rect", "height"), ("placement", "beacon")
        )
        name = r.name(d["name"], path + ("name",))
        names.add(name, "location", path)
        height = r.number(d["height"], path + ("height",), MAX_SIZE)
        if height < 0:
            raise r.error(path + ("height",), f"height {height} is negative")
        locations[name] = Location(
            name=name,
            kind=r.name(d["kind"], path + ("kind",)),
            room=r.ref(d["room"], path + ("room",), "room", rooms),
            rect=r.rect(d["rect"], path + ("rect",)),
            height=height,
            placement=r.boolean(d.get("placement", True), path + ("placement",)),
            beacon=r.boolean(d.get("beacon", True), path + ("beacon",)),
        )

    for cat, cpath in zip(cats, cat_paths, strict=True):
        for j, prior in enumerate(cat.priors):
            r.ref(prior, cpath + ("priors", j), "location", locations)

    objects: list[Object] = []
    for i, item in enumerate(r.seq(top.get("objects", []), ("objects",))):
        path = ("objects", i)
        d = r.mapping(item, path, ("name", "category", "location"), ("size", "offset"))
        name = r.name(d["name"], path + ("name",))
        names.add(name, "object", path)
        obj = Object(
            name=name,
            category=r.ref(d["category"], path + ("category",), "category", cat_names),
            location=r.ref(d["location"], path + ("location",), "location", locations),
        )
        if "size" in d:  # absent keys keep the model's defaults
            w, dp, h = r.vector(d["size"], path + ("size",), (3,), "a size [w, d, h]", MAX_SIZE)
            if min(w, dp, h) <= 0:
                raise r.error(path + ("size",), "sizes must be positive")
            obj = replace(obj, size=(w, dp, h))
        if "offset" in d:
            dx, dy = r.vector(d["offset"], path + ("offset",), (2,), "an offset [dx, dy]")
            obj = replace(obj, offset=(dx, dy))
        objects.append(obj)

    people: list[Person] = []
    for i, item in enumerate(r.seq(top.get("people", []), ("people",))):
        path = ("people", i)
        d = r.mapping(item, path, ("name", "room", "pose"))
        name = r.name(d["name"], path + ("name",))
        names.add(name, "person", path)
        people.append(
            Person(
                name,
                r.ref(d["room"], path + ("room",), "room", rooms),
                r.pose(d["pose"], path + ("pose",)),
            )
        )

    robot = r.mapping(top["robot"], ("robot",), ("room", "pose"))
    robot_room = r.ref(robot["room"], ("robot", "room"), "room", rooms)
    robot_pose = r.pose(robot["pose"], ("robot", "pose"))

    speaker = ""
    if top.get("speaker") is not None:
        speaker = r.ref(top["speaker"], ("speaker",), "person", {p.name: p for p in people})

    grid_map = None
    if top.get("map") is not None:
        grid_map = _grid_map(r, top["map"])
    return World(
        grid_map=grid_map,
        name=world_name,
        rooms=tuple(rooms.values()),
        doors=tuple(doors),
        locations=tuple(locations.values()),
        objects=tuple(objects),
        people=tuple(people),
        robot_room=robot_room,
        robot_pose=robot_pose,
        categories=CategoryTree(tuple(cats)),
        speaker=speaker,
    )


def _room(r: _Reader, d: Mapping[str, Any], name: str, path: KeyPath) -> Room:
    if "rect" not in d and "polygon" not in d:
        raise r.error(path, "missing key 'rect'", "or give the room a polygon: [[x, y], ...]")
    if "rect" in d and "polygon" in d:
        raise r.error(path, "a room has a rect or a polygon, not both")
    if "rect" in d:
        return Room(name, r.rect(d["rect"], path + ("rect",)))
    where = path + ("polygon",)
    corners = r.seq(d["polygon"], where, nonempty=True)
    pts = tuple(
        tuple(r.vector(c, where + (i,), (2,), "a corner [x, y]")) for i, c in enumerate(corners)
    )
    from homebot.world import shapes

    if len(pts) < 3 or abs(shapes.polygon_area(pts)) < 1e-6:  # type: ignore[arg-type]
        raise r.error(where, "a polygon needs three corners or more around an area")
    if shapes.polygon_area(pts) < 0:  # type: ignore[arg-type]
        pts = pts[::-1]
    poly = tuple((float(x), float(y)) for x, y in pts)
    return Room(name, shapes.bounding_rect(poly), poly)


def _grid_map(r: _Reader, value: object) -> WorldMap:
    import os

    from homebot.world.gridmap import load_world_map

    if not isinstance(value, str) or not value:
        raise r.error(("map",), f"expected the path of a map_server YAML, got {value!r}")
    source = r.smap.source
    base = os.path.dirname(os.path.abspath(source)) if os.path.isfile(source) else os.getcwd()
    return load_world_map(value, base, r.smap.where(("map",)))


def _rect(r: Rect) -> list[float]:
    return [float(v) for v in r.as_tuple()]


def _pose(p: Pose) -> list[float]:
    return [float(p.x), float(p.y), float(p.yaw)]


def world_to_data(world: World) -> dict[str, Any]:
    """The plain data of a world file (every field spelled out), for :func:`yaml.safe_dump`.

    ``world_from_data(world_to_data(w)) == w`` for every valid world.
    """
    cats: list[dict[str, Any]] = []
    for c in world.categories:
        entry: dict[str, Any] = {"name": c.name}
        if c.parent is not None:
            entry["parent"] = c.parent
        entry["graspable"] = c.graspable
        if c.priors:
            entry["priors"] = list(c.priors)
        cats.append(entry)
    data: dict[str, Any] = {"name": world.name}
    if world.speaker:
        data["speaker"] = world.speaker
    data["categories"] = cats
    data["rooms"] = [
        {"name": r.name, "polygon": [[float(x), float(y)] for x, y in r.polygon]}
        if r.polygon
        else {"name": r.name, "rect": _rect(r.rect)}
        for r in world.rooms
    ]
    data["doors"] = [
        {"name": d.name, "rooms": list(d.rooms), "rect": _rect(d.rect), "state": d.state.value}
        for d in world.doors
    ]
    data["locations"] = [
        {
            "name": loc.name,
            "kind": loc.kind,
            "room": loc.room,
            "rect": _rect(loc.rect),
            "height": float(loc.height),
            "placement": loc.placement,
            "beacon": loc.beacon,
        }
        for loc in world.locations
    ]
    data["objects"] = [
        {
            "name": o.name,
            "category": o.category,
            "location": o.location,
            "size": [float(v) for v in o.size],
            "offset": [float(v) for v in o.offset],
        }
        for o in world.objects
    ]
    data["people"] = [{"name": p.name, "room": p.room, "pose": _pose(p.pose)} for p in world.people]
    data["robot"] = {"room": world.robot_room, "pose": _pose(world.robot_pose)}
    if world.grid_map is not None:
        data["map"] = world.grid_map.path
    return data
