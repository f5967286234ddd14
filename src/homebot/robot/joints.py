"""Position-controlled joint motions: the elevator, the pan/tilt neck, the arm, the gripper.

The paper drives these with ros_control position controllers (3.1.2–3.1.3).
Here a motion is a straight line in joint space at each joint's speed limit,
with every joint of the motion arriving at the same time: the duration is the
maximum over the joints of ``|Δq| / speed``. The result is a
:class:`JointTrajectory` value that skills put into the trace.

>>> traj = plan_motion({"elevator": 0.7, "neck_pan": 0.0}, {"elevator": 0.4, "neck_pan": 0.5})
>>> round(traj.duration, 3)
1.0
>>> round(traj.at(0.5)["elevator"], 3)
0.55
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from homebot.errors import InputError, UnknownNameError
from homebot.robot.arm import JOINT_NAMES as ARM_JOINTS
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec

__all__ = [
    "ELEVATOR",
    "NECK_PAN",
    "NECK_TILT",
    "GRIPPER",
    "ARM_JOINTS",
    "ALL_JOINTS",
    "URDF_JOINT_NAMES",
    "FINGER_JOINTS",
    "urdf_columns",
    "JointTrajectory",
    "joint_speeds",
    "joint_limits",
    "rest_pose",
    "plan_motion",
    "plan_sequence",
]

ELEVATOR = "elevator"
"""Elevator position in metres, 0 = bottom."""
NECK_PAN = "neck_pan"
"""Pan angle of the neck (rad, counter-clockwise from the base's heading)."""
NECK_TILT = "neck_tilt"
"""Tilt angle of the neck (rad, positive looks down, as in ROS pitch)."""
GRIPPER = "gripper"
"""Distance between the fingers in metres."""
ALL_JOINTS: tuple[str, ...] = (ELEVATOR, NECK_PAN, NECK_TILT, *ARM_JOINTS, GRIPPER)
"""Every position-controlled joint of Kejia (the wheels are velocity controlled)."""

URDF_JOINT_NAMES: dict[str, str] = {
    ELEVATOR: "elevator_joint",
    NECK_PAN: "neck_pan_joint",
    NECK_TILT: "neck_tilt_joint",
    **{a: a for a in ARM_JOINTS},
}
"""The bundled URDF's name of each joint (the gripper is its two fingers, below)."""
FINGER_JOINTS: tuple[str, str] = ("left_finger_joint", "right_finger_joint")
"""The URDF's prismatic fingers; each opens half the gripper's opening."""


def urdf_columns(
    names: Iterable[str], rows: Iterable[Iterable[float]]
) -> tuple[list[str], list[list[float]]]:
    """Joint columns renamed to the URDF's names; ``gripper`` becomes its two fingers.

    This is how trajectories are written into traces, so a trace replays on
    the URDF (``kejia.urdf``) as it is.

    >>> urdf_columns(["neck_pan", "gripper"], [[0.5, 0.16]])
    (['neck_pan_joint', 'left_finger_joint', 'right_finger_joint'], [[0.5, 0.08, 0.08]])
    """
    names = list(names)
    out_names: list[str] = []
    for n in names:
        out_names.extend(FINGER_JOINTS if n == GRIPPER else (URDF_JOINT_NAMES.get(n, n),))
    out_rows = []
    for r in rows:
        row: list[float] = []
        for n, q in zip(names, r, strict=True):
            row.extend((q / 2.0, q / 2.0) if n == GRIPPER else (q,))
        out_rows.append(row)
    return out_names, out_rows


def joint_speeds(spec: KejiaSpec = DEFAULT_SPEC) -> dict[str, float]:
    """Speed limit of every joint (m/s or rad/s; the gripper's is the opening rate)."""
    speeds = {
        ELEVATOR: spec.elevator.speed,
        NECK_PAN: spec.neck.speed,
        NECK_TILT: spec.neck.speed,
        GRIPPER: 2.0 * spec.gripper.speed,  # both fingers move
    }
    speeds.update({name: spec.arm.joint_speed for name in ARM_JOINTS})
    return speeds


def joint_limits(spec: KejiaSpec = DEFAULT_SPEC) -> dict[str, tuple[float, float]]:
    """``(lower, upper)`` of every joint."""
    limits = {
        ELEVATOR: (0.0, spec.elevator.travel),
        NECK_PAN: spec.neck.pan_limits,
        NECK_TILT: spec.neck.tilt_limits,
        GRIPPER: (0.0, spec.gripper.max_opening),
    }
    limits.update(spec.arm.limits)
    return limits


def rest_pose(spec: KejiaSpec = DEFAULT_SPEC) -> dict[str, float]:
    """The tucked pose: elevator up, neck straight, arm hanging (α = 0), hand level, open."""
    return {
        ELEVATOR: spec.elevator.travel,
        NECK_PAN: 0.0,
        NECK_TILT: 0.0,
        "arm_yaw": 0.0,
        "arm_shoulder": -math.pi / 2.0,
        "arm_elbow": 0.0,
        "arm_wrist_pitch": math.pi / 2.0,
        "arm_wrist_roll": 0.0,
        GRIPPER: spec.gripper.max_opening,
    }


@dataclass(frozen=True)
class JointTrajectory:
    """Joint positions over time: knots joined by straight lines.

    Attributes:
        joints: the joint names, in column order.
        times: knot times in simulated seconds, non-decreasing.
        positions: one row per knot, one value per joint.
    """

    joints: tuple[str, ...]
    times: tuple[float, ...]
    positions: tuple[tuple[float, ...], ...]

    def __post_init__(self) -> None:
        if len(self.times) != len(self.positions) or not self.times:
            raise ValueError("a trajectory needs one position row per time, at least one")
        if any(len(row) != len(self.joints) for row in self.positions):
            raise ValueError("every position row needs one value per joint")
        if any(b < a for a, b in zip(self.times, self.times[1:], strict=False)):
            raise ValueError("trajectory times must not decrease")

    @property
    def start_time(self) -> float:
        """Time of the first knot."""
        return self.times[0]

    @property
    def end_time(self) -> float:
        """Time of the last knot."""
        return self.times[-1]

    @property
    def duration(self) -> float:
        """``end_time − start_time``."""
        return self.times[-1] - self.times[0]

    @property
    def start(self) -> dict[str, float]:
        """Positions at the first knot."""
        return dict(zip(self.joints, self.positions[0], strict=True))

    @property
    def end(self) -> dict[str, float]:
        """Positions at the last knot."""
        return dict(zip(self.joints, self.positions[-1], strict=True))

    @property
    def points(self) -> list[tuple[float, dict[str, float]]]:
        """The knots as ``(t, {joint: q})``."""
        return [
            (t, dict(zip(self.joints, row, strict=True)))
            for t, row in zip(self.times, self.positions, strict=True)
        ]

    def at(self, t: float) -> dict[str, float]:
        """Positions at time ``t`` (held constant before the start and after the end)."""
        times = self.times
        if t <= times[0]:
            return self.start
        if t >= times[-1]:
            return self.end
        i = next(k for k in range(1, len(times)) if times[k] >= t)
        t0, t1 = times[i - 1], times[i]
        w = (t - t0) / (t1 - t0) if t1 > t0 else 1.0
        a, b = self.positions[i - 1], self.positions[i]
        return {n: qa + w * (qb - qa) for n, qa, qb in zip(self.joints, a, b, strict=True)}

    def then(self, other: JointTrajectory) -> JointTrajectory:
        """This trajectory followed by ``other`` (shifted to start when this one ends).

        Joints that only one of the two moves hold their last (or first) value
        in the other part.
        """
        new = tuple(n for n in other.joints if n not in self.joints)
        names = self.joints + new
        end = self.end
        first = other.start
        shift = self.end_time - other.start_time
        if len(set(self.joints)) == len(self.joints):
            # a row keeps its values and gains the new joints' first values
            pad = tuple(first.get(n, 0.0) for n in new)
            rows = [tuple(r) + pad for r in self.positions]
        else:  # a repeated name: the last value wins, as a dict of the row has it
            rows = [
                tuple(
                    dict(zip(self.joints, r, strict=True)).get(n, first.get(n, 0.0)) for n in names
                )
                for r in self.positions
            ]
        times = list(self.times)
        where = {n: i for i, n in enumerate(other.joints)}  # the last index of a repeated name
        fill = [(where.get(n), end.get(n, 0.0)) for n in names]
        for t, r in zip(other.times, other.positions, strict=True):
            rows.append(tuple(r[i] if i is not None else v for i, v in fill))
            times.append(t + shift)
        return JointTrajectory(names, tuple(times), tuple(rows))

    def to_json(self) -> dict[str, Any]:
        """A JSON-able form: ``{"joints": [...], "points": [{"t": ..., "q": {...}}, ...]}``."""
        return {
            "joints": list(self.joints),
            "points": [
                {"t": round(t, 6), "q": {n: round(q, 6) for n, q in p.items()}}
                for t, p in self.points
            ],
        }


def _check_names(where: str, names: Iterable[str], known: Mapping[str, object]) -> None:
    for n in names:
        if n not in known:
            raise UnknownNameError(where, "joint", n, known)


def plan_motion(
    start: Mapping[str, float],
    goal: Mapping[str, float],
    speeds: Mapping[str, float] | None = None,
    *,
    t0: float = 0.0,
    limits: Mapping[str, tuple[float, float]] | None = None,
) -> JointTrajectory:
    """A synchronised straight-line motion from ``start`` to ``goal``.

    Args:
        start: current positions; must include every joint of ``goal``. Joints
            not in ``goal`` are left out of the trajectory (they do not move).
        goal: target positions of the joints to move.
        speeds: speed limit per joint; ``None`` means :func:`joint_speeds`.
        t0: start time of the motion (simulated seconds).
        limits: ``(lower, upper)`` per joint; ``None`` means :func:`joint_limits`.

    Returns:
        A two-knot trajectory (one knot when nothing moves) whose duration is
        ``max(|goal − start| / speed)``.

    Raises:
        InputError: unknown joint, a joint without a start value or a speed,
            a non-finite value, or a goal outside the joint's limits.
    """
    sp = joint_speeds() if speeds is None else speeds
    lim = joint_limits() if limits is None else limits
    _check_names("plan_motion goal", goal, sp)
    names = tuple(goal)
    duration = 0.0
    for n in names:
        if n not in start:
            raise InputError(f"plan_motion start[{n!r}]", "missing start position", "")
        q0, q1 = float(start[n]), float(goal[n])
        if not (math.isfinite(q0) and math.isfinite(q1)):
            raise InputError(f"plan_motion {n}", f"non-finite position {q0} → {q1}")
        if n in lim:
            lo, hi = lim[n]
            if not lo - 1e-9 <= q1 <= hi + 1e-9:
                raise InputError(
                    f"plan_motion goal[{n!r}]",
                    f"{q1:.4f} is outside the joint limits [{lo:.4f}, {hi:.4f}]",
                )
        speed = float(sp[n])
        if not speed > 0.0:
            raise InputError(f"plan_motion speeds[{n!r}]", f"speed must be positive, not {speed}")
        duration = max(duration, abs(q1 - q0) / speed)
    first = tuple(float(start[n]) for n in names)
    last = tuple(float(goal[n]) for n in names)
    if duration == 0.0:
        return JointTrajectory(names, (t0,), (first,))
    return JointTrajectory(names, (t0, t0 + duration), (first, last))


def plan_sequence(
    start: Mapping[str, float],
    goals: Iterable[Mapping[str, float]],
    speeds: Mapping[str, float] | None = None,
    *,
    t0: float = 0.0,
    limits: Mapping[str, tuple[float, float]] | None = None,
) -> JointTrajectory:
    """Several :func:`plan_motion` steps one after the other, as one trajectory.

    Each step starts from where the previous one left every joint, so a skill
    can write its motion as a list of waypoints (``[pre_grasp, grasp, lift]``).
    """
    state = dict(start)
    traj: JointTrajectory | None = None
    t = t0
    for goal in goals:
        step = plan_motion(state, goal, speeds, t0=t, limits=limits)
        traj = step if traj is None else traj.then(step)
        state.update(goal)
        t = traj.end_time
    if traj is None:
        names = tuple(start)
        return JointTrajectory(names, (t0,), (tuple(float(start[n]) for n in names),))
    return traj
