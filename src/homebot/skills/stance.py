"""Where the base can stand to work at a point on a piece of furniture (pickup, putdown).

The arm reaches about 0.4 m beyond its shoulder, so an object deep on a
table is out of reach from the near side and within reach from another.
:func:`stances` lists the base poses around the furniture's footprint —
every side, slid along it in :data:`STEP` steps, facing square into the
furniture or straight at the point — at the standoff distance, and
:func:`reaching_stances` keeps those the caller finds free to stand at and
from which the paper's IK (:func:`~homebot.skills.reach.plan_reach`) reaches
the point after the forward approach. Both the pickup/putdown skills (with
the rig's collision test) and ``world check``'s physical feasibility (with
the map's) use it, so a skill fails exactly where the check says no base
pose reaches.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass

from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.skills.geometry import Vec3, ray_to_rect, to_base
from homebot.skills.reach import plan_reach
from homebot.world.model import Pose, Rect

__all__ = ["Stance", "stances", "reaching_stances", "first_reaching", "STEP", "GAP"]

STEP = 0.1
"""Metres between two stances slid along one side."""
GAP = 0.06
"""Closest the chassis comes to the furniture after the approach (m), with a margin."""


@dataclass(frozen=True)
class Stance:
    """A base pose beside a piece of furniture.

    Attributes:
        pose: where the base stands (at the standoff distance).
        side: which side of the footprint: ``south``, ``north``, ``west`` or ``east``.
        lateral: metres between the pose and the point along the side.
        depth: metres of the point inside the footprint from that side.
    """

    pose: Pose
    side: str
    lateral: float
    depth: float


def stances(rect: Rect, point: tuple[float, float], standoff: float) -> list[Stance]:
    """Every stance around ``rect`` at ``standoff`` (m) from its edge, best guesses first.

    Per side, poses every :data:`STEP` along it (its ends included), each both
    square to the side and turned to face ``point``; ordered by how far the
    point lies from the pose (the arm's reach is what limits).
    """
    px, py = point
    out: list[Stance] = []
    sides = (
        ("south", rect.x1, rect.x2, lambda u: (u, rect.y1 - standoff), math.pi / 2, py - rect.y1),
        ("north", rect.x1, rect.x2, lambda u: (u, rect.y2 + standoff), -math.pi / 2, rect.y2 - py),
        ("west", rect.y1, rect.y2, lambda u: (rect.x1 - standoff, u), 0.0, px - rect.x1),
        ("east", rect.y1, rect.y2, lambda u: (rect.x2 + standoff, u), math.pi, rect.x2 - px),
    )
    for side, lo, hi, at, square, depth in sides:
        n = max(1, math.ceil((hi - lo) / STEP))
        along = px if side in ("south", "north") else py
        for k in range(n + 1):
            u = lo + (hi - lo) * k / n
            x, y = at(u)
            lateral = abs(u - along)
            out.append(Stance(Pose(x, y, square), side, lateral, depth))
            facing = math.atan2(py - y, px - x)
            if abs(math.atan2(math.sin(facing - square), math.cos(facing - square))) > 0.05:
                out.append(Stance(Pose(x, y, facing), side, lateral, depth))
    out.sort(key=lambda s: (math.hypot(s.pose.x - px, s.pose.y - py), s.lateral))
    return out


def approach_room(pose: Pose, rect: Rect, spec: KejiaSpec = DEFAULT_SPEC) -> float:
    """Metres the base may drive ahead from ``pose`` before its front edge nears ``rect``.

    Rays along the heading from five points of the chassis' front edge (its
    corners first reach a piece the robot faces at an angle); 0 when none hits.
    """
    c, s = math.cos(pose.yaw), math.sin(pose.yaw)
    hx, hy = spec.base.length / 2.0, spec.base.width / 2.0
    hits = []
    for f in (-1.0, -0.5, 0.0, 0.5, 1.0):
        x = pose.x + hx * c - f * hy * s
        y = pose.y + hx * s + f * hy * c
        d = ray_to_rect(Pose(x, y, pose.yaw), rect)
        if d is not None:
            hits.append(d)
    if not hits:
        return 0.0
    return max(0.0, min(hits) - GAP)


def reaching_stances(
    rect: Rect,
    target: Vec3,
    standoff: float,
    free: Callable[[Pose], bool],
    *,
    elevator: float = 0.0,
    spec: KejiaSpec = DEFAULT_SPEC,
    shift_step: float = 0.02,
) -> Iterator[Stance]:
    """The stances (in :func:`stances` order) that are ``free`` and from which the arm
    reaches ``target`` after driving forward to the furniture (lazily: stop when you
    have one). ``shift_step`` is the grid step of base shifts and elevator positions
    the IK tries; a multiple of the skills' 0.02 m gives a subset of their grid, so a
    stance found with a coarser step is one the skill finds too."""
    arm = spec.arm
    ax = arm.shoulder_xyz[0]
    stretch = arm.l1 + arm.l2 + arm.l3 + 0.01
    for st in stances(rect, (target[0], target[1]), standoff):
        # necessary conditions first (the stretched arm, at the best shift, reaches the
        # point's horizontal distance): most far stances end here without the IK, and
        # the cheapest test — with no limit to the approach — before the rays
        tx, ty, _ = to_base(st.pose, target)
        if math.hypot(tx - ax - max(tx - ax, -0.3), ty) > stretch:
            continue
        room = approach_room(st.pose, rect, spec)
        s = min(max(tx - ax, -0.3), room)
        if math.hypot(tx - ax - s, ty) > stretch or not free(st.pose):
            continue
        plan = plan_reach(
            st.pose,
            target,
            elevator=elevator,
            shifts=(-0.3, room),
            spec=spec,
            shift_step=shift_step,
            elevator_step=shift_step,
        )
        if plan.ok:
            yield st


def first_reaching(
    rect: Rect,
    target: Vec3,
    standoff: float,
    free: Callable[[Pose], bool],
    *,
    spec: KejiaSpec = DEFAULT_SPEC,
    shift_step: float = 0.04,
) -> Stance | None:
    """One free stance from which ``target`` is reachable, or ``None`` (a feasibility
    check: coarser IK grid, see :func:`reaching_stances`)."""
    return next(
        reaching_stances(rect, target, standoff, free, spec=spec, shift_step=shift_step), None
    )
