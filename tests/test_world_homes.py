"""The home generator: plausible, connected, furnished, deterministic, same catalogue."""

from __future__ import annotations

import itertools
import math
from collections import deque
from pathlib import Path

import pytest

from homebot.errors import InputError
from homebot.eval.homes import FURNITURE, ROOM_FURNITURE, catalogue, generate_home
from homebot.world import World, check_world, dumps_world, load_world, write_world
from homebot.world.check import straddles_wall

SIZES = (4, 7, 20, 50)
SEEDS = range(20)


def _passes_check_world(n_rooms: int, seeds: range) -> None:
    for seed in seeds:
        world = generate_home(n_rooms, 30, seed)
        assert check_world(world) == [], (n_rooms, seed)
        assert len(world.rooms) == n_rooms
        assert len(world.objects) == 30


@pytest.mark.parametrize("n_rooms", SIZES[:3])
def test_check_world_passes_for_twenty_seeds(n_rooms: int) -> None:
    _passes_check_world(n_rooms, SEEDS)


def test_check_world_passes_for_fifty_rooms() -> None:
    # a generated home is checked for the robot's feasibility as it is made (#11), which
    # costs ~0.7 s CPU at 50 rooms: a few seeds here, twenty in the slow run
    _passes_check_world(50, range(4))


@pytest.mark.slow
def test_check_world_passes_for_twenty_seeds_of_fifty_rooms() -> None:
    _passes_check_world(50, SEEDS)


def _connected(world: World) -> bool:
    seen = {world.rooms[0].name}
    todo = deque(seen)
    while todo:
        room = todo.popleft()
        for d in world.doors_of(room):
            if d.other(room) not in seen:
                seen.add(d.other(room))
                todo.append(d.other(room))
    return len(seen) == len(world.rooms)


@pytest.mark.parametrize("n_rooms", SIZES)
def test_doors_form_a_connected_graph_with_loops_on_shared_walls(n_rooms: int) -> None:
    for seed in range(5):
        w = generate_home(n_rooms, 0, seed)
        assert _connected(w)
        assert len(w.doors) > n_rooms - 1  # a spanning tree plus at least one loop
        assert len({frozenset(d.rooms) for d in w.doors}) == len(w.doors)
        for d in w.doors:
            a, b = (w.room(r).rect for r in d.rooms)
            assert straddles_wall(d.rect, a, b), d.name


def test_rooms_tile_without_overlap() -> None:
    w = generate_home(20, 0, 3)
    for a, b in itertools.combinations(w.rooms, 2):
        overlap_w = min(a.rect.x2, b.rect.x2) - max(a.rect.x1, b.rect.x1)
        overlap_d = min(a.rect.y2, b.rect.y2) - max(a.rect.y1, b.rect.y1)
        assert overlap_w <= 1e-9 or overlap_d <= 1e-9, (a.name, b.name)
        assert a.rect.width >= 3.0 and a.rect.depth >= 3.0


def _gap(a_rect: object, b_rect: object) -> float:
    from homebot.world import Rect

    assert isinstance(a_rect, Rect) and isinstance(b_rect, Rect)
    dx = max(0.0, b_rect.x1 - a_rect.x2, a_rect.x1 - b_rect.x2)
    dy = max(0.0, b_rect.y1 - a_rect.y2, a_rect.y1 - b_rect.y2)
    return math.hypot(dx, dy)


@pytest.mark.parametrize("n_rooms", SIZES)
def test_furniture_two_to_four_per_room_apart_and_clear_of_doors(n_rooms: int) -> None:
    for seed in range(5):
        w = generate_home(n_rooms, 0, seed)
        for room in w.rooms:
            pieces = w.locations_in(room.name)
            assert 2 <= len(pieces) <= 4, (seed, room.name)
            for a, b in itertools.combinations(pieces, 2):
                assert _gap(a.rect, b.rect) >= 0.9 - 1e-9, (a.name, b.name)
            for loc in pieces:
                assert loc.kind in FURNITURE
                assert loc.placement == FURNITURE[loc.kind].placement
                for d in w.doors_of(room.name):
                    assert not loc.rect.intersects(d.rect, margin=0.3), (loc.name, d.name)


def test_first_piece_is_the_rooms_signature() -> None:
    w = generate_home(6, 0, 0)
    assert [r.name for r in w.rooms] == [
        "living_room",
        "kitchen",
        "bedroom",
        "bathroom",
        "dining_room",
        "study",
    ]
    for room in w.rooms:
        assert w.locations_in(room.name)[0].kind == ROOM_FURNITURE[room.name][0]
    assert w.location("kitchen_table").kind == "table"


def test_same_seed_same_world_other_seed_other_world() -> None:
    a = generate_home(20, 100, 7)
    b = generate_home(20, 100, 7)
    assert a == b
    assert dumps_world(a) == dumps_world(b)
    assert generate_home(20, 100, 8) != a


def test_categories_come_from_kejia_home() -> None:
    kejia = load_world("kejia_home")
    w = generate_home(7, 50, 1)
    assert [(c.name, c.parent, c.graspable) for c in w.categories] == [
        (c.name, c.parent, c.graspable) for c in kejia.categories
    ]
    assert set(catalogue().leaves) == {o.category for o in kejia.objects}
    kejia_sizes = {o.category: o.size for o in kejia.objects}
    for obj in w.objects:
        assert obj.size == kejia_sizes[obj.category]


def test_priors_point_at_generated_placement_furniture_of_kejias_kinds() -> None:
    kejia = load_world("kejia_home")
    w = generate_home(20, 0, 2)
    for cat in w.categories:
        kejia_kinds = {kejia.location(p).kind for p in kejia.categories.get(cat.name).priors}
        if not kejia_kinds:
            assert cat.priors == ()
            continue
        assert cat.priors, cat.name
        for prior in cat.priors:
            loc = w.location(prior)
            assert loc.placement
            assert loc.kind in kejia_kinds, (cat.name, prior)


def test_objects_stand_on_placement_furniture_mostly_where_priors_say() -> None:
    w = generate_home(20, 400, 5)
    placements = {loc.name for loc in w.locations if loc.placement}
    assert all(o.location in placements for o in w.objects)
    at_prior = sum(o.location in w.categories.priors(o.category) for o in w.objects)
    assert at_prior > len(w.objects) / 2


def test_people_and_robot() -> None:
    for seed in range(10):
        w = generate_home(7, 0, seed)
        assert w.robot_room == w.rooms[0].name
        assert 1 <= len(w.people) <= 2
        assert w.speaker == w.people[0].name
        spots = [w.robot_pose] + [p.pose for p in w.people]
        for p, q in itertools.combinations(spots, 2):
            assert p.distance(q) >= 0.9


def _scales(n_rooms: int, n_objects: int) -> None:
    w = generate_home(n_rooms, n_objects, 0)
    assert len(w.rooms) == n_rooms and len(w.objects) == n_objects
    assert len(w.names) == n_rooms + len(w.doors) + len(w.locations) + n_objects + len(w.people)
    assert check_world(w) == []


def test_scales_to_fifty_rooms_and_two_hundred_objects() -> None:
    _scales(50, 200)


@pytest.mark.slow
def test_scales_to_fifty_rooms_and_a_thousand_objects() -> None:
    # each object is placed where the arm reaches it and the camera sees it (#11): ~8 s
    _scales(50, 1000)


def test_generated_world_round_trips_through_a_file(tmp_path: Path) -> None:
    w = generate_home(7, 40, 11, name="my_home")
    assert w.name == "my_home"
    path = tmp_path / "my_home.yaml"
    write_world(w, path)
    assert load_world(path) == w


@pytest.mark.parametrize(("rooms", "objects"), [(3, 1), (101, 1), (7, -1)])
def test_bad_arguments_are_input_errors(rooms: int, objects: int) -> None:
    with pytest.raises(InputError):
        generate_home(rooms, objects, 0)
