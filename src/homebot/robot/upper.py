"""The upper body's joint positions as a value: elevator, neck, arm and the gripper's state.

A robot fact (no world state): the skills move it (:mod:`homebot.skills.motion`),
the bodies that carry it (:mod:`homebot.sim.kinematic`, the 3D one) keep it,
and the rig protocol (:mod:`homebot.body.rig`) names it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from homebot.robot.arm import ArmJoints
from homebot.robot.gripper import GripperState, hand_pose
from homebot.robot.joints import ELEVATOR, GRIPPER, rest_pose
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.world.model import Pose

__all__ = ["UpperBody", "Vec3"]

Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class UpperBody:
    """Positions of the elevator, neck and arm joints, and the gripper's state.

    Attributes:
        joints: joint name → position for every joint of
            :data:`~homebot.robot.joints.ALL_JOINTS` except the gripper.
        gripper: the fingers' opening and the attached object.
    """

    joints: Mapping[str, float]
    gripper: GripperState

    @classmethod
    def rest(cls, spec: KejiaSpec = DEFAULT_SPEC) -> UpperBody:
        """The tucked pose (:func:`~homebot.robot.joints.rest_pose`), gripper open and empty."""
        q = rest_pose(spec)
        q.pop(GRIPPER)
        return cls(q, GripperState.open_state(spec))

    @property
    def elevator(self) -> float:
        """Elevator position (0 = bottom)."""
        return self.joints[ELEVATOR]

    @property
    def arm(self) -> ArmJoints:
        """The arm joints."""
        return ArmJoints.from_mapping(self.joints)

    def positions(self) -> dict[str, float]:
        """Every joint including the gripper opening."""
        return {**self.joints, GRIPPER: self.gripper.opening}

    def moved(self, goal: Mapping[str, float]) -> UpperBody:
        """This body with the joints of ``goal`` at their goal positions (not the gripper)."""
        q = dict(self.joints)
        q.update({k: float(v) for k, v in goal.items() if k != GRIPPER})
        return UpperBody(q, self.gripper)

    def hand(self, base: Pose, spec: KejiaSpec = DEFAULT_SPEC) -> Vec3:
        """The gripper centre in the map frame for the base at ``base``."""
        return hand_pose(base, self.arm, self.elevator, spec=spec)
