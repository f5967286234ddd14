"""The topological map of figure 4: rooms as nodes, doors as edges, with metric data.

Navigation between rooms (the paper's ``moveIn``) needs more than the graph:
where each door's centre is and a point in front of it on each side (the
robot "moves to a point in front of the centre of the door and then goes
through the door"), and where each room's centre is. :class:`TopoMap` holds
exactly that, built from a :class:`~homebot.maps.semantic.SemanticMap` or a
world, and answers neighbour and shortest-route questions.

>>> from homebot.maps.editor_format import parse_map_text
>>> m = parse_map_text("room.a\\t0 0 2 2\\nroom.b\\t2 0 4 2\\ndoor.d:a,b\\t1.9 0.5 2.1 1.5\\n")
>>> t = build_topology(m)
>>> t.neighbours("a")
(('d', 'b'),)
>>> t.edge("d").approach_for("a")
(1.5, 1.0)
>>> t.route("a", "b")
('d',)
"""

from __future__ import annotations

import heapq
import math
from collections.abc import Mapping
from dataclasses import dataclass

from homebot.errors import InputError, UnknownNameError
from homebot.maps.semantic import SemanticMap, door_axis, semantic_from_world
from homebot.world.model import DoorState, Rect, World

__all__ = ["TopoNode", "TopoEdge", "TopoMap", "build_topology", "topology_from_world"]

Point = tuple[float, float]


@dataclass(frozen=True)
class TopoNode:
    """A room of the graph: its name, rectangle and centre."""

    room: str
    rect: Rect
    center: Point


@dataclass(frozen=True)
class TopoEdge:
    """A door of the graph.

    Attributes:
        door: the door's name.
        rooms: the two rooms it joins.
        center: the door's centre.
        approach: ``(room, point)`` for both rooms: the point in front of the door's
            centre on that room's side, where the robot lines up before passing.
        width: the door's clear width (its long side).
        state: ``open``, ``closed`` or ``locked`` (semantic maps: open by default).
    """

    door: str
    rooms: tuple[str, str]
    center: Point
    approach: tuple[tuple[str, Point], tuple[str, Point]]
    width: float
    state: DoorState = DoorState.OPEN

    def approach_for(self, room: str) -> Point:
        """The approach point on ``room``'s side."""
        for name, point in self.approach:
            if name == room:
                return point
        raise UnknownNameError("", f"room of door {self.door}", room, self.rooms)

    def other(self, room: str) -> str:
        """The room across the door from ``room``."""
        a, b = self.rooms
        return b if room == a else a


@dataclass(frozen=True)
class TopoMap:
    """Rooms joined by doors, with centres and approach points."""

    nodes: tuple[TopoNode, ...]
    edges: tuple[TopoEdge, ...]

    def node(self, room: str) -> TopoNode:
        """The node of ``room``."""
        for n in self.nodes:
            if n.room == room:
                return n
        raise UnknownNameError("", "room", room, [n.room for n in self.nodes])

    def edge(self, door: str) -> TopoEdge:
        """The edge of ``door``."""
        for e in self.edges:
            if e.door == door:
                return e
        raise UnknownNameError("", "door", door, [e.door for e in self.edges])

    def neighbours(self, room: str, *, passable_only: bool = False) -> tuple[tuple[str, str], ...]:
        """``(door, other room)`` for every door of ``room``, in edge order."""
        self.node(room)
        return tuple(
            (e.door, e.other(room))
            for e in self.edges
            if room in e.rooms and (not passable_only or e.state is DoorState.OPEN)
        )

    def route(self, start: str, goal: str, *, passable_only: bool = True) -> tuple[str, ...] | None:
        """The doors of the shortest route from ``start`` to ``goal``, or ``None``.

        Lengths are metric: room centre → approach point → door centre →
        approach point → ... → room centre. Closed and locked doors are skipped
        unless ``passable_only`` is false.
        """
        self.node(goal)
        start_point = self.node(start).center
        best: dict[str, float] = {start: 0.0}
        # (cost, tie-break, room, point where the robot stands, doors so far)
        heap: list[tuple[float, int, str, Point, tuple[str, ...]]] = [
            (0.0, 0, start, start_point, ())
        ]
        counter = 1
        while heap:
            cost, _, room, here, doors = heapq.heappop(heap)
            if room == goal:
                return doors
            if cost > best.get(room, math.inf):
                continue
            for door, nxt in self.neighbours(room, passable_only=passable_only):
                e = self.edge(door)
                a, b = e.approach_for(room), e.approach_for(nxt)
                step = _dist(here, a) + _dist(a, e.center) + _dist(e.center, b)
                if cost + step < best.get(nxt, math.inf):
                    best[nxt] = cost + step
                    heapq.heappush(heap, (cost + step, counter, nxt, b, doors + (door,)))
                    counter += 1
        return None

    def to_json(self) -> dict[str, object]:
        """A JSON-able dict: ``nodes`` and ``edges`` with their metric data."""
        return {
            "nodes": [
                {"room": n.room, "rect": list(n.rect.as_tuple()), "center": list(n.center)}
                for n in self.nodes
            ],
            "edges": [
                {
                    "door": e.door,
                    "rooms": list(e.rooms),
                    "center": list(e.center),
                    "approach": {r: list(p) for r, p in e.approach},
                    "width": e.width,
                    "state": str(e.state),
                }
                for e in self.edges
            ],
        }


def _dist(p: Point, q: Point) -> float:
    return math.hypot(p[0] - q[0], p[1] - q[1])


def _approach(door: Rect, room: Rect, distance: float) -> Point:
    """The point ``distance`` in front of the door's centre, on ``room``'s side."""
    cx, cy = door.center
    rx, ry = room.center
    if door_axis(door) == "y":  # wall runs along y: step along x
        sign = -1.0 if rx < cx else 1.0
        candidates = [(cx + sign * distance, cy), (cx - sign * distance, cy)]
    else:
        sign = -1.0 if ry < cy else 1.0
        candidates = [(cx, cy + sign * distance), (cx, cy - sign * distance)]
    for p in candidates:
        if room.contains(*p):
            return p
    return candidates[0]


def build_topology(
    smap: SemanticMap,
    *,
    approach_distance: float = 0.5,
    door_states: Mapping[str, DoorState] | None = None,
) -> TopoMap:
    """Build the topological map of a semantic map.

    Args:
        smap: a semantic map whose doors name existing rooms (see
            :func:`homebot.maps.semantic.validate`).
        approach_distance: how far in front of a door's centre the robot lines up.
        door_states: state of each door by name; doors not named are open.

    Raises:
        InputError: when a door names a room that is not in the map.
    """
    if approach_distance <= 0:
        raise InputError("approach_distance", f"must be positive, got {approach_distance}")
    states = dict(door_states or {})
    nodes = tuple(TopoNode(r.name, r.rect, r.rect.center) for r in smap.rooms)
    rects = {r.name: r.rect for r in smap.rooms}
    edges: list[TopoEdge] = []
    for d in smap.doors:
        for n in d.rooms:
            if n not in rects:
                raise UnknownNameError(f"door {d.name}", "room", n, rects)
        a, b = d.rooms
        width = max(d.rect.width, d.rect.depth)
        approach = (
            (a, _approach(d.rect, rects[a], approach_distance)),
            (b, _approach(d.rect, rects[b], approach_distance)),
        )
        edges.append(
            TopoEdge(
                d.name, d.rooms, d.rect.center, approach, width, states.get(d.name, DoorState.OPEN)
            )
        )
    return TopoMap(nodes, tuple(edges))


def topology_from_world(world: World, *, approach_distance: float = 0.5) -> TopoMap:
    """The topological map of a homebot world, with its doors' states."""
    return build_topology(
        semantic_from_world(world),
        approach_distance=approach_distance,
        door_states={d.name: d.state for d in world.doors},
    )
