"""homebot.language: natural-language commands → the paper's action frames.

>>> from homebot.language import Frame, FrameAction
>>> str(Frame(FrameAction.GET, "beer", "kitchen", "jamie"))
'action(robot, get, beer, kitchen, jamie), number(1, beer)'

The entry point is :func:`parse_command`; spaCy is imported (and its model
loaded) only on the first call.
"""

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
