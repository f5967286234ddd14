"""The one exception hierarchy of homebot.

Exceptions are only for misuse and bad input (a malformed file, an unknown
name). Ordinary failures of the robot are :class:`homebot.outcome.Outcome`
values, never exceptions.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable

__all__ = [
    "HomebotError",
    "InputError",
    "UnknownNameError",
    "did_you_mean",
    "one_line",
    "MAX_MESSAGE",
]

MAX_MESSAGE = 400
"""Longest error message (characters): longer ones are cut with an ellipsis."""


def one_line(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` on one line (control characters as spaces) of at most ``limit`` characters.

    A message may echo what it read (a name, a value), and what it read may be
    a megabyte of garbage or hold line breaks; the person gets one short line.

    >>> one_line("a\\nb  c")
    'a b c'
    >>> len(one_line("x" * 1000))
    400
    """
    flat = " ".join("".join(c if c.isprintable() else " " for c in text[: 4 * limit]).split())
    if len(flat) > limit or len(text) > 4 * limit:
        return flat[: limit - 1] + "…"
    return flat


class HomebotError(Exception):
    """Base of every error homebot raises on purpose.

    The message is meant for a person: it names the place (file, line, key,
    word) and, where it can, suggests a fix. The CLI prints it as one line.
    """


class InputError(HomebotError):
    """Bad input in a file or on the command line.

    Attributes:
        where: the place, e.g. ``"world.yaml: rooms[2].name"`` or ``"kejia.hbd:12:5"``.
        problem: what is wrong.
        hint: a suggestion, or an empty string.
    """

    def __init__(self, where: str, problem: str, hint: str = "") -> None:
        self.where = one_line(where, 160)
        self.problem = one_line(problem, 240)
        self.hint = one_line(hint, 160)
        where, problem, hint = self.where, self.problem, self.hint
        text = f"{where}: {problem}" if where else problem
        if hint:
            text += f" ({hint})"
        super().__init__(one_line(text))


class UnknownNameError(InputError):
    """A name that is not in the vocabulary it should come from."""

    def __init__(self, where: str, kind: str, name: str, known: Iterable[str]) -> None:
        self.name = name
        self.kind = kind
        super().__init__(where, f"unknown {kind} {name!r}", did_you_mean(name, known))


def did_you_mean(word: str, known: Iterable[str]) -> str:
    """Return a "did you mean ...?" hint for ``word`` among ``known``, or ``""``.

    >>> did_you_mean("kitchn", ["kitchen", "study"])
    "did you mean 'kitchen'?"
    >>> did_you_mean("zzz", ["kitchen"])
    ''
    >>> did_you_mean("ASP", ["asp", "fd"])  # case does not hide a match
    "did you mean 'asp'?"
    """
    choices = sorted(set(known))
    by_lower: dict[str, list[str]] = {}
    for c in choices:
        by_lower.setdefault(c.lower(), []).append(c)
    close_lower = difflib.get_close_matches(word.lower(), list(by_lower), n=3, cutoff=0.6)
    close = [c for lo in close_lower for c in by_lower[lo]][:3]
    if not close:
        return ""
    return "did you mean " + " or ".join(repr(c) for c in close) + "?"
