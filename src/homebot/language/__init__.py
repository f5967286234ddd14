"""homebot.language: natural-language commands → the paper's action frames.

>>> from homebot.language import Frame, FrameAction
>>> str(Frame(FrameAction.GET, "beer", "kitchen", "jamie"))
'action(robot, get, beer, kitchen, jamie), number(1, beer)'

The entry point is :func:`parse_command`; spaCy is imported (and its model
loaded) only on the first call. The names below are imported on first use,
so that importing one module of the package (``homebot.language.nlp``, in
the start-up helper of :mod:`homebot.preload`) does not import the parser,
the lexicon and the world model with it.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from homebot.language.clauses import UnknownWordError
    from homebot.language.frames import Frame, FrameAction, frames_to_json
    from homebot.language.lexicon import Entry, EntryKind, Lexicon, Match
    from homebot.language.parse import lexicon_for, parse_command

__all__ = [
    "Entry",
    "EntryKind",
    "Frame",
    "FrameAction",
    "Lexicon",
    "Match",
    "UnknownWordError",
    "frames_to_json",
    "lexicon_for",
    "parse_command",
]

_HOME: dict[str, str] = {
    "UnknownWordError": "clauses",
    "Frame": "frames",
    "FrameAction": "frames",
    "frames_to_json": "frames",
    "Entry": "lexicon",
    "EntryKind": "lexicon",
    "Lexicon": "lexicon",
    "Match": "lexicon",
    "lexicon_for": "parse",
    "parse_command": "parse",
}
"""The module of the package each public name lives in."""


def __getattr__(name: str) -> Any:
    home = _HOME.get(name)
    if home is None:
        raise AttributeError(f"module 'homebot.language' has no attribute {name!r}")
    value = getattr(importlib.import_module(f"homebot.language.{home}"), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted([*globals(), *__all__])
