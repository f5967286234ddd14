"""The MuJoCo backend's physics and sensors: resting objects, grasps, doors, laser, camera."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("mujoco")

from homebot.knowledge.observations import ObjectSeen  # noqa: E402
from homebot.outcome import Status  # noqa: E402
from homebot.planning.plan import GroundAction  # noqa: E402
from homebot.sim.backend import ActionContext  # noqa: E402
from homebot.sim.laser import Laser  # noqa: E402
from homebot.sim.mujoco.backend3d import MujocoBackend  # noqa: E402
from homebot.sim.mujoco.camera3d import MIN_PIXELS  # noqa: E402
from homebot.skills.perceive import look_at_location  # noqa: E402
from homebot.world.model import DoorState, Object, Pose, World  # noqa: E402


def _resting(b: MujocoBackend, name: str, location: str) -> bool:
    x, y, z = b.plant.object_position(name)
    loc = b.truth.location(location)
    o = next(o for o in b.scene.world.objects if o.name == name)
    return loc.rect.contains(x, y) and abs(z - (loc.height + o.size[2] / 2.0)) < 0.01


def test_objects_settle_on_their_tables_and_stay(kejia_home: World) -> None:
    b = MujocoBackend(kejia_home)
    start = {o.name: b.plant.object_position(o.name) for o in kejia_home.objects}
    b.advance_to(3.0)
    for o in kejia_home.objects:
        now = b.plant.object_position(o.name)
        assert math.dist(now, start[o.name]) < 0.005, o.name
        assert b.plant.object_speed(o.name) < 1e-3, o.name
        assert _resting(b, o.name, o.location), o.name
        assert b.resting_on(o.name) == o.location


def test_laser_agrees_with_the_2d_laser_within_a_cell(kejia_home: World) -> None:
    b = MujocoBackend(kejia_home)
    flat = Laser(b.spec.laser, b.body.truth_grid)
    rng = np.random.default_rng(3)
    poses = [kejia_home.robot_pose]
    while len(poses) < 12:  # random free poses all over the home
        x, y = rng.uniform(-8.3, 5.3), rng.uniform(-3.8, 4.2)
        if b.body.truth_grid.is_free(x, y) and not b.body.costmap.is_lethal(x, y):
            poses.append(Pose(float(x), float(y), float(rng.uniform(-math.pi, math.pi))))
    for pose in poses:
        r3 = b.body.laser.scan(pose).true_ranges
        r2 = flat.scan(pose, people=b.body.people_circles()).true_ranges
        assert np.abs(r3 - r2).max() <= b.body.resolution, pose
    # and it is really the 3D scene that answers: a closed door's leaf is seen
    assert b.body.laser.casts > 0


def _at_cupboard(world: World, **kw: object) -> MujocoBackend:
    b = MujocoBackend(world, **kw)  # type: ignore[arg-type]
    goal = b.body.standoff("cupboard")
    b.place_robot(goal, "kitchen", "cupboard")
    return b


def test_the_rendered_camera_finds_the_beer_and_not_behind_a_box(kejia_home: World) -> None:
    b = _at_cupboard(kejia_home)
    out = b.execute(GroundAction("findObj", ("beer1", "cupboard")), ActionContext())
    assert out.status is Status.SUCCESS
    seen = [o for o in out.observations if isinstance(o, ObjectSeen)]
    assert "beer1" in {s.obj for s in seen}
    assert b.camera.frames >= 1
    beer = next(s for s in seen if s.obj == "beer1")
    assert beer.pose is not None
    assert math.dist(beer.pose, b.plant.object_position("beer1")) < 0.05  # measured, not looked up
    # a box between the camera and the beer: the camera cannot see it any more
    p = b.body.pose
    cup = kejia_home.location("cupboard")
    cx, cy = cup.rect.center
    beer_obj = kejia_home.object("beer1")
    bx, by = cx + beer_obj.offset[0], cy + beer_obj.offset[1]
    d = math.hypot(p.x - bx, p.y - by)
    ux, uy = (p.x - bx) / d, (p.y - by) / d
    box = Object(
        "box1", "bowl", "cupboard", (0.30, 0.30, 0.45), (bx - cx + 0.22 * ux, by - cy + 0.22 * uy)
    )
    hidden = replace(kejia_home, objects=(*kejia_home.objects, box))
    b2 = _at_cupboard(hidden)
    # one sweep of the top from where the robot stands (findObj's first look)
    look = look_at_location(b2, b2._motion(), "cupboard", "beer1", until=lambda s: False, looks=9)
    assert "beer1" not in {o.obj for o in look.objects}
    # the frame shows why: hardly a pixel of the beer, plenty of the box
    f = b2.camera.last
    assert f is not None
    beer_px = int((f.geom == b2.scene.object_geoms["beer1"]).sum())
    box_px = int((f.geom == b2.scene.object_geoms["box1"]).sum())
    assert beer_px < MIN_PIXELS <= box_px
    # findObj then looks from another free side of the cupboard (#11)
    b3 = _at_cupboard(hidden)
    out3 = b3.execute(GroundAction("findObj", ("beer1", "cupboard")), ActionContext())
    assert [m["phase"] for m in out3.details["base"]][:1] == ["look_around"]
    assert out3.status is Status.SUCCESS, out3.reason  # the box hides it from one side only
    assert "beer1" in {o.obj for o in out3.observations if isinstance(o, ObjectSeen)}


def test_pickup_lifts_and_putdown_leaves_it_resting(kejia_home: World) -> None:
    b = _at_cupboard(kejia_home)
    ctx = ActionContext()
    was = b.plant.object_position("beer1")
    out = b.execute(GroundAction("pickup", ("beer1", "cupboard", "gripper")), ctx)
    assert out.status is Status.SUCCESS, out.reason
    assert b.plant.holder_of("beer1") == "robot"
    assert b.missed_grasps == []
    now = b.plant.object_position("beer1")
    assert math.dist(now, was) > 0.2 and not _resting(b, "beer1", "cupboard")  # off the top
    assert math.dist(now, b.plant.gripper_point()) < 0.06  # in the hand
    out = b.execute(GroundAction("moveTo", ("kitchen_table", "kitchen")), ctx)
    assert out.status is Status.SUCCESS, out.reason
    assert math.dist(b.plant.object_position("beer1"), b.plant.gripper_point()) < 0.06  # carried
    out = b.execute(GroundAction("putdown", ("beer1", "kitchen_table", "gripper")), ctx)
    assert out.status is Status.SUCCESS, out.reason
    assert b.plant.holder_of("beer1") == ""
    b.advance_to(b.time + 2.0)
    assert _resting(b, "beer1", "kitchen_table")
    assert b.plant.object_speed("beer1") < 1e-3
    assert b.truth.object("beer1").location == "kitchen_table"
    # the truth's offset is where physics left it
    loc = kejia_home.location("kitchen_table")
    px, py, _ = b.plant.object_position("beer1")
    off = b.truth.object("beer1").offset
    assert math.dist((loc.rect.center[0] + off[0], loc.rect.center[1] + off[1]), (px, py)) < 0.02


def test_a_closed_door_stops_the_base_physically(kejia_home: World) -> None:
    shut = kejia_home.with_door_state("study_corridor1", DoorState.CLOSED)
    b = MujocoBackend(shut)
    # in the corridor, facing the closed door 0.8 m ahead; straight on into it
    b.place_robot(Pose(0.7, 2.8, 0.0), "corridor1")
    why = b._drive_profile(1.5, 0.3, False)  # open loop, no map check: only physics stops it
    assert "door:study_corridor1" in why
    p = b.body.pose
    assert p.x < 1.5 - 0.2  # the chassis is on the corridor side of the leaf
    assert abs(b.plant.door_angle("study_corridor1")) < 0.05  # the leaf held
    # the laser sees the leaf where it is
    scan = b.body.laser.scan(Pose(0.5, 2.8, 0.0))
    mid = b.spec.laser.beams // 2
    leaf_x = 1.5 - 0.02
    assert scan.true_ranges[mid] == pytest.approx(leaf_x - scan.pose.x, abs=0.005)


def test_a_door_closed_during_a_drive_blocks_it(kejia_home: World) -> None:
    from homebot.sim.faults import DoorEvent, Faults

    faults = Faults(door_events=(DoorEvent(3.0, "study_corridor1", DoorState.CLOSED),))
    b = MujocoBackend(kejia_home, faults=faults)
    out = b.execute(
        GroundAction("moveIn", ("corridor1", "study", "study_corridor1")), ActionContext()
    )
    assert out.status is Status.BLOCKED
    assert "study_corridor1" in out.reason
    assert b.truth.room_at(b.body.pose.x, b.body.pose.y) == "study"
    assert abs(b.plant.door_angle("study_corridor1")) < 0.05
    assert b.plant.robot_contacts() == []  # seen and stopped short, not bumped


def test_a_grasp_that_does_not_hold_fails_the_pickup(kejia_home: World) -> None:
    # contact-only grasping: no weld, the fingers' friction alone must lift the beer;
    # whatever physics makes of it, the outcome says what really happened
    b = _at_cupboard(kejia_home, grasp="contact")
    out = b.execute(GroundAction("pickup", ("beer1", "cupboard", "gripper")), ActionContext())
    in_hand = math.dist(b.plant.object_position("beer1"), b.plant.gripper_point()) < 0.08
    assert (out.status is Status.SUCCESS) == in_hand
    if not in_hand:
        assert "not in the gripper" in out.reason
        assert b.truth.object("beer1").location == b.resting_on("beer1") == "cupboard"
        assert "beer1" not in b.holders


def test_people_are_seen_in_the_rendered_frame_where_they_stand(kejia_home: World) -> None:
    b = MujocoBackend(kejia_home)
    jamie = kejia_home.person("jamie").pose
    p = b.body.pose
    pan = math.atan2(jamie.y - p.y, jamie.x - p.x) - p.yaw
    seen = b.camera.people_seen(b.world_now(), p, pan, 0.1, rng=np.random.default_rng(0))
    hit = [s for s in seen if s.person == "jamie"]
    assert hit and hit[0].room == "study"
    assert hit[0].pose is not None
    assert math.dist(hit[0].pose, (jamie.x, jamie.y)) < 0.15  # measured from the pixels
    # looking the other way: nobody
    away = b.camera.people_seen(b.world_now(), p, pan + math.pi, 0.1, rng=np.random.default_rng(0))
    assert not [s for s in away if s.person == "jamie"]


def test_odometry_integrates_the_wheels_and_the_views_are_drawn(
    kejia_home: World, tmp_path: object
) -> None:
    from pathlib import Path

    b = MujocoBackend(kejia_home)
    out = b.execute(
        GroundAction("moveIn", ("corridor1", "study", "study_corridor1")), ActionContext()
    )
    assert out.status is Status.SUCCESS
    snap = b.snapshot()
    ox, oy, _ = snap["odometry_pose"]
    p = b.body.pose
    assert b.body.odometer > 2.0
    # dead reckoning from the wheel joints drifts (the wheels skid in turns), the truth
    # (which the laser sees) does not
    drift = math.hypot(ox - p.x, oy - p.y)
    assert 0.0 < drift < 0.3 * b.body.odometer
    folder = Path(str(tmp_path))
    b.render_views(folder / "view.png")
    from PIL import Image

    img = Image.open(folder / "view.png")
    assert img.size == (2 * b.spec.camera.width, b.spec.camera.height)
    b.plant.recorded[:] = b.plant.recorded[::8]  # a short video is enough here
    b.render_video(folder / "run.mp4")
    assert (folder / "run.mp4").stat().st_size > 1000


def test_video_needs_the_mujoco_backend(
    tmp_path: object, capsys: pytest.CaptureFixture[str]
) -> None:
    from homebot.cli import main

    code = main(["demo", "--backend", "kinematic", "--video", f"{tmp_path}/run.mp4"])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--video" in err[0] and "mujoco" in err[0]
