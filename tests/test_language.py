"""Natural-language commands → action frames, over the bundled kejia_home world."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from homebot.errors import InputError, UnknownNameError
from homebot.language import (
    Frame,
    FrameAction,
    frames_to_json,
    lexicon_for,
    parse_command,
)
from homebot.language.clauses import Where, split_clauses
from homebot.language.nlp import analyse
from homebot.language.semantics import build_frames
from homebot.language.vocab import strip_wrapper
from homebot.world.io import load_world
from homebot.world.model import World


@pytest.fixture(scope="module")
def world() -> World:
    return load_world("kejia_home")


def frames(text: str, world: World, **kw: str) -> list[str]:
    return [str(f) for f in parse_command(text, world, **kw)]


def get(obj: str, src: str, goal: str, n: int = 1, room: str | None = None) -> str:
    out = f"action(robot, get, {obj}, {src}, {goal}), number({n}, {obj})"
    return out + (f", person_room({goal}, {room})" if room else "")


def put(obj: str, src: str, goal: str, n: int = 1) -> str:
    return f"action(robot, put, {obj}, {src}, {goal}), number({n}, {obj})"


def find(obj: str, src: str = "none", n: int = 1) -> str:
    return f"action(robot, find, {obj}, {src}, none), number({n}, {obj})"


def find_person(who: str, src: str = "none") -> str:
    return f"action(robot, find, {who}, {src}, none)"


def go(goal: str) -> str:
    return f"action(robot, go, none, none, {goal})"


def go_person(who: str, src: str = "none") -> str:
    return f"action(robot, go, {who}, {src}, none)"


TABLE: list[tuple[str, list[str]]] = [
    # --- bring/fetch/get/give me X (from S)
    ("Bring a beer from the kitchen for me", [get("beer", "kitchen", "jamie")]),
    ("Bring me a beer", [get("beer", "none", "jamie")]),
    ("bring me a coke", [get("coke", "none", "jamie")]),
    ("BRING ME A COKE", [get("coke", "none", "jamie")]),
    ("Fetch the juice from the fridge", [get("juice", "refrigerator", "jamie")]),
    ("Fetch coke1", [get("coke1", "none", "jamie")]),  # the tagger calls "Fetch" a PROPN
    ("Get me a water from the study", [get("water", "study", "jamie")]),
    ("Give me the apple", [get("apple", "none", "jamie")]),
    ("Get a coke", [get("coke", "none", "jamie")]),
    ("Bring Jamie a coke", [get("coke", "none", "jamie")]),
    ("Give alex a coke", [get("coke", "none", "alex")]),
    ("Deliver the biscuit to alex", [get("biscuit", "none", "alex")]),
    ("Hand the banana to Jamie", [get("banana", "none", "jamie")]),
    ("Fetch an orange for alex", [get("orange", "none", "alex")]),
    ("Get beer1 for jamie", [get("beer1", "none", "jamie")]),
    ("Bring me the object on the nightstand", [get("object", "nightstand", "jamie")]),
    ("Bring the apple on the dining table to alex", [get("apple", "dining_table", "alex")]),
    ("Fetch a beer from the cupboard in the kitchen for me", [get("beer", "cupboard", "jamie")]),
    ("Get some food for jamie", [get("food", "none", "jamie")]),
    # --- numbers and plurals
    ("Bring me two cokes", [get("coke", "none", "jamie", 2)]),
    ("Bring me 3 apples", [get("apple", "none", "jamie", 3)]),
    ("Get me three apples from the dining table", [get("apple", "dining_table", "jamie", 3)]),
    ("Bring a couple of cokes for me", [get("coke", "none", "jamie", 2)]),
    ("Bring two beers to alex in the bedroom", [get("beer", "none", "alex", 2, "bedroom")]),
    ("Bring me the oranges", [get("orange", "none", "jamie", 2)]),
    ("Bring me some apples", [get("apple", "none", "jamie", 2)]),
    ("Bring me the biscuits", [get("biscuit", "none", "jamie", 2)]),
    ("Place two plates on the dining table", [put("plate", "none", "dining_table", 2)]),
    (
        "Bring me 2 cokes and 1 beer",
        [get("coke", "none", "jamie", 2), get("beer", "none", "jamie")],
    ),
    (
        "Bring me a coke and a beer",
        [get("coke", "none", "jamie"), get("beer", "none", "jamie")],
    ),
    # --- take X from S and give/deliver/bring it to NAME / me
    (
        "Take the cup from the kitchen table and give it to alex in the bedroom",
        [get("cup", "kitchen_table", "alex", room="bedroom")],
    ),
    (
        "Take the cup from the kitchen table and bring it to me",
        [get("cup", "kitchen_table", "jamie")],
    ),
    (
        "Take the plate from the dining table and deliver it to alex in the bedroom",
        [get("plate", "dining_table", "alex", room="bedroom")],
    ),
    (
        "Grab the chips from the tea table and give them to jamie",
        [get("chips", "tea_table", "jamie")],
    ),
    (
        "Pick up the bowl from the kitchen table and deliver it to me",
        [get("bowl", "kitchen_table", "jamie")],
    ),
    ("Pick the cup up and bring it to alex", [get("cup", "none", "alex")]),
    (
        "Grasp the cup from the kitchen table and hand it over to jamie",
        [get("cup", "kitchen_table", "jamie")],
    ),
    ("Take the bottle to alex", [get("bottle", "none", "alex")]),
    ("Take the cup", ["action(robot, get, cup, none, none), number(1, cup)"]),
    # --- take X from S and put/place it on L
    (
        "Grasp the bottle1 from the cupboard and place it on the tea table",
        [put("bottle1", "cupboard", "tea_table")],
    ),
    (
        "Pick up coke1 from the cupboard and put it on the desk",
        [put("coke1", "cupboard", "desk")],
    ),
    ("Take the bowl and place it on the sink", [put("bowl", "none", "sink")]),
    (
        "Take beer1 from the cupboard, then put it on the kitchen table",
        [put("beer1", "cupboard", "kitchen_table")],
    ),
    (
        "Take the bottle out of the fridge and bring it to the living room",
        [put("bottle", "refrigerator", "living_room")],
    ),
    (
        "Get the apple from the dining room and put it on the tea table",
        [put("apple", "dining_room", "tea_table")],
    ),
    (
        "Get a cup from the kitchen and put it on the table in the dining room",
        [put("cup", "kitchen", "dining_table")],
    ),
    (
        "Take the cup and the bowl and put them on the desk",
        [put("cup", "none", "desk"), put("bowl", "none", "desk")],
    ),
    ("Put the cup1 into the wardrobe", [put("cup1", "none", "wardrobe")]),
    ("Please put the cup on the desk", [put("cup", "none", "desk")]),
    ("Set the bowl on the desk", [put("bowl", "none", "desk")]),
    ("Drop the cup in the sink", [put("cup", "none", "sink")]),
    ("Put the cup on the table in the kitchen", [put("cup", "none", "kitchen_table")]),
    ("Bring the cup to the kitchen table", [put("cup", "none", "kitchen_table")]),
    ("Take the bottle to the bedroom", [put("bottle", "none", "bedroom")]),
    # --- find X in ROOM, then take it and ...
    (
        "Find an apple in the kitchen, then take it and put it on the dining table",
        [find("apple", "kitchen"), put("apple", "kitchen", "dining_table")],
    ),
    (
        "Look for the water in the study and bring it to alex",
        [find("water", "study"), get("water", "study", "alex")],
    ),
    (
        "Find a drink in the kitchen, take it and give it to me",
        [find("drink", "kitchen"), get("drink", "kitchen", "jamie")],
    ),
    (
        "Find the chips on the tea table then take them and put them on the sofa",
        [find("chips", "tea_table"), put("chips", "tea_table", "sofa")],
    ),
    ("Locate the banana in the bedroom", [find("banana", "bedroom")]),
    ("Search for the coke in the kitchen", [find("coke", "kitchen")]),
    ("Search the kitchen for a coke", [find("coke", "kitchen")]),
    ("Find the bowl", [find("bowl")]),
    ("I want you to find the orange", [find("orange")]),
    # --- find a person
    ("Look for alex", [find_person("alex")]),
    ("Locate alex", [find_person("alex")]),  # the tagger calls "Locate" a PROPN
    ("Find alex in the bedroom", [find_person("alex", "bedroom")]),
    (
        "Find alex in the bedroom and give him the biscuit",
        [find_person("alex", "bedroom"), get("biscuit", "none", "alex")],
    ),
    # --- go/navigate/move
    ("Go to the study", [go("study")]),
    ("Navigate to the bathroom", [go("bathroom")]),
    ("Move to the bookshelf", [go("bookshelf")]),
    ("Move to the shoe cabinet", [go("shoe_cabinet")]),
    ("Move to the tv cabinet", [go("tv_cabinet")]),
    ("Navigate to the dining table", [go("dining_table")]),
    ("Go to the corridor1", [go("corridor1")]),
    ("Go to the shoe cabinet in the corridor1", [go("shoe_cabinet")]),
    ("Return to the study", [go("study")]),
    ("Come to me", [go_person("jamie")]),
    ("Come here", [go_person("jamie")]),
    ("Go to alex in the bedroom", [go_person("alex", "bedroom")]),
    # --- polite wrappers
    ("Could you please fetch me an apple", [get("apple", "none", "jamie")]),
    ("Could you bring me a beer from the kitchen, please?", [get("beer", "kitchen", "jamie")]),
    ("Can you please go to the bedroom", [go("bedroom")]),
    ("I want you to navigate to the bedroom", [go("bedroom")]),
    ("I would like you to bring me some water", [get("water", "none", "jamie")]),
    ("Robot, fetch me a juice", [get("juice", "none", "jamie")]),
    ("Kejia, go to the dining room.", [go("dining_room")]),
    ("Please go to the living room", [go("living_room")]),
    # --- several clauses
    (
        "Go to the kitchen, take a coke from the cupboard and bring it to me",
        [go("kitchen"), get("coke", "cupboard", "jamie")],
    ),
    (
        "Head to the living room and then find alex",
        [go("living_room"), find_person("alex", "living_room")],
    ),
    ("Go to the study and find jamie", [go("study"), find_person("jamie", "study")]),
    ("Bring me a coke. Then go to the kitchen.", [get("coke", "none", "jamie"), go("kitchen")]),
    (
        "Go to the kitchen and take the cup from the table",
        [go("kitchen"), "action(robot, get, cup, kitchen_table, none), number(1, cup)"],
    ),
    (
        "Take the cup and bring a beer to alex",
        ["action(robot, get, cup, none, none), number(1, cup)", get("beer", "none", "alex")],
    ),
    (
        "Bring me a coke then put the cup on the desk",
        [get("coke", "none", "jamie"), put("cup", "none", "desk")],
    ),
    (
        "Go to the kitchen. After that, bring me a coke",
        [go("kitchen"), get("coke", "kitchen", "jamie")],
    ),
    (
        "First go to the kitchen, then bring me a coke",
        [go("kitchen"), get("coke", "kitchen", "jamie")],
    ),
    (
        "Go to the bedroom and find alex, then give him a juice",
        [go("bedroom"), find_person("alex", "bedroom"), get("juice", "none", "alex")],
    ),
    # --- places described by other places
    ("Put the cup on the nightstand next to the bed", [put("cup", "none", "nightstand")]),
    ("Put the cup on the table next to the sofa", [put("cup", "none", "tea_table")]),
    (
        "Take the cup from the table near the oven and put it on the table next to the sofa",
        [put("cup", "kitchen_table", "tea_table")],
    ),
    # --- coordinated objects, each with its own places
    (
        "Put the cup on the kitchen table and the bowl on the dining table",
        [put("cup", "none", "kitchen_table"), put("bowl", "none", "dining_table")],
    ),
    (
        "Bring a coke from the kitchen and a beer from the cupboard to alex",
        [get("coke", "kitchen", "alex"), get("beer", "cupboard", "alex")],
    ),
    (
        "Take the cup from the kitchen table, the bowl from the sink and put them on the desk",
        [put("cup", "kitchen_table", "desk"), put("bowl", "sink", "desk")],
    ),
]


def test_table_is_large_and_varied() -> None:
    assert len(TABLE) >= 60
    assert len({cmd for cmd, _ in TABLE}) == len(TABLE)
    actions = {f.split(",")[1].strip() for _, fs in TABLE for f in fs}
    assert actions == {"get", "put", "find", "go"}


@pytest.mark.parametrize(("command", "expected"), TABLE, ids=[c for c, _ in TABLE])
def test_command_table(command: str, expected: list[str], world: World) -> None:
    assert frames(command, world) == expected


# ---- frames ------------------------------------------------------------------
def test_paper_example_frame_values(world: World) -> None:
    [f] = parse_command("Bring a beer from the kitchen for me", world)
    assert f == Frame(FrameAction.GET, "beer", "kitchen", "jamie", 1)
    assert f.action_atom == "action(robot, get, beer, kitchen, jamie)"
    assert f.modifiers == ("number(1, beer)",)
    assert f.to_json() == {
        "actor": "robot",
        "action": "get",
        "object": "beer",
        "source": "kitchen",
        "goal": "jamie",
        "number": 1,
    }


def test_frames_to_json_is_json(world: World) -> None:
    fs = parse_command("Find alex and go to the study", world)
    data = json.loads(json.dumps(frames_to_json(fs)))
    assert data == [
        {"actor": "robot", "action": "find", "object": "alex", "source": None, "goal": None,
         "number": 1},
        {"actor": "robot", "action": "go", "object": None, "source": None, "goal": "study",
         "number": 1},
    ]  # fmt: skip


def test_frames_are_frozen() -> None:
    f = Frame(FrameAction.GO, None, None, "study")
    with pytest.raises(dataclasses.FrozenInstanceError):
        f.goal = "kitchen"  # type: ignore[misc]


def test_person_object_has_no_number_modifier(world: World) -> None:
    [f] = parse_command("Find jamie", world)
    assert f.object_is_person and f.modifiers == ()


# ---- grounding ---------------------------------------------------------------
def test_instance_stays_instance_category_stays_category(world: World) -> None:
    [a] = parse_command("Bring me beer1", world)
    [b] = parse_command("Bring me a beer", world)
    assert (a.object, b.object) == ("beer1", "beer")


def test_multiword_names_beat_their_parts(world: World) -> None:
    [f] = parse_command("Take the bowl from the kitchen table and put it on the tea table", world)
    assert (f.source, f.goal) == ("kitchen_table", "tea_table")
    [g] = parse_command("Go to the living room", world)
    assert g.goal == "living_room"


def test_underscored_names_are_accepted(world: World) -> None:
    [f] = parse_command("Put the cup on the dining_table", world)
    assert f.goal == "dining_table"


def test_ambiguous_head_word_told_apart_by_earlier_room(world: World) -> None:
    fs = parse_command("Go to the living room and put the cup on the table", world)
    assert fs[1].goal == "tea_table"


def test_speaker_argument_overrides_world_speaker(world: World) -> None:
    assert frames("Bring me a coke", world, speaker="alex") == [get("coke", "none", "alex")]


def test_unknown_speaker_is_an_error(world: World) -> None:
    with pytest.raises(UnknownNameError, match="did you mean 'alex'"):
        parse_command("Bring me a coke", world, speaker="alexx")


def test_me_without_speaker_is_a_clear_error(world: World) -> None:
    quiet = dataclasses.replace(world, speaker="")
    with pytest.raises(InputError, match="no speaker"):
        parse_command("Bring me a coke", quiet)
    with pytest.raises(InputError, match="no speaker"):
        parse_command("Get a coke", quiet)
    assert frames("Bring a coke to alex", quiet) == [get("coke", "none", "alex")]


def test_mis_tagged_imperative_still_parses(world: World) -> None:
    """The small model sometimes tags an imperative as a proper noun; the lexicon rescues it."""
    tokens = analyse("Bring me a coke")
    bad = (dataclasses.replace(tokens[0], pos="PROPN", tag="NNP", dep="compound", head=3),)
    where = Where("Bring me a coke")
    lex = lexicon_for(world)
    out = build_frames(split_clauses(bad + tokens[1:], lex, where), lex, "jamie", where)
    assert [str(f) for f in out] == [get("coke", "none", "jamie")]


# ---- bad input ---------------------------------------------------------------
@pytest.mark.parametrize(
    ("command", "word", "suggestion"),
    [
        ("Bring me a bear", "bear", "beer"),
        ("Go to the bdrm", "bdrm", "bedroom"),
        ("Bring me a cup from the kitchen tbl", "tbl", "kitchen_table"),
        ("Bring me a cup from the dinnning tabble", "dinnning", "dining_table"),
        ("Find the bnanaa", "bnanaa", "banana"),
        ("Give the cup to alexa", "alexa", "alex"),
    ],
)
def test_unknown_word_did_you_mean(command: str, word: str, suggestion: str, world: World) -> None:
    with pytest.raises(UnknownNameError) as err:
        parse_command(command, world)
    assert err.value.name == word
    assert f"'{word}'" in str(err.value)
    assert f"did you mean '{suggestion}'" in err.value.hint
    assert f"column {command.index(word) + 1}" in err.value.where


def test_unknown_object_names_its_slot(world: World) -> None:
    with pytest.raises(UnknownNameError, match="unknown object 'bear'"):
        parse_command("Bring me a bear", world)
    with pytest.raises(UnknownNameError, match="unknown person or place 'bob'"):
        parse_command("Bring a coke to Bob", world)


@pytest.mark.parametrize(
    ("command", "match"),
    [
        ("", "empty command"),
        ("   ", "empty command"),
        ("\n\t", "empty command"),
        ("Could you please", "no command"),
        ("Dance in the kitchen", "no command verb"),
        ("the kitchen", "no command verb"),
        ("Brng me a coke", "did you mean 'bring'"),
        ("Bring it to me", "'it' refers to nothing"),
        ("Give him the cup", "'him' refers to no person"),
        ("Put the cup", "needs a place"),
        ("Put the cup on the table", "'table' is ambiguous"),
        ("Go to the coke", "cannot go to an object"),
        ("Find the kitchen", "cannot find a place"),
        ("Bring me two beer1", "one object"),
        ("Go", "needs a room"),
        ("Bring the kitchen to me", "needs an object"),
    ],
)
def test_bad_commands_raise_input_error(command: str, match: str, world: World) -> None:
    with pytest.raises(InputError, match=match) as err:
        parse_command(command, world)
    assert "command " in str(err.value)  # names the command and the column


_WORDS = (
    "bring take put find go give me it them him the a two 3 of and then , . from to in on for "
    "at into out up next cup cups coke beer1 kitchen table kitchen_table dining tea alex jamie "
    "study bedroom please could you look pick fridge shoe cabinet living room here some bear !"
).split()


@settings(
    max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.lists(st.sampled_from(_WORDS), max_size=12).map(" ".join) | st.text(max_size=20))
def test_any_text_gives_frames_or_input_error(world: World, text: str) -> None:
    """Never a traceback: any text parses into frames or raises InputError."""
    try:
        out = parse_command(text, world)
    except InputError as err:
        assert str(err)
    else:
        assert out and all(isinstance(f, Frame) for f in out)


def test_non_text_is_an_input_error(world: World) -> None:
    with pytest.raises(InputError, match="expected text"):
        parse_command(42, world)  # type: ignore[arg-type]


# ---- wrappers and laziness ------------------------------------------------------
@pytest.mark.parametrize(
    ("text", "rest"),
    [
        ("Could you please bring me a coke", "bring me a coke"),
        ("can you go", "go"),
        ("Robot, I want you to go to the study", "go to the study"),
        ("Please, kindly fetch it", "fetch it"),
        ("I'd like you to find alex", "find alex"),
        ("bring me a coke", "bring me a coke"),
    ],
)
def test_strip_wrapper(text: str, rest: str) -> None:
    assert text[strip_wrapper(text) :] == rest


def test_importing_language_does_not_import_spacy() -> None:
    code = "import sys, homebot.language; print('spacy' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
