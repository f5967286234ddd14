"""Arm kinematics of Kejia: the paper's closed-form IK (equations 1–5) and its FK.

The arm is a yaw joint followed by three pitch joints A (shoulder), B (elbow)
and C (wrist pitch) and a wrist roll; the last link CD is kept parallel to the
ground (section 3.1.3, figure 3 of the seed paper). The yaw axis is vertical
through A, so A, B, C and D always lie in one vertical plane.

Angle convention (see ``docs/arm_ik.md``): joint values follow
:class:`homebot.robot.spec.ArmSpec` — each pitch is measured from the previous
link (the shoulder from the horizontal), positive upwards, and all zeros is the
arm stretched straight forward. The paper's α = ∠HAB (H straight below A) is
``shoulder + π/2``; its β and γ are the elbow and wrist values unchanged.

Failures are values, not exceptions: :func:`arm_reach` returns an
:class:`ArmSolution` (``ok`` is True) or an :class:`IKFailure` (``ok`` is
False, ``reason`` says why) — also for NaN or infinite targets.

>>> sol = arm_reach(0.7, 0.0, 1.0)
>>> sol.ok, sol.case, sol.family
(True, 3, 4)
>>> d = arm_fk(sol.joints, sol.elevator).d
>>> [round(v, 6) for v in d]
[0.7, 0.0, 1.0]
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from enum import StrEnum
from typing import Literal

from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec

__all__ = [
    "JOINT_NAMES",
    "ArmJoints",
    "ArmPoints",
    "ArmSolution",
    "IKFailureCode",
    "IKFailure",
    "ArmResult",
    "arm_fk",
    "arm_reach",
    "classify_case",
]

JOINT_NAMES: tuple[str, ...] = (
    "arm_yaw",
    "arm_shoulder",
    "arm_elbow",
    "arm_wrist_pitch",
    "arm_wrist_roll",
)
"""Arm joint names in chain order (the keys of :attr:`ArmSpec.limits`)."""

_EPS = 1e-9
Vec3 = tuple[float, float, float]


@dataclass(frozen=True)
class ArmJoints:
    """Arm joint values in radians (spec convention: zeros = stretched forward)."""

    yaw: float = 0.0
    shoulder: float = 0.0
    elbow: float = 0.0
    wrist_pitch: float = 0.0
    wrist_roll: float = 0.0

    def as_dict(self) -> dict[str, float]:
        """Joint name → value, with the names of :data:`JOINT_NAMES`."""
        return dict(zip(JOINT_NAMES, self.as_tuple(), strict=True))

    def as_tuple(self) -> tuple[float, float, float, float, float]:
        """``(yaw, shoulder, elbow, wrist_pitch, wrist_roll)``."""
        return (self.yaw, self.shoulder, self.elbow, self.wrist_pitch, self.wrist_roll)

    @classmethod
    def from_mapping(cls, joints: Mapping[str, float]) -> ArmJoints:
        """Build from a name → value mapping; missing joints are zero."""
        return cls(*(float(joints.get(n, 0.0)) for n in JOINT_NAMES))

    @property
    def paper_angles(self) -> tuple[float, float, float]:
        """The paper's ``(α, β, γ)``: α = ∠HAB from the downward vertical, β, γ relative."""
        return (self.shoulder + math.pi / 2.0, self.elbow, self.wrist_pitch)


@dataclass(frozen=True)
class ArmPoints:
    """The joints A, B, C and the gripper centre D in the base frame (metres)."""

    a: Vec3
    b: Vec3
    c: Vec3
    d: Vec3


@dataclass(frozen=True)
class ArmSolution:
    """A reachable target: the joint values and how they were found.

    Attributes:
        joints: the joint values.
        elevator: the elevator position the solution is for (0 = bottom).
        case: the case of the paper's figure 3 (1–6, see :func:`classify_case`).
        family: which of the paper's equations gave it: 4 (elbow up) or 5 (elbow down).
        target: the target ``(x, y, z)`` in the base frame.
    """

    joints: ArmJoints
    elevator: float
    case: int
    family: int
    target: Vec3

    @property
    def ok(self) -> Literal[True]:
        """Always True (an :class:`IKFailure` has ``ok`` False)."""
        return True

    @property
    def reason(self) -> str:
        """Always ``""``."""
        return ""


class IKFailureCode(StrEnum):
    """Why a target cannot be reached."""

    INVALID_TARGET = "invalid_target"
    OUT_OF_REACH = "out_of_reach"
    TOO_CLOSE = "too_close"
    YAW_LIMIT = "yaw_limit"
    JOINT_LIMITS = "joint_limits"
    ELEVATOR = "elevator"


@dataclass(frozen=True)
class IKFailure:
    """A target the arm cannot reach, with a human reason.

    Attributes:
        code: the kind of failure.
        reason: what is wrong and, where possible, what would help.
        target: the target as given.
    """

    code: IKFailureCode
    reason: str
    target: tuple[float, float, float]

    @property
    def ok(self) -> Literal[False]:
        """Always False."""
        return False


ArmResult = ArmSolution | IKFailure
"""What :func:`arm_reach` returns."""


def classify_case(family: int, z_b: float, z_c: float) -> int:
    """The case of figure 3 from the family and the heights of B and C relative to A.

    Odd cases come from equation (4) (elbow up: B above the line AC), even
    ones from equation (5) (elbow down); case ``2k`` mirrors case ``2k - 1``
    top to bottom:

    ====  ======  ===================  ====  ======  ===================
    case  family  heights              case  family  heights
    ====  ======  ===================  ====  ======  ===================
    1     (4)     B above A, C above A  2     (5)     B below A, C below A
    3     (4)     B above A, C below A  4     (5)     B below A, C above A
    5     (4)     B below A (C below B) 6     (5)     B above A (C above B)
    ====  ======  ===================  ====  ======  ===================

    >>> classify_case(4, 0.1, 0.2), classify_case(5, -0.1, 0.2), classify_case(5, 0.1, 0.3)
    (1, 4, 6)
    """
    b_up = z_b >= 0.0
    c_up = z_c >= 0.0
    if family == 4:
        if not b_up:
            return 5
        return 1 if c_up else 3
    if b_up:
        return 6
    return 4 if c_up else 2


def _fmt(p: tuple[float, float, float]) -> str:
    return "(" + ", ".join(f"{v:.3f}" for v in p) + ")"


def arm_fk(
    joints: ArmJoints | Mapping[str, float],
    elevator: float | None = None,
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
) -> ArmPoints:
    """Forward kinematics: the points A, B, C, D in the base frame.

    Args:
        joints: joint values (an :class:`ArmJoints` or a name → value mapping).
        elevator: elevator position (0 = bottom); ``None`` means the top.
        spec: the robot.

    Returns:
        The four points of the chain. The wrist roll turns the gripper about
        CD and does not move D.
    """
    q = joints if isinstance(joints, ArmJoints) else ArmJoints.from_mapping(joints)
    arm = spec.arm
    elev = spec.elevator.travel if elevator is None else elevator
    ax, ay, _ = arm.shoulder_xyz
    az = spec.shoulder_height(elev)
    cy, sy = math.cos(q.yaw), math.sin(q.yaw)
    e1 = q.shoulder
    e2 = e1 + q.elbow
    e3 = e2 + q.wrist_pitch
    r_b = arm.l1 * math.cos(e1)
    z_b = arm.l1 * math.sin(e1)
    r_c = r_b + arm.l2 * math.cos(e2)
    z_c = z_b + arm.l2 * math.sin(e2)
    r_d = r_c + arm.l3 * math.cos(e3)
    z_d = z_c + arm.l3 * math.sin(e3)

    def at(r: float, z: float) -> Vec3:
        return (ax + r * cy, ay + r * sy, az + z)

    return ArmPoints(a=(ax, ay, az), b=at(r_b, z_b), c=at(r_c, z_c), d=at(r_d, z_d))


def _limit_problems(spec: KejiaSpec, q: tuple[float, float, float]) -> list[str]:
    arm = spec.arm
    out = []
    named = (
        ("shoulder", q[0], arm.shoulder_limits),
        ("elbow", q[1], arm.elbow_limits),
        ("wrist pitch", q[2], arm.wrist_pitch_limits),
    )
    for name, v, (lo, hi) in named:
        if v < lo - _EPS:
            out.append(f"{name} {math.degrees(v):.1f}° < {math.degrees(lo):.1f}°")
        elif v > hi + _EPS:
            out.append(f"{name} {math.degrees(v):.1f}° > {math.degrees(hi):.1f}°")
    return out


def arm_reach(
    x: float,
    y: float,
    z: float,
    *,
    elevator: float | None = None,
    spec: KejiaSpec = DEFAULT_SPEC,
    family: int | None = None,
    wrist_roll: float = 0.0,
) -> ArmResult:
    """Inverse kinematics: joint values that put the gripper centre D at ``(x, y, z)``.

    Implements the paper's equations (1)–(5) with two corrections (see
    ``docs/arm_ik.md``): the wrist C lies ``l3`` before D horizontally, so
    ``l4 = |AC| = sqrt((d_xy − l3)² + z²)`` and ``θ = atan2(z, d_xy − l3)``
    with ``d_xy`` the horizontal distance from A (the paper writes ``d`` and
    ``arctan(z / l4)``).

    Args:
        x: target x in the base frame (metres, forward).
        y: target y in the base frame (left).
        z: target height above the floor.
        elevator: elevator position (0 = bottom); ``None`` means the top.
        spec: the robot.
        family: 4 or 5 to force one equation; ``None`` tries (4) first and
            falls back to (5) when (4) breaks a joint limit, as the paper does.
        wrist_roll: the wrist roll to report (it does not move D).

    Returns:
        An :class:`ArmSolution`, or an :class:`IKFailure` whose ``reason``
        names the violated bound (distance or joint limit).
    """
    target = (float(x), float(y), float(z))
    if not all(math.isfinite(v) for v in target):
        return IKFailure(
            IKFailureCode.INVALID_TARGET, f"target {target} is not a finite point", target
        )
    arm = spec.arm
    elev = spec.elevator.travel if elevator is None else float(elevator)
    if not (math.isfinite(elev) and -_EPS <= elev <= spec.elevator.travel + _EPS):
        return IKFailure(
            IKFailureCode.ELEVATOR,
            f"elevator position {elev} is outside [0, {spec.elevator.travel}]",
            target,
        )
    ax, ay, _ = arm.shoulder_xyz
    dx, dy, dz = target[0] - ax, target[1] - ay, target[2] - spec.shoulder_height(elev)
    # Equation (1): distances in the arm plane (relative to A).
    d_xy = math.hypot(dx, dy)
    yaw = math.atan2(dy, dx) if d_xy > _EPS else 0.0
    ylo, yhi = arm.yaw_limits
    if not ylo - _EPS <= yaw <= yhi + _EPS:
        return IKFailure(
            IKFailureCode.YAW_LIMIT,
            f"target {_fmt(target)} needs arm yaw {math.degrees(yaw):.1f}°, outside "
            f"[{math.degrees(ylo):.0f}°, {math.degrees(yhi):.0f}°] (turn the base towards it)",
            target,
        )
    l1, l2, l3 = arm.l1, arm.l2, arm.l3
    r_c = d_xy - l3  # horizontal offset of the wrist C from A (corrected eq. 3)
    l4 = math.hypot(r_c, dz)
    if l4 > l1 + l2 + 1e-9:
        return IKFailure(
            IKFailureCode.OUT_OF_REACH,
            f"target {_fmt(target)} puts the wrist {l4:.3f} m from the shoulder, more than "
            f"l1 + l2 = {l1 + l2:.3f} m (move the base closer or change the elevator)",
            target,
        )
    if l4 < max(abs(l1 - l2), 1e-6):
        return IKFailure(
            IKFailureCode.TOO_CLOSE,
            f"target {_fmt(target)} puts the wrist {l4:.3f} m from the shoulder, too close "
            f"to fold the arm (step the base back)",
            target,
        )
    # Equation (2), corrected: angle of AC above the horizontal.
    theta = math.atan2(dz, r_c)
    # Equation (3): the triangle ABC.
    zeta = math.acos(_clip((l1 * l1 + l2 * l2 - l4 * l4) / (2.0 * l1 * l2)))
    delta = math.acos(_clip((l1 * l1 + l4 * l4 - l2 * l2) / (2.0 * l1 * l4)))
    eta = math.pi - zeta - delta
    families = (4, 5) if family is None else (family,)
    problems: list[str] = []
    for fam in families:
        if fam == 4:  # equation (4): α = π/2 + δ + θ, β = ζ − π, γ = η − θ
            q = (delta + theta, zeta - math.pi, eta - theta)
        elif fam == 5:  # equation (5): α = π/2 − δ + θ, β = π − ζ, γ = −η − θ
            q = (theta - delta, math.pi - zeta, -eta - theta)
        else:
            raise ValueError(f"family must be 4, 5 or None, not {fam!r}")
        bad = _limit_problems(spec, q)
        if bad:
            problems.append(f"eq. ({fam}): " + ", ".join(bad))
            continue
        z_b = l1 * math.sin(q[0])
        z_c = z_b + l2 * math.sin(q[0] + q[1])
        joints = ArmJoints(yaw, q[0], q[1], q[2], wrist_roll)
        return ArmSolution(joints, elev, classify_case(fam, z_b, z_c), fam, target)
    return IKFailure(
        IKFailureCode.JOINT_LIMITS,
        f"target {_fmt(target)} breaks joint limits: " + "; ".join(problems),
        target,
    )


def _clip(v: float) -> float:
    return -1.0 if v < -1.0 else 1.0 if v > 1.0 else v
