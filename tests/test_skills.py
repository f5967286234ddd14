"""Skills from basic motions: timed joint motions, geometry, base/elevator/arm placement."""

from __future__ import annotations

import math

import pytest

from homebot.robot.arm import IKFailureCode, arm_fk
from homebot.robot.gripper import base_to_map, close_on
from homebot.robot.joints import ELEVATOR, NECK_PAN, joint_speeds
from homebot.robot.spec import DEFAULT_SPEC
from homebot.skills.geometry import free_spots, ray_to_rect, to_base
from homebot.skills.motion import Motion, UpperBody
from homebot.skills.reach import plan_reach
from homebot.world.model import Location, Pose, Rect


def test_motions_take_their_time_at_the_joint_speeds() -> None:
    body = UpperBody.rest()
    m = Motion(body, t0=5.0)
    m.move("lower", {ELEVATOR: 0.4})  # 0.3 m at 0.3 m/s
    assert m.t == pytest.approx(6.0)
    m.wait("observe", 0.5)
    m.move("pan", {NECK_PAN: 0.5})
    assert m.t == pytest.approx(6.5 + 0.5 / joint_speeds()[NECK_PAN])
    assert m.body.elevator == pytest.approx(0.4) and body.elevator == pytest.approx(0.7)
    rec = m.record()
    assert [p["phase"] for p in rec["phases"]] == ["lower", "observe", "pan"]
    traj = rec["trajectory"]
    assert traj["joints"] == ["elevator_joint", "neck_pan_joint"]  # moved ones, URDF names
    # the elevator holds still while the camera looks, then the neck pans
    assert traj["t"] == pytest.approx([5.0, 6.0, 6.5, 7.0])
    assert [row[0] for row in traj["q"]] == pytest.approx([0.7, 0.4, 0.4, 0.4])
    assert [row[1] for row in traj["q"]] == pytest.approx([0.0, 0.0, 0.0, 0.5])


def test_a_grasp_attaches_the_object_and_it_moves_with_the_hand() -> None:
    m = Motion(UpperBody.rest(), t0=0.0)
    m.grip("grasp", close_on(m.body.gripper, "beer1", 0.066, t0=m.t))
    assert m.body.gripper.attached == "beer1"
    assert m.body.gripper.opening == pytest.approx(0.066)
    base = Pose(1.0, 2.0, 0.0)
    before = m.body.hand(base)
    m.move("lower", {ELEVATOR: 0.2})
    after = m.body.hand(base)
    assert after[2] == pytest.approx(before[2] - 0.5) and after[:2] == pytest.approx(before[:2])


def test_frames_and_rays() -> None:
    base = Pose(-2.0, 1.0, 0.7)
    p = (0.4, -0.3, 0.9)
    assert to_base(base, base_to_map(base, p)) == pytest.approx(p)
    r = Rect(1.0, -1.0, 2.0, 1.0)
    assert ray_to_rect(Pose(0.0, 0.0, 0.0), r) == pytest.approx(1.0)
    assert ray_to_rect(Pose(0.0, 0.0, math.pi), r) is None
    assert ray_to_rect(Pose(1.5, 0.0, 0.0), r) == 0.0


def test_free_spots_keep_clear_of_objects_and_edges() -> None:
    table = Location("t", "table", "r", Rect(0.0, 0.0, 0.6, 0.4), 0.75)
    size = (0.07, 0.07, 0.12)
    empty = free_spots(table, size, [])
    assert empty
    assert all(0.085 <= x <= 0.515 and 0.085 <= y <= 0.315 for x, y in empty)
    plate = (0.3, 0.2, (0.22, 0.22, 0.02))
    spots = free_spots(table, size, [plate])
    assert spots and len(spots) < len(empty)
    for x, y in spots:  # no overlap with the plate (plus the gap)
        assert abs(x - 0.3) >= 0.145 + 0.03 - 1e-9 or abs(y - 0.2) >= 0.145 + 0.03 - 1e-9
    # a surface too small for the object has no spot
    tiny = Location("s", "stool", "r", Rect(0.0, 0.0, 0.1, 0.1), 0.5)
    assert free_spots(tiny, size, []) == []


def test_plan_reach_puts_the_hand_on_the_target() -> None:
    base = Pose(0.0, 0.0, 0.0)
    target = (0.85, 0.15, 0.80)
    plan = plan_reach(base, target, elevator=0.7, shifts=(0.0, 0.25))
    assert plan.ok
    assert 0.0 <= plan.shift <= 0.25 and 0.0 <= plan.elevator <= 0.7
    moved = Pose(plan.shift, 0.0, 0.0)
    d = base_to_map(moved, arm_fk(plan.at, plan.elevator).d)
    assert d == pytest.approx(target, abs=1e-6)
    lifted = base_to_map(moved, arm_fk(plan.lifted, plan.elevator).d)
    assert lifted[2] == pytest.approx(target[2] + 0.05)
    pre = base_to_map(moved, arm_fk(plan.pre, plan.elevator).d)
    assert math.dist(pre, target) == pytest.approx(0.08)
    # the target is 0.85 m ahead: without moving the base it is out of reach at that height
    assert not plan_reach(base, (1.3, 0.0, 0.8), elevator=0.7).ok


@pytest.mark.parametrize("bad", [(math.nan, 0.0, 0.8), (0.7, math.inf, 0.8), (0.7, 0.0, -math.inf)])
def test_plan_reach_rejects_non_finite_targets_as_a_value(
    bad: tuple[float, float, float],
) -> None:
    res = plan_reach(Pose(0.0, 0.0, 0.0), bad, elevator=0.7, shifts=(0.0, 0.2))
    assert not res.ok
    assert res.code is IKFailureCode.INVALID_TARGET and "not a finite point" in res.reason


def test_plan_reach_names_the_height_bound() -> None:
    res = plan_reach(Pose(0.0, 0.0, 0.0), (0.6, 0.0, 1.86), elevator=0.7, shifts=(-0.3, 0.3))
    assert not res.ok
    assert res.code is IKFailureCode.ELEVATOR and "highest wrist height" in res.reason


def test_plan_reach_prefers_the_quickest_combination() -> None:
    # reachable with the elevator where it is: neither base nor elevator moves
    plan = plan_reach(Pose(0.0, 0.0, 0.0), (0.7, 0.0, 1.0), elevator=0.7, shifts=(-0.2, 0.2))
    assert plan.ok and plan.shift == 0.0 and plan.elevator == pytest.approx(0.7)
    assert DEFAULT_SPEC.elevator.speed == pytest.approx(0.3)
