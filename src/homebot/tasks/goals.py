"""Frames + beliefs → goals, with open-world assumptions where beliefs are silent.

This is the paper's goal generation (Table 2). For "Bring a beer from the
kitchen for me" the beliefs know no beer in the kitchen, so a hypothetical
object ``o_a3_1`` (frame slot 3 is the Object; ``1`` is the first such
object) is introduced with ``assume(isPlaced(o_a3_1, kitchen_table))``, the
most likely place for a drink in the kitchen by the category priors, and
the goal is ``isHeld(o_a3_1, jamie)``.

Frames are done in order: each becomes one :class:`SubGoal` (a find that is
followed by a frame about the same object only lends it its source).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace

from homebot.errors import InputError
from homebot.knowledge.beliefs import GRIPPER, ROBOT, Beliefs, Provenance
from homebot.language.frames import Frame, FrameAction
from homebot.planning.atoms import Atom

__all__ = ["Hypothesis", "SubGoal", "Task", "make_task", "goal_task", "hypothesis_name"]


def hypothesis_name(index: int) -> str:
    """The paper's name of the ``index``-th hypothetical object (``o_a3_1``)."""
    return f"o_a3_{index}"


@dataclass(frozen=True)
class Hypothesis:
    """A hypothetical object the task needs: its category and where to look."""

    name: str
    category: str
    source: str | None  # a room, a location, or None for anywhere
    not_at: str | None = None  # where it cannot be: the place a put takes it to


@dataclass(frozen=True)
class SubGoal:
    """The goal of one frame (``frame`` is ``None`` for a goal given as atoms)."""

    frame: Frame | None
    goal: frozenset[Atom]
    goal_not: frozenset[Atom] = frozenset()

    def describe(self) -> str:
        """The goal as text."""
        parts = [str(g) for g in sorted(self.goal)] + [f"not {g}" for g in sorted(self.goal_not)]
        return ", ".join(parts)


@dataclass(frozen=True)
class Task:
    """What a command asks for: sub-goals in order, and the hypotheses they rely on."""

    frames: tuple[Frame, ...]
    subgoals: tuple[SubGoal, ...]
    hypotheses: tuple[Hypothesis, ...]

    def hypothesis(self, name: str) -> Hypothesis | None:
        """The hypothesis called ``name``."""
        for h in self.hypotheses:
            if h.name == name:
                return h
        return None


def make_task(frames: Sequence[Frame], beliefs: Beliefs) -> tuple[Task, Beliefs]:
    """Goals for ``frames`` and the beliefs with the assumptions they need."""
    if not frames:
        raise InputError("command", "the command asks for nothing", "say what to bring or find")
    frames = _merge_finds(list(frames))
    builder = _Builder(beliefs)
    subgoals = tuple(g for f in frames for g in _one_by_one(builder.subgoal(f)))
    return Task(tuple(frames), subgoals, tuple(builder.hyps)), builder.beliefs


ONE_BY_ONE_FROM = 3
"""A get/put of this many objects or more is achieved one object at a time.

With one gripper every object is its own trip, so one plan for all of them
needs a horizon that grows with the count (three drinks: 17 steps and more);
in turn, each is a short plan. Two stay one goal (the plans of the paper's
"two cokes" are unchanged).
"""


def _one_by_one(sub: SubGoal) -> list[SubGoal]:
    if sub.frame is None or sub.frame.action not in (FrameAction.GET, FrameAction.PUT):
        return [sub]
    if sub.goal_not:
        return [sub]
    if len(sub.goal) < ONE_BY_ONE_FROM:
        return [sub]
    return [SubGoal(sub.frame, frozenset([g])) for g in sorted(sub.goal)]


def goal_task(goal: frozenset[Atom], goal_not: frozenset[Atom] = frozenset()) -> Task:
    """A task of one sub-goal given as atoms (no command, no hypotheses).

    This is how a goal of a user's own domain (``clean(kitchen_table)``) is run:
    the language knows only the bundled verbs.
    """
    if not goal and not goal_not:
        raise InputError("goal", "the goal is empty", "e.g. goal='isHeld(beer1,jamie)'")
    return Task((), (SubGoal(None, goal, goal_not),), ())


def _merge_finds(frames: list[Frame]) -> list[Frame]:
    """Fold "find X in R, then take it and ..." into the frame that takes X."""
    out: list[Frame] = []
    pending: Frame | None = None
    for f in frames:
        if pending is not None and f.object == pending.object and f.source is None:
            f = replace(f, source=pending.source)
        pending = None
        if f.action is FrameAction.FIND and not f.object_is_person:
            pending = f
        out.append(f)
    merged: list[Frame] = []
    for i, f in enumerate(out):
        nxt = out[i + 1] if i + 1 < len(out) else None
        if (
            f.action is FrameAction.FIND
            and not f.object_is_person
            and nxt is not None
            and nxt.object == f.object
        ):
            continue
        merged.append(f)
    return merged


#: How many things of one kind not yet known may be assumed on one surface. A
#: bound on the hypotheses a count makes (each is a plan variable), not a
#: physical capacity: more than this on one surface is refused in one line.
MAX_ASSUMED_PER_PLACE = 4


class _Builder:
    def __init__(self, beliefs: Beliefs) -> None:
        self.beliefs = beliefs
        self.hyps: list[Hypothesis] = []
        self.used: set[str] = set()

    # ---- objects -----------------------------------------------------------
    def _things(self, f: Frame) -> list[str]:
        """Objects for the frame: known matching ones at the source, else hypotheses."""
        if f.object is None:
            raise InputError(
                "command", f"'{f.action.value}' needs an object", "say what to bring, put or find"
            )
        b = self.beliefs
        cats = b.static.categories
        if f.object not in cats:  # an instance name
            if f.object in b.objects:
                self.used.add(f.object)
                return [f.object]
            raise InputError(
                f"object {f.object!r}",
                "the robot knows nothing about this object yet",
                "name its category instead (e.g. 'a beer') so it can look for one",
            )
        known = [
            o
            for o, c in sorted(b.objects.items())
            if cats.is_a(c, f.object)
            and o not in self.used
            and self._at_source(o, f.source)
            and o not in b.bindings.values()
        ]
        self._check_count(f, len(known))
        out: list[str] = []
        for i in range(f.number):
            if i < len(known):
                out.append(known[i])
                self.used.add(known[i])
                continue
            name = hypothesis_name(len(self.hyps) + 1)
            goal = f.goal if f.action is FrameAction.PUT else None
            hyp = Hypothesis(name, f.object, f.source, not_at=goal)
            loc = next_location(self.beliefs, hyp)
            if loc is None:
                raise InputError(
                    f"object {f.object!r}",
                    f"there is no place to look for a {f.object}"
                    + (f" in {f.source}" if f.source else ""),
                )
            self.hyps.append(hyp)
            self.beliefs = self.beliefs.assume(name, f.object, loc)
            out.append(name)
        return out

    def _check_count(self, f: Frame, known: int) -> None:
        """Refuse a count the home cannot hold before making a hypothesis for each.

        A thing not yet known may be assumed on any surface where it could
        stand (the source, the source room's surfaces, else every surface),
        up to :data:`MAX_ASSUMED_PER_PLACE` of a kind on each (two fruits may
        well share the dining table), so at most ``known + 4 × surfaces`` of
        them can be fetched: "bring 1000 beers" is one line, not minutes of
        planning.
        """
        s = self.beliefs.static
        if f.source is not None and f.source in s.locations:
            places = 1
        elif f.source in s.rooms:
            places = sum(1 for loc, room in s.locations.items() if room == f.source)
        else:
            places = sum(1 for loc in s.locations if s.placement.get(loc, False))
        cap = known + MAX_ASSUMED_PER_PLACE * places
        if f.number > cap:
            where = f" in {f.source}" if f.source else ""
            raise InputError(
                f"number {f.number}",
                f"only {cap} {f.object}(s) are known or could be assumed{where}",
                f"ask for at most {cap}",
            )

    def _at_source(self, obj: str, source: str | None) -> bool:
        if source is None:
            return self.beliefs.where_is(obj) is not None
        loc = self.beliefs.where_is(obj)
        if loc is None:
            return False
        return loc == source or self.beliefs.static.locations.get(loc) == source

    # ---- frames ------------------------------------------------------------
    def subgoal(self, f: Frame) -> SubGoal:
        s = self.beliefs.static
        if f.action is FrameAction.GET:
            person = f.goal or ROBOT  # "take the cup": the robot just holds it
            if person != ROBOT and person not in s.people:
                raise InputError("command", f"'get' needs a person to bring it to, not {person!r}")
            objs = self._things(f)
            if f.person_room is not None and person != ROBOT:
                self._place_person(person, f.person_room)  # "... to alex in the bedroom"
            return SubGoal(f, frozenset(Atom("isHeld", (o, person)) for o in objs))
        if f.action is FrameAction.PUT:
            target = f.goal or ""
            objs = self._things(f)
            if target in s.locations:
                if not s.placement[target]:
                    raise InputError(
                        "command",
                        f"nothing can be put on {target}",
                        "choose a table, shelf or cupboard",
                    )
                return SubGoal(f, frozenset(Atom("isPlaced", (o, target)) for o in objs))
            if target in s.rooms:
                return SubGoal(
                    f,
                    frozenset(Atom("inRoom", (o, target)) for o in objs),
                    frozenset(Atom("inHand", (o, GRIPPER)) for o in objs),
                )
            raise InputError("command", f"'put' needs a place, not {target!r}")
        if f.action is FrameAction.FIND:
            if f.object_is_person or (f.object in s.people):
                return self._person(f, f.object)
            objs = self._things(f)
            goal: set[Atom] = set()
            src = f.source or ""
            for o in objs:
                loc = self.beliefs.where_is(o)
                if src in s.rooms:
                    goal.add(Atom("inRoom", (o, src)))
                elif src in s.locations:
                    goal.add(Atom("isPlaced", (o, src)))
                elif loc is not None:
                    goal.add(Atom("isNear", (ROBOT, loc)))
                else:
                    raise InputError(
                        "command",
                        f"say where to look for the {f.object}",
                        f"e.g. 'find a {f.object} in the kitchen'",
                    )
            return SubGoal(f, frozenset(goal))
        if f.action is FrameAction.GO:
            if f.object is not None and f.object in s.people:
                return self._person(f, f.object)
            target = f.goal or ""
            if target in s.rooms:
                return SubGoal(f, frozenset([Atom("inRoom", (ROBOT, target))]))
            if target in s.locations:
                return SubGoal(f, frozenset([Atom("isNear", (ROBOT, target))]))
            if target in s.people:
                return self._person(f, target)
            raise InputError("command", f"cannot go to {target!r}")
        raise InputError("command", f"unsupported frame action {f.action}")  # pragma: no cover

    def _person(self, f: Frame, person: str | None) -> SubGoal:
        if person is None:
            raise InputError("command", f"'{f.action.value}' needs a person", "name who to find")
        s = self.beliefs.static
        room = f.source if f.source in s.rooms else s.locations.get(f.source or "")
        if room is not None:
            self._place_person(person, room)
        return SubGoal(f, frozenset([Atom("isNear", (ROBOT, person))]))

    def _place_person(self, person: str, room: str) -> None:
        """Believe what the command says: ``person`` is in ``room`` (assumed, so it can be revised).

        The robot then looks for the person there, whether its beliefs put
        them elsewhere or nowhere.
        """
        if room not in self.beliefs.static.rooms:
            raise InputError("command", f"{room!r} is not a room to look for {person} in")
        if not self.beliefs.holds(Atom("inRoom", (person, room))):
            old = [a for a in self.beliefs.fluents if a.pred == "inRoom" and a.args[0] == person]
            self.beliefs = self.beliefs.with_fluents(
                [Atom("inRoom", (person, room))], old, Provenance.ASSUMED
            )


def next_location(beliefs: Beliefs, hyp: Hypothesis) -> str | None:
    """The most likely place for ``hyp`` not yet searched, by the category priors.

    * a source location: that location, then the rest of its room as below
      (the person said the table; it stands on the counter);
    * a source room: the priors that stand in it, in order (its most
      plausible places), then the room's other surfaces by name;
    * no source: every prior in order, then every surface room by room, the
      robot's room and the rooms nearest it (by doors) first, so an object
      with no prior, or not where the priors say, is still looked for.

    ``None`` when every candidate has been searched.
    """
    s = beliefs.static
    cats = s.categories
    priors = [p for p in cats.priors(hyp.category) if p in s.locations]
    candidates: list[str]
    if hyp.source is not None and (hyp.source in s.locations or hyp.source in s.rooms):
        room = s.locations.get(hyp.source, hyp.source)
        first = [hyp.source] if hyp.source in s.locations else []
        candidates = first + _room_surfaces(beliefs, room, priors)
    else:
        candidates = list(priors)
        for room in _rooms_by_distance(beliefs):
            candidates += _room_surfaces(beliefs, room, priors)
    seen: set[str] = set()
    for loc in candidates:
        if loc in seen or loc == hyp.not_at:
            continue
        seen.add(loc)
        if not any(
            (loc, c) in beliefs.searched for c in cats.ancestors(hyp.category)
        ) and s.placement.get(loc, False):
            return loc
    return None


def _room_surfaces(beliefs: Beliefs, room: str, priors: Sequence[str]) -> list[str]:
    """The surfaces of ``room``: the category's priors among them first, then the rest by name."""
    s = beliefs.static
    in_room = [loc for loc, r in s.locations.items() if r == room and s.placement[loc]]
    return [p for p in priors if p in in_room] + sorted(x for x in in_room if x not in priors)


def _rooms_by_distance(beliefs: Beliefs) -> list[str]:
    """Every room, the robot's first, then by the number of doors from it (then by name)."""
    s = beliefs.static
    start = beliefs.robot_room()
    if start is None or start not in s.rooms:
        return sorted(s.rooms)
    links: dict[str, set[str]] = {r: set() for r in s.rooms}
    for a, b in s.doors.values():
        links.setdefault(a, set()).add(b)
        links.setdefault(b, set()).add(a)
    order = [start]
    frontier = [start]
    while frontier:
        nxt = sorted({n for r in frontier for n in links.get(r, ()) if n not in order})
        order += nxt
        frontier = nxt
    return order + sorted(r for r in s.rooms if r not in order)
