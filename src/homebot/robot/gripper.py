"""The two-finger gripper and where the hand is.

Like the paper's Gazebo gripper plugin, grasping is simplified: closing on an
object stops the fingers at the object's width and attaches the object to the
hand, which then carries it (its pose is :func:`hand_pose`) until the gripper
opens again. An object wider than the fully open gripper (0.16 m) cannot be
grasped; that is a failure value with a reason, not an exception.

>>> g = GripperState.open_state()
>>> m = close_on(g, "beer1", 0.07)
>>> m.ok, m.state.attached, round(m.state.opening, 3), round(m.trajectory.duration, 3)
(True, 'beer1', 0.07, 0.9)
>>> close_on(g, "tray", 0.30).reason
'tray is 0.300 m wide; the gripper opens to 0.160 m'
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from homebot.robot.arm import ArmJoints, arm_fk
from homebot.robot.joints import GRIPPER, JointTrajectory, joint_speeds, plan_motion
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.world.model import Pose

__all__ = [
    "GripperState",
    "GripperMotion",
    "grasp_width",
    "open_gripper",
    "close_on",
    "close_empty",
    "hand_pose",
    "base_to_map",
]


@dataclass(frozen=True)
class GripperState:
    """The fingers' opening and the object fixed to the hand, if any.

    Attributes:
        opening: distance between the fingers (m).
        attached: name of the grasped object, or ``None``.
    """

    opening: float
    attached: str | None = None

    @classmethod
    def open_state(cls, spec: KejiaSpec = DEFAULT_SPEC) -> GripperState:
        """Fully open and empty."""
        return cls(spec.gripper.max_opening, None)

    @property
    def holding(self) -> bool:
        """True when an object is attached."""
        return self.attached is not None


@dataclass(frozen=True)
class GripperMotion:
    """The result of moving the gripper.

    Attributes:
        ok: whether the motion did what was asked.
        state: the gripper state afterwards (unchanged on failure).
        trajectory: the finger motion (the ``gripper`` joint), possibly still.
        reason: why it failed, ``""`` on success.
    """

    ok: bool
    state: GripperState
    trajectory: JointTrajectory
    reason: str = ""


def grasp_width(size: tuple[float, float, float]) -> float:
    """Width the fingers close to for an object of ``(width, depth, height)``: its narrower side."""
    return min(size[0], size[1])


def _move(state: GripperState, opening: float, spec: KejiaSpec, t0: float) -> JointTrajectory:
    return plan_motion(
        {GRIPPER: state.opening},
        {GRIPPER: opening},
        {GRIPPER: joint_speeds(spec)[GRIPPER]},
        t0=t0,
        limits={GRIPPER: (0.0, spec.gripper.max_opening)},
    )


def open_gripper(
    state: GripperState, *, spec: KejiaSpec = DEFAULT_SPEC, t0: float = 0.0
) -> GripperMotion:
    """Open fully, releasing any attached object (the paper's ``open_hand``)."""
    opening = spec.gripper.max_opening
    return GripperMotion(True, GripperState(opening, None), _move(state, opening, spec, t0))


def close_on(
    state: GripperState,
    obj: str,
    width: float,
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
    t0: float = 0.0,
) -> GripperMotion:
    """Close on object ``obj`` of grasp width ``width`` (the paper's ``close_hand``).

    The fingers stop at ``width`` and the object becomes attached. Fails
    (state unchanged, no motion) when the hand already holds something, when
    the object is wider than the gripper can open, or when the gripper is not
    open wide enough to get around it.
    """
    still = _move(state, state.opening, spec, t0)
    if state.attached is not None:
        return GripperMotion(False, state, still, f"the gripper already holds {state.attached}")
    if not (math.isfinite(width) and width > 0.0):
        return GripperMotion(False, state, still, f"{obj} has no graspable width ({width})")
    max_open = spec.gripper.max_opening
    if width > max_open + 1e-9:
        return GripperMotion(
            False,
            state,
            still,
            f"{obj} is {width:.3f} m wide; the gripper opens to {max_open:.3f} m",
        )
    if width > state.opening + 1e-9:
        return GripperMotion(
            False,
            state,
            still,
            f"the gripper is open {state.opening:.3f} m, less than {obj}'s {width:.3f} m "
            "(open it first)",
        )
    return GripperMotion(True, GripperState(width, obj), _move(state, width, spec, t0))


def close_empty(
    state: GripperState, *, spec: KejiaSpec = DEFAULT_SPEC, t0: float = 0.0
) -> GripperMotion:
    """Close the fingers on nothing (an empty grasp: nothing becomes attached)."""
    if state.attached is not None:
        return close_on(state, "", 0.0, spec=spec, t0=t0)
    return GripperMotion(True, GripperState(0.0, None), _move(state, 0.0, spec, t0))


def base_to_map(base_pose: Pose, point: tuple[float, float, float]) -> tuple[float, float, float]:
    """A point of the base frame in the map frame (the base frame's z is height above the floor)."""
    c, s = math.cos(base_pose.yaw), math.sin(base_pose.yaw)
    x, y, z = point
    return (base_pose.x + c * x - s * y, base_pose.y + s * x + c * y, z)


def hand_pose(
    base_pose: Pose,
    joints: ArmJoints | Mapping[str, float],
    elevator: float,
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> tuple[float, float, float]:
    """The gripper centre D in the map frame; an attached object moves with it.

    >>> p = hand_pose(Pose(1.0, 2.0, math.pi / 2), ArmJoints(), 0.7)
    >>> [round(v, 3) for v in p]
    [1.0, 2.89, 1.18]
    """
    return base_to_map(base_pose, arm_fk(joints, elevator, spec=spec).d)
