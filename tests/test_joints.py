"""Joint motions, trajectories and the gripper."""

from __future__ import annotations

import json
import math

import pytest

from homebot.errors import InputError, UnknownNameError
from homebot.robot.arm import ArmJoints, arm_fk, arm_reach
from homebot.robot.gripper import (
    GripperState,
    base_to_map,
    close_empty,
    close_on,
    grasp_width,
    hand_pose,
    open_gripper,
)
from homebot.robot.joints import (
    ALL_JOINTS,
    ELEVATOR,
    GRIPPER,
    NECK_PAN,
    NECK_TILT,
    JointTrajectory,
    joint_limits,
    joint_speeds,
    plan_motion,
    plan_sequence,
    rest_pose,
)
from homebot.robot.spec import DEFAULT_SPEC
from homebot.world.model import Pose

SPEEDS = joint_speeds()


def test_speeds_and_limits_cover_every_joint_and_come_from_the_spec() -> None:
    assert set(SPEEDS) == set(ALL_JOINTS) == set(joint_limits())
    assert SPEEDS[ELEVATOR] == DEFAULT_SPEC.elevator.speed
    assert SPEEDS[NECK_PAN] == DEFAULT_SPEC.neck.speed
    assert SPEEDS["arm_elbow"] == DEFAULT_SPEC.arm.joint_speed
    rest = rest_pose()
    for name, (lo, hi) in joint_limits().items():
        assert lo <= rest[name] <= hi, name


def test_duration_is_the_slowest_joint_and_all_arrive_together() -> None:
    start = {ELEVATOR: 0.7, NECK_PAN: 0.0, NECK_TILT: 0.0}
    goal = {ELEVATOR: 0.1, NECK_PAN: 1.0, NECK_TILT: 0.3}
    traj = plan_motion(start, goal, t0=5.0)
    expected = max(0.6 / SPEEDS[ELEVATOR], 1.0 / SPEEDS[NECK_PAN], 0.3 / SPEEDS[NECK_TILT])
    assert traj.duration == pytest.approx(expected)
    assert traj.start_time == 5.0 and traj.end_time == pytest.approx(5.0 + expected)
    assert traj.end == pytest.approx(goal)
    mid = traj.at(5.0 + expected / 2)
    for name in goal:
        assert mid[name] == pytest.approx((start[name] + goal[name]) / 2)
    assert traj.at(0.0) == start and traj.at(100.0) == pytest.approx(goal)
    # Speed limits hold at every instant.
    for name in goal:
        assert abs(goal[name] - start[name]) / traj.duration <= SPEEDS[name] + 1e-9


def test_arm_motion_uses_the_arm_speed() -> None:
    start = ArmJoints().as_dict()
    goal = ArmJoints(0.2, -1.0, 0.5, 0.5).as_dict()
    traj = plan_motion(start, goal)
    assert traj.duration == pytest.approx(1.0 / DEFAULT_SPEC.arm.joint_speed)


def test_no_motion_is_a_single_knot() -> None:
    traj = plan_motion({ELEVATOR: 0.3}, {ELEVATOR: 0.3}, t0=2.0)
    assert traj.duration == 0.0 and traj.points == [(2.0, {ELEVATOR: 0.3})]


def test_sequence_chains_waypoints_and_holds_other_joints() -> None:
    start = {ELEVATOR: 0.7, NECK_TILT: 0.0}
    traj = plan_sequence(start, [{ELEVATOR: 0.4}, {NECK_TILT: 0.5}, {ELEVATOR: 0.7}], t0=1.0)
    d1, d2, d3 = 0.3 / SPEEDS[ELEVATOR], 0.5 / SPEEDS[NECK_TILT], 0.3 / SPEEDS[ELEVATOR]
    assert traj.duration == pytest.approx(d1 + d2 + d3)
    assert set(traj.joints) == {ELEVATOR, NECK_TILT}
    assert traj.at(1.0 + d1 / 2)[NECK_TILT] == 0.0  # the neck waits for the elevator
    assert traj.at(1.0 + d1 + d2 / 2)[ELEVATOR] == pytest.approx(0.4)
    assert traj.end == pytest.approx({ELEVATOR: 0.7, NECK_TILT: 0.5})


def test_trajectory_is_json_able() -> None:
    traj = plan_motion({ELEVATOR: 0.7}, {ELEVATOR: 0.4})
    data = json.loads(json.dumps(traj.to_json()))
    assert data["joints"] == [ELEVATOR]
    assert [p["t"] for p in data["points"]] == [0.0, 1.0]
    assert data["points"][1]["q"] == {ELEVATOR: 0.4}


def test_bad_motion_input_raises_input_error() -> None:
    with pytest.raises(UnknownNameError, match="did you mean 'elevator'"):
        plan_motion({"elevater": 0.0}, {"elevater": 0.1})
    with pytest.raises(InputError, match="outside the joint limits"):
        plan_motion({ELEVATOR: 0.7}, {ELEVATOR: 1.5})
    with pytest.raises(InputError, match="missing start"):
        plan_motion({}, {ELEVATOR: 0.5})
    with pytest.raises(InputError, match="non-finite"):
        plan_motion({ELEVATOR: 0.5}, {ELEVATOR: math.nan})
    with pytest.raises(ValueError):
        JointTrajectory((ELEVATOR,), (1.0, 0.0), ((0.0,), (1.0,)))


def test_gripper_closes_on_an_object_and_stops_at_its_width() -> None:
    state = GripperState.open_state()
    width = grasp_width((0.07, 0.09, 0.12))
    assert width == 0.07
    m = close_on(state, "beer1", width, t0=3.0)
    assert m.ok and m.state.attached == "beer1" and m.state.holding
    assert m.state.opening == pytest.approx(0.07)
    assert m.trajectory.end[GRIPPER] == pytest.approx(0.07)
    assert m.trajectory.duration == pytest.approx((0.16 - 0.07) / SPEEDS[GRIPPER])
    released = open_gripper(m.state)
    assert released.ok and released.state.attached is None
    assert released.state.opening == DEFAULT_SPEC.gripper.max_opening


def test_gripper_failures_are_values_with_reasons() -> None:
    state = GripperState.open_state()
    wide = close_on(state, "tray", 0.2)
    assert not wide.ok and wide.state == state and "0.160" in wide.reason
    assert wide.trajectory.duration == 0.0
    held = close_on(state, "beer1", 0.07).state
    again = close_on(held, "cup", 0.05)
    assert not again.ok and "already holds beer1" in again.reason
    narrow = close_on(GripperState(0.05), "beer1", 0.07)
    assert not narrow.ok and "open it first" in narrow.reason
    empty = close_empty(state)
    assert empty.ok and empty.state == GripperState(0.0, None)


def test_hand_pose_follows_the_base_and_the_arm() -> None:
    sol = arm_reach(0.7, 0.1, 1.0)
    assert sol.ok
    base = Pose(2.0, -1.0, math.pi / 2)
    x, y, z = hand_pose(base, sol.joints, sol.elevator)
    # Rotated by 90°: base x becomes map y, base y becomes map −x.
    assert (x, y, z) == pytest.approx((2.0 - 0.1, -1.0 + 0.7, 1.0))
    d = arm_fk(sol.joints, sol.elevator).d
    assert base_to_map(Pose(0.0, 0.0, 0.0), d) == pytest.approx(d)
