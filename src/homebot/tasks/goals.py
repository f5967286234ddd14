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
    subgoals = tuple(builder.subgoal(f) for f in frames)
    return Task(tuple(frames), subgoals, tuple(builder.hyps)), builder.beliefs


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


class _Builder:
    def __init__(self, beliefs: Beliefs) -> None:
        self.beliefs = beliefs
        self.hyps: list[Hypothesis] = []
        self.used: set[str] = set()

    # ---- objects -----------------------------------------------------------
    def _things(self, f: Frame) -> list[str]:
        """Objects for the frame: known matching ones at the source, else hypotheses."""
        assert f.object is not None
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
            hyp = Hypothesis(name, f.object, f.source)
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
        stand (the source, the source room's surfaces, else every surface), so
        at most ``known + surfaces`` of them can be fetched: "bring 1000
        beers" is one line, not minutes of planning.
        """
        s = self.beliefs.static
        if f.source is not None and f.source in s.locations:
            places = 1
        elif f.source in s.rooms:
            places = sum(1 for loc, room in s.locations.items() if room == f.source)
        else:
            places = sum(1 for loc in s.locations if s.placement.get(loc, False))
        cap = known + places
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
            return SubGoal(f, frozenset(Atom("isHeld", (o, person)) for o in self._things(f)))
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
        assert person is not None
        room = f.source if f.source in self.beliefs.static.rooms else None
        if room is not None and not self.beliefs.holds(Atom("inRoom", (person, room))):
            old = [a for a in self.beliefs.fluents if a.pred == "inRoom" and a.args[0] == person]
            self.beliefs = self.beliefs.with_fluents(
                [Atom("inRoom", (person, room))], old, Provenance.ASSUMED
            )
        return SubGoal(f, frozenset([Atom("isNear", (ROBOT, person))]))


def next_location(beliefs: Beliefs, hyp: Hypothesis) -> str | None:
    """The most likely place for ``hyp`` not yet searched, by the category priors.

    Within a source room: the priors that stand in it, in order (its most
    plausible places), then the room's other surfaces by name; with no
    source, every prior in order. ``None`` when
    every plausible place has been searched.
    """
    s = beliefs.static
    cats = s.categories
    candidates: list[str]
    if hyp.source is not None and hyp.source in s.locations:
        candidates = [hyp.source]
    else:
        priors = list(cats.priors(hyp.category))
        if hyp.source in s.rooms:
            in_room = [loc for loc, room in s.locations.items() if room == hyp.source]
            candidates = [p for p in priors if p in in_room]
            # then every other surface of the room: the thing may stand anywhere
            candidates += sorted(loc for loc in in_room if s.placement[loc] and loc not in priors)
        else:
            candidates = [p for p in priors if p in s.locations]
    for loc in candidates:
        if not any(
            (loc, c) in beliefs.searched for c in cats.ancestors(hyp.category)
        ) and s.placement.get(loc, False):
            return loc
    return None
