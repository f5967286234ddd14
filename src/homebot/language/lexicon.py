"""The world's vocabulary as a phrase matcher: words → rooms, furniture, objects, people.

A :class:`Lexicon` is built from a :class:`~homebot.world.model.World` and
knows every surface form of every name in it: ``dining table`` and
``dining_table`` for the location ``dining_table``, ``cokes`` for the
category ``coke``, ``table`` for the three tables (an ambiguous entry), a few
everyday aliases (``fridge`` for ``refrigerator``) when the target exists.
It matches the longest phrase at each position of a token list, so
``kitchen table`` is the table and not the kitchen.

The lexicon does not know about spaCy; it works on lower-cased words and
(optionally) their lemmas.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from enum import StrEnum

from homebot.world.model import World

__all__ = ["EntryKind", "Entry", "Match", "Lexicon", "plural_forms", "ALIASES"]


class EntryKind(StrEnum):
    """What a name denotes."""

    PERSON = "person"
    INSTANCE = "instance"
    ROOM = "room"
    LOCATION = "location"
    CATEGORY = "category"

    @property
    def is_thing(self) -> bool:
        """True for objects (instances and categories)."""
        return self in (EntryKind.INSTANCE, EntryKind.CATEGORY)

    @property
    def is_place(self) -> bool:
        """True for rooms and locations."""
        return self in (EntryKind.ROOM, EntryKind.LOCATION)


@dataclass(frozen=True)
class Entry:
    """What a surface form means.

    Attributes:
        kind: the kind of thing named.
        names: the world names it may denote; more than one for an
            ambiguous head word (``table``).
        plural: whether the form is a plural (``cokes``).
    """

    kind: EntryKind
    names: tuple[str, ...]
    plural: bool = False

    @property
    def name(self) -> str:
        """The first (for an unambiguous entry, the only) name."""
        return self.names[0]

    @property
    def ambiguous(self) -> bool:
        """True when the form may denote several names."""
        return len(self.names) > 1


@dataclass(frozen=True)
class Match:
    """A phrase found in a token list: tokens ``start`` up to (not including) ``end``."""

    start: int
    end: int
    entry: Entry


ALIASES: Mapping[str, str] = {
    "fridge": "refrigerator",
    "couch": "sofa",
    "bookcase": "bookshelf",
    "book shelf": "bookshelf",
    "night stand": "nightstand",
    "bedside table": "nightstand",
    "tub": "bathtub",
    "bath tub": "bathtub",
    "tv": "tv_cabinet",
    "television": "tv_cabinet",
    "lounge": "living_room",
    "livingroom": "living_room",
    "diningroom": "dining_room",
    "cola": "coke",
    "soda": "coke",
    "crisps": "chips",
    "cookie": "biscuit",
    "mug": "cup",
    "thing": "object",
    "something": "object",
    "anything": "object",
    "an object": "object",
    # vague objects: what a person means by them is a category of the home
    "something to drink": "drink",
    "anything to drink": "drink",
    "something to eat": "food",
    "anything to eat": "food",
    "something to snack": "snack",
    "beverage": "drink",
    "refreshment": "drink",
    "snack": "food",
    "piece of fruit": "fruit",
    "toiletry": "cleaning_supply",
    "cutlery": "dish",
    "tableware": "dish",
    "utensil": "dish",
}
"""Everyday words for world names; used only when the target name exists."""

_KIND_ORDER = tuple(EntryKind)  # priority when two names share a form


def plural_forms(word: str) -> tuple[str, ...]:
    """Likely plural spellings of an English noun (regular rules only).

    Irregular plurals are left to the tagger's lemmas.

    >>> plural_forms("coke"), plural_forms("glass"), plural_forms("berry")
    (('cokes',), ('glasses',), ('berries',))
    >>> plural_forms("potato"), plural_forms("shelf")
    (('potatos', 'potatoes'), ('shelfs', 'shelves'))
    """
    if not word.isalpha():
        return ()
    if word.endswith("y") and len(word) > 1 and word[-2] not in "aeiou":
        return (word[:-1] + "ies",)
    if word.endswith(("s", "x", "z", "ch", "sh")):
        return (word + "es",)
    if word.endswith("o"):
        return (word + "s", word + "es")
    if word.endswith("fe"):
        return (word + "s", word[:-2] + "ves")
    if word.endswith("f"):
        return (word + "s", word[:-1] + "ves")
    return (word + "s",)


def _words(name: str) -> tuple[str, ...]:
    return tuple(w for w in name.lower().replace("_", " ").split() if w)


def _split_digits(name: str) -> tuple[str, ...] | None:
    """``cup1`` → ``("cup", "1")``; ``None`` when the name has no digit suffix."""
    stem = name.rstrip("0123456789")
    if stem and stem != name and stem.isalpha():
        return (stem.lower(), name[len(stem) :])
    return None


@dataclass(frozen=True)
class Lexicon:
    """Every surface form of every name in one world.

    Build it with :meth:`from_world`. Look-ups are by tuples of lower-case
    words; :meth:`match` finds the longest known phrases in a token list.

    Attributes:
        forms: surface form (tuple of words) → entry.
        by_kind: every canonical name, by kind.
        location_rooms: the room each location stands in (to tell tables apart).
        no_placement: locations nothing can be put on (an armchair, a wardrobe).
    """

    forms: Mapping[tuple[str, ...], Entry]
    by_kind: Mapping[EntryKind, tuple[str, ...]]
    location_rooms: Mapping[str, str] = field(default_factory=dict)
    no_placement: frozenset[str] = frozenset()
    _longest: int = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_longest", max((len(f) for f in self.forms), default=1))

    # ---- construction ---------------------------------------------------
    @classmethod
    def from_world(cls, world: World) -> Lexicon:
        """The lexicon of ``world``'s people, objects, rooms, furniture and categories.

        Priority when forms collide: an exact name beats an alias, and an
        alias beats a head word (``table``) or a furniture kind; among exact
        names the order is person, instance, room, location, category.
        """
        by_kind: dict[EntryKind, tuple[str, ...]] = {
            EntryKind.PERSON: tuple(p.name for p in world.people),
            EntryKind.INSTANCE: tuple(o.name for o in world.objects),
            EntryKind.ROOM: tuple(r.name for r in world.rooms),
            EntryKind.LOCATION: tuple(loc.name for loc in world.locations),
            EntryKind.CATEGORY: tuple(world.categories.names),
        }
        exact: dict[tuple[str, ...], Entry] = {}
        for kind in _KIND_ORDER:
            for name in by_kind[kind]:
                _add_name(exact, name, kind)
        aliases: dict[tuple[str, ...], Entry] = {}
        for alias, target in ALIASES.items():
            for kind in _KIND_ORDER:
                if target in by_kind[kind]:
                    _add_name(aliases, target, kind, surface=alias)
                    break
        heads = _head_words(world)
        forms: dict[tuple[str, ...], Entry] = dict(heads)
        forms.update(aliases)
        forms.update(exact)
        rooms = {loc.name: loc.room for loc in world.locations}
        bare = frozenset(loc.name for loc in world.locations if not loc.placement)
        return cls(forms=forms, by_kind=by_kind, location_rooms=rooms, no_placement=bare)

    # ---- look-ups -------------------------------------------------------
    def lookup(self, phrase: str | Sequence[str]) -> Entry | None:
        """The entry of a phrase (``"dining table"`` or ``["dining", "table"]``), or ``None``."""
        words = _words(phrase) if isinstance(phrase, str) else tuple(w.lower() for w in phrase)
        return self.forms.get(words)

    def match(self, words: Sequence[str], lemmas: Sequence[str] | None = None) -> list[Match]:
        """The known phrases in a token list, longest first, left to right, not overlapping.

        Args:
            words: the tokens, any case.
            lemmas: their lemmas (same length); a phrase whose last word is
                unknown may still match through its lemma (``knives`` →
                ``knife``), and then counts as a plural.

        Returns:
            The matches in order of position.
        """
        low = [w.lower() for w in words]
        lem = [w.lower() for w in lemmas] if lemmas is not None else low
        out: list[Match] = []
        i = 0
        while i < len(low):
            found = self._match_at(low, lem, i)
            if found is None:
                i += 1
                continue
            out.append(found)
            i = found.end
        return out

    def _match_at(self, low: Sequence[str], lem: Sequence[str], i: int) -> Match | None:
        for n in range(min(self._longest, len(low) - i), 0, -1):
            key = tuple(low[i : i + n])
            entry = self.forms.get(key)
            if entry is None and lem[i + n - 1] != low[i + n - 1]:
                entry = self.forms.get((*key[:-1], lem[i + n - 1]))
                if entry is not None and entry.kind is EntryKind.CATEGORY:
                    entry = Entry(entry.kind, entry.names, plural=True)
            if entry is not None:
                return Match(i, i + n, entry)
        return None

    def names(self, kinds: Iterable[EntryKind]) -> tuple[str, ...]:
        """Every canonical name of the given kinds, in world order."""
        return tuple(n for k in kinds for n in self.by_kind.get(k, ()))

    def suggest(self, word: str, kinds: Iterable[EntryKind], context: Sequence[str] = ()) -> str:
        """A "did you mean ...?" hint for an unknown ``word`` among names of ``kinds``.

        ``context`` holds ``word`` joined with its neighbours
        (``dinning_table``); those are tried first, so ``dinning table``
        suggests ``dining_table`` rather than ``dining_room``.

        Returns:
            The hint, or ``""`` when nothing is close.
        """
        kinds = tuple(kinds)
        # every unambiguous surface form of these kinds ("dining_table", "cokes")
        surfaces = {
            "_".join(f): e.name
            for f, e in self.forms.items()
            if e.kind in kinds and not e.ambiguous
        }
        for n in self.names(kinds):
            surfaces.setdefault(n, n)
        attempts = [(c.lower(), 0.8) for c in context] + [(word.lower(), 0.6)]
        for attempt, cutoff in attempts:
            close = difflib.get_close_matches(attempt, sorted(surfaces), n=6, cutoff=cutoff)
            picked = list(dict.fromkeys(surfaces[c] for c in close))[:3]
            if picked:
                return "did you mean " + " or ".join(repr(p) for p in picked) + "?"
        return ""


def _add_name(
    table: dict[tuple[str, ...], Entry], name: str, kind: EntryKind, surface: str | None = None
) -> None:
    words = _words(surface if surface is not None else name)
    variants: dict[tuple[str, ...], bool] = {words: False, (name.lower(),): False}
    if surface is None:
        digits = _split_digits(name)
        if digits is not None:
            variants[digits] = False
    if kind in (EntryKind.CATEGORY, EntryKind.LOCATION, EntryKind.ROOM):
        for p in plural_forms(words[-1]):
            variants[(*words[:-1], p)] = True
        if kind is EntryKind.CATEGORY and len(words) == 1 and words[0].endswith("s"):
            variants[(words[0][:-1],)] = False  # "chips" → "chip"
    for form, plural in variants.items():
        table.setdefault(form, Entry(kind, (name,), plural))


def _head_words(world: World) -> dict[tuple[str, ...], Entry]:
    """``table`` → every table; from furniture kinds and last words of names."""
    groups: dict[str, list[str]] = {}
    for loc in world.locations:
        heads = {loc.kind.lower()} if loc.kind else set()
        words = _words(loc.name)
        if len(words) > 1:
            heads.add(words[-1])
        for h in heads:
            groups.setdefault(h, []).append(loc.name)
    out: dict[tuple[str, ...], Entry] = {}
    for head, names in groups.items():
        out[(head,)] = Entry(EntryKind.LOCATION, tuple(names))
        for p in plural_forms(head):
            out.setdefault((p,), Entry(EntryKind.LOCATION, tuple(names), plural=True))
    return out
