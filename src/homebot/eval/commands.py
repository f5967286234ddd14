"""Commands in the style of the RoboCup@Home GPSR tasks, with the goal each one expects.

:func:`generate_commands` draws commands for one world from its true
contents, so every command is solvable without uncertainty:

* ``bring``: "Bring me a cup from the kitchen" → ``held(cup, jamie)``
* ``deliver``: "Take a juice from the dining room table and deliver it to
  alex in the study" → ``held(juice, alex)``
* ``put``: "Take a cup from the dining room cupboard and put it on the
  kitchen table" → ``placed(cup, kitchen_table)``
* ``find_then``: "Find an apple in the dining room then bring it to me" →
  ``held(apple, jamie)``
* ``count``: "Bring me two apples from the dining room" → ``held(apple, jamie, 2)``

Names are written the way the language parser grounds them (underscores
become spaces). Objects the gripper cannot take (too wide, not graspable)
are never asked for.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from homebot.errors import InputError
from homebot.eval.expect import Expect
from homebot.world.model import Object, World

__all__ = ["CommandKind", "GeneratedCommand", "COMMAND_KINDS", "generate_commands", "takeable"]

CommandKind = str
COMMAND_KINDS: tuple[CommandKind, ...] = ("bring", "deliver", "put", "find_then", "count")
_GRIPPER_OPENING = 0.16  # metres (the symbolic backend's check)
_NUMBERS = {2: "two", 3: "three"}
_MASS = {"bread", "water", "juice", "chips", "beer", "coke"}  # no plural in the parser's vocabulary


@dataclass(frozen=True)
class GeneratedCommand:
    """A command, its kind and what must be true at the end."""

    text: str
    kind: CommandKind
    expect: tuple[Expect, ...]


def _say(name: str) -> str:
    return name.replace("_", " ")


def _a(word: str) -> str:
    return ("an " if word[0] in "aeiou" else "a ") + word


def takeable(world: World, o: Object) -> bool:
    """Whether the robot can pick ``o`` up (graspable and narrow enough)."""
    return world.categories.graspable(o.category) and min(o.size[0], o.size[1]) <= _GRIPPER_OPENING


def _one(world: World, kind: CommandKind, rng: np.random.Generator) -> GeneratedCommand | None:
    objs = [o for o in world.objects if takeable(world, o)]
    if not objs:
        return None
    speaker = world.speaker
    o = objs[int(rng.integers(len(objs)))]
    cat, loc = o.category, o.location
    room = world.location(loc).room
    if kind == "bring":
        if not speaker:
            return None
        text = f"Bring me {_a(cat)} from the {_say(room)}"
        return GeneratedCommand(text, kind, (Expect("held", (cat, speaker)),))
    if kind == "deliver":
        p = world.people[int(rng.integers(len(world.people)))]
        text = (
            f"Take {_a(cat)} from the {_say(loc)} and deliver it to {p.name} in the {_say(p.room)}"
        )
        return GeneratedCommand(text, kind, (Expect("held", (cat, p.name)),))
    if kind == "put":
        targets = [q.name for q in world.locations if q.placement and q.name != loc]
        if not targets:
            return None
        q = targets[int(rng.integers(len(targets)))]
        text = f"Take {_a(cat)} from the {_say(loc)} and put it on the {_say(q)}"
        return GeneratedCommand(text, kind, (Expect("placed", (cat, q)),))
    if kind == "find_then":
        if not speaker:
            return None
        text = f"Find {_a(cat)} in the {_say(room)} then bring it to me"
        return GeneratedCommand(text, kind, (Expect("held", (cat, speaker)),))
    if kind == "count":
        if not speaker:
            return None
        per_room = Counter(
            (x.category, world.location(x.location).room) for x in objs if x.category not in _MASS
        )
        many = sorted(k for k, n in per_room.items() if n >= 2)
        if not many:
            return None
        cat, room = many[int(rng.integers(len(many)))]
        n = 2
        text = f"Bring me {_NUMBERS[n]} {cat}s from the {_say(room)}"
        return GeneratedCommand(text, kind, (Expect("held", (cat, speaker), n),))
    raise InputError("command kind", f"unknown command kind {kind!r}", ", ".join(COMMAND_KINDS))


def generate_commands(
    world: World,
    n: int,
    rng: np.random.Generator,
    kinds: Sequence[CommandKind] = COMMAND_KINDS,
) -> list[GeneratedCommand]:
    """``n`` commands for ``world``, kinds taken in turn (skipping ones the world cannot pose).

    Args:
        world: the world whose true contents the commands ask about.
        n: how many commands.
        rng: the seeded generator for every choice.
        kinds: the command kinds to cycle through.

    Returns:
        Up to ``n`` commands (fewer only when the world has nothing to take).
    """
    for k in kinds:
        if k not in COMMAND_KINDS:
            raise InputError(
                "command kind", f"unknown command kind {k!r}", ", ".join(COMMAND_KINDS)
            )
    out: list[GeneratedCommand] = []
    attempts = 0
    while len(out) < n and attempts < 4 * n + 8:
        kind = kinds[attempts % len(kinds)] if kinds else "bring"
        attempts += 1
        cmd = _one(world, kind, rng)
        if cmd is not None:
            out.append(cmd)
    return out
