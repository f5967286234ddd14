"""World ⇄ text format + facts: round trips to the millimetre, import with a grid, bad input."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest
import yaml

from homebot.errors import InputError
from homebot.maps.editor_format import format_map_text, parse_map_text, write_map_text
from homebot.maps.grid import rasterise, save_map
from homebot.maps.import_world import (
    check_against_grid,
    export_map,
    facts_from_world,
    import_map,
    import_map_to_file,
    world_from_semantic,
)
from homebot.maps.semantic import semantic_from_world
from homebot.world.check import check_world
from homebot.world.io import load_world
from homebot.world.model import DoorState, World

HOME = Path(__file__).with_name("test_semantic_home.txt")


def _rects(world: World) -> dict[str, tuple[float, ...]]:
    out = {}
    for group in (world.rooms, world.doors, world.locations):
        for e in group:
            out[e.name] = tuple(round(v, 3) for v in e.rect.as_tuple())
    return out


def test_world_to_text_to_world_keeps_every_rectangle_to_the_millimetre() -> None:
    world = load_world("kejia_home")
    text = format_map_text(semantic_from_world(world))
    back = world_from_semantic(parse_map_text(text), facts_from_world(world))
    assert _rects(back) == _rects(world)
    assert len(_rects(world)) == len(world.rooms) + len(world.doors) + len(world.locations)
    # and with the facts, nothing else is lost either
    assert back == world


def test_import_files_gives_a_world_that_loads_and_checks(tmp_path: Path) -> None:
    world = load_world("kejia_home").with_door_state("bedroom_corridor1", DoorState.CLOSED)
    write_map_text(semantic_from_world(world), tmp_path / "home.txt")
    (tmp_path / "facts.yaml").write_text(yaml.safe_dump(facts_from_world(world)))
    # the map was made with every door open (a door shut on the map is a wall to the world)
    opened = world.with_door_state("bedroom_corridor1", DoorState.OPEN)
    save_map(rasterise(opened, 0.05), tmp_path / "home.yaml")
    out = tmp_path / "world.yaml"
    made = import_map_to_file(
        tmp_path / "home.txt",
        out,
        grid_yaml=tmp_path / "home.yaml",
        facts_yaml=tmp_path / "facts.yaml",
    )
    assert load_world(out) == made
    assert made.grid_map is not None  # the world keeps its map
    assert replace(made, grid_map=None) == world
    assert check_world(made) == []


def test_defaults_without_facts() -> None:
    world = world_from_semantic(parse_map_text(HOME.read_text()), name="fixture")
    assert world.name == "fixture"
    assert world.robot_room == "kitchen"
    assert world.location("kitchen_table").kind == "table"
    assert world.location("kitchen_table").room == "kitchen"
    assert world.location("cupboard").height == pytest.approx(0.75)  # no height in the file
    assert world.location("desk").height == pytest.approx(0.72)
    assert all(d.state is DoorState.OPEN for d in world.doors)
    assert world.categories.names == ("object",)
    assert check_world(world) == []


def test_facts_fill_people_poses_and_furniture(tmp_path: Path) -> None:
    facts = {
        "name": "fixture",
        "speaker": "jamie",
        "categories": [{"name": "object"}, {"name": "beer", "parent": "object"}],
        "objects": [{"name": "beer1", "category": "beer", "location": "kitchen_table"}],
        "people": [{"name": "jamie", "room": "study"}],
        "robot": {"room": "study"},
        "furniture": {"cupboard": {"kind": "shelf", "height": 1.2, "placement": False}},
        "doors": {"study_corridor1": "closed"},
    }
    world = world_from_semantic(parse_map_text(HOME.read_text()), facts)
    assert world.person("jamie").pose.x == pytest.approx(3.5)
    assert world.robot_room == "study"
    assert world.location("cupboard").kind == "shelf"
    assert world.location("cupboard").height == pytest.approx(1.2)
    assert not world.location("cupboard").placement
    assert world.door("study_corridor1").state is DoorState.CLOSED
    assert world.object_room("beer1") == "kitchen"


@pytest.mark.parametrize(
    ("facts_text", "words"),
    [
        ("objcts: []\n", "facts.yaml:1: objcts: unknown key 'objcts' (did you mean 'objects'?)"),
        ("furniture:\n  cupbord: {kind: shelf}\n", "facts.yaml:2: furniture.cupbord"),
        ("furniture:\n  cupboard: {knd: shelf}\n", "unknown key 'knd'"),
        ("doors:\n  nope: closed\n", "facts.yaml:2: doors.nope"),
        (
            "categories: [{name: object}]\nobjects:\n- {name: b, category: beer, location: desk}\n",
            "facts.yaml:3: objects[0].category: unknown category 'beer'",
        ),
        ("people:\n- {name: jo, room: attic}\n", "facts.yaml:2: people[0].room"),
        ("[1, 2]\n", "a facts file is a mapping"),
        ("name: [unclosed\n", "malformed YAML"),
    ],
)
def test_facts_errors_name_the_line(tmp_path: Path, facts_text: str, words: str) -> None:
    (tmp_path / "facts.yaml").write_text(facts_text)
    with pytest.raises(InputError) as err:
        import_map(HOME, facts_yaml=tmp_path / "facts.yaml")
    assert words in str(err.value).replace(str(tmp_path) + "/", "")


def test_map_outside_the_grid_and_a_grid_that_disagrees_with_its_yaml(tmp_path: Path) -> None:
    world = world_from_semantic(parse_map_text(HOME.read_text()))
    small = rasterise(world, 0.1)
    save_map(small, tmp_path / "home.yaml")
    shifted = HOME.read_text() + "room.garden\t   20.000    0.000   22.000    2.000\n"
    (tmp_path / "home.txt").write_text(shifted)
    with pytest.raises(InputError, match=r"home.txt:24: room 'garden' lies outside the map"):
        import_map(tmp_path / "home.txt", grid_yaml=tmp_path / "home.yaml")
    assert any("outside" in p.message for p in check_against_grid(parse_map_text(shifted), small))
    # an image whose size disagrees with its YAML is the grid loader's error, passed through
    pgm = tmp_path / "home.pgm"
    data = pgm.read_bytes()
    header, _, _ = data.partition(b"\n255\n")
    pgm.write_bytes(header + b"\n255\n" + b"\xfe" * 10)
    with pytest.raises(InputError, match="home.pgm"):
        import_map(HOME, grid_yaml=tmp_path / "home.yaml")


def test_door_blocked_on_the_grid_is_reported() -> None:
    world = world_from_semantic(parse_map_text(HOME.read_text()))
    grid = rasterise(world.with_door_state("study_corridor1", DoorState.CLOSED), 0.05)
    problems = check_against_grid(semantic_from_world(world), grid)
    assert [p.name for p in problems] == ["study_corridor1"]
    assert "occupied" in problems[0].message


def test_export_then_import_gives_the_world_back(tmp_path: Path) -> None:
    world = load_world("kejia_home")
    export_map(world, tmp_path / "kejia.txt", tmp_path / "kejia_facts.yaml")
    assert import_map(tmp_path / "kejia.txt", facts_yaml=tmp_path / "kejia_facts.yaml") == world
