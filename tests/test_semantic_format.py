"""The map-editor text format: parsing, formatting, round trips and line-naming errors."""

from __future__ import annotations

from pathlib import Path

import pytest

from homebot.errors import InputError
from homebot.maps.editor_format import (
    format_map_text,
    parse_map_text,
    read_map_text,
    write_map_text,
)
from homebot.maps.semantic import (
    MapDoor,
    MapFurniture,
    MapRoom,
    MapWay,
    SemanticMap,
    door_side,
    validate,
)
from homebot.world.model import Rect

KITCHEN = (
    "room.kitchen\t   -8.500   -1.300   -5.500    4.350\n"
    "room.living_room\t   -5.500   -1.300    0.000    4.350\n"
    "furniture.cupboard\t   -8.450    2.950   -7.750    4.100\n"
    "furniture.kitchen_table\t   -7.600    0.200   -6.400    1.000    0.750\n"
    "way.hall\t   -4.000    0.000   -3.000    1.000\n"
    "door.living_room_kitchen:kitchen,living_room,left\t   -5.550    0.800   -5.300    2.050\n"
)


def test_parses_the_papers_example() -> None:
    m = parse_map_text(KITCHEN, "home.txt")
    assert m.room_names == ("kitchen", "living_room")
    assert m.rooms[0].rect == Rect(-8.5, -1.3, -5.5, 4.35)
    assert m.furniture[0] == MapFurniture("cupboard", Rect(-8.45, 2.95, -7.75, 4.1), None)
    assert m.furniture[1].height == pytest.approx(0.75)
    assert m.ways == (MapWay("hall", Rect(-4.0, 0.0, -3.0, 1.0)),)
    door = m.doors[0]
    assert door.rooms == ("kitchen", "living_room")
    assert door.side == "left"
    assert door.line == 6


def test_format_matches_the_papers_layout_and_round_trips() -> None:
    m = parse_map_text(KITCHEN)
    text = format_map_text(m)
    assert text.splitlines()[0] == "room.kitchen\t   -8.500   -1.300   -5.500    4.350"
    assert text.splitlines()[-1] == (
        "door.living_room_kitchen:kitchen,living_room,left\t   -5.550    0.800   -5.300    2.050"
    )
    assert "furniture.kitchen_table\t   -7.600    0.200   -6.400    1.000    0.750" in text
    assert parse_map_text(text) == m


def test_side_is_computed_when_missing_and_aliases_accepted() -> None:
    base = "room.a\t0 0 2 2\nroom.b\t0 2 2 4\n"
    m = parse_map_text(base + "door.d:b,a\t0.5 1.9 1.5 2.1\n")
    assert m.doors[0].side == "top"
    m2 = parse_map_text(base + "door.d:a,b,down\t0.5 1.9 1.5 2.1\n")
    assert m2.doors[0].side == "bottom"
    assert door_side(Rect(0.5, 1.9, 1.5, 2.1), Rect(0, 0, 2, 2)) == "bottom"


def test_comments_blank_lines_and_space_separated_lines() -> None:
    m = parse_map_text("# my home\n\nroom.a 0 0 1 1\n")
    assert m.rooms == (MapRoom("a", Rect(0, 0, 1, 1)),)


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("room.a\t0 0 1 1\nsofa.b\t0 0 1 1\n", 2, "unknown entity type 'sofa'"),
        ("room.a\t0 0 1 1\ndoor.d:a,garden\t0.9 0 1.1 1\n", 2, "does not exist: 'garden'"),
        ("room.a\t2 0 1 1\n", 1, "x2 < x1"),
        ("room.a\t0 3 1 1\n", 1, "y2 < y1"),
        ("room.a\t0 0 1 1\n\nfurniture.f\t5 5 6 6\n", 3, "outside every room"),
        ("room.a\t0 0 1 1\nroom.a\t1 0 2 1\n", 1, "duplicate name 'a'"),
        ("room.a\t0 0 one 1\n", 1, "not a number: 'one'"),
        ("room.a\t0 0 1\n", 1, "needs 4 numbers, got 3"),
        ("room.a\t0 0 1 1 2\n", 1, "needs 4 numbers, got 5"),
        ("room.a\t0 0 1 1\nroom.b\t1 0 2 1\ndoor.d\t0.9 0 1.1 1\n", 3, "needs ':roomA"),
        ("room.a\t0 0 1 1\nroom.b\t1 0 2 1\ndoor.d:a,b,north\t0.9 0 1.1 1\n", 3, "side"),
        ("room.a:b,c\t0 0 1 1\n", 1, "only doors"),
        ("room.\t0 0 1 1\n", 1, "without a name"),
        ("room.Kitchen\t0 0 1 1\n", 1, "bad name"),
        ("room.a\t0 0 1 nan\n", 1, "not finite"),
        ("room.a\t0 0 1 1\nroom.b\t3 0 4 1\ndoor.d:a,b\t0.9 0 1.1 1\n", 3, "does not touch"),
    ],
)
def test_errors_name_the_line(text: str, line: int, words: str) -> None:
    with pytest.raises(InputError) as err:
        parse_map_text(text, "home.txt")
    assert str(err.value).startswith(f"home.txt:{line}:")
    assert words in str(err.value)


def test_unknown_room_gets_did_you_mean() -> None:
    with pytest.raises(InputError, match="did you mean 'kitchen'"):
        parse_map_text("room.kitchen\t0 0 1 1\nroom.b\t1 0 2 1\ndoor.d:kitchn,b\t0.9 0 1.1 1\n")


def test_validate_reports_editor_problems() -> None:
    m = SemanticMap(
        rooms=(MapRoom("", Rect(0, 0, 1, 1)), MapRoom("x", Rect(1, 0, 2, 1))),
        doors=(MapDoor("x", Rect(0.9, 0.2, 1.1, 0.8), ("", "")),),
    )
    messages = [p.message for p in validate(m)]
    assert "unnamed room" in messages
    assert "duplicate name 'x'" in messages
    assert any("must join two rooms" in s for s in messages)
    assert "it touches x" in [p.hint for p in validate(m)]


def test_write_is_checked_and_atomic(tmp_path: Path) -> None:
    path = tmp_path / "home.txt"
    m = parse_map_text(KITCHEN)
    write_map_text(m, path)
    assert read_map_text(path) == m
    before = path.read_text()
    bad = SemanticMap(rooms=(MapRoom("a", Rect(0, 0, 1, 1)), MapRoom("a", Rect(1, 0, 2, 1))))
    with pytest.raises(InputError, match="duplicate"):
        write_map_text(bad, path)
    assert path.read_text() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["home.txt"]


def test_read_missing_file_names_it(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="nope.txt: cannot read"):
        read_map_text(tmp_path / "nope.txt")
