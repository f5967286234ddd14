"""Belief policies: how much of a world the robot knows when a task starts.

This is the one place where beliefs are made from a world. A policy is a
named function; the registry feeds the CLI and scenario files.
"""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType

from homebot.errors import UnknownNameError
from homebot.knowledge.beliefs import GRIPPER, ROBOT, Beliefs, Fact, Provenance, StaticMap
from homebot.planning.atoms import Atom
from homebot.world.model import DoorState, World

__all__ = ["static_map", "make_beliefs", "policy_names", "POLICIES"]


def static_map(world: World) -> StaticMap:
    """The map and catalogue of ``world`` (what no policy hides)."""
    return StaticMap(
        rooms=tuple(r.name for r in world.rooms),
        doors=MappingProxyType({d.name: d.rooms for d in world.doors}),
        locations=MappingProxyType({loc.name: loc.room for loc in world.locations}),
        placement=MappingProxyType({loc.name: loc.placement for loc in world.locations}),
        people=tuple(p.name for p in world.people),
        categories=world.categories,
    )


def _base(world: World, *, people: bool, doors: bool) -> tuple[dict[Atom, Fact], dict[str, str]]:
    k = Fact(Provenance.KNOWN, 0.0)
    f: dict[Atom, Fact] = {
        Atom("inRoom", (ROBOT, world.robot_room)): k,
        Atom("empty", (GRIPPER,)): k,
    }
    for loc in world.locations:
        f[Atom("inRoom", (loc.name, loc.room))] = k
    for d in world.doors:
        if not doors or d.state is DoorState.OPEN:
            f[Atom("open", (d.name,))] = k
    if people:
        for p in world.people:
            f[Atom("inRoom", (p.name, p.room))] = k
    return f, {}


def map_and_people(world: World) -> Beliefs:
    """The paper's demo: the map (doors believed open) and the people's rooms; no objects."""
    f, objs = _base(world, people=True, doors=False)
    return Beliefs(static_map(world), MappingProxyType(f), MappingProxyType(objs))


def map_only(world: World) -> Beliefs:
    """Only the map: doors believed open, no people, no objects."""
    f, objs = _base(world, people=False, doors=False)
    return Beliefs(static_map(world), MappingProxyType(f), MappingProxyType(objs))


def omniscient(world: World) -> Beliefs:
    """Everything the world holds, doors' states included."""
    f, _ = _base(world, people=True, doors=True)
    k = Fact(Provenance.KNOWN, 0.0)
    objs = {}
    for o in world.objects:
        objs[o.name] = o.category
        f[Atom("isPlaced", (o.name, o.location))] = k
        f[Atom("inRoom", (o.name, world.location(o.location).room))] = k
    return Beliefs(static_map(world), MappingProxyType(f), MappingProxyType(objs))


POLICIES: dict[str, Callable[[World], Beliefs]] = {
    "map_and_people": map_and_people,
    "map_only": map_only,
    "omniscient": omniscient,
}


def policy_names() -> list[str]:
    """The registered policy names."""
    return sorted(POLICIES)


def make_beliefs(world: World, policy: str = "map_and_people") -> Beliefs:
    """Beliefs of a robot about ``world`` under the named policy."""
    try:
        fn = POLICIES[policy]
    except KeyError:
        raise UnknownNameError("--beliefs", "belief policy", policy, POLICIES) from None
    return fn(world)
