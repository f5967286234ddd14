"""Crowd text → the command as it was meant, keeping every column of the original.

People type and speech recognisers write commands with typos of the home's
names ("kitchn", "fro the bookshelf"), doubled spaces, all capitals,
repeated or glued punctuation ("soap,from"), split compounds ("bed room").
:func:`normalise` mends these *before* the tagger sees the text, so the
parse is of the sentence meant, and returns a column map so every error
message still points into what the user wrote.

What is mended, and what is not:

* a word that is neither in the world's vocabulary nor in the command
  vocabulary is replaced by the one known word within one edit (a letter
  added, dropped, changed, or two swapped; two edits from nine letters on),
  if exactly one is that close. Words under five letters are left alone
  ("bear" is not a typo of "beer"), and so are names of *people*: "alexa"
  may be someone else, so it stays an unknown name with a "did you mean".
  Ties between spellings of one name ("cornflake", "cornflakes") are no
  ties;
* a name written as one word ("teddybear", "kitchentable") is split into
  the home's words;
* at the start of a clause, an unknown word one edit from exactly one
  command verb ("brign", "fecth"; four-letter words only by two swapped
  letters: "tkae") is that verb: a clause starts with its verb, so the
  place says which vocabulary the word was meant from;
* a few typos of function words ("fro", "pls", "u"), every swap of two
  neighbouring letters of the common ones ("teh", "form", "adn", "inot"),
  and contractions typed without the apostrophe ("thats", "hes");
* two words whose concatenation is a room or furniture word of the home
  ("bed room") are joined;
* runs of spaces become one, runs of the same punctuation one mark, a comma
  glued to the next word gets its space, a text in capitals only is lower-cased.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

from homebot.language.lexicon import EntryKind, Lexicon
from homebot.language.verbs import VERBS

__all__ = ["Normalised", "normalise", "FUNCTION_TYPOS", "corrector_words"]

FUNCTION_TYPOS: dict[str, str] = {
    "fro": "from",
    "frm": "from",
    "teh": "the",
    "hte": "the",
    "th": "the",
    "ot": "to",
    "adn": "and",
    "nad": "and",
    "pls": "please",
    "plz": "please",
    "u": "you",
    "ur": "your",
    "cud": "could",
}
"""Typos and chat spellings of the command's function words."""

_SWAPPABLE = ("from", "the", "and", "into", "onto", "with", "then", "that", "this", "there",
              "please", "where", "which")  # fmt: skip
"""Function words whose two-swapped-letter spellings ("form", "teh") are mended."""

_APOSTROPHE_DROPPED: dict[str, str] = {
    "thats": "that's", "theres": "there's", "whats": "what's", "hes": "he's",
    "shes": "she's", "im": "i'm", "youre": "you're", "dont": "don't", "isnt": "isn't",
}  # fmt: skip
"""Contractions typed without their apostrophe."""


def _swaps(word: str) -> list[str]:
    """Every spelling of ``word`` with two neighbouring letters swapped ("from" → "rfom", ...)."""
    return [word[:k] + word[k + 1] + word[k] + word[k + 2 :] for k in range(len(word) - 1)]


def _function_typos() -> dict[str, str]:
    out = {s: w for w in _SWAPPABLE for s in _swaps(w) if s != w}
    out.update(_APOSTROPHE_DROPPED)
    out.update(FUNCTION_TYPOS)  # the listed ones win ("fro" is "from", not "for")
    return out


_TYPOS = _function_typos()

_CLAUSE_START_WORDS = frozenset(
    {"and", "then", "please", "pls", "plz", "you", "u", "robot", "now", "first", "also",
     "just", "next", "finally", "afterwards", "kindly", "to", "can", "could", "would"}
)  # fmt: skip
"""Words after which a clause's verb may come ("... and *brign* it", "please *fecth*")."""

_VERB_TARGETS = tuple(v for v in VERBS if len(v) >= 4)

_WORD = re.compile(r"[A-Za-z][A-Za-z']*")
_MIN_LEN = 5  # shorter words are too often other real words ("bear", "bed")
_TWO_EDITS_FROM = 9


@dataclass(frozen=True)
class Normalised:
    """A mended command and where each of its characters came from.

    Attributes:
        text: the mended text.
        cols: ``cols[i]`` is the column in the original command of character
            ``i`` of ``text`` (one extra entry for the end).
        fixes: ``(original word, replacement)`` pairs, in order.
    """

    text: str
    cols: tuple[int, ...]
    fixes: tuple[tuple[str, str], ...] = ()


def corrector_words(
    lexicon: Lexicon, closed: Iterable[str]
) -> tuple[frozenset[str], dict[str, str]]:
    """(every known word, the correctable ones → what they spell) for a lexicon.

    Known words are the words of every surface form of the world's names
    and the ``closed`` command vocabulary; the correctable ones are the
    words of names of things and places (not people), at least five letters.
    The correctable words map to what they spell: the name of a one-word
    form (so "cornflake" and "cornflakes" are one target), else the word.
    """
    known: set[str] = {w.lower() for w in closed}
    targets: dict[str, str] = {}
    people = set(lexicon.by_kind.get(EntryKind.PERSON, ()))
    for form, entry in lexicon.forms.items():
        known.update(form)
        if entry.kind is EntryKind.PERSON or set(entry.names) & people:
            continue
        for w in form:
            if len(w) >= 3 and w.isalpha():
                # a target may be short ("coke"): a typo of it is then a tie
                group = entry.names[0] if len(form) == 1 and not entry.ambiguous else w
                if targets.setdefault(w, group) != group:
                    targets[w] = w
    return frozenset(known), targets


def normalise(
    text: str, offset: int, lexicon: Lexicon, known: frozenset[str], targets: dict[str, str]
) -> Normalised:
    """Mend ``text`` (which starts at column ``offset`` of the command); see the module doc."""
    out: list[str] = []
    cols: list[int] = []
    fixes: list[tuple[str, str]] = []
    caps = text.upper() == text and any(c.isalpha() for c in text)
    prev = ""
    start = True  # at the start of a clause: a verb may come
    i = 0
    n = len(text)
    while i < n:
        c = text[i]
        if c.isspace():
            if out and out[-1] != " ":
                out.append(" ")
                cols.append(offset + i)
            i += 1
            continue
        m = _WORD.match(text, i)
        if m is None:
            if c in ",.;!?" and c == prev:
                i += 1  # "!!!" → "!"
                continue
            out.append(c)
            cols.append(offset + i)
            prev = c
            start = start or c in ",.;:!?"
            if c == "," and i + 1 < n and text[i + 1].isalpha():
                out.append(" ")
                cols.append(offset + i + 1)
            i += 1
            continue
        word = m.group(0)
        nxt = _WORD.match(text, _skip_spaces(text, m.end()))
        joined = _join(word, nxt.group(0) if nxt else None, lexicon)
        if joined is not None and nxt is not None:
            fixes.append((text[i : nxt.end()], joined))
            _emit(out, cols, joined, offset + i, nxt.end() - i)
            i = nxt.end()
        else:
            fixed = _fix(word, known, targets, lexicon, start)
            if fixed != word.lower():
                fixes.append((word, fixed))
                _emit(out, cols, fixed, offset + i, len(word))
            else:
                _emit(out, cols, word.lower() if caps else word, offset + i, len(word))
            i = m.end()
            start = fixed in _CLAUSE_START_WORDS
            prev = ""
            continue
        prev = ""
        start = False
    cols.append(offset + n)
    return Normalised("".join(out), tuple(cols), tuple(fixes))


def _skip_spaces(text: str, i: int) -> int:
    while i < len(text) and text[i] == " ":
        i += 1
    return i


def _emit(out: list[str], cols: list[int], word: str, col: int, width: int) -> None:
    """Write ``word`` for ``width`` original characters from ``col`` (extras map to the last)."""
    for k, ch in enumerate(word):
        out.append(ch)
        cols.append(col + min(k, width - 1))


def _fix(
    word: str,
    known: frozenset[str],
    targets: dict[str, str],
    lexicon: Lexicon,
    clause_start: bool = False,
) -> str:
    low = word.lower()
    if low in known:
        return low
    if low in _TYPOS:
        return _TYPOS[low]
    if low.endswith("'s") and low.replace("'", "") in known:
        return low.replace("'", "")  # "Rubik's cube": the home says "rubiks cube"
    if not low.isalpha():
        return low
    if clause_start:
        verb = _verb_typo(low)
        if verb is not None:
            return verb
    if len(low) < _MIN_LEN:
        return low
    split = _split_glued(low, lexicon)
    if split is not None:
        return split
    from rapidfuzz.distance import OSA  # only for an unknown word (start-up of `homebot parse`)

    limit = 2 if len(low) >= _TWO_EDITS_FROM else 1
    best: list[tuple[int, int, str]] = []
    for t in targets:
        if abs(len(t) - len(low)) > limit:
            continue
        d = OSA.distance(low, t, score_cutoff=limit)
        if d <= limit:
            best.append((d, abs(len(t) - len(low)), t))
    if not best:
        return low
    best.sort()
    closest = [t for d, _, t in best if d == best[0][0]]
    if len({targets[t] for t in closest}) > 1:
        return low  # two names as close: leave it to the "did you mean"
    return closest[0]


def _verb_typo(low: str) -> str | None:
    """The one command verb ``low`` is a typo of (one edit; typed in four letters: one swap)."""
    from rapidfuzz.distance import OSA

    if len(low) < 4:
        return None
    hits = set()
    for v in _VERB_TARGETS:
        if len(low) == 4:
            if low in _swaps(v):
                hits.add(v)
        elif abs(len(v) - len(low)) <= 1 and OSA.distance(low, v, score_cutoff=1) <= 1:
            hits.add(v)
    return hits.pop() if len(hits) == 1 else None


def _split_glued(low: str, lexicon: Lexicon) -> str | None:
    """``teddybear`` → ``teddy bear``: the word is a many-word name of a thing or place, glued."""
    for k in range(2, len(low) - 1):
        head, tail = low[:k], low[k:]
        for parts in [(head, tail)] + [(head, tail[:j], tail[j:]) for j in range(2, len(tail) - 1)]:
            entry = lexicon.forms.get(parts)
            if entry is not None and entry.kind is not EntryKind.PERSON:
                return " ".join(parts)
    return None


def _join(word: str, nxt: str | None, lexicon: Lexicon) -> str | None:
    """``bed room`` → ``bedroom``: the joined word is a place of the home, the pair is not."""
    if nxt is None:
        return None
    a, b = word.lower(), nxt.lower()
    if (a, b) in lexicon.forms:
        return None
    entry = lexicon.forms.get((a + b,))
    if entry is not None and entry.kind in (EntryKind.ROOM, EntryKind.LOCATION):
        return a + b
    return None
