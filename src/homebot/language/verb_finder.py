"""Which tokens of a parsed command are its command verbs, and which words go with them.

A command verb is a lexicon verb (:mod:`.verbs`) that the tagger calls a verb
*or* that stands where a clause may begin (the start, after ``and``/``then``/
a comma), so a mis-tagged imperative ("Bring" as a proper noun) still
counts. Verbs that need a word ("look *for*") count only with it in their
clause; idioms ("make *your way* to") change the verb's class, and their words,
like particles ("pick *up*"), carry no role. Split from :mod:`.clauses`,
which builds the clauses around these verbs.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from homebot.errors import InputError, UnknownNameError
from homebot.language.nlp import Token
from homebot.language.verbs import COMMON_VERBS, IDIOMS, NEEDS_PARTICLE
from homebot.language.vocab import (
    BOUNDARY,
    CLAUSE_LEAD,
    IGNORABLE,
    OBJECT_PRONOUNS,
    PARTICLE_VERBS,
    PREPOSITIONS,
    VERBS,
    VerbClass,
)

if TYPE_CHECKING:
    from homebot.language.clauses import Where

__all__ = [
    "verb_lemma",
    "verb_class",
    "at_clause_start",
    "find_verbs",
    "particles",
    "idiom_words",
    "no_verb",
]


def verb_lemma(t: Token) -> str:
    """The lexicon lemma of a token: its lemma, or its text when the tagger missed."""
    if t.lemma in VERBS:
        return t.lemma
    return t.lower


def _idiom(tokens: Sequence[Token], i: int) -> tuple[VerbClass, int] | None:
    """(class, length) of an idiom starting at token ``i`` ("make your way"), or ``None``."""
    for words, vclass in IDIOMS.items():
        if tuple(t.lower for t in tokens[i : i + len(words)]) == words:
            return vclass, len(words)
    return None


def idiom_words(tokens: Sequence[Token], verbs: Sequence[int]) -> set[int]:
    """The words of idioms after their verb ("make *your way*"): no role, like particles."""
    out: set[int] = set()
    for vi in verbs:
        idiom = _idiom(tokens, vi)
        if idiom is not None:
            out.update(range(vi + 1, vi + idiom[1]))
    return out


def verb_class(tokens: Sequence[Token], i: int) -> VerbClass:
    """The class of the verb at token ``i``: its idiom's, else its lemma's."""
    idiom = _idiom(tokens, i)
    return idiom[0] if idiom is not None else VERBS[verb_lemma(tokens[i])]


def at_clause_start(tokens: Sequence[Token], i: int) -> bool:
    j = i - 1
    while j >= 0 and tokens[j].lower in CLAUSE_LEAD:
        j -= 1
    return j < 0 or tokens[j].lower in BOUNDARY


def find_verbs(tokens: Sequence[Token], covered: set[int]) -> list[int]:
    out: list[int] = []
    for t in tokens:
        if t.i in covered or (verb_lemma(t) not in VERBS and _idiom(tokens, t.i) is None):
            continue
        tagged = t.pos in ("VERB", "AUX") and t.dep in (
            "ROOT", "conj", "dep", "xcomp", "ccomp", "advcl", "parataxis"
        )  # fmt: skip
        if tagged or at_clause_start(tokens, t.i):
            need = NEEDS_PARTICLE.get(verb_lemma(t))
            if need is not None and not any(_followed_by(tokens, t.i, w) for w in need):
                continue  # "look at ..." is no command
            out.append(t.i)
    return out


def _followed_by(tokens: Sequence[Token], i: int, word: str) -> bool:
    """Whether ``word`` comes after token ``i`` before the clause ends ("look in X *for* Y")."""
    for t in tokens[i + 1 :]:
        if t.lower == word:
            return True
        if t.lower in BOUNDARY:
            return False
    return False


def particles(tokens: Sequence[Token], verbs: Sequence[int]) -> set[int]:
    """Verb particles ("pick *up*") that are neither prepositions nor unknown words."""
    out: set[int] = set()
    for vi in verbs:
        for t in tokens[vi + 1 : vi + 4]:
            if t.lower not in PARTICLE_VERBS:
                continue
            if t.lower in PREPOSITIONS:
                # "drop off the cup", "take out the milk" - not "take the cup off the
                # table" nor "out of the fridge": only right after the verb (or "it")
                after_it = t.i == vi + 2 and tokens[vi + 1].lower in OBJECT_PRONOUNS
                nxt = tokens[t.i + 1].lower if t.i + 1 < len(tokens) else ""
                if (t.i == vi + 1 or after_it) and nxt != "of":
                    out.add(t.i)
            elif t.dep == "prt" or t.head == vi or t.i == vi + 1:
                out.add(t.i)
    return out


def no_verb(tokens: Sequence[Token], where: Where) -> InputError:
    known = sorted(VERBS)
    if not tokens:
        return InputError(where.at(0), "empty command", "say e.g. 'bring me a coke'")
    first = next((t for t in tokens if t.lower not in IGNORABLE), tokens[0])
    if first.lower == "look":
        return InputError(where.at(first.idx), "'look' needs 'for'", "say 'look for the cup'")
    hint = UnknownNameError("", "verb", first.lower, known).hint
    return InputError(
        where.at(first.idx),
        "no command verb I know (" + ", ".join(COMMON_VERBS) + ", ...)",
        hint or "start with a verb such as 'bring', 'put', 'find' or 'go'",
    )
