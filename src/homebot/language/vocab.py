"""The closed-class vocabulary of commands: verbs, prepositions, numbers, fillers.

The world's own names (rooms, furniture, objects, people) live in
:class:`homebot.language.lexicon.Lexicon`; this module holds the words that
are the same in every home.
"""

from __future__ import annotations

import re

from homebot.language.verbs import PARTICLES, VERBS, VerbClass

__all__ = [
    "VerbClass",
    "VERBS",
    "PARTICLE_VERBS",
    "SOURCE_PREPS",
    "NEAR_PREPS",
    "PLACE_PREPS",
    "GOAL_PREPS",
    "PREPOSITIONS",
    "NUMBER_WORDS",
    "ONE_WORDS",
    "IGNORABLE",
    "BOUNDARY",
    "CLAUSE_LEAD",
    "OBJECT_PRONOUNS",
    "PERSON_PRONOUNS",
    "SPEAKER_WORDS",
    "strip_wrapper",
    "desire_opening",
    "named_person_spans",
    "DESIRE_VERB",
]


PARTICLE_VERBS: frozenset[str] = PARTICLES
"""Particles that may follow a verb ("pick up", "put down") and carry no role."""

SOURCE_PREPS: frozenset[str] = frozenset({"from", "off", "out"})
"""Prepositions that name where an object comes from."""

NEAR_PREPS: frozenset[str] = frozenset({"near", "by", "beside"})
"""Prepositions of nearness; after a place they only describe it ("next to the bed")."""

PLACE_PREPS: frozenset[str] = frozenset({"in", "on", "at", "inside"}) | NEAR_PREPS
"""Prepositions of position: a source for get/find, a goal for put."""

GOAL_PREPS: frozenset[str] = frozenset({"to", "into", "onto", "toward", "towards"})
"""Prepositions that name where an object or the robot ends up."""

PREPOSITIONS: frozenset[str] = SOURCE_PREPS | PLACE_PREPS | GOAL_PREPS | {"for"}
"""Every preposition that can open a role."""

NUMBER_WORDS: dict[str, int] = {
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "five": 5,
    "six": 6,
    "seven": 7,
    "eight": 8,
    "nine": 9,
    "ten": 10,
    "couple": 2,
    "pair": 2,
}
"""Counting words (digits are read as numbers too)."""

ONE_WORDS: frozenset[str] = frozenset({"a", "an", "the", "one", "this", "that", "any", "some"})
"""Determiners that count one (``some`` before a plural counts two, see semantics)."""

OBJECT_PRONOUNS: frozenset[str] = frozenset({"it", "them", "this", "that"})
"""Pronouns that refer to the last object mentioned."""

PERSON_PRONOUNS: frozenset[str] = frozenset({"him", "her"})
"""Pronouns that refer to the last person mentioned."""

SPEAKER_WORDS: frozenset[str] = frozenset({"me", "myself", "us", "here"})
"""Words that mean the speaker (``here``: "come here")."""

BOUNDARY: frozenset[str] = frozenset({"and", "then", ",", ".", ";", "!", "?", "after", "next"})
"""Tokens after which a new clause may start."""

CLAUSE_LEAD: frozenset[str] = frozenset(
    {"please", "also", "now", "first", "finally", "afterwards", "quickly", "just", "to"}
)
"""Words that may stand between a clause boundary and its verb."""

IGNORABLE: frozenset[str] = frozenset(
    {
        "a", "an", "the", "this", "that", "these", "those", "some", "any", "all", "my",
        "your", "of", "please", "kindly", "then", "and", "also", "now", "first",
        "finally", "afterwards", "quickly", "just", "there", "again", "robot", "kejia",
        "you", "i", "we", "thanks", "thank", "ok", "okay", "up", "down", "back",
        "after", "next", "with", "over", "around", "one", "'s", "could", "can",
        "would", "will", "must", "should", "do", "it", "them", "him", "her",
    }
)  # fmt: skip
"""Words that carry no role and are never reported as unknown."""

_WRAPPER = re.compile(
    r"""\s*(?:
        (?:hey\s+|hi\s+|ok(?:ay)?\s*,?\s+)?
        (?:robot|kejia)\s*[,:]?\s*
      | please\s*,?\s+
      | (?:would|do)\s+you\s+mind\s+
      | (?:(?:would|could|will)\s+you\s+)?(?:please\s+)?be\s+so\s+kind\s+(?:as\s+)?to\s+
      | (?:would|will|could)\s+you\s+be\s+able\s+to\s+
      | (?:are|were)\s+you\s+able\s+to\s+
      | do\s+you\s+think\s+you\s+(?:could|can)\s+
      | i\s+(?:was|am)\s+wondering\s+if\s+you\s+(?:could|can|would)\s+
      | is\s+it\s+possible\s+(?:for\s+you\s+)?to\s+
      | (?:could|can|would|will)\s+you\s+(?:please\s+|kindly\s+)?
      | i(?:\s+want|\s+need|\s+would\s+like|['’]d\s+like|\s+wish)\s+(?:you\s+)?to\s+
      | kindly\s+
      | go\s+ahead\s+and\s+
    )""",
    re.IGNORECASE | re.VERBOSE,
)


_DESIRE = re.compile(
    r"""\s*(?:
        (?:i|we)\s*(?:['’]d|\s+would|\s+really|\s+also)?\s+(?:like|want|need|love)
        (?:\s+to\s+(?:have|get))?\s+(?!you\b|to\b)
      | (?:can|could|may)\s+(?:i|we)\s+(?:please\s+)?(?:have|get)\s+
    )""",
    re.IGNORECASE | re.VERBOSE,
)

DESIRE_VERB = "bring me "
"""What a stated wish for a thing means: "I'd like a cola" is "bring me a cola"."""


def desire_opening(text: str) -> int:
    """The length of a wish for a thing that opens ``text`` (0 when none).

    "I'd like a cola from the bar", "I need a piece of fruit", "We want
    something to drink", "Can I have the mug?" ask for a thing to be
    brought to the speaker; the caller reads them as :data:`DESIRE_VERB`
    followed by ``text[n:]``. A wish for an action ("I want you to go ...",
    "I'd like to ...") is a polite wrapper instead (:func:`strip_wrapper`).

    >>> t = "I'd like a cola from the bar"
    >>> DESIRE_VERB + t[desire_opening(t):]
    'bring me a cola from the bar'
    >>> desire_opening("I want you to go to the study")
    0
    """
    m = _DESIRE.match(text)
    return m.end() if m is not None else 0


_NAMED = re.compile(
    r"\b(?:the\s+|a\s+)?(?:person|man|woman|guy|lady|girl|boy|gentleman|kid)\s+"
    r"(?:named|called)\s+(?=[A-Za-z])",
    re.IGNORECASE,
)


def named_person_spans(text: str) -> list[tuple[int, int]]:
    """Spans of "the person named" / "a woman called" before a name, to read as the name.

    >>> t = "find the person named Paris"
    >>> [t[a:b] for a, b in named_person_spans(t)]
    ['the person named ']
    """
    return [m.span() for m in _NAMED.finditer(text)]


def strip_wrapper(text: str) -> int:
    """The length of the polite wrapper that opens ``text`` (0 when none).

    The caller parses ``text[n:]`` so that the tagger sees a plain imperative,
    and adds ``n`` to column numbers in error messages.

    >>> t = "Could you please bring me a coke"
    >>> t[strip_wrapper(t):]
    'bring me a coke'
    >>> t = "Robot, I want you to go to the study"
    >>> t[strip_wrapper(t):]
    'go to the study'
    """
    n = 0
    while True:
        m = _WRAPPER.match(text, n)
        if m is None or m.end() == n:
            return n
        n = m.end()


MEASURE_WORDS: frozenset[str] = frozenset(
    {
        "glass", "can", "bottle", "cup", "bag", "box", "pack", "packet", "piece", "jar",
        "carton", "slice", "bowl", "bit", "bunch", "plate", "mug", "handful", "portion",
    }
)  # fmt: skip
"""Words that measure out a thing ("a *glass* of milk"); matched by word or lemma."""

RELATIVE_WORDS: frozenset[str] = frozenset({"that", "which", "who", "whom", "where"})
"""Words that open a relative clause after a noun ("the apple *that* is on the counter")."""

RELATIVE_FILLERS: frozenset[str] = frozenset(
    {
        "is", "are", "'s", "’s", "was", "were", "be", "been", "currently", "now", "still",
        "located", "lying", "sitting", "standing", "placed", "kept", "stored", "left",
        "found", "put", "set", "you", "will", "can", "could", "may", "might", "find",
        "see", "should", "usually", "probably", "right", "just", "there",
        # what someone is doing where they are ("Simone is *waiting* in the dining room")
        "waiting", "seated", "sat", "resting", "staying", "working", "sleeping", "reading",
    }
)  # fmt: skip
"""Words that may stand inside such a clause before its place ("which you will find on")."""

RESTATING_PRONOUNS: dict[str, bool] = {"he": True, "she": True, "they": True, "it": False}
"""Subject pronouns that restate a mention in a clause of its own ("give it to Paris, *she*
is in the living room"): ``True`` for pronouns of people (``they`` fits both)."""

COPULAS: frozenset[str] = frozenset({"is", "are", "'s", "’s", "was", "were"})
"""The verb of a statement of where someone or something is ("Alex *is* in the bedroom")."""

EXISTENTIAL: frozenset[str] = frozenset({"there", "is", "are", "'s", "’s"})
"""The words of "there is a cup on the desk, ..." (a fronted mention, not a command)."""

CLOSED_WORDS: frozenset[str] = (
    IGNORABLE
    | PREPOSITIONS
    | BOUNDARY
    | CLAUSE_LEAD
    | frozenset(NUMBER_WORDS)
    | PARTICLES
    | OBJECT_PRONOUNS
    | PERSON_PRONOUNS
    | SPEAKER_WORDS
    | RELATIVE_WORDS
    | RELATIVE_FILLERS
    | frozenset(RESTATING_PRONOUNS)
    | MEASURE_WORDS
    | frozenset(VERBS)
    | frozenset(
        {
            "something", "anything", "eat", "drink", "piece", "bit", "hello", "hi", "hey",
            "want", "need", "like", "wish", "mind", "ahead", "thanks", "where", "here",
            "wait", "stop", "have", "has", "what", "when", "while", "other", "another",
            # the polite openings' own words (never "thing" for "think")
            "think", "wondering", "wonder", "possible", "able", "kind", "favour", "favor",
            "so", "as", "if", "was", "am", "is",
        }
    )
)  # fmt: skip
"""The command vocabulary that is the same in every home (never "corrected")."""
