"""Where to put the base, the elevator and the arm to work at a point (paper 3.2, step c).

A grasp or a placement needs four hand positions with the last link level:
*pre* (``back`` metres short of the point, towards the shoulder), *at* (the
point), *lifted* (``lift`` above it) and *pre-lifted* (both). For pickup the
hand goes pre → at → (close) → lifted → pre-lifted; for putdown
pre-lifted → lifted → at → (open) → pre. :func:`plan_reach` solves all four
with the paper's IK (:func:`~homebot.robot.arm_batch.arm_reach_many`) for
every base translation along the heading in the allowed range and every
elevator position at once, and picks the combination that takes least time
(translation at the approach speed, elevator and arm joints at their speeds).

>>> from homebot.world.model import Pose
>>> plan = plan_reach(Pose(0.0, 0.0, 0.0), (0.75, 0.1, 0.8), elevator=0.7, shifts=(0.0, 0.2))
>>> plan.ok, 0.0 <= plan.elevator <= 0.7
(True, True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from homebot.robot.arm import ArmJoints, IKFailureCode
from homebot.robot.arm_batch import (
    arm_reach_many,
    reach_with_elevator,
    unreachable_at_any_elevator,
)
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.skills.geometry import Vec3, to_base
from homebot.world.model import Pose

__all__ = ["ReachPlan", "ReachFailure", "plan_reach", "APPROACH_SPEED"]

APPROACH_SPEED = 0.15
"""Base speed (m/s) of the short translations near furniture."""


@dataclass(frozen=True)
class ReachPlan:
    """How to reach a point: base shift, elevator position and the four arm poses.

    Attributes:
        shift: base translation along its heading (m, negative = back).
        elevator: elevator position for the whole motion.
        pre: arm joints with the hand ``back`` short of the point.
        at: arm joints with the hand at the point.
        lifted: arm joints with the hand ``lift`` above the point.
        pre_lifted: arm joints with the hand short of and above the point.
        target: the point in the base frame after the shift.
    """

    shift: float
    elevator: float
    pre: ArmJoints
    at: ArmJoints
    lifted: ArmJoints
    pre_lifted: ArmJoints
    target: Vec3

    @property
    def ok(self) -> Literal[True]:
        """Always True."""
        return True


@dataclass(frozen=True)
class ReachFailure:
    """No base shift and elevator position reach the point.

    Attributes:
        code: the IK failure at the nearest shift (``invalid_target`` for NaN/inf).
        reason: a human reason naming the bound.
    """

    code: IKFailureCode
    reason: str

    @property
    def ok(self) -> Literal[False]:
        """Always False."""
        return False


def _shifted(base: Pose, s: float) -> Pose:
    return Pose(base.x + s * math.cos(base.yaw), base.y + s * math.sin(base.yaw), base.yaw)


def plan_reach(
    base: Pose,
    target: Vec3,
    *,
    elevator: float,
    shifts: tuple[float, float] = (0.0, 0.0),
    back: float = 0.08,
    lift: float = 0.05,
    start: ArmJoints | None = None,
    spec: KejiaSpec = DEFAULT_SPEC,
    shift_step: float = 0.02,
    elevator_step: float = 0.02,
) -> ReachPlan | ReachFailure:
    """The quickest base shift and elevator position from which the arm reaches ``target``.

    Args:
        base: the base pose now.
        target: the point for the gripper centre, in the map frame.
        elevator: the elevator position now.
        shifts: ``(lowest, highest)`` base translation along the heading allowed.
        back: horizontal distance of the pre pose short of the point.
        lift: height of the lifted poses above the point.
        start: the arm joints now; when given, the arm's motion time through the
            four poses counts in the choice (so it does not swap elbow up and down).
        spec: the robot.
        shift_step: grid step of the translations tried.
        elevator_step: grid step of the elevator positions tried.

    Returns:
        A :class:`ReachPlan`, or a :class:`ReachFailure` with the reason.
    """
    if not all(math.isfinite(v) for v in target):
        return ReachFailure(
            IKFailureCode.INVALID_TARGET, f"arm target {target} is not a finite point"
        )
    lo, hi = (float(v) for v in shifts)
    if not (math.isfinite(lo) and math.isfinite(hi)) or hi < lo:
        return ReachFailure(IKFailureCode.INVALID_TARGET, f"bad base shift range {shifts}")
    s_grid = np.unique(
        np.append(np.arange(lo, hi + 1e-9, shift_step), [0.0] if lo <= 0 <= hi else [])
    )
    travel = spec.elevator.travel
    e_grid = np.append(np.arange(0.0, travel, elevator_step), travel)
    ax, ay, _ = spec.arm.shoulder_xyz
    pts = []
    for s in s_grid:
        tx, ty, tz = to_base(_shifted(base, float(s)), target)
        ux, uy = tx - ax, ty - ay
        n = math.hypot(ux, uy) or 1.0
        px, py = tx - back * ux / n, ty - back * uy / n
        pts.append(((px, py, tz), (tx, ty, tz), (tx, ty, tz + lift), (px, py, tz + lift)))
    every = np.asarray(pts, dtype=np.float64)  # (S, 4, 3)
    # shifts with a pose no elevator position reaches fail in every column: solve only the others
    rows = np.flatnonzero(
        ~unreachable_at_any_elevator(every.reshape(-1, 3), spec=spec).reshape(-1, 4).any(axis=1)
    )
    if rows.size == 0:
        return _failure(base, target, elevator, s_grid, spec)
    four, shift = every[rows], s_grid[rows]
    ns, ne = rows.size, e_grid.size
    flat = np.repeat(four[:, None, :, :], ne, axis=1).reshape(-1, 3)  # (S*E*4, 3)
    elev = np.repeat(np.tile(e_grid, ns), 4)
    batch = arm_reach_many(flat, elevator=elev, spec=spec)
    ok = batch.ok.reshape(ns, ne, 4).all(axis=2)
    if not ok.any():
        return _failure(base, target, elevator, s_grid, spec)
    q_all = batch.joints.reshape(ns, ne, 4, 5)
    cost = (
        np.abs(shift)[:, None] / APPROACH_SPEED
        + np.abs(e_grid - elevator)[None, :] / spec.elevator.speed
    )
    if start is not None:  # the arm's own motion time through the four poses
        q0 = np.broadcast_to(np.asarray(start.as_tuple()), (ns, ne, 1, 5))
        seq = np.concatenate([q0, q_all], axis=2)
        steps = np.nan_to_num(np.abs(np.diff(seq, axis=2)), nan=np.inf)
        cost = cost + steps.max(axis=3).sum(axis=2) / spec.arm.joint_speed
    cost = np.where(ok, cost, np.inf)
    i, j = np.unravel_index(int(np.argmin(cost)), cost.shape)
    q = q_all[i, j]
    joints = [ArmJoints(*(float(v) for v in row)) for row in q]
    return ReachPlan(
        float(shift[i]),
        float(e_grid[j]),
        joints[0],
        joints[1],
        joints[2],
        joints[3],
        tuple(float(v) for v in four[i, 1]),  # type: ignore[arg-type]
    )


def _failure(
    base: Pose, target: Vec3, elevator: float, s_grid: np.ndarray, spec: KejiaSpec
) -> ReachFailure:
    """The reason at the translation that brings the point nearest to the shoulder."""
    ax = spec.arm.shoulder_xyz[0]
    best = min(
        (float(s) for s in s_grid),
        key=lambda s: abs(to_base(_shifted(base, s), target)[0] - ax - 0.45),
    )
    x, y, z = to_base(_shifted(base, best), target)
    res = reach_with_elevator(x, y, z, elevator, spec=spec)
    if res.ok:  # the point itself is fine, the approach or the lift is not
        return ReachFailure(
            IKFailureCode.JOINT_LIMITS,
            f"the point ({x:.2f}, {y:.2f}, {z:.2f}) in the base frame is reachable, "
            "but not the approach to it",
        )
    return ReachFailure(res.code, res.reason)
