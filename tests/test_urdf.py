"""The Kejia URDF: generated from the spec, loads in yourdfpy, kinematics agree with the spec."""

from __future__ import annotations

import math
from dataclasses import replace
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
import yourdfpy

from homebot.robot.spec import DEFAULT_SPEC, ArmSpec
from homebot.robot.urdf import JOINTS, kejia_urdf

BUNDLED = Path(str(resources.files("homebot") / "data" / "urdf" / "kejia.urdf"))
SPEC = DEFAULT_SPEC


def load(text: str, tmp_path: Path) -> yourdfpy.URDF:
    p = tmp_path / "k.urdf"
    p.write_text(text)
    return yourdfpy.URDF.load(str(p))


@pytest.fixture(scope="module")
def robot() -> yourdfpy.URDF:
    return yourdfpy.URDF.load(str(BUNDLED))


def at(robot: yourdfpy.URDF, frame: str, **cfg: float) -> np.ndarray:
    full = {j: 0.0 for j in robot.actuated_joint_names}
    full.update(cfg)
    robot.update_cfg(full)
    return np.asarray(robot.get_transform(frame, "base_link"))


def test_bundled_file_is_generated_from_the_spec() -> None:
    assert BUNDLED.read_text() == kejia_urdf(SPEC)


def test_joints_and_limits(robot: yourdfpy.URDF) -> None:
    assert set(robot.actuated_joint_names) == set(JOINTS)
    j = robot.joint_map
    assert j["left_wheel_joint"].type == j["right_wheel_joint"].type == "continuous"
    assert j["elevator_joint"].type == "prismatic"
    assert j["elevator_joint"].limit.upper == pytest.approx(SPEC.elevator.travel)
    assert j["elevator_joint"].limit.velocity == pytest.approx(SPEC.elevator.speed)
    for name in ("neck_pan_joint", "neck_tilt_joint"):
        assert (j[name].limit.lower, j[name].limit.upper) == pytest.approx((-1.7, 1.7))
    for name, (lo, hi) in SPEC.arm.limits.items():
        assert (j[name].limit.lower, j[name].limit.upper) == pytest.approx((lo, hi)), name
    assert j["arm_yaw"].limit.upper == pytest.approx(math.radians(120))
    assert j["left_finger_joint"].type == "prismatic"
    assert 2 * j["left_finger_joint"].limit.upper == pytest.approx(SPEC.gripper.max_opening)


def test_laser_and_wheels(robot: yourdfpy.URDF) -> None:
    assert at(robot, "laser_link")[:3, 3] == pytest.approx((0.23, 0.0, 0.31))
    left = at(robot, "left_wheel_link")[:3, 3]
    right = at(robot, "right_wheel_link")[:3, 3]
    assert left[1] - right[1] == pytest.approx(0.40)
    assert left[2] == pytest.approx(0.09) and right[2] == pytest.approx(0.09)
    wheel = robot.link_map["left_wheel_link"].visuals[0].geometry.cylinder
    assert wheel.radius == pytest.approx(0.09)
    # a wheel turns about the axle (y)
    assert list(robot.joint_map["left_wheel_joint"].axis) == [0.0, 1.0, 0.0]


def test_shoulder_with_elevator_top_and_bottom(robot: yourdfpy.URDF) -> None:
    top = at(robot, "upper_arm_link", elevator_joint=SPEC.elevator.travel)[:3, 3]
    assert top == pytest.approx((0.215, 0.0, 1.18))
    bottom = at(robot, "upper_arm_link", elevator_joint=0.0)[:3, 3]
    assert bottom == pytest.approx((0.215, 0.0, 1.18 - 0.70))
    assert SPEC.shoulder_height(0.0) == pytest.approx(bottom[2])


def test_arm_stretched_reaches_the_sum_of_its_links(robot: yourdfpy.URDF) -> None:
    d = at(robot, "gripper_link", elevator_joint=0.7)[:3, 3]
    assert d == pytest.approx((0.215 + 0.21 + 0.21 + 0.255, 0.0, 1.18))
    assert d[0] == pytest.approx(SPEC.arm.reach)
    # positive shoulder pitch raises the arm; yaw turns it to the left
    a = math.pi / 3
    up = at(robot, "gripper_link", elevator_joint=0.7, arm_shoulder=a)[:3, 3]
    assert up == pytest.approx((0.215 + 0.675 * math.cos(a), 0.0, 1.18 + 0.675 * math.sin(a)))
    left = at(robot, "gripper_link", elevator_joint=0.7, arm_yaw=math.pi / 2)[:3, 3]
    assert left == pytest.approx((0.215, 0.675, 1.18))
    # the elbow bent up by 90°: B at the shoulder + l1, C and D straight up from B
    bent = at(robot, "gripper_link", elevator_joint=0.7, arm_elbow=math.pi / 2)[:3, 3]
    assert bent == pytest.approx((0.215 + 0.21, 0.0, 1.18 + 0.21 + 0.255))


def test_camera_on_the_neck_near_the_top(robot: yourdfpy.URDF) -> None:
    cam = at(robot, "camera_link", elevator_joint=0.7)[:3, 3]
    assert 1.45 <= cam[2] <= 1.6
    low = at(robot, "camera_link", elevator_joint=0.0)[:3, 3]
    assert cam[2] - low[2] == pytest.approx(0.7)
    # tilting down lowers the optical axis: x axis of the camera gets a -z component
    tilted = at(robot, "camera_link", elevator_joint=0.7, neck_tilt_joint=0.5)
    assert tilted[2, 0] < -0.4


def test_urdf_follows_a_changed_spec(tmp_path: Path) -> None:
    spec = replace(SPEC, arm=replace(ArmSpec(), l1=0.3))
    u = load(kejia_urdf(spec), tmp_path)
    u.update_cfg({j: (0.7 if j == "elevator_joint" else 0.0) for j in u.actuated_joint_names})
    d = np.asarray(u.get_transform("gripper_link", "base_link"))[:3, 3]
    assert d[0] == pytest.approx(spec.arm.reach)
