"""``check_world``: is a world plausible as a home the robot can work in?

The loader (:mod:`homebot.world.schema`) rejects files that cannot even be
built; this checker looks at a built :class:`~homebot.world.model.World`
(from a file, a generator or code) and lists every plausibility problem
instead of stopping at the first, in the spirit of Gymnasium's
``env_checker``: rooms reachable from the robot's room, doors on the wall
between the two rooms they join, furniture inside its room, objects on
existing furniture within its top, people and robot on free floor, known
categories and priors.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator
from dataclasses import dataclass

from homebot.world.model import Rect, World

__all__ = ["Problem", "check_world", "shared_wall", "straddles_wall"]

_TOL = 1e-6


@dataclass(frozen=True)
class Problem:
    """One plausibility problem of a world.

    Attributes:
        where: what it is about, e.g. ``"door study_corridor1"``.
        message: what is wrong, for a person.
        severity: ``"error"`` (the world is broken) or ``"warning"`` (a task that needs
            this thing cannot succeed; ``world check --strict`` treats it as an error).
    """

    where: str
    message: str
    severity: str = "error"

    def __str__(self) -> str:
        return f"{self.where}: {self.message}"


def shared_wall(a: Rect, b: Rect, tol: float = _TOL) -> Rect | None:
    """The wall segment two rooms share (a zero-width rect), or ``None`` if they do not touch.

    >>> shared_wall(Rect(0, 0, 2, 2), Rect(2, 1, 4, 3))
    Rect(x1=2, y1=1, x2=2, y2=2)
    """
    x1, x2 = max(a.x1, b.x1), min(a.x2, b.x2)
    y1, y2 = max(a.y1, b.y1), min(a.y2, b.y2)
    if x2 < x1 - tol or y2 < y1 - tol:
        return None
    vertical = abs(x2 - x1) <= tol and y2 - y1 > tol
    horizontal = abs(y2 - y1) <= tol and x2 - x1 > tol
    if not (vertical or horizontal):
        return None
    return Rect(x1, y1, x1 if vertical else x2, y1 if horizontal else y2)


def straddles_wall(door: Rect, a: Rect, b: Rect, tol: float = _TOL) -> bool:
    """True when ``door`` crosses the wall shared by rooms ``a`` and ``b`` and lies along it."""
    wall = shared_wall(a, b, tol)
    if wall is None:
        return False
    if wall.x1 == wall.x2:  # vertical wall at x = wall.x1
        return door.x1 < wall.x1 < door.x2 and door.y1 >= wall.y1 - tol and door.y2 <= wall.y2 + tol
    return door.y1 < wall.y1 < door.y2 and door.x1 >= wall.x1 - tol and door.x2 <= wall.x2 + tol


def _duplicates(world: World) -> Iterator[Problem]:
    seen: set[str] = set()
    kinds: Iterable[tuple[str, Iterable[str]]] = (
        ("room", (r.name for r in world.rooms)),
        ("door", (d.name for d in world.doors)),
        ("location", (loc.name for loc in world.locations)),
        ("object", (o.name for o in world.objects)),
        ("person", (p.name for p in world.people)),
    )
    for kind, names in kinds:
        for name in names:
            if name in seen:
                yield Problem(f"{kind} {name}", "the name is used twice")
            seen.add(name)


def _reachability(world: World, rooms: dict[str, Rect]) -> Iterator[Problem]:
    if world.robot_room not in rooms:
        return
    reached = {world.robot_room}
    todo = deque([world.robot_room])
    while todo:
        room = todo.popleft()
        for door in world.doors_of(room):
            nxt = door.other(room)
            if nxt in rooms and nxt not in reached:
                reached.add(nxt)
                todo.append(nxt)
    for name in rooms:
        if name not in reached:
            yield Problem(
                f"room {name}", f"not reachable from the robot's room {world.robot_room!r}"
            )


def _doors(world: World, rooms: dict[str, Rect]) -> Iterator[Problem]:
    for door in world.doors:
        where = f"door {door.name}"
        a, b = door.rooms
        missing = [r for r in door.rooms if r not in rooms]
        if missing:
            yield Problem(where, f"joins missing room(s) {', '.join(map(repr, missing))}")
            continue
        if a == b:
            yield Problem(where, f"joins room {a!r} to itself")
            continue
        for room in (a, b):
            if not door.rect.intersects(rooms[room], margin=_TOL):
                yield Problem(where, f"its rect does not touch room {room!r}")
        if shared_wall(rooms[a], rooms[b]) is None:
            yield Problem(where, f"rooms {a!r} and {b!r} share no wall")


def _locations(world: World, rooms: dict[str, Rect]) -> Iterator[Problem]:
    for loc in world.locations:
        where = f"location {loc.name}"
        if loc.room not in rooms:
            yield Problem(where, f"stands in missing room {loc.room!r}")
        elif not loc.rect.inside(rooms[loc.room]):
            yield Problem(where, f"is not inside its room {loc.room!r}")
        if loc.height < 0:
            yield Problem(where, f"has negative height {loc.height}")


def _objects(world: World) -> Iterator[Problem]:
    locations = {loc.name: loc for loc in world.locations}
    for obj in world.objects:
        where = f"object {obj.name}"
        if obj.category not in world.categories:
            yield Problem(where, f"has unknown category {obj.category!r}")
        loc = locations.get(obj.location)
        if loc is None:
            yield Problem(where, f"stands on missing location {obj.location!r}")
            continue
        w, d, _h = obj.size
        dx, dy = obj.offset
        half_w, half_d = loc.rect.width / 2, loc.rect.depth / 2
        if abs(dx) + w / 2 > half_w + _TOL or abs(dy) + d / 2 > half_d + _TOL:
            yield Problem(where, f"hangs over the edge of {loc.name!r} (offset {obj.offset})")


def _on_floor(
    world: World, rooms: dict[str, Rect], where: str, room: str, x: float, y: float
) -> Iterator[Problem]:
    if room not in rooms:
        yield Problem(where, f"is in missing room {room!r}")
        return
    if not rooms[room].contains(x, y):
        yield Problem(where, f"stands at ({x:g}, {y:g}), outside its room {room!r}")
    for loc in world.locations:
        if loc.rect.contains(x, y):
            yield Problem(where, f"stands inside the furniture {loc.name!r}")


def _categories(world: World) -> Iterator[Problem]:
    names = set(world.categories.names)
    locations = {loc.name for loc in world.locations}
    for cat in world.categories:
        where = f"category {cat.name}"
        if cat.parent is not None and cat.parent not in names:
            yield Problem(where, f"has unknown parent {cat.parent!r}")
        chain = [cat.name]
        cur = cat.parent
        while cur is not None and cur in names:
            if cur in chain:
                yield Problem(where, "is part of a cycle of parents")
                break
            chain.append(cur)
            cur = world.categories.get(cur).parent
        for prior in cat.priors:
            if prior not in locations:
                yield Problem(where, f"prior names missing location {prior!r}")


def check_world(world: World) -> list[Problem]:
    """Every plausibility problem of ``world`` (an empty list when it is fine).

    Checks: unique names; every room reachable from the robot's room through
    doors in any state; every door joins two distinct existing rooms that
    share a wall, and its rect touches both; furniture inside its room;
    objects on existing furniture, within its top, of known categories;
    people and the robot inside their rooms and not inside furniture; the
    speaker is a person; category parents and priors exist, no cycles.
    """
    rooms = {r.name: r.rect for r in world.rooms}
    problems: list[Problem] = []
    problems += _duplicates(world)
    problems += _reachability(world, rooms)
    problems += _doors(world, rooms)
    problems += _locations(world, rooms)
    problems += _objects(world)
    for person in world.people:
        p = person.pose
        problems += _on_floor(world, rooms, f"person {person.name}", person.room, p.x, p.y)
    rp = world.robot_pose
    problems += _on_floor(world, rooms, "robot", world.robot_room, rp.x, rp.y)
    if world.speaker and world.speaker not in {p.name for p in world.people}:
        problems.append(Problem("speaker", f"{world.speaker!r} is not a person of the world"))
    problems += _categories(world)
    if world.grid_map is not None:
        from homebot.world.check_grid import grid_problems

        problems += grid_problems(world)
    return problems
