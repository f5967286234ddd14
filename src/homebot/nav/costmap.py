"""The navigation costmap: static map, closed-door leaves and laser marks, inflated.

Layers, as in ROS move_base:

* **static**: the robot's map (an :class:`~homebot.maps.grid.OccupancyGrid`;
  occupied and unknown cells are obstacles), plus rectangles the robot learned
  are blocked (a door it saw closed, :meth:`Costmap.block`).
* **marks**: obstacles the laser saw that the map does not explain (people,
  a closed door it believed open), within ``obstacle_range`` of the laser. A
  mark is cleared when a later beam passes through its cell.

Inflation is by the footprint's circumscribed radius plus one cell: a robot
centre closer than :attr:`Costmap.inflation` to an obstacle could touch it, so
those cells are *lethal*. The static distance field (metres to the nearest
static obstacle) is an EDT computed once per change of the static layer; the
planning cost grid (coarser, for Dijkstra) only when the planner asks after a
change.
"""

from __future__ import annotations

import math

import numpy as np
from scipy import ndimage

from homebot.maps.grid import OccupancyGrid
from homebot.robot.spec import BaseSpec
from homebot.sim.laser import LaserScan
from homebot.world.model import Rect

__all__ = ["Costmap"]


class Costmap:
    """Obstacles for navigation, with distance fields and a planning cost grid.

    Args:
        grid: the robot's map.
        base: the chassis (its circumscribed radius sets the inflation).
        plan_resolution: cell size of the planning grid (a multiple of the map's).
        obstacle_range: laser hits farther than this are not marked.
        wall_bias: extra planning cost near obstacles (keeps paths off the walls).
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        base: BaseSpec,
        *,
        plan_resolution: float = 0.1,
        obstacle_range: float = 3.0,
        wall_bias: float = 4.0,
    ) -> None:
        self.grid = grid
        self.base = base
        self.inflation = base.circumscribed_radius + grid.resolution
        self.factor = max(1, round(plan_resolution / grid.resolution))
        self.obstacle_range = obstacle_range
        self.wall_bias = wall_bias
        self._static = np.array(grid.blocked, dtype=bool)
        self.marks = np.zeros(grid.occupied.shape, dtype=bool)
        self.version = 0
        self._plan_version = -1
        self._plan_costs: np.ndarray | None = None
        self._mark_pts = np.zeros((0, 2))
        self._recompute_static()

    # ---- static layer ------------------------------------------------------
    def _recompute_static(self) -> None:
        self.static_dist = ndimage.distance_transform_edt(~self._static) * self.grid.resolution
        self._dist_flat = self.static_dist.ravel()
        self.version += 1

    def block(self, rect: Rect) -> None:
        """Make the cells in ``rect`` static obstacles (e.g. the leaf of a door seen closed)."""
        rs, cs = self.grid.rect_slices(rect)
        self._static[rs, cs] = True
        self._recompute_static()

    @property
    def static(self) -> np.ndarray:
        """The static obstacle layer (read-only view)."""
        v = self._static.view()
        v.flags.writeable = False
        return v

    # ---- look-ups --------------------------------------------------------------
    def clearance(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        """Distance (m) from each point to the nearest static obstacle; 0 off the map."""
        g = self.grid
        rows, cols = g.world_to_cells(xs, ys)
        inside = (rows >= 0) & (cols >= 0) & (rows < g.rows) & (cols < g.cols)
        flat = np.where(inside, rows * g.cols + cols, 0)
        return np.where(inside, self._dist_flat[flat], 0.0)

    def is_lethal(self, x: float, y: float) -> bool:
        """True when a robot centred at ``(x, y)`` could touch a static obstacle or a mark."""
        d = float(self.clearance(np.array([x]), np.array([y]))[0])
        if d < self.inflation:
            return True
        pts = self._mark_pts
        if pts.shape[0] == 0:
            return False
        return bool(np.min(np.hypot(pts[:, 0] - x, pts[:, 1] - y)) < self.inflation)

    @property
    def mark_points(self) -> np.ndarray:
        """Centres of the marked cells, ``(m, 2)``."""
        return self._mark_pts

    # ---- marks -----------------------------------------------------------------
    def update(self, scan: LaserScan) -> int:
        """Fold a scan into the marks layer; returns how many marks changed.

        A hit within ``obstacle_range`` whose cell lies more than two cells from any
        static obstacle is marked (so range noise on walls never marks). A mark in the
        scan's field of view and range is cleared when its beam reads farther than it.
        """
        g = self.grid
        res = g.resolution
        changed = 0
        lp = scan.pose
        rng = scan.ranges
        sp = scan.spec
        # clear marks the beams now pass through
        if self._mark_pts.shape[0]:
            dx = self._mark_pts[:, 0] - lp.x
            dy = self._mark_pts[:, 1] - lp.y
            dist = np.hypot(dx, dy)
            bearing = np.arctan2(dy, dx) - lp.yaw
            bearing = (bearing + math.pi) % (2 * math.pi) - math.pi
            beam = np.rint((bearing - sp.angle_min) / sp.angle_increment).astype(np.intp)
            seen = (beam >= 0) & (beam < sp.beams) & (dist < self.obstacle_range)
            beam = np.clip(beam, 0, sp.beams - 1)
            gone = seen & (rng[beam] > dist + 2.0 * res)
            if gone.any():
                rows, cols = g.world_to_cells(self._mark_pts[gone, 0], self._mark_pts[gone, 1])
                self.marks[rows, cols] = False
                changed += int(gone.sum())
        # add new marks
        near = (rng < self.obstacle_range) & (rng < sp.range_max)
        if near.any():
            a = scan.angles[near] + lp.yaw
            hx = lp.x + rng[near] * np.cos(a)
            hy = lp.y + rng[near] * np.sin(a)
            rows, cols = g.world_to_cells(hx, hy)
            inside = (rows >= 0) & (cols >= 0) & (rows < g.rows) & (cols < g.cols)
            rows, cols = rows[inside], cols[inside]
            new = (self.static_dist[rows, cols] > 2.0 * res) & ~self.marks[rows, cols]
            if new.any():
                self.marks[rows[new], cols[new]] = True
                changed += int(new.sum())
        if changed:
            r, c = np.nonzero(self.marks)
            self._mark_pts = np.column_stack(
                (g.origin[0] + (c + 0.5) * res, g.origin[1] + (r + 0.5) * res)
            )
            self.version += 1
        return changed

    def clear_marks(self) -> None:
        """Forget every mark."""
        self.marks[:] = False
        self._mark_pts = np.zeros((0, 2))
        self.version += 1

    # ---- planning grid -----------------------------------------------------------
    def plan_costs(self) -> np.ndarray:
        """The planning cost grid (``inf`` = lethal), coarsened by ``factor`` (max-pooled)."""
        if self._plan_costs is not None and self._plan_version == self.version:
            return self._plan_costs
        res = self.grid.resolution
        if self.marks.any():
            dist = ndimage.distance_transform_edt(~(self._static | self.marks)) * res
        else:
            dist = self.static_dist
        cost = np.where(
            dist < self.inflation,
            np.inf,
            1.0 + self.wall_bias * np.exp(-(dist - self.inflation) / 0.25),
        )
        f = self.factor
        if f > 1:
            rows, cols = cost.shape
            pr, pc = (-rows) % f, (-cols) % f
            cost = np.pad(cost, ((0, pr), (0, pc)), constant_values=np.inf)
            cost = cost.reshape(cost.shape[0] // f, f, cost.shape[1] // f, f).max(axis=(1, 3))
        self._plan_costs = cost
        self._plan_version = self.version
        return cost

    def plan_cell(self, x: float, y: float) -> tuple[int, int]:
        """The planning-grid cell of a map point."""
        r, c = self.grid.world_to_cell(x, y)
        return (r // self.factor, c // self.factor)

    def plan_cell_centre(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Map-frame centres of planning cells, ``(n, 2)``."""
        g = self.grid
        size = g.resolution * self.factor
        xs = g.origin[0] + (np.asarray(cols) + 0.5) * size
        ys = g.origin[1] + (np.asarray(rows) + 0.5) * size
        return np.column_stack((xs, ys))
