"""Navigation on kejia_home and small worlds: standoffs, doors, closed doors, people, seeds."""

from __future__ import annotations

import math

import numpy as np
import pytest

from homebot.body.result import NavResult
from homebot.errors import InputError, UnknownNameError
from homebot.maps.grid import door_opening, rasterise
from homebot.nav.costmap import Costmap
from homebot.nav.planner import GlobalPlanner
from homebot.outcome import Status
from homebot.robot.spec import DEFAULT_SPEC
from homebot.sim.body import PERSON_RADIUS, KinematicBody, door_passage
from homebot.world.io import load_world
from homebot.world.model import (
    Category,
    CategoryTree,
    DoorState,
    Pose,
    Rect,
    Room,
    World,
)

R_CIRC = DEFAULT_SPEC.base.circumscribed_radius


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


def body(world: World, seed: int = 0) -> KinematicBody:
    return KinematicBody(world, np.random.default_rng(seed))


def assert_outside_inflation(b: KinematicBody, r: NavResult) -> None:
    """No trajectory point lies in an inflated cell of the robot's static costmap."""
    traj = np.array(r.trajectory)
    clear = b.costmap.clearance(traj[:, 1], traj[:, 2])
    assert clear.min() >= b.costmap.inflation, (clear.min(), traj[np.argmin(clear)])


def test_every_furniture_and_person_standoff_is_reached(home: World) -> None:
    b = body(home)
    names = [loc.name for loc in home.locations] + [p.name for p in home.people]
    for name in names:
        goal = b.standoff(name)
        r = b.go_to(goal)
        assert r.status is Status.SUCCESS, (name, r.reason)
        assert b.pose.distance(goal) <= 0.1
        assert abs(math.remainder(b.pose.yaw - goal.yaw, 2 * math.pi)) <= 0.1
        assert_outside_inflation(b, r)
        assert r.distance > 0 and r.duration > 0
        assert [t for t, *_ in r.trajectory] == sorted(t for t, *_ in r.trajectory)


def test_standoffs_face_their_furniture_from_free_space(home: World) -> None:
    b = body(home)
    for loc in home.locations:
        p = b.standoff(loc.name)
        assert not b.costmap.is_lethal(p.x, p.y)

        # a step ahead along the heading gets closer to the furniture's rectangle
        def gap(x: float, y: float, r: Rect = loc.rect) -> float:
            return math.hypot(max(r.x1 - x, 0, x - r.x2), max(r.y1 - y, 0, y - r.y2))

        ahead = gap(p.x + 0.1 * math.cos(p.yaw), p.y + 0.1 * math.sin(p.yaw))
        assert ahead < gap(p.x, p.y) - 0.09, loc.name
        assert gap(p.x, p.y) < b.costmap.inflation + 0.15
    jamie = home.person("jamie").pose
    p = b.standoff("jamie")
    assert math.hypot(p.x - jamie.x, p.y - jamie.y) == pytest.approx(1.2, abs=0.4)
    facing = math.atan2(jamie.y - p.y, jamie.x - p.x)
    assert abs(math.remainder(p.yaw - facing, 2 * math.pi)) < 1e-9
    with pytest.raises(UnknownNameError):
        b.standoff("kitchen_tabel")


def test_every_door_is_passed_in_the_papers_two_parts(home: World) -> None:
    b = body(home)
    route = [
        ("study_corridor1", "study", "corridor1"),
        ("bedroom_corridor1", "corridor1", "bedroom"),
        ("bedroom_corridor1", "bedroom", "corridor1"),
        ("dining_room_corridor1", "corridor1", "dining_room"),
        ("bathroom_dining_room", "dining_room", "bathroom"),
        ("bathroom_dining_room", "bathroom", "dining_room"),
        ("living_room_dining_room", "dining_room", "living_room"),
        ("living_room_kitchen", "living_room", "kitchen"),
        ("living_room_kitchen", "kitchen", "living_room"),
        ("living_room_corridor1", "living_room", "corridor1"),
        ("study_corridor1", "corridor1", "study"),
    ]
    assert {d for d, _, _ in route} == {d.name for d in home.doors}
    for door, src, dst in route:
        r = b.move_in(door, src, dst)
        assert r.status is Status.SUCCESS, (door, r.reason)
        assert home.room_at(b.pose.x, b.pose.y) == dst
        assert (door, DoorState.OPEN) in [(n, s) for _, n, s in r.doors]
        # the robot crossed the door's centre line within the opening
        d = home.door(door)
        traj = np.array(r.trajectory)
        cx, cy = d.rect.center
        across = traj[:, 1] if d.rect.width < d.rect.depth else traj[:, 2]
        along = traj[:, 2] if d.rect.width < d.rect.depth else traj[:, 1]
        line = cx if d.rect.width < d.rect.depth else cy
        k = int(np.argmin(np.abs(across - line)))
        lo, hi = (d.rect.y1, d.rect.y2) if d.rect.width < d.rect.depth else (d.rect.x1, d.rect.x2)
        assert lo + 0.3 < along[k] < hi - 0.3
        assert_outside_inflation(b, r)


def test_move_in_rejects_wrong_rooms_and_names(home: World) -> None:
    b = body(home)
    with pytest.raises(InputError, match="joins"):
        b.move_in("study_corridor1", "study", "kitchen")
    with pytest.raises(UnknownNameError):
        b.move_in("study_corridor2", "study", "corridor1")


def test_door_closed_on_the_way_is_seen_by_the_laser_and_blocks(home: World) -> None:
    b = body(home)
    goal = b.standoff("kitchen_table")
    b.schedule(5.0, lambda bb: bb.set_door("living_room_kitchen", DoorState.CLOSED))
    r = b.go_to(goal)
    assert r.status is Status.BLOCKED
    assert r.door == "living_room_kitchen"
    assert "living_room_kitchen" in r.reason
    seen = [(t, n, s) for t, n, s in r.doors if n == "living_room_kitchen"]
    assert seen and seen[0][2] is DoorState.CLOSED and seen[0][0] > 5.0
    assert r.door_observations()[0].door == "living_room_kitchen"
    # it was seen from the living room, not by bumping into it
    assert home.room_at(b.pose.x, b.pose.y) == "living_room"
    assert_outside_inflation(b, r)
    # the robot's map still has the door open: only the costmap learned it
    d = home.door("living_room_kitchen")
    assert b.map_grid.is_free(*d.rect.center)


def test_move_in_through_a_door_closed_from_the_start_is_blocked(home: World) -> None:
    b = body(home)
    b.set_door("study_corridor1", DoorState.CLOSED)
    r = b.move_in("study_corridor1", "study", "corridor1")
    assert r.status is Status.BLOCKED and r.door == "study_corridor1"
    assert home.room_at(b.pose.x, b.pose.y) == "study"


def corridor_world() -> World:
    cats = CategoryTree((Category("object", None),))
    return World(
        "corridor",
        (Room("corridor", Rect(0.0, 0.0, 8.0, 3.0)),),
        (),
        (),
        (),
        (),
        "corridor",
        Pose(0.8, 1.5, 0.0),
        cats,
    )


def test_person_in_a_corridor_is_avoided() -> None:
    b = body(corridor_world())
    b.set_person("sam", 4.0, 1.5)
    r = b.go_to(Pose(7.2, 1.5, 0.0))
    assert r.status is Status.SUCCESS, r.reason
    traj = np.array(r.trajectory)
    gap = np.hypot(traj[:, 1] - 4.0, traj[:, 2] - 1.5)
    assert gap.min() >= PERSON_RADIUS + R_CIRC
    # the static plan went straight through the person: the robot swerved round them
    assert np.abs(traj[:, 2] - 1.5).max() > 0.5


def test_same_seed_same_trajectory_with_noise_in_play() -> None:
    runs = []
    for _ in range(2):
        b = body(corridor_world(), seed=42)
        b.set_person("sam", 4.0, 1.4)
        runs.append(b.go_to(Pose(7.2, 1.5, 0.0)))
    assert runs[0].status is Status.SUCCESS
    assert runs[0].trajectory == runs[1].trajectory


def test_goal_inside_an_obstacle_is_unreachable_at_once(home: World) -> None:
    b = body(home)
    table = home.location("kitchen_table").rect
    r = b.go_to(Pose(*table.center))
    assert r.status is Status.UNREACHABLE and "obstacle" in r.reason
    assert r.duration == 0.0 and len(r.trajectory) == 1
    r = b.go_to(Pose(40.0, 40.0))
    assert r.status is Status.UNREACHABLE


def test_goal_in_a_closed_off_room_has_no_path() -> None:
    cats = CategoryTree((Category("object", None),))
    w = World(
        "two",
        (Room("a", Rect(0, 0, 3, 3)), Room("b", Rect(3, 0, 6, 3))),
        (),
        (),
        (),
        (),
        "a",
        Pose(1.5, 1.5),
        cats,
    )
    r = body(w).go_to(Pose(4.5, 1.5))
    assert r.status is Status.UNREACHABLE and r.reason == "no path"


def test_collision_is_reported_never_passed_through() -> None:
    b = body(corridor_world())
    b.schedule(2.0, lambda bb: bb.set_person("ghost", bb.pose.x + 0.3, bb.pose.y))
    r = b.go_to(Pose(7.2, 1.5, 0.0))
    assert r.status is Status.EXECUTION_FAILED and "ghost" in r.reason
    assert b.v == 0.0


def test_timeout_is_bounded(home: World) -> None:
    b = body(home)
    r = b.go_to(b.standoff("kitchen_table"), timeout=3.0)
    assert r.status is Status.TIMEOUT
    assert 3.0 <= r.duration <= 3.0 + 2 * b.clock.dt


def test_planner_path_stays_out_of_inflated_cells(home: World) -> None:
    cm = Costmap(rasterise(home), DEFAULT_SPEC.base)
    pl = GlobalPlanner(cm)
    p = pl.plan((2.5, 3.6), (-6.8, 0.76))
    assert p is not None and p.length > 10
    assert tuple(p.points[0]) == (2.5, 3.6) and tuple(p.points[-1]) == (-6.8, 0.76)
    inner = p.points[1:-1]
    assert cm.clearance(inner[:, 0], inner[:, 1]).min() >= cm.inflation


def test_planner_reuses_each_goals_field_and_forgets_it_when_the_map_changes(home: World) -> None:
    cm = Costmap(rasterise(home), DEFAULT_SPEC.base)
    pl = GlobalPlanner(cm)
    goals = [(-6.8, 0.76), (3.8, 3.2), (-2.6, -3.5)]
    first = [pl.plan((0.75, 0.0), g) for g in goals]
    again = [pl.plan((0.75, 0.0), g) for g in reversed(goals)][::-1]
    for g, a, b in zip(goals, first, again, strict=True):
        assert a is not None and b is not None
        assert np.array_equal(a.points, b.points) and tuple(a.points[-1]) == g
        # consecutive waypoints are neighbouring cells: a connected walk
        steps = np.hypot(*np.diff(a.points[1:-1], axis=0).T)
        assert steps.max() <= cm.grid.resolution * math.sqrt(2) + 1e-9
    # another start, same goal: still ends there, and starts here
    p = pl.plan((2.5, 3.6), goals[0])
    assert p is not None and tuple(p.points[0]) == (2.5, 3.6)
    # closing the kitchen door in the costmap cuts the kitchen off
    cm.block(door_opening(home.door("living_room_kitchen"), 0.1, margin=0.0))
    assert pl.plan((0.75, 0.0), goals[0]) is None


def test_a_local_plan_through_each_door_is_the_global_one(home: World) -> None:
    """``local``: Dijkstra round the start–goal box only; the same path through a door."""
    b = body(home)
    for door in home.doors:
        for side in (0, 1):
            room = b.world.room(door.rooms[side])
            before, beyond = door_passage(door, room.rect, b.config.door_pass)
            start, goal = (before.x, before.y), (beyond.x, beyond.y)
            full = GlobalPlanner(b.costmap).navigation_function(start, goal)
            near = GlobalPlanner(b.costmap).navigation_function(start, goal, local=1.5)
            assert full is not None and near is not None, door.name
            assert np.array_equal(full[0].points, near[0].points), door.name
            # the local field is finite only round the door
            pad, _, _, _ = near[1].padded()
            finite = np.isfinite(pad).sum()
            assert 0 < finite < 0.5 * np.isfinite(full[1].padded()[0]).sum()


def test_a_local_plan_with_no_way_inside_its_box_looks_at_the_whole_map(home: World) -> None:
    cm = Costmap(rasterise(home), DEFAULT_SPEC.base)
    for name, detour in (("living_room_dining_room", True), ("living_room_kitchen", False)):
        door = home.door(name)
        room = home.room(door.rooms[0])
        before, beyond = door_passage(door, room.rect, 0.7)
        cm.block(door_opening(door, 0.1, margin=0.0))
        start, goal = (before.x, before.y), (beyond.x, beyond.y)
        full = GlobalPlanner(cm).navigation_function(start, goal)
        near = GlobalPlanner(cm).navigation_function(start, goal, local=1.5)
        if detour:  # the dining room is also reached from the corridor: the same detour
            assert full is not None and near is not None
            assert np.array_equal(full[0].points, near[0].points)
            assert full[0].length > 5.0
        else:  # the kitchen's only door: no way at all
            assert full is None and near is None


def test_a_drive_planned_in_its_window_drives_as_one_planned_on_the_whole_map(
    home: World,
) -> None:
    """``NavConfig.plan_window``: the same drives, tick for tick, at a fraction of the search."""
    from homebot.sim.body import NavConfig

    def drive(window: float | None) -> list[NavResult]:
        b = KinematicBody(home, np.random.default_rng(4), config=NavConfig(plan_window=window))
        b.set_person("sam", -3.0, 0.9)  # in the living room: seen, marked, avoided
        out = [b.move_in("study_corridor1", "study", "corridor1")]
        out.append(b.move_in("living_room_corridor1", "corridor1", "living_room"))
        out.append(b.go_to(b.standoff("tea_table")))
        return out

    whole, windowed = drive(None), drive(2.0)
    assert [r.status for r in whole] == [Status.SUCCESS] * 3
    for a, b in zip(whole, windowed, strict=True):
        assert (a.status, a.trajectory, a.doors, a.replans) == (
            b.status,
            b.trajectory,
            b.doors,
            b.replans,
        )


def test_a_local_plan_needs_a_positive_window(home: World) -> None:
    pl = GlobalPlanner(Costmap(rasterise(home), DEFAULT_SPEC.base))
    for bad in (0.0, -1.0, float("nan"), float("inf")):
        with pytest.raises(InputError, match="window margin"):
            pl.navigation_function((0.75, 0.0), (2.5, 3.6), local=bad)
