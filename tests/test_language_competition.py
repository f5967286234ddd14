"""The RoboCup@Home-level constructions of issue #13, one table per construction.

Over the bundled ``robocup_arena`` (speaker jane) unless a row says
``kejia_home`` (speaker jamie). Frames are written as the paper prints them;
see docs/language.md for the convention.
"""

from __future__ import annotations

import dataclasses

import pytest

from homebot.errors import InputError, UnknownNameError
from homebot.knowledge.beliefs import Beliefs
from homebot.knowledge.policies import make_beliefs
from homebot.language import Frame, FrameAction, parse_command
from homebot.language.lexicon import Lexicon
from homebot.language.normalise import corrector_words, normalise
from homebot.language.verbs import VERB_CLASSES, VERBS, VerbClass
from homebot.language.vocab import CLOSED_WORDS
from homebot.planning.atoms import Atom
from homebot.tasks import Hypothesis, make_task, next_location
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="module")
def arena() -> World:
    return load_world("robocup_arena")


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


LEADING_GO = [
    (
        "Go to the bedroom, look for a pear and bring it to me",
        [go("bedroom"), find("pear", "bedroom"), get("pear", "bedroom", "jane")],
    ),
    ("go to the kitchen and bring me a milk", [go("kitchen"), get("milk", "kitchen", "jane")]),
    (
        "Go to the kitchen table, grab the cup and put it on the desk",
        [go("kitchen_table"), put("cup", "kitchen_table", "desk")],
    ),
    ("Head to the office and find the mug", [go("office"), find("mug", "office")]),
    ("Navigate to the study then locate jules", None),  # no study here: an error
    ("Drive to the office and search for Jules", [go("office"), findp("jules", "office")]),
    ("Go find Jules in the office", [findp("jules", "office")]),  # a serial "go find"
    ("come get the cup and bring it to me", [get("cup", "none", "jane")]),
    ("Go and find the cup in the kitchen", [find("cup", "kitchen")]),
    # a location that holds nothing lends its room
    (
        "go to the armchair then find a cola and bring it to me",
        [go("armchair"), find("cola", "living_room"), get("cola", "living_room", "jane")],
    ),
    # after meeting a person the go lends nothing more
    (
        "Navigate to the living room, locate Paris, and bring her a cola",
        [go("living_room"), findp("paris", "living_room"), get("cola", "none", "paris")],
    ),
    # a later go replaces the place
    (
        "go to the kitchen, then go to the office and bring me the mug",
        [go("kitchen"), go("office"), get("mug", "office", "jane")],
    ),
    # an explicit source wins
    (
        "go to the kitchen and bring me the milk from the bar",
        [go("kitchen"), get("milk", "bar", "jane")],
    ),
]

PERSON_ROOM = [
    (
        "Take the cola from the bar and deliver it to Axel in the living room",
        [get("cola", "bar", "axel", room="living_room")],
    ),
    ("Give the mug to Jules who is in the office", [get("mug", "none", "jules", room="office")]),
    (
        "Take the pear from the kitchen table and bring it to Robin, who is in the kitchen",
        [get("pear", "kitchen_table", "robin", room="kitchen")],
    ),
    (
        "Bring a bowl to Simone at the dining table",
        [get("bowl", "none", "simone", room="dining_room")],
    ),
    (
        "Give Morgan in the bedroom the teddy bear",
        [get("teddy_bear", "none", "morgan", room="bedroom")],
    ),
    ("Give the mug to Jules", [get("mug", "none", "jules")]),
    # a find's room is where to look, not a person_room
    ("Find Jules in the office", [findp("jules", "office")]),
]

VERB_ROWS = [
    ("Move the cup to the desk", [put("cup", "none", "desk")]),
    ("Move to the living room", [go("living_room")]),
    ("Relocate the bowl to the dishwasher", [put("bowl", "none", "dishwasher")]),
    ("Put away the cleanser in the storage rack", [put("cleanser", "none", "storage_rack")]),
    ("Drop off the soccer ball at the bookshelf", [put("soccer_ball", "none", "bookshelf")]),
    ("Pass me the mustard", [get("mustard", "none", "jane")]),
    ("Hand over the sponge to Robin", [get("sponge", "none", "robin")]),
    ("Offer a cola to Axel", [get("cola", "none", "axel")]),
    ("Provide Charlie with the teddy bear", [get("teddy_bear", "none", "charlie")]),
    ("Pinpoint the rubiks cube", [find("rubiks_cube")]),
    ("Spot the tennis ball in the living room", [find("tennis_ball", "living_room")]),
    ("Track down the dice", [find("dice")]),
    ("Take out the milk and give it to Robin", [get("milk", "none", "robin")]),
    ("Take the milk out of the refrigerator", [get("milk", "refrigerator", "none")]),
    ("Transport the milk from the refrigerator to the bar", [put("milk", "refrigerator", "bar")]),
    ("Travel to the bedroom", [go("bedroom")]),
]

RELATIVE = [
    ("Get me the apple that is on the kitchen counter", [get("apple", "kitchen_counter", "jane")]),
    ("Bring me the cup which is in the kitchen", [get("cup", "kitchen", "jane")]),
    ("Bring me the banana that's on the bedside table", [get("banana", "bedside_table", "jane")]),
    ("Fetch the cola which you will find on the bar", [get("cola", "bar", "jane")]),
    ("Bring Axel the peach lying on the coffee table", [get("peach", "coffee_table", "axel")]),
    (
        "Put the bowl that is in the sink on the kitchen table",
        [put("bowl", "sink", "kitchen_table")],
    ),
    ("From the refrigerator bring me a milk", [get("milk", "refrigerator", "jane")]),
    ("In the living room, find the dice", [find("dice", "living_room")]),
    ("The mug on the printer table, bring it to me", [get("mug", "printer_table", "jane")]),
    (
        "There is a sponge in the sink, put it on the storage rack",
        [put("sponge", "sink", "storage_rack")],
    ),
    ("Out of the refrigerator, bring me the milk", [get("milk", "refrigerator", "jane")]),
]

VAGUE = [
    ("Fetch me something to drink", [get("drink", "none", "jane")]),
    ("Bring me something to eat", [get("food", "none", "jane")]),
    ("Bring me a snack", [get("snack", "none", "jane")]),
    ("Get me some fruit", [get("fruit", "none", "jane")]),
    ("Bring me some fruits", [get("fruit", "none", "jane", 2)]),
    ("Get me a beverage", [get("drink", "none", "jane")]),
    ("Grab a piece of fruit for me", [get("fruit", "none", "jane")]),
    ("Fetch three drinks for Axel", [get("drink", "none", "axel", 3)]),
    ("Bring me something from the pantry", [get("object", "pantry", "jane")]),
    ("Find me a snack in the living room", [find("snack", "living_room")]),
]

CROWD = [
    ("bring me the dice fro the bookshelf", [get("dice", "bookshelf", "jane")]),
    ("go to the kitchn and bring me the milk", [go("kitchen"), get("milk", "kitchen", "jane")]),
    ("Bring  me   the cola", [get("cola", "none", "jane")]),
    ("bring me apple from kitchen", [get("apple", "kitchen", "jane")]),
    ("BRING ME A PEACH!!!", [get("peach", "none", "jane")]),
    ("put the cup on teh desk.", [put("cup", "none", "desk")]),
    ("bring me a pear from the kitchen tabel", [get("pear", "kitchen_table", "jane")]),
    (
        "Bring me teh orange juice from the refridgerator",
        [get("orange_juice", "refrigerator", "jane")],
    ),
    ("Fetch the soap,from the dresser", [get("soap", "dresser", "jane")]),
    ("navigate to the bed room", [go("bedroom")]),
    ("can u bring me the iced tea?", [get("iced_tea", "none", "jane")]),
    ("Bring me the cola , please .", [get("cola", "none", "jane")]),
]

# Wishes and indirect requests (held-out paraphrases, session 5): a stated wish
# for a thing is a fetch for the speaker; "would you mind VERBing" is a wrapper;
# "the person named X" is X; a possessive spelling of a name ("Rubik's") is the name.
WISHES = [
    ("I'd like a cola from the bar", [get("cola", "bar", "jane")]),
    ("I need a piece of fruit", [get("fruit", "none", "jane")]),
    ("I would like the water from the desk", [get("water", "desk", "jane")]),
    ("We want something to drink", [get("drink", "none", "jane")]),
    ("Can I have the mug from the printer table?", [get("mug", "printer_table", "jane")]),
    ("I want you to go to the office", [go("office")]),
    ("I'd like to go to the bedroom", [go("bedroom")]),
    ("Would you mind bringing me a tropical juice?", [get("tropical_juice", "none", "jane")]),
    ("Do you mind taking the cup to the desk", [put("cup", "none", "desk")]),
    ("Find the person named Paris in the living room", [findp("paris", "living_room")]),
    ("Bring a cola to the woman called Simone", [get("cola", "none", "simone")]),
    ("Move the Rubik's cube to the desk", [put("rubiks_cube", "none", "desk")]),
]
CONSTRUCTIONS = LEADING_GO + PERSON_ROOM + VERB_ROWS + RELATIVE + VAGUE + CROWD + WISHES


@pytest.mark.parametrize(("text", "expected"), CONSTRUCTIONS, ids=[t for t, _ in CONSTRUCTIONS])
def test_competition_constructions(text: str, expected: list[str] | None, arena: World) -> None:
    if expected is None:
        with pytest.raises(InputError):
            parse_command(text, arena)
        return
    assert frames(text, arena) == expected


def test_person_room_is_a_frame_field_and_in_json(arena: World) -> None:
    (f,) = parse_command("Bring the apple to Charlie in the bedroom", arena)
    assert f.person_room == "bedroom"
    assert f.to_json()["person_room"] == "bedroom"
    assert "person_room" not in parse_command("Bring me the apple", arena)[0].to_json()


# ---- verbs ------------------------------------------------------------------------------
def test_verb_lexicon_is_by_classes_with_the_competition_lists() -> None:
    # the 2019 grammar's $vbtake, $vbplace, $vbdeliver, $vbgopl, $vbfind and 2024 verb_dict
    competition = {
        "take": "get grasp take pick",
        "put": "put place",
        "carry": "bring give deliver",
        "go": "go navigate",
        "find": "find locate look",
    }
    for words in competition.values():
        for w in words.split():
            assert w in VERBS, w
    assert set(VERBS) == {v for vs in VERB_CLASSES.values() for v in vs}
    assert VERBS["relocate"] is VerbClass.MOVE and VERBS["pinpoint"] is VerbClass.FIND


@pytest.mark.parametrize(
    ("text", "word", "col"),
    [("Dance to the kitchen", "dance", 1), ("please yeet the cup to the desk", "no command", 8)],
)
def test_unknown_verb_is_one_line_with_the_column(
    text: str, word: str, col: int, arena: World
) -> None:
    with pytest.raises(InputError) as err:
        parse_command(text, arena)
    msg = str(err.value)
    assert "\n" not in msg and f"column {col}" in msg and ("did you mean" in msg or word in msg)


# ---- crowd text ---------------------------------------------------------------------------
def test_typos_are_mended_but_short_words_and_people_are_not(arena: World) -> None:
    with pytest.raises(UnknownNameError, match="did you mean"):
        parse_command("Give the cup to Jain", arena)  # a person: never guessed
    kejia = load_world("kejia_home")
    with pytest.raises(UnknownNameError, match="did you mean 'beer'"):
        parse_command("Bring me a bear", kejia)  # under five letters


def test_error_columns_point_into_the_original_text(arena: World) -> None:
    text = "Bring   teh  cup fro the  kitchn to Zorblax"
    with pytest.raises(UnknownNameError) as err:
        parse_command(text, arena)
    assert f"column {text.index('Zorblax') + 1}" in err.value.where


@pytest.mark.parametrize(
    ("text", "word"),
    [
        ("I'd like a zorblax from the bar", "zorblax"),
        ("Find the person named Zorblax", "Zorblax"),
        ("Would you mind bringing me a zorblax", "zorblax"),
    ],
)
def test_rewritten_openings_keep_the_columns_of_the_original(
    text: str, word: str, arena: World
) -> None:
    with pytest.raises(UnknownNameError) as err:
        parse_command(text, arena)
    assert f"column {text.index(word) + 1}" in err.value.where


def test_a_wish_without_a_thing_is_still_one_line(arena: World) -> None:
    with pytest.raises(InputError, match="column"):
        parse_command("I would like", arena)


def test_normalise_keeps_a_column_for_every_character(arena: World) -> None:
    lex = Lexicon.from_world(arena)
    known, targets = corrector_words(lex, CLOSED_WORDS)
    text = "Brng  me the mlik fro the  refridgerator!!!"
    n = normalise(text, 0, lex, known, targets)
    assert n.text == "Brng me the mlik from the refrigerator!"  # "mlik": four letters, kept
    assert len(n.cols) == len(n.text) + 1
    assert n.cols[n.text.index("refrigerator")] == text.index("refridgerator")
    assert ("fro", "from") in n.fixes and ("refridgerator", "refrigerator") in n.fixes


# ---- tasks: person rooms, room-by-room search, searching around the place said ----------------
def test_person_room_makes_the_robot_look_for_the_person_there(arena: World) -> None:
    beliefs = make_beliefs(arena, "map_and_people")
    assert beliefs.holds(Atom("inRoom", ("charlie", "bedroom")))
    fs = parse_command("Bring the apple to Charlie in the kitchen", arena)
    _task, after = make_task(fs, beliefs)
    assert after.holds(Atom("inRoom", ("charlie", "kitchen")))
    assert not after.holds(Atom("inRoom", ("charlie", "bedroom")))


def test_an_object_without_priors_is_searched_room_by_room_nearest_first(arena: World) -> None:
    beliefs = make_beliefs(arena, "map_and_people")  # the robot is in the office
    hyp = Hypothesis("o_a3_1", "object", None)  # the root category has no priors
    seen = []
    b = beliefs
    while (loc := next_location(b, hyp)) is not None:
        seen.append(loc)
        b = _searched(b, loc, "object")
    rooms = {loc.name: loc.room for loc in arena.locations}
    order = list(dict.fromkeys(rooms[x] for x in seen))
    assert order[0] == "office" and set(order[1:3]) == {"kitchen", "bedroom"}
    assert len(seen) == sum(1 for loc in arena.locations if loc.placement)


def test_a_source_location_is_searched_then_the_rest_of_its_room(arena: World) -> None:
    beliefs = make_beliefs(arena, "map_and_people")
    hyp = Hypothesis("o_a3_1", "apple", "kitchen_table")
    seen = []
    b = beliefs
    while (loc := next_location(b, hyp)) is not None:
        seen.append(loc)
        b = _searched(b, loc, "apple")
    assert seen[0] == "kitchen_table"
    assert {arena.location(x).room for x in seen} == {"kitchen"} and len(seen) == 7


def test_a_put_never_assumes_the_object_already_at_its_goal(arena: World) -> None:
    beliefs = make_beliefs(arena, "map_and_people")
    fs = parse_command("take a cleanser to the sink", arena)  # the sink is its first prior
    task, after = make_task(fs, beliefs)
    (hyp,) = task.hypotheses
    assert hyp.not_at == "sink"
    assert not after.holds(Atom("assume", (Atom("isPlaced", (hyp.name, "sink")),)))


def test_three_objects_are_fetched_one_at_a_time(arena: World) -> None:
    beliefs = make_beliefs(arena, "map_and_people")
    task, _ = make_task(parse_command("Fetch three drinks for Axel", arena), beliefs)
    assert len(task.frames) == 1 and len(task.subgoals) == 3
    assert all(len(s.goal) == 1 for s in task.subgoals)
    two, _ = make_task(parse_command("Fetch two drinks for Axel", arena), beliefs)
    assert len(two.subgoals) == 1


def _searched(beliefs: Beliefs, loc: str, category: str) -> Beliefs:
    return dataclasses.replace(beliefs, searched=beliefs.searched | {(loc, category)})


def test_frames_are_values(arena: World) -> None:
    f = Frame(FrameAction.GET, "cola", "bar", "axel", person_room="living_room")
    assert str(f) == get("cola", "bar", "axel", room="living_room")
