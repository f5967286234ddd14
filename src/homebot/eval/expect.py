"""Expected goals, checked against the world's truth after a run.

An episode succeeds when what the command asked for is *really* so at the
end, not merely when the executive says so: a false detection can make the
robot hand over a cup believing it is a beer. An :class:`Expect` is written
like an atom::

    held(beer, jamie)          # jamie holds a beer (a category or an object name)
    held(apple, jamie, 2)      # ... two apples
    placed(cup, kitchen_table) # a cup stands on the kitchen table
    in_room(cup, kitchen)      # a cup stands somewhere in the kitchen
    robot_in(study)            # the robot is in the study
    robot_near(jamie)          # the robot stands at jamie (or a location)
    found(cup, kitchen)        # the robot stands at a place in the kitchen that holds a cup
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from homebot.errors import InputError
from homebot.world.model import World

__all__ = ["Expect", "EXPECT_KINDS", "parse_expect", "check_expects"]

EXPECT_KINDS = ("held", "placed", "in_room", "robot_in", "robot_near", "found")
_ARITY = {"held": 2, "placed": 2, "in_room": 2, "robot_in": 1, "robot_near": 1, "found": 2}
_ATOM = re.compile(r"^\s*([a-z_]+)\s*\(\s*([^()]*)\)\s*$")


@dataclass(frozen=True)
class Expect:
    """One expected fact about the final truth."""

    kind: str
    args: tuple[str, ...]
    number: int = 1

    def __str__(self) -> str:
        extra = f",{self.number}" if self.number != 1 else ""
        return f"{self.kind}({','.join(self.args)}{extra})"

    def names(self) -> tuple[str, ...]:
        """The world names (or categories) the expectation mentions."""
        return self.args


def parse_expect(text: str, where: str) -> Expect:
    """Parse ``held(beer, jamie)``-style text; errors name ``where``."""
    m = _ATOM.match(text)
    if m is None:
        raise InputError(
            where, f"cannot read expected goal {text!r}", "write e.g. held(beer, jamie)"
        )
    kind = m.group(1)
    if kind not in _ARITY:
        raise InputError(where, f"unknown expected goal {kind!r}", "use " + ", ".join(EXPECT_KINDS))
    args = [a.strip() for a in m.group(2).split(",") if a.strip()]
    n = _ARITY[kind]
    number = 1
    if len(args) == n + 1 and args[-1].isdigit():
        number = int(args.pop())
    if len(args) != n or number < 1:
        raise InputError(where, f"{kind} takes {n} names (and an optional count), got {text!r}")
    return Expect(kind, tuple(args), number)


def _matches(world: World, obj_name: str, category: str, what: str) -> bool:
    if obj_name == what:
        return True
    return what in world.categories and world.categories.is_a(category, what)


def _check(e: Expect, truth: World, snap: dict[str, Any], held_cats: dict[str, str]) -> bool:
    holders: dict[str, str] = dict(snap.get("holders", {}))
    if e.kind == "held":
        what, person = e.args
        n = sum(
            1
            for o, h in holders.items()
            if h == person and _matches(truth, o, held_cats.get(o, ""), what)
        )
        return n >= e.number
    if e.kind in ("placed", "in_room"):
        what, where = e.args
        objs = [
            o
            for o in truth.objects
            if (
                o.location == where
                if e.kind == "placed"
                else truth.location(o.location).room == where
            )
        ]
        return sum(1 for o in objs if _matches(truth, o.name, o.category, what)) >= e.number
    if e.kind == "robot_in":
        return bool(snap.get("room") == e.args[0])
    if e.kind == "robot_near":
        return bool(snap.get("near") == e.args[0])
    if e.kind == "found":
        what, room = e.args
        near = str(snap.get("near", ""))
        if near not in {loc.name for loc in truth.locations if loc.room == room}:
            return False
        on = truth.objects_on(near)
        return sum(1 for o in on if _matches(truth, o.name, o.category, what)) >= e.number
    return False  # pragma: no cover - parse_expect admits only known kinds


def check_expects(
    expects: Iterable[Expect], truth: World, snapshot: dict[str, Any], start: World
) -> tuple[bool, str]:
    """Whether every expectation holds in the final ``truth``.

    Args:
        expects: what the command asked for.
        truth: the backend's world at the end.
        snapshot: the backend's snapshot (``holders``, ``room``, ``near``).
        start: the world the run started from (categories of objects now held).

    Returns:
        ``(True, "")`` or ``(False, "the first unmet expectation")``.
    """
    cats = {o.name: o.category for o in start.objects}
    for e in expects:
        if not _check(e, truth, snapshot, cats):
            return False, f"expected {e} is not true at the end"
    return True, ""
