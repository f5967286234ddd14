"""Syntax: tokens → clauses, each a command verb with its grounded mentions.

This is the first half of semantic analysis (the paper's step 2). It reads
the dependency parse where it is reliable and falls back on word order and
the lexicon where the small model is not:

* **mentions** come from the lexicon's phrase matcher (longest match over
  words and lemmas), plus pronouns (``it``, ``them``, ``him``) and the
  speaker (``me``);
* **counts** come from ``nummod`` children, else from a number word in front
  of the phrase;
* **verbs** are lexicon verbs that the tagger calls a verb *or* that stand
  where a clause may begin (start, after ``and``/``then``/a comma), so a
  mis-tagged imperative ("Bring" as a proper noun) still counts;
* **prepositions** come from the ``pobj`` → ``prep`` arc, else from the word
  in front of the phrase; a ``prep`` arc that lands inside a person's
  mention ("to alex *in the bedroom*") marks a modifier of that person.

Unknown content words in an argument slot raise
:class:`~homebot.errors.UnknownNameError` with a "did you mean".
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from collections.abc import Set as AbstractSet
from dataclasses import dataclass, field, replace
from enum import StrEnum

from homebot.errors import InputError, UnknownNameError
from homebot.language.lexicon import Entry, EntryKind, Lexicon
from homebot.language.nlp import Token
from homebot.language.verb_finder import (
    at_clause_start,
    find_verbs,
    idiom_words,
    no_verb,
    particles,
    verb_class,
    verb_lemma,
)
from homebot.language.vocab import (
    BOUNDARY,
    CLAUSE_LEAD,
    COPULAS,
    GOAL_PREPS,
    IGNORABLE,
    MEASURE_WORDS,
    NEAR_PREPS,
    NUMBER_WORDS,
    OBJECT_PRONOUNS,
    PARTICLE_VERBS,
    PERSON_PRONOUNS,
    PLACE_PREPS,
    PREPOSITIONS,
    RELATIVE_FILLERS,
    RELATIVE_WORDS,
    RESTATING_PRONOUNS,
    SOURCE_PREPS,
    SPEAKER_WORDS,
    VERBS,
    VerbClass,
)

__all__ = ["MentionKind", "Mention", "Clause", "Where", "UnknownWordError", "split_clauses"]

_NP_FILLER_POS = frozenset({"DET", "NUM", "ADJ", "PRON"})
_CONTENT_POS = frozenset({"NOUN", "PROPN", "X"})


class MentionKind(StrEnum):
    """What a mention refers to."""

    ENTITY = "entity"  # a name from the lexicon
    THING_PRONOUN = "it"  # the last object
    PERSON_PRONOUN = "him"  # the last person
    SPEAKER = "me"  # the speaker


@dataclass(frozen=True)
class Mention:
    """A phrase that names a role filler.

    Attributes:
        start: first token.
        end: one past the last token.
        kind: entity, pronoun or speaker.
        entry: the lexicon entry (entities only).
        number: an explicit count ("two cokes"), or ``None``.
        plural: whether the phrase is plural ("cokes", "them").
        prep: the preposition that governs it (``from``, ``to``, ...), or ``None``.
        modifies: index (in the clause's mentions) of the mention this
            prepositional phrase modifies, or ``None`` when it hangs off the verb.
        text: the words, as written.
        col: character offset in the command.
        coordinated: the phrase follows ``and`` or a comma and no preposition.
    """

    start: int
    end: int
    kind: MentionKind
    entry: Entry | None
    number: int | None
    plural: bool
    prep: str | None
    modifies: int | None
    text: str
    col: int
    coordinated: bool = False

    @property
    def entity_kind(self) -> EntryKind | None:
        """The lexicon kind, with the speaker and person pronouns counting as persons."""
        if self.entry is not None:
            return self.entry.kind
        if self.kind in (MentionKind.SPEAKER, MentionKind.PERSON_PRONOUN):
            return EntryKind.PERSON
        return None


@dataclass(frozen=True)
class Clause:
    """One command verb and the mentions in its stretch of the sentence.

    Attributes:
        verb: the verb token.
        verb_class: what kind of command it is.
        lemma: the verb's lemma (``bring``).
        mentions: the mentions between this verb and the next, in order.
        fronted: for the first clause, the mentions before its verb ("*from
            the fridge* bring me a juice", "*the cup on the desk*, bring it").
    """

    verb: Token
    verb_class: VerbClass
    lemma: str
    mentions: tuple[Mention, ...] = field(default=())
    fronted: tuple[Mention, ...] = field(default=())


@dataclass(frozen=True)
class Where:
    """Formats the place of a problem in the command for error messages."""

    text: str

    def at(self, col: int) -> str:
        """``command "..." at column N`` (1-based)."""
        return f"command {self.text!r} at column {col + 1}"


def split_clauses(tokens: Sequence[Token], lexicon: Lexicon, where: Where) -> list[Clause]:
    """Split a parsed command into clauses with grounded mentions.

    Raises:
        InputError: no command verb, or an ambiguous name.
        UnknownNameError: an unknown word in an argument slot.
    """
    mentions, measures = _measures(tokens, _find_mentions(tokens, lexicon))
    relative, restated = _relative_spans(tokens, mentions)
    relative |= measures
    mentions = [m for m in mentions if m.start not in relative]
    covered = {i for m in mentions for i in range(m.start, m.end)} | relative
    verbs = find_verbs(tokens, covered)
    if not verbs:
        raise no_verb(tokens, where)
    marked = particles(tokens, verbs) | idiom_words(tokens, verbs)
    tokens = [
        replace(t, dep="prt", pos="PART") if t.i in marked or t.i in relative else t for t in tokens
    ]
    _check_unknown(tokens, covered | set(verbs) | marked, verbs, mentions, lexicon, where)
    fronted = [m for m in mentions if m.start < verbs[0]]  # people: see semantics
    clauses: list[Clause] = []
    for k, vi in enumerate(verbs):
        end = verbs[k + 1] if k + 1 < len(verbs) else len(tokens)
        inside = [m for m in mentions if vi < m.start < end]
        inside = _attach(tokens, inside, vi, relative, lexicon.location_rooms, restated)
        verb = tokens[vi]
        lemma = verb_lemma(verb)
        front = (
            tuple(_attach(tokens, fronted, -1, relative, lexicon.location_rooms, restated))
            if k == 0
            else ()
        )
        clauses.append(Clause(verb, verb_class(tokens, vi), lemma, tuple(inside), front))
    return clauses


def _measures(tokens: Sequence[Token], mentions: list[Mention]) -> tuple[list[Mention], set[int]]:
    """ "a glass of milk", "two bottles of water": the thing is the milk, counted by the glass.

    Returns the mentions without the measure (when it is itself a name, as
    "bottle" may be) and the measure's tokens, which carry no role.
    """
    by_end = {m.end: m for m in mentions}
    drop: set[int] = set()
    covered: set[int] = set()
    out: list[Mention] = []
    for m in mentions:
        i = m.start - 1
        while i >= 0 and tokens[i].pos in ("DET", "ADJ") and tokens[i].lower != "of":
            i -= 1
        if i < 1 or tokens[i].lower != "of" or m.entity_kind is None or not m.entity_kind.is_thing:
            out.append(m)
            continue
        j = i - 1
        measure = by_end.get(j + 1)
        if measure is not None and measure.entity_kind is not None and measure.entity_kind.is_thing:
            drop.add(measure.start)
            covered.update(range(measure.start, measure.end))
            first = measure.start
        elif tokens[j].lower in MEASURE_WORDS or tokens[j].lemma in MEASURE_WORDS:
            covered.update(range(j, i + 1))
            first = j
        else:
            out.append(m)
            continue
        covered.add(i)
        n = _count(tokens, first, first + 1)
        out.append(replace(m, number=n if n is not None else m.number))
    return [m for m in out if m.start not in drop], covered


_PARTICIPLES = frozenset(
    {"located", "lying", "sitting", "standing", "placed", "kept", "stored", "waiting", "seated"}
)


def _relative_spans(
    tokens: Sequence[Token], mentions: Sequence[Mention]
) -> tuple[set[int], dict[int, int]]:
    """Tokens of relative clauses, participles and statements between a mention and its place.

    "the apple *that is* on the counter", "jules *who is* in the office",
    "the cola *which you will find* on the bar", "the peach *lying* on the
    table": the words up to the preposition say nothing a role needs, and a
    verb among them ("find") is no command. A statement reads the same way:
    "*Alex is* in the bedroom, bring him a beer", "give it to Paris, *she is*
    in the living room", "bring me the cup, *it's* on the desk" — a copula
    right after the mention, or a pronoun that restates it (``it`` a thing,
    ``he``/``she`` the last person named).

    Returns:
        The tokens, and for a person restated after some other mention ("give
        alex the orange, *he's* in the bedroom") the place's preposition →
        the first token of that person's mention.
    """
    n = len(tokens)
    out: set[int] = set()
    restated: dict[int, int] = {}
    person: Mention | None = None  # the last person named so far
    for m in mentions:
        if m.kind is MentionKind.ENTITY and m.entity_kind is EntryKind.PERSON:
            person = m
        end = m.end
        j = end + 1 if end < n and tokens[end].lower in (",", ";") else end
        if j >= n:
            continue
        word = tokens[j].lower
        thing = m.entity_kind is not None and m.entity_kind.is_thing
        of_person = RESTATING_PRONOUNS.get(word, False) and person is not None
        restates = of_person or (word in RESTATING_PRONOUNS and thing and word in ("it", "they"))
        if word in COPULAS and j == end and (m is person or thing):
            k = j
        elif word in RELATIVE_WORDS or word in _PARTICIPLES or restates:
            k = j + 1
        else:
            continue
        while k < n and tokens[k].lower in RELATIVE_FILLERS:
            k += 1
        if k < n and tokens[k].lower in PLACE_PREPS:
            out.update(range(end, k))
            if of_person and person is not None and person is not m:
                restated[k] = person.start
    return out, restated


# ---- mentions ---------------------------------------------------------------
def _find_mentions(tokens: Sequence[Token], lexicon: Lexicon) -> list[Mention]:
    words = [t.text for t in tokens]
    lemmas = [t.lemma for t in tokens]
    found: dict[int, Mention] = {}
    for m in lexicon.match(words, lemmas):
        if _is_verb_use(tokens, m.start, m.end):
            continue
        found[m.start] = _mention(tokens, m.start, m.end, MentionKind.ENTITY, m.entry)
    for t in tokens:
        if t.i in found or any(f.start <= t.i < f.end for f in found.values()):
            continue
        if t.lower in SPEAKER_WORDS:
            found[t.i] = _mention(tokens, t.i, t.i + 1, MentionKind.SPEAKER, None)
        elif t.lower in PERSON_PRONOUNS:
            found[t.i] = _mention(tokens, t.i, t.i + 1, MentionKind.PERSON_PRONOUN, None)
        elif (
            t.lower in OBJECT_PRONOUNS
            and t.dep != "det"
            and not _starts_np(tokens, t.i + 1)
            and not (t.i > 0 and tokens[t.i - 1].lower in ("after", "before"))  # "after that"
        ):
            found[t.i] = _mention(tokens, t.i, t.i + 1, MentionKind.THING_PRONOUN, None)
    return [found[k] for k in sorted(found)]


def _is_verb_use(tokens: Sequence[Token], start: int, end: int) -> bool:
    """A one-word name that is a command verb where a clause begins ("place ...")."""
    return (
        end - start == 1 and verb_lemma(tokens[start]) in VERBS and at_clause_start(tokens, start)
    )


def _starts_np(tokens: Sequence[Token], i: int) -> bool:
    return i < len(tokens) and tokens[i].pos in ("NOUN", "PROPN", "NUM", "ADJ")


def _mention(
    tokens: Sequence[Token], start: int, end: int, kind: MentionKind, entry: Entry | None
) -> Mention:
    number = _count(tokens, start, end)
    plural = bool(entry and entry.plural) or tokens[start].lower == "them"
    if number is None and plural and _determiner(tokens, start) == "some":
        number = 2
    text = " ".join(t.text for t in tokens[start:end])
    return Mention(start, end, kind, entry, number, plural, None, None, text, tokens[start].idx)


def _count(tokens: Sequence[Token], start: int, end: int) -> int | None:
    """The count of a noun phrase: a ``nummod`` child, else a number word before it."""
    for t in tokens:
        if t.dep == "nummod" and start <= t.head < end and t.i < start:
            n = _number(t)
            if n is not None:
                return n
    i = start - 1
    while i >= 0 and (tokens[i].pos in _NP_FILLER_POS or tokens[i].lower in NUMBER_WORDS):
        if tokens[i].lower in ("of",):
            break
        n = _number(tokens[i])
        if n is not None:
            return n
        i -= 1
    if i >= 1 and tokens[i].lower == "of" and tokens[i - 1].lower in ("couple", "pair"):
        return 2
    return None


def _number(t: Token) -> int | None:
    if t.text.isdigit():
        return int(t.text)
    return NUMBER_WORDS.get(t.lower)


def _determiner(tokens: Sequence[Token], start: int) -> str | None:
    i = start - 1
    while i >= 0 and tokens[i].pos in ("ADJ", "NUM"):
        i -= 1
    return tokens[i].lower if i >= 0 and tokens[i].pos == "DET" else None


# ---- prepositions and attachment -------------------------------------------
def _attach(
    tokens: Sequence[Token],
    mentions: list[Mention],
    verb: int,
    relative: AbstractSet[int] = frozenset(),
    location_rooms: Mapping[str, str] | None = None,
    restated: Mapping[int, int] | None = None,
) -> list[Mention]:
    """Set each mention's governing preposition and the mention it modifies.

    ``location_rooms`` (each location's room) lets a room right after a
    location that stands in it qualify that location: "put the cup on the
    counter *in the kitchen*" puts it on the kitchen's counter. ``restated``
    (from :func:`_relative_spans`) ties a place to the person a pronoun
    restated ("give alex the orange, he's *in the bedroom*").
    """
    rooms = location_rooms or {}
    people = restated or {}
    out: list[Mention] = []
    for m in mentions:
        p = _governing_prep(tokens, m, verb)
        if p is None:
            out.append(replace(m, coordinated=_after_conjunction(tokens, m.start, verb)))
            continue
        word = tokens[p].lower
        if word == "of" and p > 0 and tokens[p - 1].lower == "out":
            word = "from"
        start = p
        if word == "to" and p > 0 and tokens[p - 1].lower in ("next", "close"):
            word, start = "near", p - 1  # "next to the bed"
        modifies = None
        head = tokens[p].head
        for k, other in enumerate(out):
            if other.start <= head < other.end or (
                _adjacent(other.end, start, relative)
                and word in PLACE_PREPS
                and (
                    _modifiable(other, m, word, other.end != start)
                    or (other.end == start and _room_of(other, m, rooms))
                )
            ):
                modifies = k
        if p in people:
            modifies = next((k for k, o in enumerate(out) if o.start == people[p]), modifies)
        out.append(replace(m, prep=word, modifies=modifies))
    return out


def _after_conjunction(tokens: Sequence[Token], start: int, verb: int) -> bool:
    """Whether a noun phrase follows ``and`` or a comma ("... and *the bowl* on ...")."""
    i = start - 1
    while i > verb and tokens[i].pos in ("DET", "NUM", "ADJ"):
        i -= 1
    return i > verb and tokens[i].lower in ("and", ",")


def _room_of(head: Mention, m: Mention, rooms: Mapping[str, str]) -> bool:
    """Whether ``m`` is the room the location ``head`` stands in ("the counter in the kitchen")."""
    return (
        head.entry is not None
        and head.entry.kind is EntryKind.LOCATION
        and m.entry is not None
        and m.entry.kind is EntryKind.ROOM
        and all(rooms.get(n) == m.entry.name for n in head.entry.names)
    )


def _adjacent(end: int, start: int, relative: AbstractSet[int]) -> bool:
    """Whether only a relative clause's words stand between a mention's end and a phrase."""
    return all(i in relative for i in range(end, start))


def _modifiable(head: Mention, m: Mention, word: str, relative: bool = False) -> bool:
    """Whether "HEAD in M" reads as M modifying HEAD when the parse says nothing."""
    if head.entity_kind is EntryKind.PERSON:
        return True  # "alex in the bedroom"
    if relative:
        return False  # "the apple that is on the counter": where the thing is
    if word in NEAR_PREPS and head.entity_kind is not None and head.entity_kind.is_place:
        return True  # "the nightstand next to the bed"
    return (
        head.entry is not None
        and head.entry.ambiguous
        and m.entry is not None
        and m.entry.kind is EntryKind.ROOM
    )  # "the table in the kitchen"


def _governing_prep(tokens: Sequence[Token], m: Mention, verb: int) -> int | None:
    """The preposition heading a mention: the ``pobj`` arc, else the word in front."""
    root = next((t for t in tokens[m.start : m.end] if not m.start <= t.head < m.end), None)
    if root is not None and root.dep == "pobj":
        h = tokens[root.head]
        if _is_role_prep(tokens, h.i) and verb < h.i < m.start:
            return h.i
    i = m.start - 1
    while i > verb and not _is_role_prep(tokens, i):
        if not (tokens[i].pos in ("DET", "NUM", "ADJ") or tokens[i].lower in IGNORABLE):
            return None
        i -= 1
    return i if i > verb else None


def _is_role_prep(tokens: Sequence[Token], i: int) -> bool:
    """A preposition that opens a role; ``of`` only in ``out of``, never in ``a couple of``."""
    word = tokens[i].lower
    if tokens[i].dep == "prt" and tokens[i].pos == "PART" and word in PREPOSITIONS:
        return False  # a particle marked by split_clauses ("drop *off* the cup")
    if word == "of":
        return i > 0 and tokens[i - 1].lower == "out" and tokens[i - 1].pos != "PART"
    return word in PREPOSITIONS


# ---- unknown words ----------------------------------------------------------
def _check_unknown(
    tokens: Sequence[Token],
    known: set[int],
    verbs: Sequence[int],
    mentions: Sequence[Mention],
    lexicon: Lexicon,
    where: Where,
) -> None:
    starts = {m.start: m for m in mentions}
    for t in tokens:
        if t.i in known or not _wordlike(t) or t.lower in _FUNCTION_WORDS:
            continue
        if t.i < verbs[0] and not at_clause_start(tokens, t.i):
            continue  # words before the first verb ("hey there, ...")
        if t.pos in ("VERB", "AUX") and at_clause_start(tokens, t.i) and t.i not in verbs:
            raise UnknownNameError(where.at(t.idx), "command verb", t.lower, VERBS)
        if not _in_slot(tokens, t, known, starts):
            continue
        prep = _prep_before(tokens, t.i, known)
        kinds, what = _slot_kinds(prep, tokens, verbs, t.i)
        context = [
            f"{tokens[j].lower}_{tokens[j + 1].lower}"
            for j in (t.i - 1, t.i)
            if 0 <= j and j + 1 < len(tokens)
        ]
        hint = lexicon.suggest(t.lemma, kinds, context) or lexicon.suggest(t.lower, kinds)
        raise UnknownWordError(where.at(t.idx), what, t.lower, hint)


class UnknownWordError(UnknownNameError):
    """An unknown word in an argument slot, with a hint from the world's vocabulary."""

    def __init__(self, where: str, kind: str, name: str, hint: str) -> None:
        InputError.__init__(self, where, f"unknown {kind} {name!r}", hint)
        self.name = name
        self.kind = kind


_FUNCTION_WORDS = (
    IGNORABLE | PREPOSITIONS | BOUNDARY | CLAUSE_LEAD | frozenset(NUMBER_WORDS) | PARTICLE_VERBS
)


def _wordlike(t: Token) -> bool:
    return any(c.isalpha() for c in t.text) and t.pos not in ("PUNCT", "SYM")


def _in_slot(
    tokens: Sequence[Token], t: Token, known: set[int], starts: Mapping[int, Mention]
) -> bool:
    """Whether an uncovered word stands where a name should be."""
    nxt = tokens[t.i + 1] if t.i + 1 < len(tokens) else None
    head = starts.get(t.i + 1)
    if head is not None and head.entry is not None and head.entry.ambiguous:
        return True  # "the dinning table": a misspelt part of a name
    if nxt is not None and (head is not None or nxt.pos in _CONTENT_POS) and t.dep in (
        "compound", "amod", "nmod", "poss"
    ):  # fmt: skip
        return False  # a modifier of a known (or other) noun: "the plastic cup"
    if t.pos in _CONTENT_POS or t.dep in ("dobj", "pobj", "dative", "attr", "oprd", "appos"):
        return True
    prev = tokens[t.i - 1] if t.i > 0 else None
    if prev is None or prev.i in known:
        return False
    ends_np = nxt is None or nxt.lower in BOUNDARY or nxt.lower in PREPOSITIONS
    return ends_np and (prev.pos in ("DET", "NUM") or prev.lower in PREPOSITIONS)


def _prep_before(tokens: Sequence[Token], i: int, known: set[int]) -> str | None:
    """The preposition in front of word ``i``'s noun phrase ("from the kitchen *tabel*")."""
    j = i - 1
    while j >= 0 and (tokens[j].pos in ("DET", "NUM", "ADJ", "NOUN") or j in known):
        if tokens[j].lower in PREPOSITIONS or verb_lemma(tokens[j]) in VERBS:
            break
        j -= 1
    return tokens[j].lower if j >= 0 and tokens[j].lower in PREPOSITIONS else None


def _slot_kinds(
    prep: str | None, tokens: Sequence[Token], verbs: Sequence[int], i: int
) -> tuple[tuple[EntryKind, ...], str]:
    place = (EntryKind.ROOM, EntryKind.LOCATION)
    thing = (EntryKind.CATEGORY, EntryKind.INSTANCE)
    person = (EntryKind.PERSON,)
    vclass = verb_class(tokens, max(v for v in verbs if v < i)) if verbs[0] < i else None
    if prep in SOURCE_PREPS or prep in PLACE_PREPS:
        return place, "place"
    if prep in GOAL_PREPS:
        if vclass is VerbClass.PUT:
            return place, "place"
        return (*person, *place), "person or place"
    if prep == "for":
        if vclass is VerbClass.FIND:
            return (*thing, *person), "object or person"
        return person, "person"
    if vclass is VerbClass.GO:
        return (*place, *person), "place"
    if vclass is VerbClass.FIND:
        return (*thing, *person, *place), "object or person"
    return thing, "object"
