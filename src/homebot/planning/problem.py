"""A planning problem: the facts a planner reads, made from beliefs, never from the world.

``statics`` hold type atoms (``object(o_a3_1)``, only the most specific
types: the hierarchy is the domain's business) and static predicates
(``door(study_corridor1,study,corridor1)``); ``init`` holds the fluents of
the current state, assumptions included (``assume(isPlaced(o_a3_1,kitchen_table))``).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from homebot.errors import InputError
from homebot.planning.atoms import Atom, parse_atom

__all__ = ["Problem", "goal_from_text"]

_NAME = re.compile(r"^[a-z][A-Za-z0-9_]*$")


@dataclass(frozen=True)
class Problem:
    """Initial state, static facts and goal of one planning call.

    Attributes:
        statics: type atoms and static facts.
        init: fluents true now.
        goal: fluents that must hold at the end.
        goal_not: fluents that must not hold at the end.
        hypotheses: hypothetical objects → the category they stand for (for reports).
    """

    statics: frozenset[Atom]
    init: frozenset[Atom]
    goal: frozenset[Atom]
    goal_not: frozenset[Atom] = frozenset()
    hypotheses: tuple[tuple[str, str], ...] = field(default=())

    def names(self) -> frozenset[str]:
        """Every name that appears in the facts."""
        out: set[str] = set()
        for facts in (self.statics, self.init):
            for a in facts:
                for x in a.args:
                    if isinstance(x, str):
                        out.add(x)
                    else:
                        out.update(x.names)
        return frozenset(out)

    def validate_names(self) -> None:
        """Raise :class:`InputError` for a name ASP cannot carry, or a goal name no fact knows."""
        known = self.names()
        goal_names = {n for a in self.goal | self.goal_not for n in a.names}
        bad = {n for n in known | goal_names if not _NAME.match(n)}
        if bad:
            for a in sorted(self.statics | self.init | self.goal | self.goal_not, key=str):
                for n in a.names:
                    if n in bad:
                        raise InputError(
                            f"fact {a}",
                            f"the name {n!r} is not a plain lower-case identifier",
                            "use letters, digits and '_' and start with a lower-case letter",
                        )
        from homebot.errors import did_you_mean

        for a in sorted(self.goal | self.goal_not, key=str):
            for n in a.names:
                if n not in known:
                    raise InputError(f"goal {a}", f"unknown name {n!r}", did_you_mean(n, known))

    def with_init(self, init: frozenset[Atom]) -> Problem:
        """A copy with another initial state."""
        return Problem(self.statics, init, self.goal, self.goal_not, self.hypotheses)


def goal_from_text(text: str) -> frozenset[Atom]:
    """Parse ``"isHeld(beer1,jamie), isPlaced(cup1,desk)"`` into goal atoms."""
    atoms: list[Atom] = []
    depth = 0
    cur = ""
    for ch in text:
        if ch == "(":
            depth += 1
        elif ch == ")":
            depth -= 1
        if ch == "," and depth == 0:
            atoms.append(_atom(cur))
            cur = ""
        else:
            cur += ch
    if cur.strip():
        atoms.append(_atom(cur))
    if not atoms:
        raise InputError("goal", "the goal is empty", "e.g. --goal 'isHeld(beer1,jamie)'")
    return frozenset(atoms)


def _atom(text: str) -> Atom:
    try:
        return parse_atom(text)
    except ValueError as exc:
        raise InputError("goal", str(exc), "write atoms like isHeld(beer1,jamie)") from None
