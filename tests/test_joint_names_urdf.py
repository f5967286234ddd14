"""Joint names in traces are the bundled URDF's names."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from homebot.robot.joints import ALL_JOINTS, rest_pose, urdf_columns

URDF = Path(__file__).resolve().parents[1] / "src" / "homebot" / "data" / "urdf" / "kejia.urdf"


def _movable_joints() -> set[str]:
    root = ET.parse(URDF).getroot()
    return {
        j.get("name", "")
        for j in root.iter("joint")
        if j.get("type") not in ("fixed", "continuous")  # the wheels are velocity controlled
    }


def test_every_trace_joint_is_a_urdf_joint() -> None:
    names, rows = urdf_columns(ALL_JOINTS, [[rest_pose()[n] for n in ALL_JOINTS]])
    assert set(names) == _movable_joints()
    fingers = dict(zip(names, rows[0], strict=True))
    assert fingers["left_finger_joint"] + fingers["right_finger_joint"] == rest_pose()["gripper"]


def test_a_recorded_motion_speaks_urdf_names() -> None:
    from homebot.skills.motion import Motion, UpperBody

    m = Motion(UpperBody.rest(), t0=0.0)
    m.move("lower", {"elevator": 0.4, "neck_tilt": 0.3, "gripper": 0.05})
    joints = m.record()["trajectory"]["joints"]
    assert set(joints) <= _movable_joints()
    assert {"elevator_joint", "neck_tilt_joint", "left_finger_joint"} <= set(joints)
