"""check_world: clean on every bundled world; each problem kind found on a broken copy."""

from __future__ import annotations

from dataclasses import replace

import pytest

from homebot.world import (
    Category,
    CategoryTree,
    Door,
    Object,
    Person,
    Pose,
    Problem,
    Rect,
    World,
    bundled_worlds,
    check_world,
    load_world,
)
from homebot.world.check import shared_wall, straddles_wall


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


@pytest.mark.parametrize("name", bundled_worlds())
def test_bundled_worlds_have_no_problems(name: str) -> None:
    assert check_world(load_world(name)) == []


def _messages(world: World) -> list[str]:
    return [str(p) for p in check_world(world)]


def _only(world: World, where: str, words: str) -> None:
    problems = check_world(world)
    assert problems, "expected a problem"
    assert all(isinstance(p, Problem) for p in problems)
    hits = [p for p in problems if p.where == where and words in p.message]
    assert hits, f"no {where!r} problem with {words!r} in {_messages(world)}"


def _without_door(world: World, name: str) -> World:
    return replace(world, doors=tuple(d for d in world.doors if d.name != name))


def test_unreachable_room(home: World) -> None:
    broken = _without_door(home, "bathroom_dining_room")
    _only(broken, "room bathroom", "not reachable from the robot's room 'study'")
    assert len(check_world(broken)) == 1


def test_closed_and_locked_doors_still_count_for_reachability(home: World) -> None:
    from homebot.world import DoorState

    w = home.with_door_state("bathroom_dining_room", DoorState.LOCKED)
    assert check_world(w) == []


def test_door_to_missing_room(home: World) -> None:
    d = home.door("bathroom_dining_room")
    broken = replace(
        home, doors=home.doors + (replace(d, name="x_door", rooms=("attic", "bathroom")),)
    )
    _only(broken, "door x_door", "missing room(s) 'attic'")


def test_door_joining_a_room_to_itself(home: World) -> None:
    d = home.door("bathroom_dining_room")
    broken = replace(
        home, doors=home.doors + (replace(d, name="x_door", rooms=("bathroom", "bathroom")),)
    )
    _only(broken, "door x_door", "to itself")


def test_door_rect_away_from_its_rooms(home: World) -> None:
    doors = tuple(
        replace(d, rect=Rect(3.0, 2.0, 3.25, 3.2)) if d.name == "living_room_kitchen" else d
        for d in home.doors
    )
    broken = replace(home, doors=doors)
    _only(broken, "door living_room_kitchen", "does not touch room 'kitchen'")
    _only(broken, "door living_room_kitchen", "does not touch room 'living_room'")


def test_door_between_rooms_without_a_shared_wall(home: World) -> None:
    extra = Door("kitchen_study", Rect(-5.6, 0.8, -5.4, 2.0), ("kitchen", "study"))
    _only(replace(home, doors=home.doors + (extra,)), "door kitchen_study", "share no wall")


def test_location_outside_its_room(home: World) -> None:
    locs = tuple(
        replace(loc, rect=Rect(-5.7, 1.0, -5.0, 1.5)) if loc.name == "refrigerator" else loc
        for loc in home.locations
    )
    _only(replace(home, locations=locs), "location refrigerator", "not inside its room 'kitchen'")


def test_location_in_missing_room(home: World) -> None:
    locs = tuple(
        replace(loc, room="attic") if loc.name == "sink" else loc for loc in home.locations
    )
    _only(replace(home, locations=locs), "location sink", "missing room 'attic'")


def test_object_on_missing_location(home: World) -> None:
    objs = home.objects + (Object("ghost1", "beer", "attic_shelf"),)
    _only(replace(home, objects=objs), "object ghost1", "missing location 'attic_shelf'")


def test_object_of_unknown_category(home: World) -> None:
    objs = home.objects + (Object("wine1", "wine", "kitchen_table"),)
    _only(replace(home, objects=objs), "object wine1", "unknown category 'wine'")


def test_object_hanging_over_the_edge(home: World) -> None:
    objs = home.objects + (Object("cup9", "cup", "kitchen_table", offset=(0.58, 0.0)),)
    _only(replace(home, objects=objs), "object cup9", "over the edge")


def test_person_outside_room_and_inside_furniture(home: World) -> None:
    people = (Person("jamie", "study", Pose(-3.0, 2.1)),)
    broken = replace(home, people=people)
    _only(broken, "person jamie", "outside its room 'study'")
    _only(broken, "person jamie", "inside the furniture 'tea_table'")


def test_person_in_missing_room(home: World) -> None:
    people = home.people + (Person("kim", "attic", Pose(0.5, 0.0)),)
    _only(replace(home, people=people), "person kim", "missing room 'attic'")


def test_robot_outside_its_room(home: World) -> None:
    _only(replace(home, robot_pose=Pose(0.5, 0.0)), "robot", "outside its room 'study'")


def test_robot_in_missing_room(home: World) -> None:
    _only(replace(home, robot_room="attic"), "robot", "missing room 'attic'")


def test_speaker_who_is_not_a_person(home: World) -> None:
    _only(replace(home, speaker="bob"), "speaker", "'bob' is not a person")


def test_duplicate_names(home: World) -> None:
    objs = home.objects + (Object("kitchen", "cup", "kitchen_table"),)
    _only(replace(home, objects=objs), "object kitchen", "used twice")


def test_category_problems(home: World) -> None:
    cats = home.categories.categories + (
        Category("wine", "liquor"),
        Category("a", "b"),
        Category("b", "a"),
        Category("tea", "drink", priors=("teapot_shelf",)),
    )
    broken = replace(home, categories=CategoryTree(cats))
    _only(broken, "category wine", "unknown parent 'liquor'")
    _only(broken, "category a", "cycle")
    _only(broken, "category tea", "missing location 'teapot_shelf'")


def test_shared_wall_and_straddling() -> None:
    a, b = Rect(0, 0, 2, 2), Rect(2, 1, 4, 3)
    assert shared_wall(a, b) == Rect(2, 1, 2, 2)
    assert shared_wall(a, Rect(3, 0, 4, 2)) is None
    assert shared_wall(a, Rect(2, 2, 3, 3)) is None  # corners only
    assert straddles_wall(Rect(1.9, 1.2, 2.1, 1.8), a, b)
    assert not straddles_wall(Rect(2.0, 1.2, 2.2, 1.8), a, b)  # only on one side
    assert not straddles_wall(Rect(1.9, 0.2, 2.1, 0.8), a, b)  # beside the shared part
