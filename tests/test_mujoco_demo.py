"""The paper's demo on the MuJoCo backend, and the executive replanning round a door."""

from __future__ import annotations

import math
from typing import Any

import pytest

pytest.importorskip("mujoco")

from homebot.session import DEMO_COMMAND, Episode, run_episode  # noqa: E402
from homebot.sim.faults import DoorEvent, Faults  # noqa: E402
from homebot.world.model import DoorState, World  # noqa: E402

TABLE3 = [
    "moveIn(corridor1,study,study_corridor1)",
    "moveIn(living_room,corridor1,living_room_corridor1)",
    "moveIn(kitchen,living_room,living_room_kitchen)",
    "moveTo(kitchen_table,kitchen)",
    "findObj(o_a3_1,kitchen_table)",
    "pickup(o_a3_1,kitchen_table,gripper)",
    "moveIn(living_room,kitchen,living_room_kitchen)",
    "moveIn(corridor1,living_room,living_room_corridor1)",
    "moveIn(study,corridor1,study_corridor1)",
    "moveTo(jamie,study)",
    "give(o_a3_1,jamie,gripper)",
]
TABLE4 = [
    "moveTo(cupboard,kitchen)",
    "findObj(o_a3_1,cupboard)",
    "pickup(o_a3_1,cupboard,gripper)",
    *TABLE3[6:],
]


@pytest.fixture(scope="module")
def demo(kejia_home: World) -> tuple[Any, Any, int]:
    from homebot.sim.mujoco import camera3d

    looks = {"n": 0}
    real = camera3d.Camera3D.frame

    def counted(self: Any, cam: Any) -> Any:
        looks["n"] += 1
        return real(self, cam)

    camera3d.Camera3D.frame = counted  # type: ignore[method-assign]
    try:
        result, backend = run_episode(
            Episode(world=kejia_home, command=DEMO_COMMAND, backend="mujoco")
        )
    finally:
        camera3d.Camera3D.frame = real  # type: ignore[method-assign]
    return result, backend, looks["n"]


@pytest.mark.slow
def test_demo_plans_table3_then_table4(demo: tuple[Any, Any, int]) -> None:
    result, _, _ = demo
    assert result.status == "success"
    plans = [e for e in result.trace.to_json()["events"] if e["kind"] == "plan"]
    assert plans[0]["actions"] == TABLE3
    assert plans[1]["actions"] == TABLE4
    assert len(plans) == 2


@pytest.mark.slow
def test_demo_ends_with_the_beer_in_jamies_hand(demo: tuple[Any, Any, int]) -> None:
    _, b, looks = demo
    assert b.plant.holder_of("beer1") == "jamie"
    x, y, z = b.plant.object_position("beer1")
    # jamie's hand region: the site 0.35 m in front of them at 1 m, give or take a hand's reach
    mj = b.plant.mj
    hand = b.plant.data.site_xpos[mj.mj_name2id(b.plant.model, mj.mjtObj.mjOBJ_SITE, "hand:jamie")]
    assert math.dist((x, y, z), tuple(hand)) < 0.3
    assert 0.7 < z < 1.3
    jamie = b.truth.person("jamie").pose
    assert 0.15 < math.hypot(x - jamie.x, y - jamie.y) < 0.8
    # the beer was found by rendering: frames were rendered, and findObj reported it
    assert looks >= 3 and b.camera.frames == looks
    assert b.missed_grasps == []


@pytest.mark.parametrize("backend", ["mujoco", "kinematic"])
def test_a_door_closed_on_the_way_makes_the_executive_replan(
    kejia_home: World, backend: str
) -> None:
    faults = Faults(door_events=(DoorEvent(3.0, "study_corridor1", DoorState.CLOSED),))
    ep = Episode(world=kejia_home, command="go to the corridor1", backend=backend, faults=faults)
    result, b = run_episode(ep)
    events = result.trace.to_json()["events"]
    ends = [e for e in events if e["kind"] == "action_end"]
    assert ends[0]["status"] == "blocked" and "study_corridor1" in ends[0]["reason"]
    assert any(e["kind"] == "replan" for e in events)
    # the new plan opens the door the laser saw closed, then drives through (the opened
    # leaf leaves the costmap: the way is free again)
    assert any(e["action"].startswith("open(study_corridor1") for e in ends)
    assert result.status == "success"
    assert b.truth.room_at(b.body.pose.x, b.body.pose.y) == "corridor1"
