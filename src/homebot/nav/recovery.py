"""Navigation recovery: plan around the place where the local controller stalled.

The global planner sees the robot as a circle on the grid; the local planner
(DWA, and slow path tracking in tight spots) moves the real rectangle with a
safety margin. So a way can be on the plan and still be one the controller
cannot drive: a bend in a passage too tight to turn the rectangle in, a gap it
cannot line up with. Re-planning on the same costmap gives the same path
again. When a drive has been stuck for ``NavConfig.blocked_time`` (the point at
which it used to give up), :func:`stall_point` names where it could not get on
— the path a little ahead of the robot — and the drive raises the planning
cost of a disc there (:meth:`homebot.nav.costmap.Costmap.penalise`: passable,
never lethal) and re-plans on the whole map, at most ``NavConfig.recoveries``
(default :data:`RECOVERIES`) times per drive. Another way is taken when there
is one; when the stalled one is the only way, it is planned again, and after
the last recovery the drive ends ``blocked`` with the reason "no safe way
forward" and the count.

Everything here is a pure function of the path and the pose: no clock, no
random draw, so the Python loop (:mod:`homebot.nav.drive`) and the compiled
one (:mod:`homebot.nav.drive_compiled`) recover alike.
"""

from __future__ import annotations

import numpy as np

__all__ = ["RECOVERIES", "STALL_AHEAD", "STALL_COST", "STALL_RADIUS", "stall_point"]

RECOVERIES = 3
"""Re-plans around a stall a drive makes before it ends blocked (``NavConfig``'s default)."""

STALL_AHEAD = 0.3
"""How far along the path beyond its nearest point (m) the stall disc is centred."""

STALL_RADIUS = 0.5
"""Radius (m) of a stall disc: the robot's half-diagonal and a margin."""

STALL_COST = 40.0
"""Planning cost added per metre inside a stall disc: a way round up to about this
many times the disc's width longer is preferred."""


def stall_point(points: np.ndarray, along: np.ndarray, idx: int) -> tuple[float, float]:
    """Where the robot could not get on: the path ``STALL_AHEAD`` beyond point ``idx``.

    Args:
        points: the global path ``(n, 2)``.
        along: the arc length at each point.
        idx: the path point nearest the robot.

    Returns:
        The first path point at least ``STALL_AHEAD`` further along (the goal when
        the path ends sooner).
    """
    n = points.shape[0]
    j = min(int(np.searchsorted(along, along[idx] + STALL_AHEAD)), n - 1)
    return (float(points[j, 0]), float(points[j, 1]))
