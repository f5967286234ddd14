"""Camera perception: frustum, walls, furniture and object occlusion, seeded misses."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from homebot.errors import InputError
from homebot.sim.camera import (
    camera_pose,
    in_view,
    look_at,
    observe,
    people_seen,
    search_location,
    surface_point,
)
from homebot.world.model import (
    Category,
    CategoryTree,
    Door,
    DoorState,
    Location,
    Object,
    Person,
    Pose,
    Rect,
    Room,
    World,
)

CATS = CategoryTree(
    (
        Category("object", None),
        Category("beer", "object"),
        Category("cup", "object"),
        Category("cereal", "object"),
    )
)


def make_world(
    *, door: DoorState = DoorState.OPEN, extra: tuple[Object, ...] = (), **kw: object
) -> World:
    """Two 4 × 4 m rooms side by side (kitchen x < 4, hall x > 4), a door at y 1.5–2.5."""
    objects = (
        Object("beer1", "beer", "kitchen_table", (0.07, 0.07, 0.12), (0.3, 0.0)),
        Object("beer2", "beer", "hall_table", (0.07, 0.07, 0.12), (0.0, 0.0)),
        *extra,
    )
    world = World(
        name="two_rooms",
        rooms=(Room("kitchen", Rect(0, 0, 4, 4)), Room("hall", Rect(4, 0, 8, 4))),
        doors=(Door("kitchen_hall", Rect(3.9, 1.5, 4.1, 2.5), ("kitchen", "hall"), door),),
        locations=(
            Location("kitchen_table", "table", "kitchen", Rect(1.5, 1.5, 2.5, 2.1), 0.75),
            Location("hall_table", "table", "hall", Rect(6.0, 0.2, 7.0, 0.8), 0.75),
        ),
        objects=objects,
        people=(Person("jamie", "hall", Pose(6.5, 3.0, 0.0)),),
        robot_room="kitchen",
        robot_pose=Pose(2.0, 0.8, math.pi / 2),
        categories=CATS,
    )
    return replace(world, **kw) if kw else world  # type: ignore[arg-type]


# In front of the kitchen table, facing it (+y).
FRONT = Pose(2.0, 0.8, math.pi / 2)


def _seen(world: World, base: Pose, target: tuple[float, float, float], **kw: float) -> list[str]:
    pan, tilt = look_at(base, target)
    rng = np.random.default_rng(0)
    return [s.obj for s in observe(world, base, pan, tilt, rng=rng, **kw)]


def test_objects_on_the_kitchen_table_of_the_bundled_home() -> None:
    from homebot.world.io import load_world

    world = load_world("kejia_home")
    table = world.location("kitchen_table")
    base = Pose(table.rect.center[0], table.rect.y2 + 0.7, -math.pi / 2)  # 0.7 m in front
    rng = np.random.default_rng(1)
    seen, record = search_location(world, "kitchen_table", base, rng=rng, looked_for="beer")
    on_table = {o.name for o in world.objects_on("kitchen_table")}
    assert {s.obj for s in seen} == on_table == {"cup1", "bottle1", "bowl1"}
    assert record is not None
    assert set(record.seen) == on_table and record.looked_for == "beer"
    for s in seen:
        assert s.location == "kitchen_table" and s.pose is not None
        assert s.pose[2] == pytest.approx(0.75 + world.object(s.obj).size[2] / 2)


def test_object_behind_a_wall_is_not_seen_but_through_the_open_door_it_is() -> None:
    world = make_world()
    target = (6.5, 0.5, 0.81)  # beer2 on the hall table
    # From the kitchen's lower part the line to the hall table crosses the wall.
    assert "beer2" not in _seen(world, Pose(2.5, 0.5, 0.0), target)
    # Through the door opening (y 1.5–2.5) it is seen ...
    through_door = Pose(3.0, 2.3, 0.0)
    assert "beer2" in _seen(world, through_door, target)
    # ... unless the door is closed.
    closed = make_world(door=DoorState.CLOSED)
    assert "beer2" not in _seen(closed, through_door, target)


def test_object_outside_the_field_of_view_or_range_is_not_seen() -> None:
    world = make_world()
    pan, tilt = look_at(FRONT, (2.3, 1.8, 0.81))
    rng = np.random.default_rng(0)
    assert [s.obj for s in observe(world, FRONT, pan, tilt, rng=rng)] == ["beer1"]
    # Turn the neck 40° away: beer1 leaves the 57° field of view.
    away = observe(world, FRONT, pan + math.radians(40), tilt, rng=rng)
    assert away == []
    # Tilt up to the ceiling: out of the vertical field of view.
    assert observe(world, FRONT, pan, -0.6, rng=rng) == []
    # Beyond the 5 m depth range.
    far_world = make_world(
        rooms=(Room("kitchen", Rect(0, -8, 4, 4)), Room("hall", Rect(4, 0, 8, 4))),
        robot_pose=Pose(2.0, -5.0, math.pi / 2),
    )
    base = Pose(2.0, -4.0, math.pi / 2)  # 5.8 m from the table
    assert "beer1" not in _seen(far_world, base, (2.3, 1.8, 0.81))
    base_near = Pose(2.0, -2.5, math.pi / 2)  # 4.3 m
    assert "beer1" in _seen(far_world, base_near, (2.3, 1.8, 0.81))


def test_small_object_behind_a_taller_one_is_not_seen() -> None:
    cup = Object("cup1", "cup", "kitchen_table", (0.06, 0.06, 0.08), (0.0, 0.15))
    box = Object("cereal1", "cereal", "kitchen_table", (0.2, 0.06, 0.35), (0.0, -0.15))
    world = make_world(extra=(cup, box))
    target = (2.0, 1.8, 0.8)
    seen = _seen(world, FRONT, target)
    assert "cereal1" in seen and "cup1" not in seen
    # Without the box in front, the cup is seen from the same pose.
    assert "cup1" in _seen(make_world(extra=(cup,)), FRONT, target)
    # A low object in front (a 2 cm plate) does not hide it.
    plate = Object("plate1", "cup", "kitchen_table", (0.2, 0.06, 0.02), (0.0, -0.15))
    assert "cup1" in _seen(make_world(extra=(cup, plate)), FRONT, target)
    # Seen from behind the table, the cup is in front and both are seen.
    behind = Pose(2.0, 2.8, -math.pi / 2)
    assert {"cup1", "cereal1"} <= set(_seen(world, behind, target))


def test_tall_furniture_hides_what_is_behind_it() -> None:
    wardrobe = Location("wardrobe", "wardrobe", "kitchen", Rect(1.6, 1.1, 2.4, 1.3), 2.0, False)
    world = make_world(locations=make_world().locations + (wardrobe,))
    assert "beer1" not in _seen(world, FRONT, (2.3, 1.8, 0.81))
    low = replace(wardrobe, height=0.5)
    world_low = make_world(locations=make_world().locations + (low,))
    assert "beer1" in _seen(world_low, FRONT, (2.3, 1.8, 0.81))


def test_miss_probability_is_seeded_and_about_right() -> None:
    world = make_world()
    pan, tilt = look_at(FRONT, (2.3, 1.8, 0.81))

    def run(seed: int, n: int) -> list[int]:
        rng = np.random.default_rng(seed)
        return [len(observe(world, FRONT, pan, tilt, rng=rng, miss_prob=0.3)) for _ in range(n)]

    assert run(42, 200) == run(42, 200)
    counts = run(7, 2000)
    miss_rate = 1.0 - sum(counts) / len(counts)
    assert 0.26 < miss_rate < 0.34


def test_false_detection_reports_an_object_from_elsewhere() -> None:
    world = make_world()
    pan, tilt = look_at(FRONT, surface_point(world.location("kitchen_table")))
    rng = np.random.default_rng(3)
    seen = observe(world, FRONT, pan, tilt, rng=rng, false_prob=1.0)
    fake = [s for s in seen if s.obj == "beer2"]
    assert len(fake) == 1 and fake[0].location == "kitchen_table"
    assert world.object("beer2").location == "hall_table"  # the truth is unchanged
    assert observe(world, FRONT, pan, tilt, rng=rng, false_prob=0.0)[0].obj == "beer1"


@pytest.mark.parametrize("bad", [-0.1, 1.5, math.nan])
def test_bad_probability_is_an_input_error(bad: float) -> None:
    with pytest.raises(InputError, match="miss_prob"):
        observe(make_world(), FRONT, 0.0, 0.5, rng=np.random.default_rng(0), miss_prob=bad)


def test_look_at_centres_the_target_and_clamps() -> None:
    base = Pose(1.0, 1.0, 0.3)
    target = (2.2, 2.0, 0.7)
    pan, tilt = look_at(base, target)
    cam = camera_pose(base, pan, tilt)
    v = np.subtract(target, cam.position)
    v /= np.linalg.norm(v)
    assert np.dot(v, cam.forward) == pytest.approx(1.0, abs=1e-6)
    assert in_view(cam, np.asarray([target]))[0]
    # Straight behind the robot: the pan stops at its limit.
    pan_b, _ = look_at(Pose(0.0, 0.0, 0.0), (-2.0, 0.01, 1.0))
    assert pan_b == pytest.approx(1.7)


def test_search_location_records_what_was_looked_for_and_not_seen() -> None:
    world = make_world()
    rng = np.random.default_rng(0)
    seen, record = search_location(world, "kitchen_table", FRONT, rng=rng, looked_for="coke")
    assert [s.obj for s in seen] == ["beer1"]
    assert record is not None
    assert record.seen == ("beer1",) and record.looked_for == "coke"
    # With the neck turned away the table itself is not seen: no conclusion.
    _, none = search_location(world, "kitchen_table", FRONT, 1.2, 0.5, rng=rng)
    assert none is None
    # An empty table in view is a search that saw nothing.
    empty = make_world(objects=())
    seen, record = search_location(empty, "kitchen_table", FRONT, rng=rng, looked_for="beer")
    assert seen == [] and record is not None and record.seen == ()


def test_people_are_seen_when_in_view_and_not_through_walls() -> None:
    world = make_world()
    rng = np.random.default_rng(0)
    in_hall = Pose(5.0, 1.0, 0.0)
    pan, _ = look_at(in_hall, (6.5, 3.0, 1.3))
    seen = people_seen(world, in_hall, pan, 0.0, rng=rng)
    assert [p.person for p in seen] == ["jamie"]
    assert seen[0].room == "hall" and seen[0].pose == (6.5, 3.0)
    assert seen[0].location == ""  # the hall table is more than 1.5 m away
    assert people_seen(world, in_hall, pan, 0.0, rng=rng, near_radius=3.0)[0].location == (
        "hall_table"
    )
    # From the kitchen corner the wall is in the way.
    corner = Pose(3.5, 3.5, 0.0)
    pan_c, _ = look_at(corner, (6.5, 3.0, 1.3))
    assert people_seen(world, corner, pan_c, 0.0, rng=rng) == []
