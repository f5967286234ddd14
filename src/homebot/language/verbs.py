"""The command-verb lexicon, by classes: which verbs ask for which kind of frame.

The classes are the competition's verb lists (the RoboCup@Home GPSR
grammars: ``$vbtake``, ``$vbplace``, ``$vbdeliver``, ``$vbbring``,
``$vbgopl``, ``$vbfind``, ``$vbserve``, ``$vbmeet`` of 2019 and ``verb_dict``
of the 2024 generator), widened by the members of the VerbNet classes those
verbs belong to that a home command uses — put-9.1 (put, place, set, lay,
position, deposit, stow), bring-11.3 and carry-11.4 (bring, take, carry,
transport), give-13.1 and contribute-13.2 (give, hand, pass, offer, serve,
provide), get-13.5.1 and obtain-13.5.2 (get, fetch, retrieve, obtain,
acquire), search-35.2, investigate-35.4 and discover-84 (search, seek, find,
locate, spot, detect, pinpoint, identify; check, inspect, examine, scan, scour,
explore: "check the bookshelf for the dice"), escape-51.1 and run-51.3.2 (go, walk, head,
proceed, travel, enter, return). It is a closed table on purpose: a verb not
in it is refused with a one-line message and a "did you mean" rather than
guessed at.

A verb's class is only a first reading; the roles decide the frame action
(:mod:`.semantics`): a *carry* verb delivers to a person (``get``) or a place
(``put``), and a *move* verb ("move the cup to the desk" / "move to the
kitchen") carries when it has an object and goes when it has none.

Phrasal verbs are a verb and a particle ("pick up", "put away", "drop off",
"hand over", "take out", "look for", "track down"); the particle carries no
role (:data:`PARTICLES`) except where it is a preposition with an object of
its own ("take the milk *out of* the fridge"). Idioms (:data:`IDIOMS`: "make
your way to the office", "find your way to ...") are a verb whose next words
make it another class; those words carry no role either.
"""

from __future__ import annotations

from collections.abc import Mapping
from enum import StrEnum

__all__ = [
    "VerbClass",
    "VERB_CLASSES",
    "VERBS",
    "COMMON_VERBS",
    "PARTICLES",
    "NEEDS_PARTICLE",
    "IDIOMS",
]


class VerbClass(StrEnum):
    """What a command verb asks for, before its roles decide the frame action.

    ``carry`` verbs (bring, give, ...) become ``get`` for a person goal and
    ``put`` for a place goal; ``take`` verbs (take, grasp, pick up) acquire an
    object that a following clause may deliver ("... and give it to alex");
    ``move`` verbs carry an object when they have one and go otherwise.
    """

    CARRY = "carry"
    TAKE = "take"
    PUT = "put"
    FIND = "find"
    GO = "go"
    MOVE = "move"


VERB_CLASSES: Mapping[VerbClass, tuple[str, ...]] = {
    VerbClass.CARRY: (
        # $vbdeliver / $vbbring / $vbserve / verb_dict deliver, bring, offer
        "bring", "give", "deliver", "serve", "distribute", "provide", "offer",
        # give-13.1, get-13.5.1, carry-11.4
        "fetch", "get", "hand", "pass", "retrieve", "carry", "transport", "convey",
    ),
    VerbClass.TAKE: (
        # $vbtake / verb_dict take
        "take", "grasp", "grab", "pick", "collect", "lift", "obtain", "acquire", "seize",
    ),
    VerbClass.PUT: (
        # $vbplace / verb_dict place; put-9.1
        "put", "place", "set", "leave", "store", "drop", "lay", "deposit", "position",
        "stow", "arrange",
    ),
    VerbClass.MOVE: ("move", "relocate", "shift"),
    VerbClass.FIND: (
        # $vbfind / verb_dict find, meet; search-35.2, discover-84
        "find", "locate", "look", "search", "seek", "spot", "detect", "pinpoint",
        "identify", "discover", "track", "hunt", "meet",
        # investigate-35.4: "check the bookshelf for the dice"
        "check", "inspect", "examine", "scan", "scour", "explore",
    ),
    VerbClass.GO: (
        # $vbgopl / $vbgor / verb_dict go; escape-51.1, run-51.3.2
        "go", "navigate", "come", "walk", "head", "drive", "enter", "proceed",
        "return", "travel", "roll",
    ),
}  # fmt: skip
"""The command verbs (lemmas) of each class."""

VERBS: dict[str, VerbClass] = {v: c for c, vs in VERB_CLASSES.items() for v in vs}
"""Command verbs by lemma."""

COMMON_VERBS: tuple[str, ...] = (
    "bring", "take", "give", "deliver", "put", "place", "move", "find", "locate", "look for",
    "go", "navigate",
)  # fmt: skip
"""The verbs an error message names first (the competition's most used)."""

PARTICLES: frozenset[str] = frozenset({"up", "down", "away", "off", "over", "out", "back"})
"""Particles that may follow a verb ("pick up", "put away", "drop off", "hand over")."""

NEEDS_PARTICLE: Mapping[str, frozenset[str]] = {
    "look": frozenset({"for"}),
    "track": frozenset({"down"}),
    "hunt": frozenset({"for", "down"}),
}
"""Verbs that are commands only with one of these words later in their clause ("look *for*",
"look in the pantry *for* the tuna")."""

IDIOMS: Mapping[tuple[str, ...], VerbClass] = {
    ("make", "your", "way"): VerbClass.GO,  # "make your way to the office"
    ("find", "your", "way"): VerbClass.GO,  # "find your way to the kitchen"
    ("pay", "a", "visit"): VerbClass.GO,  # "pay a visit to the bedroom"
}
"""Verbs whose next words (lower case, as written) make them another class."""
