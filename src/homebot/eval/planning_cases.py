"""Planning problems on generated homes: the cases of ``benchmarks/planning.py`` and its tests.

Each case is a :class:`~homebot.planning.problem.Problem` made from the
omniscient beliefs of ``generate_home(rooms, objects, seed)`` (every object
known, every door's state believed as it is), with hypothetical beers
assumed on the placement furniture farthest from the robot and a goal of
one kind:

* ``deliver1`` … ``deliver4``: that many beers handed to the speaker;
* ``mix``: one beer to the speaker and one object put on a placement of
  another room;
* ``held``: the robot starts with an object in its hand that the goal does
  not name, and one beer goes to the speaker;
* ``goal_not``: one beer to the speaker and a known object must no longer
  stand where it stands;
* ``closed``: two beers to the speaker and a closed door on the robot's
  shortest way to the first one (a bridge of the door graph when there is one);
* ``detour``: one beer, a closed door on the way that a path of open doors
  goes round;
* ``locked``: one beer, a locked door on the way (known locked) with a way round;
* ``door_goal``: one beer and a far closed door that must end open.
* ``into_room``: three beers put into the speaker's room (``inRoom``, and
  none left in the gripper: the goal "bring three drinks to the living
  room" gets from the task layer).

Doors are changed in the problem's facts only (``open``/``locked``), so
the same generated home serves every case. Everything is seeded.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from homebot.eval.homes import generate_home
from homebot.knowledge.beliefs import Beliefs
from homebot.knowledge.policies import make_beliefs
from homebot.planning.atoms import Atom
from homebot.planning.problem import Problem
from homebot.world.model import World

__all__ = [
    "CASES",
    "GOAL_OBJECTS",
    "SMALL_KINDS",
    "PlanningCase",
    "make_case",
    "case_problem",
    "small_case",
]

#: The goal kinds, in the benchmark's order.
CASES = (
    "deliver1",
    "deliver2",
    "deliver3",
    "deliver4",
    "mix",
    "held",
    "goal_not",
    "closed",
    "detour",
    "locked",
    "door_goal",
    "into_room",
)

#: Objects the goal names (real or hypothetical) per case, the benchmark's "objects".
GOAL_OBJECTS = {
    "deliver1": 1,
    "deliver2": 2,
    "deliver3": 3,
    "deliver4": 4,
    "mix": 2,
    "held": 2,
    "goal_not": 2,
    "closed": 2,
    "detour": 1,
    "locked": 1,
    "door_goal": 1,
    "into_room": 3,
}


@dataclass(frozen=True)
class PlanningCase:
    """One benchmark problem and what it is."""

    rooms: int
    kind: str
    seed: int
    problem: Problem
    note: str


def _graph(world: World) -> dict[str, list[tuple[str, str]]]:
    adj: dict[str, list[tuple[str, str]]] = {r.name: [] for r in world.rooms}
    for d in world.doors:
        a, b = d.rooms
        adj[a].append((b, d.name))
        adj[b].append((a, d.name))
    return adj


def _bfs(
    adj: dict[str, list[tuple[str, str]]], start: str, banned: frozenset[str] = frozenset()
) -> tuple[dict[str, int], dict[str, tuple[str, str]]]:
    dist = {start: 0}
    parent: dict[str, tuple[str, str]] = {}
    queue = deque([start])
    while queue:
        cur = queue.popleft()
        for nxt, door in adj[cur]:
            if door not in banned and nxt not in dist:
                dist[nxt] = dist[cur] + 1
                parent[nxt] = (cur, door)
                queue.append(nxt)
    return dist, parent


def _path_doors(parent: dict[str, tuple[str, str]], start: str, goal: str) -> list[str]:
    out: list[str] = []
    node = goal
    while node != start:
        node, door = parent[node]
        out.append(door)
    return list(reversed(out))


def _far_placements(world: World, dist: dict[str, int], n: int, skip: set[str]) -> list[str]:
    """``n`` placements in different rooms, farthest from the robot first."""
    far = sorted(
        (loc for loc in world.locations if loc.placement and loc.room not in skip),
        key=lambda loc: (-dist.get(loc.room, -1), loc.name),
    )
    out: list[str] = []
    rooms: set[str] = set()
    for loc in far:
        if loc.room not in rooms:
            out.append(loc.name)
            rooms.add(loc.room)
        if len(out) == n:
            break
    return out


def make_case(rooms: int, kind: str, seed: int = 1, objects: int | None = None) -> PlanningCase:
    """The problem of ``kind`` (one of :data:`CASES`) on ``generate_home(rooms, objects, seed)``."""
    if kind not in CASES:
        raise ValueError(f"unknown case {kind!r}; use one of {', '.join(CASES)}")
    world = generate_home(rooms, 2 * rooms if objects is None else objects, seed)
    adj = _graph(world)
    start = world.robot_room
    dist, parent = _bfs(adj, start)
    room_of = {loc.name: loc.room for loc in world.locations}
    beliefs: Beliefs = make_beliefs(world, "omniscient")
    n_beers = {"deliver2": 2, "deliver3": 3, "deliver4": 4, "closed": 2, "into_room": 3}.get(
        kind, 1
    )
    spots = _far_placements(world, dist, n_beers, set())
    goal: list[Atom] = []
    goal_not: list[Atom] = []
    for i, loc in enumerate(spots):
        beliefs = beliefs.assume(f"h_beer{i + 1}", "beer", loc)
        goal.append(Atom("isHeld", (f"h_beer{i + 1}", world.speaker)))
    problem = beliefs.problem(goal)
    init = set(problem.init)
    note = ""
    target_room = room_of[spots[0]]
    way = _path_doors(parent, start, target_room)
    objs = sorted(world.objects, key=lambda o: (-dist.get(room_of[o.location], -1), o.name))
    if kind == "mix":
        obj = next(o for o in objs if room_of[o.location] != target_room)
        dest = _far_placements(world, dist, 1, {room_of[obj.location], target_room})[0]
        goal.append(Atom("isPlaced", (obj.name, dest)))
        note = f"{obj.name} to {dest}"
    elif kind == "held":
        obj = objs[-1]
        grip = next(str(a.args[0]) for a in problem.statics if a.pred == "gripper")
        init -= {Atom("isPlaced", (obj.name, obj.location)), Atom("empty", (grip,))}
        init -= {Atom("inRoom", (obj.name, room_of[obj.location]))}
        init |= {Atom("isHeld", (obj.name, "robot")), Atom("inHand", (obj.name, grip))}
        note = f"holding {obj.name}"
    elif kind == "goal_not":
        obj = objs[len(objs) // 2]
        goal_not.append(Atom("isPlaced", (obj.name, obj.location)))
        note = f"not isPlaced({obj.name},{obj.location})"
    elif kind in ("closed", "detour", "locked"):
        door = _pick_door(adj, start, target_room, way, need_detour=kind != "closed")
        init.discard(Atom("open", (door,)))
        if kind == "locked":
            init.add(Atom("locked", (door,)))
        note = f"{door} {'locked' if kind == 'locked' else 'closed'}"
    elif kind == "into_room":
        dest = room_of.get(world.speaker) or next(
            str(a.args[1])
            for a in problem.init
            if a.pred == "inRoom" and a.args[0] == world.speaker
        )
        grip = next(str(a.args[0]) for a in problem.statics if a.pred == "gripper")
        goal = [Atom("inRoom", (str(g.args[0]), dest)) for g in goal]
        goal_not.extend(Atom("inHand", (str(g.args[0]), grip)) for g in goal)
        note = f"into {dest}"
    elif kind == "door_goal":
        door = _far_door(world, dist, way)
        init.discard(Atom("open", (door,)))
        goal.append(Atom("open", (door,)))
        note = f"open({door})"
    problem = Problem(
        problem.statics, frozenset(init), frozenset(goal), frozenset(goal_not), problem.hypotheses
    )
    return PlanningCase(rooms, kind, seed, problem, note)


def case_problem(rooms: int, kind: str, seed: int = 1, objects: int | None = None) -> Problem:
    """Only the problem of :func:`make_case`."""
    return make_case(rooms, kind, seed, objects).problem


def _pick_door(
    adj: dict[str, list[tuple[str, str]]],
    start: str,
    goal: str,
    way: list[str],
    *,
    need_detour: bool,
) -> str:
    """A door of ``way``: with a way round it (``need_detour``) or, if possible, without."""
    best: tuple[int, str] | None = None
    for door in way:
        dist, _ = _bfs(adj, start, frozenset({door}))
        has_detour = goal in dist
        if has_detour == need_detour:
            # prefer the longest detour (or, for a bridge, the door nearest the goal)
            score = dist[goal] if has_detour else way.index(door)
            if best is None or score > best[0]:
                best = (score, door)
    if best is None:
        return way[len(way) // 2] if way else next(d for v in adj.values() for _, d in v)
    return best[1]


def _far_door(world: World, dist: dict[str, int], way: list[str]) -> str:
    """A door off the robot's way, as far from the robot as possible."""
    doors = sorted(
        (d for d in world.doors if d.name not in way),
        key=lambda d: (-min(dist.get(r, 0) for r in d.rooms), d.name),
    )
    return (doors or list(world.doors))[0].name


#: The goal kinds :func:`small_case` draws from.
SMALL_KINDS = ("deliver1", "deliver2", "mix", "held", "goal_not", "door_goal")


def small_case(index: int, kinds: tuple[str, ...] = SMALL_KINDS) -> PlanningCase:
    """Small problem number ``index``: 4–6 rooms, doors drawn open, closed or locked.

    The home is ``generate_home(4 + index % 3, 6, index)``, the goal kind
    ``kinds[index % len(kinds)]`` (:data:`SMALL_KINDS` by default); then
    every door is closed with probability 0.3 and locked with probability
    0.1 (known locked: ``locked(D)``), drawn from a generator seeded with
    ``index``. Some problems have no plan (the
    locked doors cut the goal off): both planners must agree on that too.
    """
    import numpy as np

    kind = kinds[index % len(kinds)]
    case = make_case(4 + index % 3, kind, seed=index, objects=6)
    rng = np.random.default_rng(index)
    init = set(case.problem.init)
    doors = sorted(
        str(a.args[0]) for a in case.problem.statics if a.pred == "door" and len(a.args) == 1
    )
    changed = []
    for d in doors:
        u = rng.random()
        if u < 0.1:
            init.discard(Atom("open", (d,)))
            init.add(Atom("locked", (d,)))
            changed.append(f"{d} locked")
        elif u < 0.4:
            init.discard(Atom("open", (d,)))
            changed.append(f"{d} closed")
    p = case.problem
    problem = Problem(p.statics, frozenset(init), p.goal, p.goal_not, p.hypotheses)
    note = "; ".join(x for x in (case.note, ", ".join(changed)) if x)
    return PlanningCase(case.rooms, kind, index, problem, note)
