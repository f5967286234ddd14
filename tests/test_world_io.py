"""World files: parsing with line numbers, validation errors, writer and round trip."""

from __future__ import annotations

import os
from dataclasses import replace
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from homebot.errors import InputError, UnknownNameError
from homebot.eval.homes import generate_home
from homebot.world import (
    Door,
    DoorState,
    Pose,
    Rect,
    World,
    bundled_worlds,
    dumps_world,
    load_world,
    loads_world,
    write_world,
)
from homebot.world.io import atomic_write_text, parse_yaml

SMALL = """\
name: small
speaker: ann
categories:
  - {name: object}
  - {name: drink, parent: object, priors: [table]}
  - {name: beer, parent: drink}
rooms:
  - {name: hall, rect: [0, 0, 3, 3]}
  - {name: den, rect: [3, 0, 6, 3]}
doors:
  - {name: hall_den, rooms: [den, hall], rect: [2.875, 1, 3.125, 2]}
locations:
  - {name: table, kind: table, room: den, rect: [4, 1, 5, 2], height: 0.75}
objects:
  - {name: beer1, category: beer, location: table}
people:
  - {name: ann, room: den, pose: [5.5, 0.5]}
robot: {room: hall, pose: [1, 1, 0]}
"""


def test_small_world_loads_with_defaults() -> None:
    w = loads_world(SMALL, "small.yaml")
    assert w.name == "small"
    assert w.speaker == "ann"
    assert w.room("den").rect == Rect(3.0, 0.0, 6.0, 3.0)
    assert w.door("hall_den") == Door(
        "hall_den", Rect(2.875, 1.0, 3.125, 2.0), ("den", "hall"), DoorState.OPEN
    )
    assert w.location("table").placement and w.location("table").beacon
    assert w.object("beer1").size == (0.07, 0.07, 0.12)
    assert w.person("ann").pose == Pose(5.5, 0.5, 0.0)
    assert w.categories.priors("beer") == ("table",)
    assert isinstance(w.rooms[0].rect.x1, float)


def test_parse_yaml_records_lines_of_keys_and_items() -> None:
    _data, smap = parse_yaml(SMALL, "small.yaml")
    assert smap.lines[("rooms",)] == 7
    assert smap.lines[("rooms", 1)] == 9
    assert smap.lines[("rooms", 1, "name")] == 9
    assert smap.lines[("robot", "pose")] == 18
    assert smap.where(("rooms", 1, "rect", 3)) == "small.yaml:9: rooms[1].rect[3]"


def _broken(old: str, new: str) -> str:
    assert old in SMALL, old
    return SMALL.replace(old, new, 1)


# (replace this, with that) -> (line, key path, words in the message or hint)
CASES = [
    ("{name: hall, rect", "{nmae: hall, rect", 8, "rooms[0].nmae", "did you mean 'name'"),
    ("{name: hall, rect: [0, 0, 3, 3]}", "{name: hall}", 8, "rooms[0]", "missing key 'rect'"),
    ("rect: [0, 0, 3, 3]", "rect: [0, 0, 3]", 8, "rooms[0].rect", "4 numbers"),
    ("rect: [0, 0, 3, 3]", "rect: [0, 0, a, 3]", 8, "rooms[0].rect[2]", "expected a number"),
    ("rect: [0, 0, 3, 3]", "rect: [3, 0, 0, 3]", 8, "rooms[0].rect", "x2 (0.0) <= x1 (3.0)"),
    ("rect: [0, 0, 3, 3]", "rect: [0, 3, 3, 0]", 8, "rooms[0].rect", "y2"),
    ("height: 0.75", "height: tall", 13, "locations[0].height", "expected a number"),
    ("height: 0.75}", "height: 0.75, placement: 1}", 13, "locations[0].placement", "true or"),
    ("rooms: [den, hall]", "rooms: [den, hal]", 11, "doors[0].rooms[1]", "did you mean 'hall'"),
    ("rooms: [den, hall]", "rooms: [den, den]", 11, "doors[0].rooms", "two rooms"),
    ("rooms: [den, hall]", "rooms: [den]", 11, "doors[0].rooms", "two rooms"),
    ("3.125, 2]}", "3.125, 2], state: ajar}", 11, "doors[0].state", "unknown door state"),
    ("kind: table, room: den", "kind: table, room: attic", 13, "locations[0].room", "'attic'"),
    ("location: table}", "location: tabel}", 15, "objects[0].location", "did you mean 'table'"),
    ("category: beer,", "category: wine,", 15, "objects[0].category", "unknown category"),
    ("room: den, pose", "room: cellar, pose", 17, "people[0].room", "unknown room"),
    ("{name: beer1,", "{name: den,", 15, "objects[0].name", "already a room at line 9"),
    ("{name: hall_den,", "{name: table,", 13, "locations[0].name", "already a door at line 11"),
    ("parent: drink}", "parent: drinks}", 6, "categories[2].parent", "did you mean 'drink'"),
    ("{name: object}", "{name: object, parent: beer}", 4, "categories[0].parent", "cycle"),
    ("priors: [table]", "priors: [tabel]", 5, "categories[1].priors[0]", "unknown location"),
    ("speaker: ann", "speaker: bob", 2, "speaker", "unknown person"),
    ("name: small", "name: Small", 1, "name", "lowercase"),
    ("robot: {room: hall, pose: [1, 1, 0]}", "robot: {room: hall}", 18, "robot", "'pose'"),
    ("robot: {room: hall, pose: [1, 1, 0]}", "", 1, "", "missing key 'robot'"),
    ("people:", "peeple:", 16, "peeple", "did you mean 'people'"),
    (
        "objects:\n  - {name: beer1, category: beer, location: table}\n",
        "objects: 3\n",
        14,
        "objects",
        "expected a list",
    ),
    ("pose: [5.5, 0.5]", "pose: [5.5, true]", 17, "people[0].pose[1]", "expected a number"),
    (
        "location: table}",
        "location: table, size: [0.1, 0, 0.1]}",
        15,
        "objects[0].size",
        "positive",
    ),
]


@pytest.mark.parametrize(("old", "new", "line", "path", "words"), CASES)
def test_each_bad_input_names_file_line_and_key_path(
    old: str, new: str, line: int, path: str, words: str
) -> None:
    with pytest.raises(InputError) as info:
        loads_world(_broken(old, new), "small.yaml")
    err = info.value
    expected = f"small.yaml:{line}: {path}" if path else f"small.yaml:{line}"
    assert err.where == expected
    assert words in str(err)


def test_malformed_yaml_names_file_and_line() -> None:
    text = SMALL.replace("rooms:\n", "rooms:\n  - {name: broken, rect: [1, 2\n", 1)
    with pytest.raises(InputError) as info:
        loads_world(text, "bad.yaml")
    assert info.value.where.startswith("bad.yaml:")
    assert "malformed YAML" in info.value.problem


def test_duplicate_yaml_key_is_an_error_with_line() -> None:
    text = SMALL.replace("name: small\n", "name: small\nname: other\n", 1)
    with pytest.raises(InputError) as info:
        loads_world(text, "dup.yaml")
    assert info.value.where == "dup.yaml:2"
    assert "duplicate key 'name'" in str(info.value)


def test_not_a_mapping_at_top() -> None:
    with pytest.raises(InputError, match="expected a mapping"):
        loads_world("- just\n- a list\n", "list.yaml")
    with pytest.raises(InputError, match="expected a mapping"):
        loads_world("", "empty.yaml")


def test_unknown_world_name_lists_bundled_worlds() -> None:
    with pytest.raises(UnknownNameError) as info:
        load_world("kejia_hom")
    assert "did you mean 'kejia_home'" in str(info.value)
    assert "bundled worlds: " in str(info.value)
    with pytest.raises(UnknownNameError, match="kejia_home"):
        load_world("nowhere")


def test_missing_file_is_an_input_error(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="no such world file"):
        load_world(tmp_path / "absent.yaml")


def test_bundled_worlds_lists_kejia_home() -> None:
    assert "kejia_home" in bundled_worlds()


def test_round_trip_small(tmp_path: Path) -> None:
    w = loads_world(SMALL, "small.yaml")
    out = tmp_path / "small_out.yaml"
    write_world(w, out)
    again = load_world(out)
    assert again == w
    write_world(again, out)
    assert load_world(str(out)) == w


@pytest.mark.parametrize("name", bundled_worlds())
def test_round_trip_bundled(name: str, tmp_path: Path) -> None:
    w = load_world(name)
    path = tmp_path / f"{name}.yaml"
    write_world(w, path)
    assert load_world(path) == w
    assert dumps_world(load_world(path)) == dumps_world(w)


def test_round_trip_keeps_non_defaults(tmp_path: Path) -> None:
    w = loads_world(
        _broken("3.125, 2]}", "3.125, 2], state: locked}").replace(
            "height: 0.75}", "height: 0.75, placement: false, beacon: false}"
        ),
        "x.yaml",
    )
    assert w.door("hall_den").state is DoorState.LOCKED
    path = tmp_path / "x.yaml"
    write_world(w, path)
    back = load_world(path)
    assert back == w
    assert not back.location("table").placement and not back.location("table").beacon


def test_write_is_atomic_and_leaves_no_temp_files(tmp_path: Path) -> None:
    path = tmp_path / "w.yaml"
    path.write_text("old")
    atomic_write_text(path, "new")
    assert path.read_text() == "new"
    assert os.listdir(tmp_path) == ["w.yaml"]


def test_failed_write_keeps_old_file(tmp_path: Path) -> None:
    path = tmp_path / "w.yaml"
    path.write_text("old")
    with pytest.raises(UnicodeEncodeError):
        atomic_write_text(path, "bad \udc80 surrogate")
    assert path.read_text() == "old"
    assert os.listdir(tmp_path) == ["w.yaml"]


def test_world_value_is_built_not_blindly_passed() -> None:
    w = loads_world(SMALL)
    assert isinstance(w, World)
    assert w.robot_room == "hall" and w.robot_pose == Pose(1.0, 1.0, 0.0)


# ---- property-based round trips -------------------------------------------------------
_coord = st.floats(min_value=-1e4, max_value=1e4, allow_nan=False, allow_infinity=False)
# rooms stay within homebot.limits.MAX_EXTENT of each other
_near = st.floats(min_value=-100.0, max_value=100.0, allow_nan=False, allow_infinity=False)


@settings(max_examples=60, deadline=None)
@given(x=_near, y=_near, yaw=_coord, w=st.floats(min_value=1e-3, max_value=50.0))
def test_any_finite_numbers_round_trip_exactly(x: float, y: float, yaw: float, w: float) -> None:
    base = loads_world(SMALL)
    world = replace(
        base,
        robot_pose=Pose(x, y, yaw),
        rooms=(replace(base.rooms[0], rect=Rect(x, y, x + w, y + w)),) + base.rooms[1:],
    )
    assert loads_world(dumps_world(world)) == world


@settings(max_examples=15, deadline=None)
@given(
    rooms=st.integers(min_value=4, max_value=12),
    objects=st.integers(min_value=0, max_value=60),
    seed=st.integers(min_value=0, max_value=2**32 - 1),
)
def test_generated_homes_round_trip(rooms: int, objects: int, seed: int) -> None:
    world = generate_home(rooms, objects, seed)
    assert loads_world(dumps_world(world)) == world
