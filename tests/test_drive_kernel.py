"""The compiled control loop drives exactly as the Python reference loop.

Each scenario runs twice from the same seed — ``NavConfig(compiled=False)`` (the
readable loop in :mod:`homebot.nav.drive`) and the compiled kernel
(:mod:`homebot.nav.drive_kernel`) — and everything a drive returns or leaves
behind must agree: status, reason, every trajectory sample, doors seen,
re-plans, the body's pose, speeds and clock, the laser marks and how much was cast.
The scenarios reach every exit of the kernel: success, timeout, scheduled
events (a door closing, a person appearing), a door seen closed, re-planning
when laser marks cross the path and when stuck, re-planning around a stall (a
way round, and none), blocked, collisions with a
person and with a door shut on the robot, and a full trajectory buffer.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
from tests.test_nav_recovery import DOGLEG_GOAL, dogleg

from homebot.body.result import NavResult
from homebot.nav import drive_compiled
from homebot.outcome import Status
from homebot.sim.body import KinematicBody, NavConfig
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

Drive = Callable[[KinematicBody], list[NavResult]]


def _corridor() -> World:
    cats = CategoryTree((Category("object", None),))
    return World(
        "corridor", (Room("corridor", Rect(0.0, 0.0, 8.0, 3.0)),), (), (), (), (), "corridor",
        Pose(0.8, 1.5, 0.0), cats,
    )  # fmt: skip


def _legs(b: KinematicBody) -> list[NavResult]:
    legs = [
        ("study_corridor1", "study", "corridor1"),
        ("living_room_corridor1", "corridor1", "living_room"),
        ("living_room_kitchen", "living_room", "kitchen"),
    ]
    out = [b.move_in(d, a, c) for d, a, c in legs]
    out.append(b.go_to(b.standoff("kitchen_table")))
    return out


def _door_closes(b: KinematicBody) -> list[NavResult]:
    b.schedule(5.0, lambda bb: bb.set_door("living_room_kitchen", DoorState.CLOSED))
    first = b.go_to(b.standoff("kitchen_table"))
    # and on to the kitchen another way (or blocked again): the learned door stays shut
    return [first, b.go_to(b.standoff("dining_table"))]


def _person(b: KinematicBody) -> list[NavResult]:
    b.set_person("sam", 4.0, 1.4)
    return [b.go_to(Pose(7.2, 1.5, 0.0))]


def _person_walks_in(b: KinematicBody) -> list[NavResult]:
    b.schedule(3.0, lambda bb: bb.set_person("sam", 5.0, 1.5))
    b.schedule(9.0, lambda bb: bb.remove_person("sam"))
    return [b.go_to(Pose(7.2, 1.5, 0.0))]


def _person_steps_in_front(b: KinematicBody) -> list[NavResult]:
    # too close to stop for: braking, stuck, a re-plan, and the robot runs into them
    b.schedule(2.0, lambda bb: bb.set_person("amy", bb.pose.x + 0.7, bb.pose.y))
    return [b.go_to(Pose(7.2, 1.5, 0.0))]


def _far_door_closes(b: KinematicBody) -> list[NavResult]:
    # seen closed by the laser across the corridor (its leaf covered): blocked
    b.schedule(0.5, lambda bb: bb.set_door("living_room_corridor1", DoorState.CLOSED))
    return _legs(b)


def _door_shuts_on_robot(b: KinematicBody) -> list[NavResult]:
    # shut while the robot stands in the doorway: the footprint hits the leaf
    b.schedule(8.5, lambda bb: bb.set_door("study_corridor1", DoorState.CLOSED))
    return [b.move_in("study_corridor1", "study", "corridor1")]


def _ghost(b: KinematicBody) -> list[NavResult]:
    b.schedule(2.0, lambda bb: bb.set_person("ghost", bb.pose.x + 0.3, bb.pose.y))
    return [b.go_to(Pose(7.2, 1.5, 0.0))]


def _walled_in(b: KinematicBody) -> list[NavResult]:
    # a wall of people across the corridor: no way round
    for k, y in enumerate(np.arange(0.25, 3.0, 0.45)):
        b.set_person(f"p{k}", 5.5, float(y))
    return [b.go_to(Pose(7.2, 1.5, 0.0))]


def _timeout(b: KinematicBody) -> list[NavResult]:
    return [b.go_to(b.standoff("kitchen_table"), timeout=3.0)]


def _stall(b: KinematicBody) -> list[NavResult]:
    # stuck in a bend too tight to turn in: re-planned round it (or blocked, walled in)
    return [b.go_to(DOGLEG_GOAL)]


SCENARIOS: dict[str, tuple[str, Drive, Status]] = {
    "legs": ("kejia_home", _legs, Status.SUCCESS),
    "door_closes": ("kejia_home", _door_closes, Status.BLOCKED),
    "person": ("corridor", _person, Status.SUCCESS),
    "person_walks_in": ("corridor", _person_walks_in, Status.SUCCESS),
    "ghost": ("corridor", _ghost, Status.EXECUTION_FAILED),
    "person_steps_in_front": ("corridor", _person_steps_in_front, Status.EXECUTION_FAILED),
    "far_door_closes": ("kejia_home", _far_door_closes, Status.BLOCKED),
    "door_shuts_on_robot": ("kejia_home", _door_shuts_on_robot, Status.EXECUTION_FAILED),
    "walled_in": ("corridor", _walled_in, Status.BLOCKED),
    "timeout": ("kejia_home", _timeout, Status.TIMEOUT),
    "stall_way_round": ("dogleg", _stall, Status.SUCCESS),
    "stall_no_way": ("dogleg_closed", _stall, Status.BLOCKED),
}


@pytest.fixture(params=[2048, 16], ids=["buffer2048", "buffer16"])
def traj_rows(request: pytest.FixtureRequest, monkeypatch: pytest.MonkeyPatch) -> int:
    """The kernel's trajectory buffer: its default, and so small it fills many times."""
    monkeypatch.setattr(drive_compiled, "_TRAJ_ROWS", request.param)
    return int(request.param)


def _run(world: World, drive: Drive, compiled: bool) -> tuple[KinematicBody, list[NavResult]]:
    b = KinematicBody(world, np.random.default_rng(7), config=NavConfig(compiled=compiled))
    return b, drive(b)


@pytest.fixture(scope="module")
def worlds() -> dict[str, World]:
    return {
        "kejia_home": load_world("kejia_home"),
        "corridor": _corridor(),
        "dogleg": dogleg(),
        "dogleg_closed": dogleg(way_round=False),
    }


@pytest.mark.parametrize("name", sorted(SCENARIOS))
def test_compiled_loop_equals_the_python_loop(
    name: str, worlds: dict[str, World], traj_rows: int
) -> None:
    world_name, drive, first_status = SCENARIOS[name]
    ref_body, ref = _run(worlds[world_name], drive, compiled=False)
    fast_body, fast = _run(worlds[world_name], drive, compiled=True)
    statuses = [r.status for r in ref]
    assert first_status in statuses, [r.reason for r in ref]
    assert len(fast) == len(ref)
    for a, b in zip(ref, fast, strict=True):
        assert (b.status, b.reason, b.door) == (a.status, a.reason, a.door)
        assert b.trajectory == a.trajectory
        assert b.doors == a.doors
        assert b.replans == a.replans
        assert b.distance == pytest.approx(a.distance, abs=1e-9)
        assert b.duration == a.duration
        assert b.scan == a.scan
    assert (fast_body.pose, fast_body.v, fast_body.w) == (ref_body.pose, ref_body.v, ref_body.w)
    assert fast_body.clock.steps == ref_body.clock.steps
    assert fast_body.odometer == pytest.approx(ref_body.odometer, abs=1e-9)
    assert fast_body.doors_seen == ref_body.doors_seen
    np.testing.assert_array_equal(fast_body.costmap.marks, ref_body.costmap.marks)
    np.testing.assert_array_equal(fast_body.costmap.mark_points, ref_body.costmap.mark_points)
    assert (fast_body.laser.casts, fast_body.laser.beams_cast) == (
        ref_body.laser.casts,
        ref_body.laser.beams_cast,
    )
    # the same draws from the generator: the next number is the same
    assert fast_body.rng.random() == ref_body.rng.random()


def test_rotated_grids_and_paced_clocks_use_the_python_loop() -> None:
    from homebot.nav.drive_compiled import can_run_compiled

    b = KinematicBody(_corridor(), np.random.default_rng(0))
    assert can_run_compiled(b)
    b.clock.real_time = True
    assert not can_run_compiled(b)
    slow = KinematicBody(_corridor(), np.random.default_rng(0), config=NavConfig(compiled=False))
    assert not can_run_compiled(slow)
