"""The world's vocabulary as a phrase matcher (no spaCy needed)."""

from __future__ import annotations

import pytest

from homebot.language.lexicon import Entry, EntryKind, Lexicon, plural_forms
from homebot.world.model import (
    Category,
    CategoryTree,
    Location,
    Object,
    Person,
    Pose,
    Rect,
    Room,
    World,
)


def small_world(with_fridge: bool = True) -> World:
    """Two rooms, two tables, a fridge, a few things; no speaker."""
    r = Rect(0, 0, 1, 1)
    locs = [
        Location("kitchen_table", "table", "kitchen", r, 0.7),
        Location("tea_table", "table", "living_room", r, 0.4),
        Location("shoe_cabinet", "cabinet", "living_room", r, 0.5),
    ]
    if with_fridge:
        locs.append(Location("refrigerator", "refrigerator", "kitchen", r, 1.5))
    cats = CategoryTree(
        (
            Category("object", None),
            Category("drink", "object"),
            Category("coke", "drink"),
            Category("beer", "drink"),
            Category("chips", "object"),
            Category("cherry", "object"),
            Category("glass", "object"),
        )
    )
    return World(
        name="small",
        rooms=(Room("kitchen", r), Room("living_room", Rect(1, 0, 2, 1))),
        doors=(),
        locations=tuple(locs),
        objects=(Object("coke1", "coke", "kitchen_table"), Object("beer1", "beer", "tea_table")),
        people=(Person("alex", "kitchen", Pose(0.5, 0.5)),),
        robot_room="kitchen",
        robot_pose=Pose(0.2, 0.2),
        categories=cats,
    )


@pytest.fixture(scope="module")
def lex() -> Lexicon:
    return Lexicon.from_world(small_world())


@pytest.mark.parametrize(
    ("word", "plurals"),
    [
        ("coke", ("cokes",)),
        ("glass", ("glasses",)),
        ("box", ("boxes",)),
        ("cherry", ("cherries",)),
        ("tray", ("trays",)),
        ("potato", ("potatos", "potatoes")),
        ("knife", ("knifes", "knives")),
        ("cup1", ()),
    ],
)
def test_plural_forms(word: str, plurals: tuple[str, ...]) -> None:
    assert plural_forms(word) == plurals


def test_every_kind_is_grounded(lex: Lexicon) -> None:
    assert lex.lookup("alex") == Entry(EntryKind.PERSON, ("alex",))
    assert lex.lookup("coke1") == Entry(EntryKind.INSTANCE, ("coke1",))
    assert lex.lookup("coke") == Entry(EntryKind.CATEGORY, ("coke",))
    assert lex.lookup("kitchen") == Entry(EntryKind.ROOM, ("kitchen",))
    assert lex.lookup("kitchen table") == Entry(EntryKind.LOCATION, ("kitchen_table",))


def test_multiword_and_underscored_forms(lex: Lexicon) -> None:
    for phrase in ("living room", "living_room", ["Living", "Room"]):
        entry = lex.lookup(phrase)
        assert entry is not None and entry.names == ("living_room",)
    entry = lex.lookup("shoe cabinet")
    assert entry is not None and entry.name == "shoe_cabinet"


def test_instance_with_spaced_digits(lex: Lexicon) -> None:
    entry = lex.lookup("coke 1")
    assert entry == Entry(EntryKind.INSTANCE, ("coke1",))


def test_plurals_of_categories(lex: Lexicon) -> None:
    assert lex.lookup("cokes") == Entry(EntryKind.CATEGORY, ("coke",), plural=True)
    assert lex.lookup("cherries") == Entry(EntryKind.CATEGORY, ("cherry",), plural=True)
    assert lex.lookup("glasses") == Entry(EntryKind.CATEGORY, ("glass",), plural=True)
    # a category named in the plural keeps its name, and its singular works too
    assert lex.lookup("chips") == Entry(EntryKind.CATEGORY, ("chips",))
    assert lex.lookup("chip") == Entry(EntryKind.CATEGORY, ("chips",))


def test_head_word_is_ambiguous_between_tables(lex: Lexicon) -> None:
    entry = lex.lookup("table")
    assert entry is not None and entry.ambiguous
    assert set(entry.names) == {"kitchen_table", "tea_table"}
    tables = lex.lookup("tables")
    assert tables is not None and tables.plural and tables.ambiguous


def test_aliases_only_for_existing_targets() -> None:
    with_fridge = Lexicon.from_world(small_world(with_fridge=True))
    without = Lexicon.from_world(small_world(with_fridge=False))
    assert with_fridge.lookup("fridge") == Entry(EntryKind.LOCATION, ("refrigerator",))
    assert without.lookup("fridge") is None
    assert with_fridge.lookup("sofa") is None  # the alias 'couch' -> sofa: no sofa here
    assert with_fridge.lookup("couch") is None


def test_match_prefers_the_longest_phrase(lex: Lexicon) -> None:
    words = "take the coke from the kitchen table to the kitchen".split()
    found = [(m.start, m.end, m.entry.name) for m in lex.match(words)]
    assert found == [(2, 3, "coke"), (5, 7, "kitchen_table"), (9, 10, "kitchen")]


def test_match_falls_back_on_lemmas(lex: Lexicon) -> None:
    # a lemma rescues an irregular plural the spelling rules do not produce
    words = ["two", "cokez"]
    assert lex.match(words) == []
    [m] = lex.match(words, ["two", "coke"])
    assert m.entry == Entry(EntryKind.CATEGORY, ("coke",), plural=True)


def test_names_by_kind(lex: Lexicon) -> None:
    assert lex.names([EntryKind.ROOM]) == ("kitchen", "living_room")
    assert lex.names([EntryKind.PERSON, EntryKind.INSTANCE]) == ("alex", "coke1", "beer1")
    assert lex.location_rooms["tea_table"] == "living_room"


def test_suggest(lex: Lexicon) -> None:
    things = (EntryKind.CATEGORY, EntryKind.INSTANCE)
    places = (EntryKind.ROOM, EntryKind.LOCATION)
    assert "did you mean 'beer'" in lex.suggest("bear", things)
    assert lex.suggest("zzzz", things) == ""
    assert lex.suggest("kitchn", places).startswith("did you mean 'kitchen'")
    # joined with its neighbour, a misspelt part of a name finds the whole name
    assert lex.suggest("tabel", places, ["kitchen_tabel"]) == "did you mean 'kitchen_table'?"
    # surface forms map back to names: 'cokes' suggests the category 'coke'
    assert lex.suggest("cokess", things).startswith("did you mean 'coke'")
