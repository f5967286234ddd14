"""Hands and eyes in the kinematic backend: pickup, putdown, give, findObj, findPerson."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import pytest

from homebot.cli import main
from homebot.errors import InputError
from homebot.knowledge.observations import ObjectHeld, ObjectPlaced, ObjectSeen, PersonSeen
from homebot.outcome import Outcome, Status
from homebot.planning.plan import GroundAction
from homebot.session import Episode, run_episode
from homebot.sim.backend import ActionContext
from homebot.sim.faults import DoorEvent, Faults
from homebot.sim.kinematic import KinematicBackend
from homebot.skills import SKILLS
from homebot.skills.geometry import object_point
from homebot.world.model import DoorState, Object, World

CTX = ActionContext()
PAPER_PLANS = [
    [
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
    ],
    [
        "moveTo(cupboard,kitchen)",
        "findObj(o_a3_1,cupboard)",
        "pickup(o_a3_1,cupboard,gripper)",
        "moveIn(living_room,kitchen,living_room_kitchen)",
        "moveIn(corridor1,living_room,living_room_corridor1)",
        "moveIn(study,corridor1,study_corridor1)",
        "moveTo(jamie,study)",
        "give(o_a3_1,jamie,gripper)",
    ],
]


def act(b: KinematicBackend, text: str) -> Outcome:
    return b.execute(GroundAction.parse(text), CTX)


def at_location(world: World, loc: str, objects: tuple[Object, ...] | None = None) -> World:
    """``world`` with the robot standing at ``loc``'s standoff (and maybe other objects)."""
    w = world if objects is None else replace(world, objects=objects)
    pose = KinematicBackend(w, seed=0).body.standoff(loc)
    return replace(w, robot_pose=pose, robot_room=w.location(loc).room)


def near_edge(world: World, loc: str) -> tuple[float, float]:
    """An offset 0.15 m in from the edge of ``loc`` that faces its standoff."""
    r = world.location(loc).rect
    pose = KinematicBackend(world, seed=0).body.standoff(loc)
    cx, cy = r.center
    ux, uy = round(math.cos(pose.yaw)), round(math.sin(pose.yaw))  # standoffs face a side
    half = r.width / 2 if ux else r.depth / 2
    return (-ux * (half - 0.15), -uy * (half - 0.15))


def placement_surfaces(world: World) -> list[str]:
    return [loc.name for loc in world.locations if loc.placement]


def test_every_placement_surface_can_be_reached_for_pickup_and_putdown(
    kejia_home: World,
) -> None:
    reached = []
    for loc in placement_surfaces(kejia_home):
        location = kejia_home.location(loc)
        offset = near_edge(kejia_home, loc)
        probe = Object("probe", "cup", loc, (0.07, 0.07, 0.12), offset)
        others = tuple(o for o in kejia_home.objects if o.location != loc)
        b = KinematicBackend(at_location(kejia_home, loc, (*others, probe)), seed=0)
        assert act(b, f"moveTo({loc},{location.room})").ok
        was = object_point(b.truth, b.truth.object("probe"))
        up = act(b, f"pickup(probe,{loc},gripper)")
        if location.height + 0.06 > 1.6:  # above the highest wrist height: honest unreachable
            assert up.status is Status.UNREACHABLE, (loc, up.reason)
            assert "highest wrist height" in up.reason
            assert "probe" not in b.holders
            continue
        assert up.status is Status.SUCCESS, (loc, up.reason)
        assert b.holders == {"probe": "robot"}
        assert "probe" not in {o.name for o in b.truth.objects}
        assert any(isinstance(o, ObjectHeld) and o.obj == "probe" for o in up.observations)
        # the hand closed where the object stood, and the object now moves with the hand
        assert up.details["object"]["grasped_at"] == pytest.approx(was, abs=2e-3)
        assert b.object_pose("probe") == pytest.approx(b.upper.hand(b.body.pose, b.spec), abs=1e-9)
        traj = up.details["motion"]["trajectory"]
        assert {"arm_shoulder", "arm_elbow", "left_finger_joint"} <= set(traj["joints"])
        if location.height < 0.7:  # low surfaces need the elevator down
            assert "elevator_joint" in traj["joints"]
        assert up.duration == pytest.approx(traj["t"][-1] - traj["t"][0], abs=5.0)
        down = act(b, f"putdown(probe,{loc},gripper)")
        assert down.status is Status.SUCCESS, (loc, down.reason)
        assert b.holders == {} and any(isinstance(o, ObjectPlaced) for o in down.observations)
        placed = b.truth.object("probe")
        assert placed.location == loc
        # it stands where the hand let go, inside the surface, clear of the others there
        assert list(placed.offset) == pytest.approx(down.details["object"]["offset"], abs=1e-4)
        x, y, _ = object_point(b.truth, placed)
        assert location.rect.contains(x, y, margin=-0.035)
        for o in b.truth.objects_on(loc):
            if o.name != "probe":
                ox, oy, _ = object_point(b.truth, o)
                assert abs(x - ox) > 0.07 or abs(y - oy) > 0.07
        reached.append(loc)
    assert len(reached) == len(placement_surfaces(kejia_home)) - 2  # all but the 1.8 m ones


def test_a_plate_is_too_wide_for_the_gripper(kejia_home: World) -> None:
    b = KinematicBackend(at_location(kejia_home, "dining_table"), seed=0)
    assert act(b, "moveTo(dining_table,dining_room)").ok
    out = act(b, "pickup(plate1,dining_table,gripper)")
    assert out.status is Status.EXECUTION_FAILED
    assert "grasp failed" in out.reason and "0.220 m wide" in out.reason
    assert b.holders == {} and b.truth.object("plate1").location == "dining_table"
    assert out.duration > 0.0  # it looked before it gave up
    # the bread next to it is only 0.12 m across its narrow side: that one fits
    assert act(b, "pickup(bread1,dining_table,gripper)").ok


def test_juice_on_the_refrigerator_is_honestly_unreachable(kejia_home: World) -> None:
    b = KinematicBackend(at_location(kejia_home, "refrigerator"), seed=0)
    assert act(b, "moveTo(refrigerator,kitchen)").ok
    look = act(b, "findObj(juice1,refrigerator)")
    assert look.status is Status.NOT_FOUND and "cannot see the top" in look.reason
    assert "1.80 m high" in look.reason
    out = act(b, "pickup(juice1,refrigerator,gripper)")
    assert out.status is Status.UNREACHABLE and "highest wrist height" in out.reason


def test_bad_putdowns_are_outcomes(kejia_home: World) -> None:
    b = KinematicBackend(at_location(kejia_home, "kitchen_table"), seed=0)
    assert act(b, "moveTo(kitchen_table,kitchen)").ok
    out = act(b, "putdown(cup1,kitchen_table,gripper)")
    assert out.status is Status.PRECONDITION_FAILED and "does not hold" in out.reason
    assert act(b, "pickup(cup1,kitchen_table,gripper)").ok
    assert act(b, "moveTo(oven,kitchen)").ok
    out = act(b, "putdown(cup1,oven,gripper)")
    assert out.status is Status.PRECONDITION_FAILED and "nothing can be put on oven" in out.reason
    assert b.holders == {"cup1": "robot"}


def test_a_full_surface_has_no_free_spot(kejia_home: World) -> None:
    # the sink's top is covered by one big tray: a held cup has nowhere to go
    sink = kejia_home.location("sink")
    tray = Object("tray", "plate", "sink", (sink.rect.width, sink.rect.depth, 0.02))
    cup = Object("cup9", "cup", "sink", (0.07, 0.07, 0.1), (0.1, 0.1))
    world = at_location(kejia_home, "sink", (*kejia_home.objects, cup))
    b = KinematicBackend(world, seed=0)
    assert act(b, "moveTo(sink,bathroom)").ok
    assert act(b, "pickup(cup9,sink,gripper)").ok
    b._world = replace(b._world, objects=(*b._world.objects, tray))
    out = act(b, "putdown(cup9,sink,gripper)")
    assert out.status is Status.EXECUTION_FAILED and "no free spot on sink" in out.reason
    assert b.holders == {"cup9": "robot"}


@pytest.mark.slow
def test_non_finite_object_positions_end_in_a_clear_outcome(kejia_home: World) -> None:
    objs = tuple(
        replace(o, offset=(math.nan, 0.0)) if o.name == "beer1" else o for o in kejia_home.objects
    )
    ep = Episode(
        replace(kejia_home, objects=objs),
        "Bring a beer from the kitchen for me",
        backend="kinematic",
        seed=0,
    )
    result, backend = run_episode(ep)  # no exception escapes the executive
    assert result.status is not Status.SUCCESS and result.reason
    assert "beer1" not in backend.holders  # type: ignore[attr-defined]


def test_find_person_points_the_camera(kejia_home: World) -> None:
    b = KinematicBackend(kejia_home, seed=0)
    out = act(b, "findPerson(jamie,bookshelf)")
    assert out.status is Status.SUCCESS, out.reason
    assert any(isinstance(o, PersonSeen) and o.person == "jamie" for o in out.observations)
    assert "neck_pan_joint" in out.details["motion"]["trajectory"]["joints"]
    out = act(b, "findPerson(alex,bookshelf)")
    assert out.status is Status.NOT_FOUND and out.duration > 1.0


def test_demo_beer_travels_in_the_gripper_to_jamie(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["demo", "--backend", "kinematic", "--json"]) == 0
    trace = json.loads(capsys.readouterr().out)
    assert trace["outcome"]["status"] == "success"
    assert trace["plans"] == PAPER_PLANS
    ends = [e for e in trace["events"] if e["kind"] == "action_end"]
    finds = [e for e in ends if e["action"].startswith("findObj")]
    assert [e["status"] for e in finds] == ["not_found", "success"]
    assert finds[0]["reason"] == "no beer seen on kitchen_table"
    for e in finds:  # the camera was pointed: the neck moved, then it looked
        assert {"neck_pan_joint", "neck_tilt_joint"} <= set(
            e["details"]["motion"]["trajectory"]["joints"]
        )
    assert finds[1]["details"]["bound"] == "beer1"
    pick = next(e for e in ends if e["action"].startswith("pickup"))
    beer = pick["details"]["object"]
    assert beer["name"] == "beer1" and beer["grasped_at"] == pytest.approx(beer["was"], abs=2e-3)
    carried = [e["details"]["held"]["beer1"] for e in ends if "held" in e.get("details", {})]
    assert len(carried) == 4  # three doors and the walk to jamie, with the beer in hand
    xs = [p[0] for p in carried]
    assert xs == sorted(xs)  # from the kitchen (west) to the study (east)
    give = ends[-1]
    assert give["action"] == "give(o_a3_1,jamie,gripper)" and give["status"] == "success"
    released = give["details"]["object"]["released_at"]
    assert math.dist(released[:2], (4.3, 1.5)) < 1.0  # in front of jamie
    assert "please take the beer" in give["details"]["said"]


@pytest.mark.slow
def test_misses_are_overcome_by_looking_again(kejia_home: World) -> None:
    looked_again = 0
    for seed in range(8):
        ep = Episode(
            kejia_home,
            "Bring a beer from the kitchen for me",
            backend="kinematic",
            seed=seed,
            faults=Faults(miss_prob=0.3),
        )
        result, backend = run_episode(ep)
        assert result.status is Status.SUCCESS, (seed, result.reason)
        assert backend.holders == {"beer1": "jamie"}  # type: ignore[attr-defined]
        finds = [
            e.data["action"]
            for e in result.trace.events
            if e.kind == "action_end" and e.data["action"].startswith("findObj")
        ]
        if len(finds) > 2:  # a place was searched more than once
            looked_again += 1
            break
    assert looked_again == 1


def test_object_seen_poses_come_from_the_camera(kejia_home: World) -> None:
    b = KinematicBackend(at_location(kejia_home, "kitchen_table"), seed=0)
    assert act(b, "moveTo(kitchen_table,kitchen)").ok
    out = act(b, "findObj(cup1,kitchen_table)")
    seen = {o.obj: o.pose for o in out.observations if isinstance(o, ObjectSeen)}
    cup = kejia_home.object("cup1")
    assert seen["cup1"] == pytest.approx(object_point(kejia_home, cup))
    phases = out.details["motion"]["phases"]
    assert [p["phase"] for p in phases] == ["look", "observe"]
    assert out.duration == pytest.approx(phases[-1]["t1"] - phases[0]["t0"], abs=1e-3)
    assert b.time == pytest.approx(phases[-1]["t1"], abs=1e-3)


def test_every_bundled_object_is_picked_and_put_back_or_refused_honestly(
    kejia_home: World,
) -> None:
    refused = {}
    for o in kejia_home.objects:
        room = kejia_home.location(o.location).room
        b = KinematicBackend(at_location(kejia_home, o.location), seed=0)
        assert act(b, f"moveTo({o.location},{room})").ok
        up = act(b, f"pickup({o.name},{o.location},gripper)")
        if not up.ok:
            refused[o.name] = up.status
            continue
        down = act(b, f"putdown({o.name},{o.location},gripper)")
        assert down.ok, (o.name, down.reason)
        assert b.truth.object(o.name).location == o.location
    assert refused == {"juice1": Status.UNREACHABLE, "plate1": Status.EXECUTION_FAILED}


def test_same_seed_same_manipulation(kejia_home: World) -> None:
    def run() -> list[object]:
        b = KinematicBackend(
            at_location(kejia_home, "cupboard"), seed=5, faults=Faults(miss_prob=0.3)
        )
        outs = [
            act(b, s)
            for s in (
                "moveTo(cupboard,kitchen)",
                "pickup(beer1,cupboard,gripper)",
                "putdown(beer1,cupboard,gripper)",
            )
        ]
        return [(o.status, o.reason, o.duration, json.dumps(o.details)) for o in outs]

    assert run() == run()


def test_every_registered_skill_runs_and_the_person_ends_up_holding(kejia_home: World) -> None:
    b = KinematicBackend(at_location(kejia_home, "desk"), seed=0)
    steps = [
        "moveTo(desk,study)",
        "pickup(water1,desk,gripper)",
        "putdown(water1,desk,gripper)",
        "pickup(water1,desk,gripper)",
        "give(water1,jamie,gripper)",  # not near jamie yet
        "moveTo(jamie,study)",
        "give(water1,jamie,gripper)",
    ]
    used = set()
    outs = [act(b, s) for s in steps]
    assert outs[4].status is Status.PRECONDITION_FAILED and "not near jamie" in outs[4].reason
    for text, out in zip(steps, outs, strict=True):
        name = text.split("(")[0]
        if out is outs[4]:
            continue
        assert out.ok, (text, out.reason)
        if name in SKILLS:
            used.add(name)
            assert out.details["motion"]["phases"]
    assert used == set(SKILLS)
    assert b.holders == {"water1": "jamie"}
    jamie = kejia_home.person("jamie").pose
    assert b.object_pose("water1") == pytest.approx((jamie.x, jamie.y, 1.0))
    released = outs[-1].details["object"]["released_at"]
    stand = b.body.pose
    # the hand was held out between the robot and jamie, at the handover height
    assert math.dist(released[:2], (jamie.x, jamie.y)) < math.dist(
        (stand.x, stand.y), (jamie.x, jamie.y)
    )
    assert released[2] == pytest.approx(1.0, abs=1e-3)
    phases = [p["phase"] for p in outs[-1].details["motion"]["phases"]]
    assert phases.index("announce") < phases.index("release") < phases.index("tuck")
    assert b.upper.gripper.attached is None


def test_putting_a_cup_on_the_tea_table_end_to_end(kejia_home: World) -> None:
    ep = Episode(kejia_home, "Put the cup on the tea table", backend="kinematic", seed=0)
    result, backend = run_episode(ep)
    assert result.status is Status.SUCCESS, result.reason
    truth = backend.truth
    cup = truth.object("cup1")
    assert cup.location == "tea_table" and cup.offset != (0.0, 0.0)
    x, y, _ = object_point(truth, cup)
    for other in truth.objects_on("tea_table"):
        if other.name != "cup1":  # clear of the biscuits and the chips
            ox, oy, _ = object_point(truth, other)
            assert (
                abs(x - ox) >= (cup.size[0] + other.size[0]) / 2
                or abs(y - oy) >= (cup.size[1] + other.size[1]) / 2
            )


def test_a_putdown_on_the_oven_is_refused_with_a_hint(kejia_home: World) -> None:
    with pytest.raises(InputError, match="nothing can be put on oven"):
        run_episode(Episode(kejia_home, "Put the cup on the oven", backend="kinematic"))


def test_a_door_closes_while_the_arm_works(kejia_home: World) -> None:
    world = at_location(kejia_home, "cupboard")
    b = KinematicBackend(world, seed=0)
    assert act(b, "moveTo(cupboard,kitchen)").ok
    t = b.time
    event = DoorEvent(t + 5.0, "living_room_kitchen", DoorState.CLOSED)
    b = KinematicBackend(world, seed=0, faults=Faults(door_events=(event,)))
    assert act(b, "moveTo(cupboard,kitchen)").ok
    assert b.truth.door("living_room_kitchen").state is DoorState.OPEN
    out = act(b, "pickup(beer1,cupboard,gripper)")
    assert out.ok and out.duration > 5.0
    assert b.truth.door("living_room_kitchen").state is DoorState.CLOSED  # at its time
