"""The bundled world kejia_home: the paper's layout, truths and clear floor."""

from __future__ import annotations

import itertools
from collections import deque

import pytest

from homebot.world import DoorState, Rect, World, check_world, load_world
from homebot.world.check import straddles_wall

ROBOT_SIZE = 0.5
FRONT_CLEARANCE = 0.8


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


def test_check_world_is_clean(home: World) -> None:
    assert check_world(home) == []


def test_rooms_are_the_papers_seven(home: World) -> None:
    assert {r.name: r.rect.as_tuple() for r in home.rooms} == {
        "kitchen": (-8.5, -1.3, -5.5, 4.35),
        "living_room": (-5.5, -1.3, 0.0, 4.35),
        "corridor1": (0.0, -4.0, 1.5, 4.35),
        "study": (1.5, 0.5, 5.5, 4.35),
        "bedroom": (1.5, -4.0, 5.5, 0.5),
        "dining_room": (-5.5, -4.0, 0.0, -1.3),
        "bathroom": (-8.5, -4.0, -5.5, -1.3),
    }


def test_doors_are_open_and_straddle_their_wall(home: World) -> None:
    assert len(home.doors) == 7
    for door in home.doors:
        a, b = (home.room(r).rect for r in door.rooms)
        assert door.state is DoorState.OPEN
        assert straddles_wall(door.rect, a, b), door.name
        assert max(door.rect.width, door.rect.depth) >= 1.2 - 1e-9, door.name
        assert min(door.rect.width, door.rect.depth) == pytest.approx(0.25), door.name
    assert home.door("living_room_kitchen").rect == Rect(-5.55, 0.8, -5.3, 2.05)
    assert set(home.door("study_corridor1").rooms) == {"study", "corridor1"}


def _routes(world: World, start: str, goal: str, max_doors: int) -> list[list[str]]:
    """Every simple route (door names) from start to goal with at most max_doors doors."""
    out: list[list[str]] = []
    todo: deque[tuple[str, list[str], list[str]]] = deque([(start, [start], [])])
    while todo:
        room, rooms, doors = todo.popleft()
        if room == goal:
            out.append(doors)
            continue
        if len(doors) == max_doors:
            continue
        for d in world.doors_of(room):
            nxt = d.other(room)
            if nxt not in rooms:
                todo.append((nxt, rooms + [nxt], doors + [d.name]))
    return out


def test_only_shortest_route_study_to_kitchen(home: World) -> None:
    routes = _routes(home, "study", "kitchen", 6)
    shortest = min(len(r) for r in routes)
    assert shortest == 3
    assert [r for r in routes if len(r) == 3] == [
        ["study_corridor1", "living_room_corridor1", "living_room_kitchen"]
    ]
    longer = [r for r in routes if "dining_room_corridor1" in r]
    assert longer and min(len(r) for r in longer) == 4


def test_kitchen_truth_is_the_papers(home: World) -> None:
    def on(loc: str) -> dict[str, str]:
        return {o.name: o.category for o in home.objects_on(loc)}

    assert on("kitchen_table") == {"cup1": "cup", "bottle1": "bottle", "bowl1": "bowl"}
    assert on("cupboard") == {"coke1": "coke", "coke2": "coke", "beer1": "beer"}
    assert home.location("cupboard").rect == Rect(-8.45, 2.95, -7.75, 4.1)
    assert [o.name for o in home.objects if o.category == "beer"] == ["beer1"]


def test_categories_and_priors(home: World) -> None:
    cats = home.categories
    assert set(cats.leaves_under("drink")) == {"drink", "beer", "coke", "juice", "water"}
    assert set(cats.leaves_under("food")) == {"food", "bread", "biscuit", "chips"}
    assert set(cats.leaves_under("fruit")) == {"fruit", "apple", "orange", "banana"}
    assert set(cats.leaves_under("container")) == {"container", "cup", "bottle", "bowl", "plate"}
    assert all(cats.graspable(c) for c in cats.names)
    assert cats.priors("beer") == (
        "kitchen_table",
        "cupboard",
        "refrigerator",
        "dining_table",
        "tea_table",
    )
    kitchen = [p for p in cats.priors("beer") if home.location(p).room == "kitchen"]
    assert kitchen[:2] == ["kitchen_table", "cupboard"]
    assert cats.priors("apple")[0] == "dining_table"
    assert cats.priors("cup") == ("kitchen_table", "cupboard", "sink", "dining_table")


def test_every_leaf_category_has_a_sized_instance(home: World) -> None:
    leaves = [c.name for c in home.categories if not home.categories.leaves_under(c.name)[1:]]
    have = {o.category for o in home.objects}
    assert set(leaves) <= have
    plate = home.object("plate1")
    assert plate.size[0] > 0.16  # wider than the gripper opening


def test_furniture_overlaps_neither_other_furniture_nor_door_openings(home: World) -> None:
    for a, b in itertools.combinations(home.locations, 2):
        assert not a.rect.intersects(b.rect), (a.name, b.name)
    for loc in home.locations:
        for door in home.doors:
            assert not loc.rect.intersects(door.rect, margin=0.3), (loc.name, door.name)


def _gap(a: Rect, b: Rect) -> float:
    dx = max(0.0, b.x1 - a.x2, a.x1 - b.x2)
    dy = max(0.0, b.y1 - a.y2, a.y1 - b.y2)
    return float((dx * dx + dy * dy) ** 0.5)


def test_clear_corridors_between_pieces_in_a_room(home: World) -> None:
    for room in home.rooms:
        for a, b in itertools.combinations(home.locations_in(room.name), 2):
            assert _gap(a.rect, b.rect) >= 0.9 - 1e-9, (a.name, b.name)


def _fronts(r: Rect, depth: float) -> list[Rect]:
    return [
        Rect(r.x1, r.y2, r.x2, r.y2 + depth),
        Rect(r.x1, r.y1 - depth, r.x2, r.y1),
        Rect(r.x2, r.y1, r.x2 + depth, r.y2),
        Rect(r.x1 - depth, r.y1, r.x1, r.y2),
    ]


def _overlap(a: Rect, b: Rect) -> float:
    """The area two rectangles share (0 when they only touch)."""
    w = min(a.x2, b.x2) - max(a.x1, b.x1)
    d = min(a.y2, b.y2) - max(a.y1, b.y1)
    return max(0.0, w) * max(0.0, d)


def test_each_piece_has_free_floor_in_front(home: World) -> None:
    for loc in home.locations:
        room = home.room(loc.room).rect
        others = [o.rect for o in home.locations if o.name != loc.name]
        free = [
            f
            for f in _fronts(loc.rect, FRONT_CLEARANCE)
            if f.inside(room)
            and max(f.width, f.depth) >= ROBOT_SIZE
            and all(_overlap(f, o) == 0.0 for o in others)
        ]
        assert free, loc.name


def test_people_and_robot_stand_in_free_floor(home: World) -> None:
    assert home.speaker == "jamie"
    assert home.person("jamie").room == "study"
    assert home.robot_room == "study"
    spots = [home.robot_pose] + [p.pose for p in home.people]
    for pose in spots:
        foot = Rect(pose.x - 0.25, pose.y - 0.25, pose.x + 0.25, pose.y + 0.25)
        assert not any(foot.intersects(loc.rect) for loc in home.locations), pose
        assert not any(foot.intersects(d.rect) for d in home.doors), pose


def test_dining_table_is_a_multi_word_name(home: World) -> None:
    assert home.location("dining_table").kind == "table"
    assert {o.name for o in home.objects_on("dining_table")} >= {"apple1", "orange1", "plate1"}


def test_describe_world_summarises_rooms_furniture_objects_people(home: World) -> None:
    from homebot.world import describe_world

    text = describe_world(home)
    lines = text.splitlines()
    assert lines[0] == "world kejia_home: 7 rooms, 7 doors, 16 locations, 15 objects, 2 people"
    assert "  study_corridor1: corridor1 <-> study (open)" in lines
    assert (
        "  kitchen/cupboard (cupboard, h 0.9 m): coke1 (coke), coke2 (coke), beer1 (beer)" in lines
    )
    assert "  kitchen/oven (oven, h 0.9 m, no placement)" in lines
    assert "  jamie (speaker) in study at (4.3, 1.5)" in lines
    assert lines[-1] == "robot: in study at (2.5, 3.6, yaw 0)"
