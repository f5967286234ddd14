"""The kinematic backend: the Backend protocol driven by the 2D body, laser and camera."""

from __future__ import annotations

import json

import pytest

from homebot.knowledge.observations import DoorObserved, LocationSearched, ObjectSeen, RobotAt
from homebot.outcome import Status
from homebot.planning.plan import GroundAction
from homebot.session import Episode, run_episode
from homebot.sim.backend import ActionContext, Backend
from homebot.sim.faults import DoorEvent, Faults
from homebot.sim.kinematic import KinematicBackend
from homebot.world.io import load_world
from homebot.world.model import DoorState, World

CTX = ActionContext()


@pytest.fixture(scope="module")
def home() -> World:
    return load_world("kejia_home")


def act(b: KinematicBackend, text: str, ctx: ActionContext = CTX):  # type: ignore[no-untyped-def]
    return b.execute(GroundAction.parse(text), ctx)


def test_is_a_backend_and_drives_for_real(home: World) -> None:
    b = KinematicBackend(home, seed=0)
    assert isinstance(b, Backend) and b.name == "kinematic"
    out = act(b, "moveIn(corridor1,study,study_corridor1)")
    assert out.status is Status.SUCCESS, out.reason
    assert b.time == pytest.approx(out.duration) and out.duration > 3.0
    assert home.room_at(*b.pos) == "corridor1"
    assert any(isinstance(o, RobotAt) and o.room == "corridor1" for o in out.observations)
    assert any(
        isinstance(o, DoorObserved) and o.door == "study_corridor1" and o.state is DoorState.OPEN
        for o in out.observations
    )
    assert out.details["distance"] > 1.0 and out.details["trajectory"]
    json.dumps(b.snapshot())
    # wrong room: a precondition failure, no time spent driving
    t = b.time
    out = act(b, "moveIn(kitchen,living_room,living_room_kitchen)")
    assert out.status is Status.PRECONDITION_FAILED and b.time == t


def test_find_object_uses_the_camera_from_where_the_robot_stands(home: World) -> None:
    b = KinematicBackend(home, seed=0)
    for step in (
        "moveIn(corridor1,study,study_corridor1)",
        "moveIn(living_room,corridor1,living_room_corridor1)",
        "moveIn(kitchen,living_room,living_room_kitchen)",
        "moveTo(kitchen_table,kitchen)",
    ):
        assert act(b, step).ok, step
    out = act(b, "findObj(cup1,kitchen_table)")
    assert out.status is Status.SUCCESS and out.details["bound"] == "cup1"
    seen = {o.obj for o in out.observations if isinstance(o, ObjectSeen)}
    assert seen == {o.name for o in home.objects_on("kitchen_table")}
    searched = [o for o in out.observations if isinstance(o, LocationSearched)]
    assert searched and searched[0].location == "kitchen_table"
    out = act(b, "findObj(beer1,kitchen_table)")
    assert out.status is Status.NOT_FOUND
    t = b.time
    pick = act(b, "pickup(cup1,kitchen_table,gripper)")
    assert pick.ok
    assert pick.duration > 0 and b.time == pytest.approx(t + pick.duration)


def test_door_closing_mid_drive_blocks_with_the_door_observed(home: World) -> None:
    faults = Faults(door_events=(DoorEvent(2.0, "living_room_kitchen", DoorState.CLOSED),))
    b = KinematicBackend(home, seed=0, faults=faults)
    assert act(b, "moveIn(corridor1,study,study_corridor1)").ok
    assert act(b, "moveIn(living_room,corridor1,living_room_corridor1)").ok
    out = act(b, "moveIn(kitchen,living_room,living_room_kitchen)")
    assert out.status is Status.BLOCKED and "living_room_kitchen" in out.reason
    doors = [o for o in out.observations if isinstance(o, DoorObserved)]
    assert doors and doors[0].door == "living_room_kitchen" and doors[0].state is DoorState.CLOSED
    assert b.room == "living_room" and b.truth.door("living_room_kitchen").state is DoorState.CLOSED


def test_the_papers_demo_runs_and_is_deterministic(home: World) -> None:
    ep = Episode(home, "Bring a beer from the kitchen for me", backend="kinematic", seed=3)
    first, backend = run_episode(ep)
    assert first.status is Status.SUCCESS, first.reason
    assert backend.truth is not None
    trace = first.trace.to_json()
    assert trace["metrics"]["distance"] > 20.0
    assert trace["plans"][0][0] == "moveIn(corridor1,study,study_corridor1)"
    second, _ = run_episode(ep)
    assert _sim_only(second.trace.to_json()["events"]) == _sim_only(trace["events"])


def _sim_only(events: list[dict[str, object]]) -> str:
    """The events without wall-clock figures (planning times differ run to run)."""
    return json.dumps([{k: v for k, v in e.items() if k != "planning_time"} for e in events])
