"""The 2D body tells the truth: it succeeds where a task is physically possible and fails,
with a physical reason that ``world check`` also reports, where it is not (issue #11)."""

from __future__ import annotations

import math
from dataclasses import replace

from homebot.cli import main
from homebot.outcome import Status
from homebot.planning.plan import GroundAction
from homebot.session import Episode, run_episode
from homebot.sim.backend import ActionContext
from homebot.sim.feasible import check_all, physical_problems
from homebot.sim.kinematic import KinematicBackend
from homebot.world.io import write_world
from homebot.world.model import Location, Object, Person, Pose, Rect, Room, World

CTX = ActionContext()


def _act(b: KinematicBackend, text: str):  # type: ignore[no-untyped-def]
    return b.execute(GroundAction.parse(text), CTX)


# ---- hand-over ----------------------------------------------------------------------
def test_the_hand_over_never_goes_through_a_wall(kejia_home: World) -> None:
    result, backend = run_episode(
        Episode(kejia_home, "Take the orange from the dining table to alex", backend="kinematic")
    )
    b = backend
    assert isinstance(b, KinematicBackend)
    robot_room = kejia_home.room_at(b.body.pose.x, b.body.pose.y)
    if result.status is Status.SUCCESS:
        assert b.holders.get("orange1") == "alex"
        assert robot_room == kejia_home.person("alex").room == "bedroom"
    else:
        assert result.reason


def test_a_hand_over_from_the_next_room_fails_with_the_reason(kejia_home: World) -> None:
    # the robot in the study, alex just across the wall in the bedroom
    w = replace(kejia_home, robot_room="study", robot_pose=Pose(2.2, 0.9, -math.pi / 2))
    b = KinematicBackend(w, seed=0)
    b.attach("orange1")
    b.near = "alex"
    out = _act(b, "give(orange1,alex,gripper)")
    assert out.status is Status.UNREACHABLE
    assert "alex is in bedroom, the robot in study" in out.reason
    assert b.holders.get("orange1") == "robot"


def test_the_place_to_hand_over_is_in_the_persons_room(kejia_home: World) -> None:
    # alex faces the study wall: 1.2 m ahead of them lies in the study
    alex = Person("alex", "bedroom", Pose(2.2, 0.1, math.pi / 2))
    w = replace(kejia_home, people=(kejia_home.person("jamie"), alex))
    pose = KinematicBackend(w, seed=0).body.standoff("alex")
    assert w.room_at(pose.x, pose.y) == "bedroom"
    assert math.hypot(pose.x - 2.2, pose.y - 0.1) <= 1.4


# ---- pickup from another side ---------------------------------------------------------
def _corner_table_world(kejia_home: World) -> World:
    """A kitchen whose table stands against the east wall, an apple in its far corner."""
    room = Room("kitchen", Rect(4.85, 0.0, 9.4, 4.4))
    table = Location("kitchen_table", "table", "kitchen", Rect(8.54, 2.43, 9.35, 3.62), 0.75)
    apple = Object("apple1", "apple", "kitchen_table", size=(0.07, 0.07, 0.08))
    apple = replace(apple, offset=(0.335, -0.395))
    cats = kejia_home.categories
    return World(
        "corner_table", (room,), (), (table,), (apple,), (), "kitchen", Pose(6.0, 2.0, 0.0), cats
    )


def test_a_deep_pickup_succeeds_from_another_side(kejia_home: World) -> None:
    w = _corner_table_world(kejia_home)
    b = KinematicBackend(w, seed=0)
    assert _act(b, "moveTo(kitchen_table,kitchen)").ok
    start = b.body.pose
    out = _act(b, "pickup(apple1,kitchen_table,gripper)")
    assert out.status is Status.SUCCESS, out.reason
    assert b.holders == {"apple1": "robot"}
    moved = [m for m in out.details["base"] if m["phase"] in ("slide", "align")]
    assert moved, out.details["base"]  # it left the side it arrived at
    # from the side it arrived at the apple is 0.74 m deep: beyond the arm
    assert start.x < 8.2 and abs(start.yaw) < 0.15
    assert not physical_problems(w)


def test_an_object_out_of_every_reach_is_reported_and_fails_once(kejia_home: World) -> None:
    # the apple in the middle of a 2 m deep table: no side reaches it
    w = _corner_table_world(kejia_home)
    table = replace(w.locations[0], rect=Rect(6.0, 1.2, 8.4, 3.2))
    apple = replace(w.objects[0], offset=(0.0, 0.0))
    w = replace(w, locations=(table,), objects=(apple,), robot_pose=Pose(5.4, 0.6, 0.0))
    problems = physical_problems(w)
    assert any(p.where == "object apple1" and "out of reach" in p.message for p in problems)
    b = KinematicBackend(w, seed=0)
    assert _act(b, "moveTo(kitchen_table,kitchen)").ok
    out = _act(b, "pickup(apple1,kitchen_table,gripper)")
    assert out.status is Status.UNREACHABLE
    assert "no free base pose" in out.reason


# ---- the unreachable bin -----------------------------------------------------------------
def _with_bin(kejia_home: World) -> World:
    """kejia_home with a bin in the kitchen's south-east corner, 5 cm off both walls."""
    bin_ = Location("bin", "bin", "kitchen", Rect(-5.85, -1.25, -5.55, -0.95), 0.4)
    return replace(kejia_home, locations=kejia_home.locations + (bin_,))


def test_the_unreachable_bin_ends_the_task_after_one_failed_attempt(kejia_home: World) -> None:
    w = _with_bin(kejia_home)
    assert any(p.where == "location bin" for p in physical_problems(w))
    result, _ = run_episode(
        Episode(
            w, "Take the orange from the dining table and put it on the bin", backend="kinematic"
        )
    )
    assert result.status is Status.UNREACHABLE, result.reason
    assert "moveTo(bin,kitchen)" in result.reason and "no place to stand" in result.reason
    tries = [
        e
        for e in result.trace.events
        if e.kind == "action_end" and e.data["action"].startswith("moveTo(bin")
    ]
    assert len(tries) == 1 and tries[0].data["status"] == "unreachable"
    assert any(e.kind == "refused" for e in result.trace.events)


# ---- world check ---------------------------------------------------------------------
def test_a_door_narrower_than_the_robot_is_reported(kejia_home: World) -> None:
    doors = tuple(
        replace(d, rect=Rect(1.375, 2.5, 1.625, 3.1)) if d.name == "study_corridor1" else d
        for d in kejia_home.doors
    )
    w = replace(kejia_home, doors=doors)
    hits = [p for p in physical_problems(w) if p.where == "door study_corridor1"]
    assert hits and hits[0].severity == "error"
    assert "0.60 m wide" in hits[0].message and "widen it" in hits[0].message
    assert "(1.50, 2.80)" in hits[0].message


def test_an_approach_point_in_furniture_is_reported(kejia_home: World) -> None:
    # a crate filling the corridor in front of the study door
    crate = Location("crate", "crate", "corridor1", Rect(0.05, 1.9, 1.0, 3.7), 0.5, False)
    w = replace(kejia_home, locations=kejia_home.locations + (crate,))
    hits = [p for p in physical_problems(w) if p.where == "door study_corridor1"]
    assert hits, physical_problems(w)
    assert hits[0].severity == "error"
    assert "(0.80, 2.80)" in hits[0].message and "in corridor1" in hits[0].message


def test_world_check_cli_strict_makes_warnings_errors(kejia_home: World, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bin.yaml"
    write_world(_with_bin(kejia_home), path)
    assert main(["world", "check", str(path)]) == 0
    out = capsys.readouterr().out
    assert "warning: location bin" in out
    assert main(["world", "check", "--strict", str(path)]) == 1


def test_the_robots_start_in_furniture_is_an_error(kejia_home: World) -> None:
    w = replace(kejia_home, robot_pose=Pose(3.8, 3.6, 0.0))  # against the desk
    hits = [p for p in check_all(w) if p.where == "robot"]
    assert hits and hits[0].severity == "error", check_all(w)


def test_a_door_blocked_by_a_person_moves_the_stop_beside_them(kejia_home: World) -> None:
    # alex stands 0.35 m from the paper's stop beyond the bedroom door, (2.20, -1.60)
    alex = Person("alex", "bedroom", Pose(2.25, -1.95, 0.0))
    w = replace(kejia_home, people=(kejia_home.person("jamie"), alex))
    b = KinematicBackend(replace(w, robot_room="corridor1", robot_pose=Pose(0.75, -1.6, 0.0)))
    out = _act(b, "moveIn(bedroom,corridor1,bedroom_corridor1)")
    assert out.status is Status.SUCCESS, out.reason
    p = b.body.pose
    assert w.room_at(p.x, p.y) == "bedroom"
    assert math.hypot(p.x - 2.25, p.y + 1.95) > 0.7


def test_door_points_keep_the_papers_point_when_free(kejia_home: World) -> None:
    from homebot.nav.standoff import door_passage

    b = KinematicBackend(kejia_home, seed=0).body
    kept = 0
    for door in kejia_home.doors:
        a, other = door.rooms
        paper = door_passage(door, kejia_home.room(a).rect, 0.7)
        points = b._door_points(door, a)
        for p, q in zip(points, paper, strict=True):
            if not b.costmap.is_lethal(q.x, q.y):
                assert p == q
                kept += 1
    assert kept >= 8


# ---- a cup behind a taller box -----------------------------------------------------------
def _cup_behind_box(kejia_home: World, room: Rect) -> World:
    """A table with a cup behind a cereal box, seen from the south (where moveTo stops)."""
    table = Location("table", "table", "kitchen", Rect(6.4, 2.1, 7.6, 2.9), 0.75)
    cup = Object("cup1", "cup", "table", size=(0.08, 0.08, 0.1), offset=(0.0, 0.25))
    box = Object("box1", "bread", "table", size=(0.4, 0.1, 0.45), offset=(0.0, 0.0))
    cats = kejia_home.categories
    start = Pose(7.0, 0.8, math.pi / 2)
    rooms = (Room("kitchen", room),)
    return World("cup", rooms, (), (table,), (cup, box), (), "kitchen", start, cats)


def test_find_looks_from_another_side_for_what_a_taller_object_hides(kejia_home: World) -> None:
    from homebot.sim.lookout import hidden_objects

    w = _cup_behind_box(kejia_home, Rect(4.0, 0.0, 10.0, 5.0))
    b = KinematicBackend(w, seed=0)
    assert _act(b, "moveTo(table,kitchen)").ok
    arrived = b.body.pose
    # from where moveTo stops the box hides the cup; from some other side it does not
    assert hidden_objects(w, "table", [arrived]) == ["cup1"]
    assert not [p for p in physical_problems(w) if "hidden" in p.message]
    out = _act(b, "findObj(cup1,table)")
    assert out.status is Status.SUCCESS, out.reason
    assert out.details["base"][-1]["phase"] == "look_around" and out.details["base"][-1]["ok"]
    assert math.hypot(b.body.pose.x - arrived.x, b.body.pose.y - arrived.y) > 0.5
    assert out.duration > 9.0  # the walk round the table took time
    assert _act(b, "pickup(cup1,table,gripper)").ok


def test_an_object_hidden_from_every_side_is_reported_and_not_found(kejia_home: World) -> None:
    # the table stands in an alcove: walls on three sides, only the south side is free
    w = _cup_behind_box(kejia_home, Rect(6.35, 0.0, 7.65, 2.95))
    hits = [p for p in physical_problems(w) if p.where == "object cup1" and "hidden" in p.message]
    assert hits and hits[0].severity == "warning"
    assert "behind box1" in hits[0].message and "(7.00, 2.75, 0.80)" in hits[0].message
    b = KinematicBackend(w, seed=0)
    assert _act(b, "moveTo(table,kitchen)").ok
    out = _act(b, "findObj(cup1,table)")
    assert out.status is Status.NOT_FOUND
    assert "base" not in out.details  # no other side to look from
