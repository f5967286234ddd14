"""Vectorised arm IK (NumPy) and the elevator search built on it.

:func:`arm_reach_many` solves the same equations as
:func:`homebot.robot.arm.arm_reach` for an array of targets at once (and,
optionally, one elevator position per target); :func:`reach_with_elevator`
uses it to find the elevator position nearest to the current one that brings
a target within reach, as the pickup and putdown skills need (paper, 3.2:
"calculating the translation, elevator height and all joints angles").

>>> import numpy as np
>>> batch = arm_reach_many(np.array([[0.7, 0.0, 1.0], [2.0, 0.0, 1.0]]))
>>> batch.ok.tolist(), batch.case.tolist()
([True, False], [3, 0])
>>> batch.result(1).code.value
'out_of_reach'
>>> sol = reach_with_elevator(0.6, 0.0, 0.5, current_elevator=0.7)
>>> sol.ok, round(sol.elevator, 3)
(True, 0.415)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from homebot.robot.arm import (
    ArmJoints,
    ArmResult,
    ArmSolution,
    IKFailure,
    IKFailureCode,
    arm_reach,
)
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec

__all__ = [
    "FAILURE_CODES",
    "ArmBatch",
    "arm_reach_many",
    "reach_with_elevator",
    "unreachable_at_any_elevator",
]

FAILURE_CODES: tuple[IKFailureCode, ...] = tuple(IKFailureCode)
"""``ArmBatch.code`` indexes this tuple (``-1`` where the solve succeeded)."""

_EPS = 1e-9


@dataclass(frozen=True, eq=False)
class ArmBatch:
    """The IK solutions of many targets, as parallel arrays.

    Attributes:
        targets: ``(N, 3)`` targets in the base frame.
        elevator: ``(N,)`` elevator positions used.
        joints: ``(N, 5)`` joint values (yaw, shoulder, elbow, wrist pitch, wrist roll);
            NaN where the solve failed.
        ok: ``(N,)`` whether each target was reached.
        case: ``(N,)`` case of figure 3 (1–6), 0 where it failed.
        family: ``(N,)`` equation used (4 or 5), 0 where it failed.
        code: ``(N,)`` index into :data:`FAILURE_CODES`, ``-1`` where it succeeded.
        spec: the robot the solutions are for.
    """

    targets: NDArray[np.float64]
    elevator: NDArray[np.float64]
    joints: NDArray[np.float64]
    ok: NDArray[np.bool_]
    case: NDArray[np.int8]
    family: NDArray[np.int8]
    code: NDArray[np.int8]
    spec: KejiaSpec = DEFAULT_SPEC

    def __len__(self) -> int:
        return int(self.ok.shape[0])

    def result(self, i: int) -> ArmResult:
        """Solution ``i`` as a scalar result (a failure gets its reason from :func:`arm_reach`)."""
        x, y, z = (float(v) for v in self.targets[i])
        if not self.ok[i]:
            return arm_reach(x, y, z, elevator=float(self.elevator[i]), spec=self.spec)
        q = self.joints[i]
        return ArmSolution(
            ArmJoints(*(float(v) for v in q)),
            float(self.elevator[i]),
            int(self.case[i]),
            int(self.family[i]),
            (x, y, z),
        )


def _within(v: NDArray[np.float64], lim: tuple[float, float]) -> NDArray[np.bool_]:
    return (v >= lim[0] - _EPS) & (v <= lim[1] + _EPS)


def arm_reach_many(
    targets: ArrayLike,
    *,
    elevator: float | ArrayLike | None = None,
    spec: KejiaSpec = DEFAULT_SPEC,
    family: int | None = None,
) -> ArmBatch:
    """Solve the arm IK for ``(N, 3)`` targets at once.

    Same equations, corrections, limits and family choice as
    :func:`homebot.robot.arm.arm_reach`; the results agree with it target
    by target.

    Args:
        targets: ``(N, 3)`` points in the base frame (a single ``(3,)`` point is allowed).
        elevator: one position for all, ``(N,)`` positions, or ``None`` for the top.
        spec: the robot.
        family: 4 or 5 to force one equation, ``None`` for (4) then (5).

    Returns:
        An :class:`ArmBatch`.
    """
    if family not in (None, 4, 5):
        raise ValueError(f"family must be 4, 5 or None, not {family!r}")
    pts = np.atleast_2d(np.asarray(targets, dtype=np.float64))
    if pts.ndim != 2 or pts.shape[1] != 3:
        raise ValueError(f"targets must have shape (N, 3), not {pts.shape}")
    n = pts.shape[0]
    arm = spec.arm
    travel = spec.elevator.travel
    elev = np.broadcast_to(
        np.asarray(travel if elevator is None else elevator, dtype=np.float64), (n,)
    ).copy()
    code = np.full(n, -1, dtype=np.int8)

    def fail(mask: NDArray[np.bool_], c: IKFailureCode) -> None:
        code[(code < 0) & mask] = FAILURE_CODES.index(c)

    fail(np.asarray(~np.isfinite(pts).all(axis=1)), IKFailureCode.INVALID_TARGET)
    fail(~(np.isfinite(elev) & (elev >= -_EPS) & (elev <= travel + _EPS)), IKFailureCode.ELEVATOR)
    ax, ay, az_top = arm.shoulder_xyz
    with np.errstate(invalid="ignore", divide="ignore"):
        dx = pts[:, 0] - ax
        dy = pts[:, 1] - ay
        dz = pts[:, 2] - (az_top - (travel - elev))
        d_xy = np.hypot(dx, dy)
        yaw = np.where(d_xy > _EPS, np.arctan2(dy, dx), 0.0)
        fail(~_within(yaw, arm.yaw_limits), IKFailureCode.YAW_LIMIT)
        l1, l2, l3 = arm.l1, arm.l2, arm.l3
        r_c = d_xy - l3
        l4 = np.hypot(r_c, dz)
        fail(l4 > l1 + l2 + 1e-9, IKFailureCode.OUT_OF_REACH)
        fail(l4 < max(abs(l1 - l2), 1e-6), IKFailureCode.TOO_CLOSE)
        theta = np.arctan2(dz, r_c)
        zeta = np.arccos(np.clip((l1 * l1 + l2 * l2 - l4 * l4) / (2.0 * l1 * l2), -1.0, 1.0))
        delta = np.arccos(np.clip((l1 * l1 + l4 * l4 - l2 * l2) / (2.0 * l1 * l4), -1.0, 1.0))
    eta = np.pi - zeta - delta
    q4 = np.stack([delta + theta, zeta - np.pi, eta - theta], axis=1)
    q5 = np.stack([theta - delta, np.pi - zeta, -eta - theta], axis=1)

    def in_limits(q: NDArray[np.float64]) -> NDArray[np.bool_]:
        return (
            _within(q[:, 0], arm.shoulder_limits)
            & _within(q[:, 1], arm.elbow_limits)
            & _within(q[:, 2], arm.wrist_pitch_limits)
        )

    ok4 = in_limits(q4) if family in (None, 4) else np.zeros(n, dtype=bool)
    ok5 = in_limits(q5) if family in (None, 5) else np.zeros(n, dtype=bool)
    fail(~(ok4 | ok5), IKFailureCode.JOINT_LIMITS)
    ok = code < 0
    use4 = ok4
    q = np.where(use4[:, None], q4, q5)
    fam = np.where(use4, 4, 5).astype(np.int8)
    z_b = l1 * np.sin(q[:, 0])
    z_c = z_b + l2 * np.sin(q[:, 0] + q[:, 1])
    b_up = z_b >= 0.0
    c_up = z_c >= 0.0
    case4 = np.where(~b_up, 5, np.where(c_up, 1, 3))
    case5 = np.where(b_up, 6, np.where(c_up, 4, 2))
    case = np.where(use4, case4, case5).astype(np.int8)
    joints = np.column_stack([yaw, q, np.zeros(n)])
    joints[~ok] = np.nan
    case[~ok] = 0
    fam[~ok] = 0
    return ArmBatch(pts, elev, joints, ok, case, fam, code, spec)


def unreachable_at_any_elevator(
    targets: ArrayLike, *, spec: KejiaSpec = DEFAULT_SPEC
) -> NDArray[np.bool_]:
    """``(N,)``: targets that :func:`arm_reach_many` fails at every elevator position.

    The elevator moves the shoulder up and down only, so a target beyond the
    yaw limits (the very test of :func:`arm_reach_many`), or horizontally
    farther from the wrist circle than the two links reach (with a margin far
    above rounding), fails wherever the elevator is. ``False`` means "maybe
    reachable": the full solve decides. Callers that search elevator
    positions skip the rows this marks (:func:`homebot.skills.reach.plan_reach`).
    """
    pts = np.atleast_2d(np.asarray(targets, dtype=np.float64))
    arm = spec.arm
    ax, ay, _ = arm.shoulder_xyz
    with np.errstate(invalid="ignore", divide="ignore"):
        dx = pts[:, 0] - ax
        dy = pts[:, 1] - ay
        d_xy = np.hypot(dx, dy)
        yaw = np.where(d_xy > _EPS, np.arctan2(dy, dx), 0.0)
        far = np.abs(d_xy - arm.l3) > arm.l1 + arm.l2 + 1e-6
    return np.asarray(~_within(yaw, arm.yaw_limits) | far)


def reach_with_elevator(
    x: float,
    y: float,
    z: float,
    current_elevator: float,
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
    resolution: float = 0.005,
    family: int | None = None,
) -> ArmResult:
    """Reach ``(x, y, z)``, moving the elevator only if the current position cannot.

    Elevator positions are tried nearest to ``current_elevator`` first, on a
    grid of ``resolution`` metres over the whole travel (all solved at once
    with :func:`arm_reach_many`).

    Args:
        x: target x in the base frame.
        y: target y in the base frame.
        z: target height above the floor.
        current_elevator: where the elevator is now (0 = bottom).
        spec: the robot.
        resolution: grid step of the search, in metres.
        family: as for :func:`homebot.robot.arm.arm_reach`.

    Returns:
        The solution at the chosen elevator position (its ``elevator``), or
        an :class:`IKFailure` saying why no position works.
    """
    here = arm_reach(x, y, z, elevator=current_elevator, spec=spec, family=family)
    if here.ok or here.code in (IKFailureCode.INVALID_TARGET, IKFailureCode.YAW_LIMIT):
        return here
    if not resolution > 0.0:
        raise ValueError(f"resolution must be positive, not {resolution!r}")
    travel = spec.elevator.travel
    cur = min(max(float(current_elevator), 0.0), travel) if math.isfinite(current_elevator) else 0.0
    grid = np.append(np.arange(0.0, travel, resolution), travel)
    grid = grid[np.argsort(np.abs(grid - cur), kind="stable")]
    batch = arm_reach_many(
        np.tile([x, y, z], (grid.size, 1)), elevator=grid, spec=spec, family=family
    )
    hits = np.flatnonzero(batch.ok)
    if hits.size:
        return batch.result(int(hits[0]))
    arm = spec.arm
    top = spec.shoulder_height(travel) + arm.l1 + arm.l2
    bottom = spec.shoulder_height(0.0) - arm.l1 - arm.l2
    target = (float(x), float(y), float(z))
    if z > top:
        why = f"z = {z:.3f} m is above the highest wrist height {top:.3f} m"
    elif z < bottom:
        why = f"z = {z:.3f} m is below the lowest wrist height {bottom:.3f} m"
    else:
        why = f"at the current position: {here.reason}"
    return IKFailure(
        IKFailureCode.ELEVATOR,
        f"no elevator position in [0, {travel:.2f}] m reaches {target}: {why}",
        target,
    )
