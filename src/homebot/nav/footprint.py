"""The robot's footprint and collision checks against a grid and round people.

The footprint (the chassis rectangle of :class:`~homebot.robot.spec.BaseSpec`)
is sampled at half the grid resolution, boundary and interior, so a check is a
single vectorised look-up. A collision is always reported: the body stops and
the navigator returns ``execution_failed``; nothing passes through walls.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.maps.grid import OccupancyGrid
from homebot.robot.spec import BaseSpec
from homebot.world.model import Pose

__all__ = ["Footprint"]


class Footprint:
    """A rectangular footprint, ready to be checked at any pose.

    Args:
        base: the chassis spec (length along x, width along y, centred on the base frame).
        spacing: sample spacing in metres (use at most half the grid resolution).
    """

    def __init__(self, base: BaseSpec, spacing: float) -> None:
        hx, hy = base.length / 2.0, base.width / 2.0
        nx = max(2, math.ceil(base.length / spacing) + 1)
        ny = max(2, math.ceil(base.width / spacing) + 1)
        gx, gy = np.meshgrid(np.linspace(-hx, hx, nx), np.linspace(-hy, hy, ny))
        self.points = np.column_stack((gx.ravel(), gy.ravel()))
        self.half = (hx, hy)

    def world_points(self, pose: Pose) -> np.ndarray:
        """The sample points in the map frame at ``pose``, ``(n, 2)``."""
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        p = self.points
        return np.column_stack(
            (pose.x + c * p[:, 0] - s * p[:, 1], pose.y + s * p[:, 0] + c * p[:, 1])
        )

    def hits_grid(self, grid: OccupancyGrid, pose: Pose) -> bool:
        """True when the footprint at ``pose`` overlaps a blocked (or off-map) cell."""
        pts = self.world_points(pose)
        rows, cols = grid.world_to_cells(pts[:, 0], pts[:, 1])
        inside = (rows >= 0) & (cols >= 0) & (rows < grid.rows) & (cols < grid.cols)
        if not inside.all():
            return True
        return bool(grid.blocked[rows, cols].any())

    def distance_to_circle(self, pose: Pose, cx: float, cy: float) -> float:
        """Distance from the footprint rectangle at ``pose`` to the point ``(cx, cy)``."""
        c, s = math.cos(pose.yaw), math.sin(pose.yaw)
        dx, dy = cx - pose.x, cy - pose.y
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        hx, hy = self.half
        ex, ey = max(abs(lx) - hx, 0.0), max(abs(ly) - hy, 0.0)
        return math.hypot(ex, ey)

    def hits_circles(self, pose: Pose, circles: np.ndarray) -> int:
        """Index of the first circle ``(x, y, r)`` the footprint overlaps, or -1."""
        for i, (cx, cy, r) in enumerate(np.asarray(circles, dtype=np.float64)):
            if self.distance_to_circle(pose, float(cx), float(cy)) < r:
                return i
        return -1
