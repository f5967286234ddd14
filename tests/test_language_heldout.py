"""Constructions found by held-out commands (session 6), one table per failure family.

Written blind (docs/language.md only) before the parser saw them, 216 commands
over ``robocup_arena`` (speaker jane), ``kejia_home`` (speaker jamie) and a
generated home; these tables hold the families that failed at first sight and
forms of the same families the fixes must also cover. Each row fails on the
parser before the fix, except the rows marked as controls. Frames are written
as the paper prints them.
"""

from __future__ import annotations

import pytest

from homebot.errors import InputError
from homebot.language import parse_command
from homebot.language.lexicon import Lexicon
from homebot.language.normalise import corrector_words, normalise
from homebot.language.vocab import CLOSED_WORDS
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="module")
def worlds() -> dict[str, World]:
    return {"arena": load_world("robocup_arena"), "kejia": load_world("kejia_home")}


def frames(text: str, world: World) -> list[str]:
    return [str(f) for f in parse_command(text, world)]


def get(o: str, s: str, g: str, n: int = 1, room: str | None = None) -> str:
    out = f"action(robot, get, {o}, {s}, {g}), number({n}, {o})"
    return out + (f", person_room({g}, {room})" if room else "")


def put(o: str, s: str, g: str, n: int = 1) -> str:
    return f"action(robot, put, {o}, {s}, {g}), number({n}, {o})"


def find(o: str, s: str = "none", n: int = 1) -> str:
    return f"action(robot, find, {o}, {s}, none), number({n}, {o})"


def findp(who: str, s: str = "none") -> str:
    return f"action(robot, find, {who}, {s}, none)"


def go(g: str) -> str:
    return f"action(robot, go, none, none, {g})"


# a statement of where a person (or a thing) is, before or after the command
STATEMENTS = [
    (
        "kejia",
        "Alex is in the bedroom, bring him a beer",
        [get("beer", "none", "alex", 1, "bedroom")],
    ),
    (
        "arena",
        "Charlie is in the bedroom. Take the soap to her.",
        [get("soap", "none", "charlie", 1, "bedroom")],
    ),
    (
        "arena",
        "Give a peach to Paris, she is in the living room",
        [get("peach", "none", "paris", 1, "living_room")],
    ),
    (
        "kejia",
        "Bring an apple to Alex, he's in the bedroom",
        [get("apple", "none", "alex", 1, "bedroom")],
    ),
    (
        "arena",
        "Hand the spoon to Angel; she is sitting at the dining table",
        [get("spoon", "none", "angel", 1, "dining_room")],
    ),
    (
        "arena",
        "Simone is waiting in the dining room, bring her a red wine",
        [get("red_wine", "none", "simone", 1, "dining_room")],
    ),
    (
        "arena",
        "Morgan is in the bedroom. Find her",
        [findp("morgan", "bedroom")],
    ),
    ("arena", "Bring me the cup, it's on the kitchen table", [get("cup", "kitchen_table", "jane")]),
    # a control (parsed right before): a fronted thing with a copula
    (
        "arena",
        "The mug is on the printer table, bring it to me",
        [get("mug", "printer_table", "jane")],
    ),
]

# a room that only says where a location is ("the counter in the kitchen")
ROOM_QUALIFIERS = [
    ("arena", "Put the cup on the counter in the kitchen", [put("cup", "none", "kitchen_counter")]),
    (
        "arena",
        "Place the dice on the bookshelf in the living room",
        [put("dice", "none", "bookshelf")],
    ),
    # a location elsewhere: the room is still the goal
    (
        "arena",
        "Put the cup on the dining table in the kitchen",
        [put("cup", "dining_table", "kitchen")],
    ),
]

# searching a place for a thing; investigate-35.4 verbs
SEARCH_PLACE_FOR = [
    ("arena", "Look in the pantry for the tuna", [find("tuna", "pantry")]),
    ("arena", "look inside the dresser for the soap", [find("soap", "dresser")]),
    ("arena", "Check the bookshelf for the dice", [find("dice", "bookshelf")]),
    ("kejia", "Inspect the kitchen for a bottle", [find("bottle", "kitchen")]),
    ("arena", "Look at the bookshelf", None),  # no "for": no command
]

# idioms that make a verb another class
IDIOMS = [
    (
        "arena",
        "Make your way to the office and pick up the brush",
        [go("office"), get("brush", "office", "none")],
    ),
    ("kejia", "find your way to the kitchen", [go("kitchen")]),
    (
        "arena",
        "Pay a visit to the bedroom and look for Morgan",
        [go("bedroom"), findp("morgan", "bedroom")],
    ),
]

# polite openings
WRAPPERS = [
    (
        "arena",
        "Would you be so kind as to fetch the sugar from the kitchen counter",
        [get("sugar", "kitchen_counter", "jane")],
    ),
    ("arena", "Be so kind as to bring me a cola", [get("cola", "none", "jane")]),
    ("kejia", "Would you be able to bring me a beer?", [get("beer", "none", "jamie")]),
    ("kejia", "Do you think you could put the cup in the sink", [put("cup", "none", "sink")]),
    ("arena", "I was wondering if you could find Jules", [findp("jules")]),  # a control
    ("arena", "Is it possible to go to the kitchen?", [go("kitchen")]),
]

# crowd spelling: verbs at a clause start, function words, apostrophes, glued names, ties
CROWD = [
    ("arena", "brign me an apple", [get("apple", "none", "jane")]),
    ("arena", "can u fecth me a cola", [get("cola", "none", "jane")]),
    ("arena", "tkae the cup and bring it to me", [get("cup", "none", "jane")]),
    ("arena", "grabe the sponge and put it in the sink", [put("sponge", "none", "sink")]),
    ("arena", "take the cup adn delvier it to jules", [get("cup", "none", "jules")]),
    ("kejia", "bring me the water form the desk", [get("water", "desk", "jamie")]),
    ("kejia", "put the cup inot the sink", [put("cup", "none", "sink")]),
    ("arena", "bring me the mug thats on the printer table", [get("mug", "printer_table", "jane")]),
    (
        "kejia",
        "give alex the orange, hes in the bedroom",
        [get("orange", "none", "alex", 1, "bedroom")],
    ),
    ("arena", "Put the teddybear on the bed", [put("teddy_bear", "none", "bed")]),
    ("arena", "bring me the tomatosoup", [get("tomato_soup", "none", "jane")]),
    ("kejia", "put the bowl on the kitchentable", [put("bowl", "none", "kitchen_table")]),
    ("arena", "Bring me the cornflaks from the pantry.", [get("cornflakes", "pantry", "jane")]),
]

TABLES = {
    "statement": STATEMENTS,
    "room_qualifier": ROOM_QUALIFIERS,
    "search_place_for": SEARCH_PLACE_FOR,
    "idiom": IDIOMS,
    "wrapper": WRAPPERS,
    "crowd": CROWD,
}
ROWS = [(family, w, t, e) for family, rows in TABLES.items() for w, t, e in rows]


@pytest.mark.parametrize(("family", "world", "text", "expected"), ROWS, ids=[r[2] for r in ROWS])
def test_heldout_constructions(
    family: str, world: str, text: str, expected: list[str] | None, worlds: dict[str, World]
) -> None:
    if expected is None:
        with pytest.raises(InputError):
            parse_command(text, worlds[world])
    else:
        assert frames(text, worlds[world]) == expected


# words that must stay as written: the rules mend by place and by one name only
NOT_MENDED = [
    ("bring me a bear", "unknown object 'bear'", 12),  # under five letters, not a verb's place
    (
        "bring me the brign",
        "unknown object 'brign'",
        14,
    ),  # a verb's typo, but not at a clause start
    ("lock the cup", "no command verb I know", 1),  # four letters: only two swapped letters count
    ("put the cup on the teddybeer", "unknown place 'teddybeer'", 20),  # not a glued name
]


@pytest.mark.parametrize(("text", "message", "col"), NOT_MENDED, ids=[t for t, _, _ in NOT_MENDED])
def test_what_is_not_mended_keeps_its_one_line_error_and_column(
    text: str, message: str, col: int, worlds: dict[str, World]
) -> None:
    with pytest.raises(InputError) as err:
        parse_command(text, worlds["arena"])
    line = str(err.value)
    assert "\n" not in line
    assert message in line
    assert f"at column {col}:" in line


@pytest.mark.parametrize(
    "text", ["brign me the thats teddybear form teh sofa", "tkae the cup, hes in teh office"]
)
def test_mending_keeps_a_column_for_every_character(text: str, worlds: dict[str, World]) -> None:
    lex = Lexicon.from_world(worlds["arena"])
    known, targets = corrector_words(lex, CLOSED_WORDS)
    n = normalise(text, 0, lex, known, targets)
    assert n.fixes
    assert len(n.cols) == len(n.text) + 1
    assert list(n.cols) == sorted(n.cols)
    assert all(0 <= c <= len(text) for c in n.cols)
    at = 0
    for word, fixed in n.fixes:  # in order: each mended word maps back to what was written
        at = n.text.index(fixed, at)
        assert text[n.cols[at] :].startswith(word)
        at += len(fixed)
