"""The robot's beliefs: static knowledge plus fluents with provenance.

Beliefs are a value: every update returns new beliefs. They are made from
a world only by a belief policy (:mod:`homebot.knowledge.policies`) and then
change only through observations and action outcomes. They export the facts
a planner reads (:meth:`Beliefs.problem`), so the planner never sees the world.

Hypothetical objects (``o_a3_1``) stand for "a beer the command needs";
once one is matched with a real object (``beer1``) the real object's facts
are exported under the hypothetical name, so that the remaining plan, which
speaks of ``o_a3_1``, stays valid.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from enum import StrEnum
from functools import cached_property
from types import MappingProxyType

from homebot.knowledge.observations import (
    DoorObserved,
    LocationSearched,
    ObjectHeld,
    ObjectPlaced,
    ObjectSeen,
    Observation,
    PersonAbsent,
    PersonSeen,
    RobotAt,
)
from homebot.planning.atoms import Atom, parse_atom
from homebot.planning.problem import Problem
from homebot.world.model import CategoryTree, DoorState

__all__ = ["Provenance", "Fact", "StaticMap", "Beliefs", "ROBOT", "GRIPPER"]

ROBOT = "robot"
GRIPPER = "gripper"


class Provenance(StrEnum):
    """Where a belief comes from."""

    KNOWN = "known"  # given by the belief policy
    OBSERVED = "observed"  # seen, or the outcome of an action
    ASSUMED = "assumed"  # an open-world hypothesis


@dataclass(frozen=True)
class Fact:
    """A believed fluent: since when, and why."""

    provenance: Provenance
    t: float = 0.0


@dataclass(frozen=True)
class StaticMap:
    """What the robot knows and that does not change: the map and the catalogue.

    Attributes:
        rooms: room names.
        doors: door → the two rooms it joins.
        locations: furniture → its room.
        placement: furniture → whether objects may be put on it.
        people: person names.
        categories: the category tree with its priors.
    """

    rooms: tuple[str, ...]
    doors: Mapping[str, tuple[str, str]]
    locations: Mapping[str, str]
    placement: Mapping[str, bool]
    people: tuple[str, ...]
    categories: CategoryTree


def _frozen(d: dict[Atom, Fact]) -> Mapping[Atom, Fact]:
    return MappingProxyType(d)


def _copy(m: Mapping[Atom, Fact]) -> dict[Atom, Fact]:
    """A new dict of ``m``; a dict (or a read-only view of one) is copied without rehashing keys."""
    if isinstance(m, (dict, MappingProxyType)):
        return m.copy()
    return dict(m)


@dataclass(frozen=True)
class Beliefs:
    """The knowledge base of one robot at one moment.

    Attributes:
        static: the map and catalogue.
        fluents: believed fluents and where each comes from.
        objects: known object → category (real and hypothetical).
        hypotheses: hypothetical object → category.
        bindings: hypothetical object → the real object it turned out to be.
        searched: (location, category) pairs looked at without finding one.
        t: the time of the last update.
    """

    static: StaticMap
    fluents: Mapping[Atom, Fact]
    objects: Mapping[str, str] = field(default_factory=dict)
    hypotheses: Mapping[str, str] = field(default_factory=dict)
    bindings: Mapping[str, str] = field(default_factory=dict)
    searched: frozenset[tuple[str, str]] = frozenset()
    t: float = 0.0

    # ---- queries ------------------------------------------------------------
    def holds(self, atom: Atom | str) -> bool:
        """True when the fluent is believed."""
        a = parse_atom(atom) if isinstance(atom, str) else atom
        return a in self.fluents

    @cached_property
    def state(self) -> frozenset[Atom]:
        """The believed fluents as a planning state (hypothesis names in place of bound ones).

        Computed once per beliefs value (beliefs never change; updates make new ones).
        """
        rename = {real: hyp for hyp, real in self.bindings.items()}
        return frozenset(_rename(a, rename) for a in self.fluents)

    def robot_room(self) -> str | None:
        """The room the robot believes it is in."""
        for a in self.fluents:
            if a.pred == "inRoom" and a.args[0] == ROBOT:
                return str(a.args[1])
        return None

    def objects_at(self, location: str) -> list[str]:
        """Objects believed to be on ``location``."""
        return sorted(
            str(a.args[0]) for a in self.fluents if a.pred == "isPlaced" and a.args[1] == location
        )

    def where_is(self, obj: str) -> str | None:
        """The location an object is believed to be on."""
        for a in self.fluents:
            if a.pred == "isPlaced" and a.args[0] == obj:
                return str(a.args[1])
        return None

    def assumptions(self) -> list[Atom]:
        """The open-world hypotheses currently assumed."""
        return sorted(a for a in self.fluents if a.pred == "assume")

    def category_of(self, obj: str) -> str | None:
        """The category of a real or hypothetical object."""
        return self.hypotheses.get(obj) or self.objects.get(obj)

    # ---- export -----------------------------------------------------------------
    def problem(self, goal: Iterable[Atom], goal_not: Iterable[Atom] = ()) -> Problem:
        """The planning problem these beliefs pose for ``goal``."""
        hyps = tuple(sorted(self.hypotheses.items()))
        return Problem(self.statics, self.state, frozenset(goal), frozenset(goal_not), hyps)

    @cached_property
    def statics(self) -> frozenset[Atom]:
        """The static facts of :meth:`problem`: the map, the catalogue and the objects' types.

        Computed once per beliefs value, and handed on by updates that change
        only fluents (the executive asks for them before every step).
        """
        s = self.static
        statics: set[Atom] = {Atom("gripper", (GRIPPER,))}
        statics.update(Atom("room", (r,)) for r in s.rooms)
        for d, (a, b) in s.doors.items():
            statics.add(Atom("door", (d,)))
            statics.add(Atom("door", (d, a, b)))
            statics.add(Atom("door", (d, b, a)))
        for loc in s.locations:
            statics.add(Atom("location", (loc,)))
            statics.add(Atom("isPlacement", (loc, "true" if s.placement[loc] else "false")))
        statics.update(Atom("human", (p,)) for p in s.people)
        bound = set(self.bindings.values())
        for obj, cat in list(self.objects.items()) + list(self.hypotheses.items()):
            if obj in bound:
                continue
            statics.add(Atom("object", (obj,)))
            if s.categories.graspable(cat):
                statics.add(Atom("graspable", (obj,)))
        return frozenset(statics)

    # ---- updates ------------------------------------------------------------------
    def with_fluents(
        self,
        add: Iterable[Atom] = (),
        remove: Iterable[Atom] = (),
        provenance: Provenance = Provenance.OBSERVED,
        t: float | None = None,
    ) -> Beliefs:
        """New beliefs with ``add`` believed and ``remove`` no longer believed."""
        t = self.t if t is None else t
        real = dict(self.bindings)
        old = self.fluents
        f = _copy(old)
        gone: list[Atom] = []
        for a in remove:
            k = _rename(a, real)
            if f.pop(k, None) is not None:
                gone.append(k)
        fresh: list[Atom] = []
        for a in add:
            k = _rename(a, real)
            if k not in f and k not in old:  # not re-adding one removed just now
                fresh.append(k)
            f[k] = Fact(provenance, t)
        new = type(self)(  # as replace() makes it, without its generic field walk
            static=self.static,
            fluents=_frozen(f),
            objects=self.objects,
            hypotheses=self.hypotheses,
            bindings=self.bindings,
            searched=self.searched,
            t=max(self.t, t),
        )
        cached = self.__dict__
        if "statics" in cached:  # only fluents changed: the statics are still these
            new.__dict__["statics"] = cached["statics"]
        if "state" in cached:
            state = _next_state(cached["state"], len(old), f, gone, fresh, self.bindings)
            if state is not None:
                new.__dict__["state"] = state
        return new

    def after_state(self, new_state: frozenset[Atom], t: float) -> Beliefs:
        """New beliefs whose fluents are ``new_state`` (an action's predicted outcome)."""
        old = self.state
        return self.with_fluents(new_state - old, old - new_state, Provenance.OBSERVED, t)

    def assume(self, hyp: str, category: str, location: str, t: float | None = None) -> Beliefs:
        """Introduce (or move) the hypothesis that ``hyp`` of ``category`` is on ``location``."""
        hyps = dict(self.hypotheses)
        hyps[hyp] = category
        b = replace(self, hypotheses=MappingProxyType(hyps))
        old = [a for a in b.fluents if a.pred == "assume" and _inner_subject(a) == hyp]
        return b.with_fluents(
            [Atom("assume", (Atom("isPlaced", (hyp, location)),))], old, Provenance.ASSUMED, t
        )

    def drop_hypothesis(self, hyp: str) -> Beliefs:
        """Forget the hypothesis ``hyp`` entirely."""
        hyps = {k: v for k, v in self.hypotheses.items() if k != hyp}
        gone = [a for a in self.fluents if hyp in a.names]
        b = self.with_fluents((), gone)
        return replace(b, hypotheses=MappingProxyType(hyps))

    def bind(self, hyp: str, real: str) -> Beliefs:
        """Record that hypothesis ``hyp`` is the real object ``real``."""
        binds = dict(self.bindings)
        binds[hyp] = real
        # facts about the hypothesis now are facts about the real object
        f: dict[Atom, Fact] = {}
        for a, fact in self.fluents.items():
            f[_rename(a, {hyp: real})] = fact
        return replace(self, bindings=MappingProxyType(binds), fluents=_frozen(f))

    def observe(self, obs: Observation) -> Beliefs:
        """Fold one observation in."""
        t = obs.t
        if isinstance(obs, ObjectSeen):
            return self._seen(obs.obj, obs.category, obs.location, t)
        if isinstance(obs, LocationSearched):
            return self._searched(obs, t)
        if isinstance(obs, PersonSeen):
            old = [a for a in self.fluents if a.pred == "inRoom" and a.args[0] == obs.person]
            add = [Atom("inRoom", (obs.person, obs.room))]
            return self.with_fluents(add, old, Provenance.OBSERVED, t)
        if isinstance(obs, PersonAbsent):
            gone = [
                a
                for a in self.fluents
                if (a.pred == "isNear" and a.args == (obs.person, obs.location))
                # looked for in a whole room and not there: no longer believed in it
                or (a.pred == "inRoom" and a.args == (obs.person, obs.location))
            ]
            return self.with_fluents((), gone, Provenance.OBSERVED, t)
        if isinstance(obs, DoorObserved):
            a = Atom("open", (obs.door,))
            lock = Atom("locked", (obs.door,))
            if obs.state is DoorState.OPEN:
                return self.with_fluents([a], [lock], Provenance.OBSERVED, t)
            if obs.state is DoorState.LOCKED:
                return self.with_fluents([lock], [a], Provenance.OBSERVED, t)
            return self.with_fluents((), [a, lock], Provenance.OBSERVED, t)
        if isinstance(obs, RobotAt):
            old = [
                x
                for x in self.fluents
                if x.args and x.args[0] == ROBOT and x.pred in ("inRoom", "isNear")
            ]
            add = [Atom("inRoom", (ROBOT, obs.room))]
            if obs.near:
                add.append(Atom("isNear", (ROBOT, obs.near)))
            return self.with_fluents(add, old, Provenance.OBSERVED, t)
        if isinstance(obs, ObjectHeld):
            return self._held(obs, t)
        if isinstance(obs, ObjectPlaced):
            return self._seen(obs.obj, self.objects.get(obs.obj, "object"), obs.location, t)
        raise TypeError(f"not an observation: {obs!r}")

    def observe_all(self, observations: Iterable[Observation]) -> Beliefs:
        """Fold several observations in, in order."""
        b = self
        for o in observations:
            b = b.observe(o)
        return b

    # ---- helpers ---------------------------------------------------------------------
    def _seen(self, obj: str, category: str, location: str, t: float) -> Beliefs:
        if obj in self.objects and self.objects[obj] == category:
            b = self  # known as that already: the same beliefs
        else:
            objs = dict(self.objects)
            objs[obj] = category
            b = replace(self, objects=MappingProxyType(objs))
            if "state" in self.__dict__:  # the state does not depend on the objects
                b.__dict__["state"] = self.__dict__["state"]
        room = self.static.locations.get(location)
        old = [
            a
            for a in b.fluents
            if a.args and a.args[0] == obj and a.pred in ("isPlaced", "inRoom", "isHeld", "inHand")
        ]
        add = [Atom("isPlaced", (obj, location))]
        if room:
            add.append(Atom("inRoom", (obj, room)))
        return b.with_fluents(add, old, Provenance.OBSERVED, t)

    def _searched(self, obs: LocationSearched, t: float) -> Beliefs:
        b = self
        for o in b.objects_at(obs.location):
            real = b.bindings.get(o, o)
            if real not in obs.seen and o not in b.hypotheses:
                gone = [
                    a
                    for a in b.fluents
                    if a.args and a.args[0] == real and a.pred in ("isPlaced", "inRoom")
                ]
                b = b.with_fluents((), gone, Provenance.OBSERVED, t)
        cat = b.category_of(obs.looked_for) if obs.looked_for else None
        if obs.looked_for and cat is None and obs.looked_for in b.static.categories:
            cat = obs.looked_for
        if cat is not None:
            # a thing already bound to another hypothesis is not the one looked for
            taken = {real for hyp, real in b.bindings.items() if hyp != obs.looked_for}
            found = [
                o
                for o in obs.seen
                if o in b.objects and o not in taken and b.static.categories.is_a(b.objects[o], cat)
            ]
            if not found:
                b = replace(b, searched=b.searched | {(obs.location, cat)})
        return b

    def _held(self, obs: ObjectHeld, t: float) -> Beliefs:
        obj = obs.obj
        old = [
            a
            for a in self.fluents
            if a.args and a.args[0] == obj and a.pred in ("isPlaced", "inRoom", "isHeld", "inHand")
        ]
        add = [Atom("isHeld", (obj, obs.holder))]
        if obs.holder == ROBOT:
            add.append(Atom("inHand", (obj, obs.gripper)))
        return self.with_fluents(add, old, Provenance.OBSERVED, t)


def _next_state(
    state: frozenset[Atom],
    n_before: int,
    after: Mapping[Atom, Fact],
    gone: list[Atom],
    fresh: list[Atom],
    bindings: Mapping[str, str],
) -> frozenset[Atom] | None:
    """:attr:`Beliefs.state` of ``after`` from the state before: only the changed keys renamed.

    ``gone``: keys removed (and not added back); ``fresh``: keys that were
    not there. Exact when renaming maps no two keys to one atom, which is
    checked (every state had as many atoms as keys, no fresh atom is already
    there); ``None`` otherwise, and the state is then computed from all keys.
    """
    if len(state) != n_before:
        return None
    rename = {real: hyp for hyp, real in bindings.items()}
    out = set(state)
    for k in gone:
        if k not in after:
            out.discard(_rename(k, rename))
    for k in fresh:
        a = _rename(k, rename)
        if a in state:
            return None
        out.add(a)
    if len(out) != len(after):
        return None
    return frozenset(out)


def _inner_subject(a: Atom) -> str | None:
    if a.args and isinstance(a.args[0], Atom) and a.args[0].args:
        s = a.args[0].args[0]
        return s if isinstance(s, str) else None
    return None


def _rename(a: Atom, mapping: Mapping[str, str]) -> Atom:
    """``a`` with names replaced by ``mapping`` (``a`` itself when none of its names is mapped)."""
    if not mapping:
        return a
    args = a.args
    new = tuple([_rename(x, mapping) if isinstance(x, Atom) else mapping.get(x, x) for x in args])
    return a if new == args else Atom(a.pred, new)
