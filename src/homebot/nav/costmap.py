"""The navigation costmap: static map, closed-door leaves and laser marks, inflated.

Layers, as in ROS move_base:

* **static**: the robot's map (an :class:`~homebot.maps.grid.OccupancyGrid`;
  occupied and unknown cells are obstacles), plus rectangles the robot learned
  are blocked (a door it saw closed, :meth:`Costmap.block`).
* **marks**: obstacles the laser saw that the map does not explain (people,
  a closed door it believed open), within ``obstacle_range`` of the laser. A
  mark is cleared when a later beam passes through its cell.

* **stalls**: discs where the robot could not get on during the current drive
  (:meth:`Costmap.penalise`); they raise the planning cost there, never make it
  lethal, so a re-plan takes another way when there is one
  (:mod:`homebot.nav.recovery`). The drive clears them when it ends.

Inflation is by the footprint's circumscribed radius plus half a cell: a robot
centre closer than :attr:`Costmap.inflation` to an obstacle could touch it, so
those cells are *lethal*. The static distance field (metres to the nearest
static obstacle) is an EDT computed once per change of the static layer; the
planning cost grid (coarser, for Dijkstra) only when the planner asks after a
change.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.body.scan import LaserScan
from homebot.maps.grid import OccupancyGrid
from homebot.nav.edt import distance_transform
from homebot.nav.marks_kernel import plan_cost_kernel, update_marks_kernel
from homebot.robot.spec import BaseSpec, LaserSpec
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
        inflation_margin: added to the circumscribed radius (default half a cell, for
            the distance field's cell-centre discretisation).
    """

    def __init__(
        self,
        grid: OccupancyGrid,
        base: BaseSpec,
        *,
        plan_resolution: float = 0.05,
        obstacle_range: float = 3.0,
        wall_bias: float = 20.0,
        inflation_margin: float | None = None,
    ) -> None:
        self.grid = grid
        self.base = base
        margin = grid.resolution / 2.0 if inflation_margin is None else inflation_margin
        self.inflation = base.circumscribed_radius + margin
        self.factor = max(1, round(plan_resolution / grid.resolution))
        self.obstacle_range = obstacle_range
        self.wall_bias = wall_bias
        self._static = np.array(grid.blocked, dtype=bool)
        self.marks = np.zeros(grid.occupied.shape, dtype=bool)
        self.version = 0
        self._plan_version = -1
        self._plan_costs: np.ndarray | None = None
        self._mark_pts = np.zeros((0, 2))
        self.unexplained = np.zeros((0, 2))
        """Hits of the last update the static map does not explain, ``(k, 2)``."""
        yaw = grid.origin[2]
        self._frame = np.array(
            [grid.origin[0], grid.origin[1], math.cos(yaw), math.sin(yaw), grid.resolution]
        )
        # point look-ups run several times a tick: on an unrotated grid the cell is
        # floor((y - oy) / res), floor((x - ox) / res), exactly what world_to_cell gives
        self._aligned = yaw == 0.0
        self._ox, self._oy = float(grid.origin[0]), float(grid.origin[1])
        self._res = grid.resolution
        self._rows, self._cols = grid.rows, grid.cols
        self._cost_at_key: tuple[int, int, int] = (-1, -1, -1)
        self._cost_at = 1.0
        self._static_version = 0
        self._static_cost: tuple[int, np.ndarray] = (-1, np.zeros((0, 0)))
        self._penalties: list[tuple[float, float, float, float]] = []
        self._recompute_static()

    # ---- static layer ------------------------------------------------------
    def _recompute_static(self) -> None:
        self.static_dist = distance_transform(~self._static) * self.grid.resolution
        # padded by a ring of zeros, so that a clipped look-up off the map reads 0
        self._dist_pad = np.pad(self.static_dist, 1).ravel()
        self.version += 1
        self._static_version += 1

    def block(self, rect: Rect) -> None:
        """Make the cells in ``rect`` static obstacles (e.g. the leaf of a door seen closed)."""
        rs, cs = self.grid.rect_slices(rect)
        self._static[rs, cs] = True
        self._recompute_static()

    def unblock(self, rect: Rect) -> None:
        """Give the cells in ``rect`` back to the map (a door seen closed was opened)."""
        rs, cs = self.grid.rect_slices(rect)
        self._static[rs, cs] = self.grid.blocked[rs, cs]
        self._recompute_static()

    @property
    def dist_pad(self) -> np.ndarray:
        """The static distance field padded by a ring of zeros, flat (for compiled look-ups)."""
        return self._dist_pad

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
        if g.origin[2] == 0.0:
            inv = 1.0 / g.resolution
            c = ((xs - g.origin[0]) * inv + 1.0).astype(np.intp)
            r = ((ys - g.origin[1]) * inv + 1.0).astype(np.intp)
        else:
            r, c = g.world_to_cells(xs, ys)
            r += 1
            c += 1
        # np.minimum/np.maximum: np.clip's Python wrapper costs more than the work here
        c = np.minimum(np.maximum(c, 0), g.cols + 1)
        r = np.minimum(np.maximum(r, 0), g.rows + 1)
        out: np.ndarray = self._dist_pad[r * (g.cols + 2) + c]
        return out

    def clearance_at(self, x: float, y: float) -> float:
        """:meth:`clearance` of one point."""
        if self._aligned:
            r = math.floor((y - self._oy) / self._res)
            c = math.floor((x - self._ox) / self._res)
        else:
            r, c = self.grid.world_to_cell(x, y)
        if not (0 <= r < self._rows and 0 <= c < self._cols):
            return 0.0
        return float(self.static_dist[r, c])

    def is_lethal(self, x: float, y: float) -> bool:
        """True when a robot centred at ``(x, y)`` could touch a static obstacle or a mark."""
        if self.clearance_at(x, y) < self.inflation:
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
        """Fold a whole scan into the marks layer; see :meth:`update_beams`."""
        lp = scan.pose
        return self.update_beams(lp.x, lp.y, lp.yaw, scan.ranges, scan.spec)

    def update_beams(
        self, x: float, y: float, yaw: float, ranges: np.ndarray, spec: LaserSpec
    ) -> int:
        """Fold laser ranges into the marks layer; returns how many marks changed.

        Compiled (:func:`homebot.nav.marks_kernel.update_marks_kernel`); the same as
        :meth:`update_beams_reference`, which documents the rules.
        """
        g = self.grid
        unexplained = np.empty((ranges.shape[0], 2))
        changed, k = update_marks_kernel(
            x,
            y,
            yaw,
            np.ascontiguousarray(ranges, dtype=np.float64),
            spec.angle_min,
            spec.angle_increment,
            self.obstacle_range,
            spec.range_max,
            np.ascontiguousarray(self._mark_pts, dtype=np.float64).reshape(-1, 2),
            self.marks,
            self.static_dist,
            self._frame,
            unexplained,
        )
        self.unexplained = unexplained[:k]
        if changed:
            # flat indices, then row/col: the same order as np.nonzero, ~20x faster on 2D
            flat = np.flatnonzero(self.marks)
            r, c = flat // self._cols, flat % self._cols
            res = g.resolution
            self._mark_pts = np.column_stack(
                (g.origin[0] + (c + 0.5) * res, g.origin[1] + (r + 0.5) * res)
            )
            self.version += 1
        return int(changed)

    def update_beams_reference(
        self, x: float, y: float, yaw: float, ranges: np.ndarray, spec: LaserSpec
    ) -> int:
        """Fold laser ranges into the marks layer; returns how many marks changed (NumPy).

        ``ranges`` has one entry per beam of ``spec``; ``nan`` marks a beam that was
        not cast (it neither marks nor clears). A hit within ``obstacle_range``
        whose cell lies more than two cells from any static obstacle is marked (so
        range noise on walls never marks); such hits are kept in
        :attr:`unexplained`. A mark in range is cleared when the beams around its
        bearing all read farther than it.
        """
        g = self.grid
        res = g.resolution
        changed = 0
        n = ranges.shape[0]
        if self._mark_pts.shape[0]:
            dx = self._mark_pts[:, 0] - x
            dy = self._mark_pts[:, 1] - y
            dist = np.hypot(dx, dy)
            bearing = (np.arctan2(dy, dx) - yaw + math.pi) % (2 * math.pi) - math.pi
            beam = np.rint((bearing - spec.angle_min) / spec.angle_increment).astype(np.intp)
            seen = (beam >= 0) & (beam < n) & (dist < self.obstacle_range)
            b0 = np.clip(beam, 0, n - 1)
            read = np.fmin(
                np.fmin(ranges[np.maximum(b0 - 1, 0)], ranges[b0]),
                ranges[np.minimum(b0 + 1, n - 1)],
            )
            gone = seen & (read > dist + 2.0 * res)
            if gone.any():
                rows, cols = g.world_to_cells(self._mark_pts[gone, 0], self._mark_pts[gone, 1])
                self.marks[rows, cols] = False
                changed += int(gone.sum())
        near = ranges < min(self.obstacle_range, spec.range_max)
        self.unexplained = np.zeros((0, 2))
        if near.any():
            a = spec.angle_min + np.flatnonzero(near) * spec.angle_increment + yaw
            hx = x + ranges[near] * np.cos(a)
            hy = y + ranges[near] * np.sin(a)
            rows, cols = g.world_to_cells(hx, hy)
            inside = (rows >= 0) & (cols >= 0) & (rows < g.rows) & (cols < g.cols)
            rows, cols = rows[inside], cols[inside]
            odd = self.static_dist[rows, cols] > 2.0 * res
            if odd.any():
                self.unexplained = np.column_stack((hx[inside][odd], hy[inside][odd]))
                new = odd & ~self.marks[rows, cols]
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

    def adopt_marks(self, points: np.ndarray) -> None:
        """Take ``points`` (the marked cells' centres) after :attr:`marks` changed in place.

        The compiled control loop (:mod:`homebot.nav.drive_kernel`) folds scans into
        the marks grid itself; this brings the point list and the version up to date.
        """
        self._mark_pts = np.array(points, dtype=np.float64).reshape(-1, 2)
        self.version += 1

    def clear_marks(self) -> None:
        """Forget every mark."""
        self.marks[:] = False
        self._mark_pts = np.zeros((0, 2))
        self.version += 1

    # ---- stalls -------------------------------------------------------------------
    def penalise(self, x: float, y: float, radius: float, cost: float) -> None:
        """Add ``cost`` per metre to the planning cost of the cells within ``radius`` of a point.

        For a re-plan around a place the local controller could not get through:
        the cells stay passable (a way that is the only one is still planned), but
        every other way costs less unless it is ``cost`` times longer.
        """
        self._penalties.append((float(x), float(y), float(radius), float(cost)))
        self.version += 1

    def clear_penalties(self) -> None:
        """Forget every :meth:`penalise` (the drive that made them ended)."""
        if self._penalties:
            self._penalties.clear()
            self.version += 1

    @property
    def penalties(self) -> tuple[tuple[float, float, float, float], ...]:
        """The stall discs ``(x, y, radius, cost per metre)`` now in force."""
        return tuple(self._penalties)

    def _penalty_grid(self) -> np.ndarray:
        """The extra planning cost per metre of every map cell (zero outside the discs)."""
        g = self.grid
        extra = np.zeros((g.rows, g.cols))
        yaw = g.origin[2]
        c, s = math.cos(yaw), math.sin(yaw)
        res = g.resolution
        for x, y, radius, cost in self._penalties:
            dx, dy = x - g.origin[0], y - g.origin[1]
            gx, gy = c * dx + s * dy, -s * dx + c * dy  # the centre in the grid's frame
            r0 = max(0, math.floor((gy - radius) / res))
            r1 = min(g.rows, math.ceil((gy + radius) / res) + 1)
            c0 = max(0, math.floor((gx - radius) / res))
            c1 = min(g.cols, math.ceil((gx + radius) / res) + 1)
            if r0 >= r1 or c0 >= c1:
                continue
            ys = (np.arange(r0, r1) + 0.5) * res - gy
            xs = (np.arange(c0, c1) + 0.5) * res - gx
            inside = np.hypot(xs[None, :], ys[:, None]) < radius
            extra[r0:r1, c0:c1] += np.where(inside, cost, 0.0)
        return extra

    # ---- planning grid -----------------------------------------------------------
    def plan_costs(self) -> np.ndarray:
        """The planning cost grid (``inf`` = lethal), coarsened by ``factor`` (min-pooled)."""
        if self._plan_costs is not None and self._plan_version == self.version:
            return self._plan_costs
        res = self.grid.resolution
        marked = bool(self.marks.any())
        plain = not marked and not self._penalties
        if plain and self._static_cost[0] == self._static_version:
            # no marks: the static layer's costs, the same as last time it was unmarked
            self._plan_costs = self._static_cost[1]
            self._plan_version = self.version
            return self._static_cost[1]
        if marked:
            dist = distance_transform(~(self._static | self.marks)) * res
        else:
            dist = self.static_dist
        cost = np.where(
            dist < self.inflation,
            np.inf,
            1.0 + self.wall_bias * np.exp(-(dist - self.inflation) / 0.3),
        )
        if self._penalties:
            cost = cost + self._penalty_grid()
        f = self.factor
        if f > 1:
            rows, cols = cost.shape
            pr, pc = (-rows) % f, (-cols) % f
            cost = np.pad(cost, ((0, pr), (0, pc)), constant_values=np.inf)
            # min-pooled: a planning cell is passable when any of its cells is; safe because
            # lethal cells already keep the inflation radius (>> one planning cell) from
            # every obstacle, and the DWA checks the fine grid
            cost = cost.reshape(cost.shape[0] // f, f, cost.shape[1] // f, f).min(axis=(1, 3))
        self._plan_costs = cost
        self._plan_version = self.version
        if plain:
            self._static_cost = (self._static_version, cost)
        return cost

    def plan_cost_at(self, x: float, y: float) -> float:
        """The planning cost per metre at a point (1 in open space; 1 off the grid or lethal).

        The value :meth:`plan_costs` holds for the point's planning cell without the
        stall discs (:meth:`penalise`; the local planner's progress term is in metres
        of the ordinary cost), computed for that cell alone (the local planner asks
        every tick, and marks change often: rebuilding the whole grid each time
        would cost a millisecond).
        """
        r, c = self.plan_cell(x, y)
        key = (r, c, self.version)
        if key == self._cost_at_key:  # the robot often stays in a cell for a few ticks
            return self._cost_at
        f = self.factor
        r0, c0 = r * f, c * f
        if not (0 <= r0 < self._rows and 0 <= c0 < self._cols):
            return 1.0
        r1, c1 = min(r0 + f, self._rows), min(c0 + f, self._cols)
        cost = float(
            plan_cost_kernel(
                self.static_dist,
                r0,
                r1,
                c0,
                c1,
                np.ascontiguousarray(self._mark_pts, dtype=np.float64).reshape(-1, 2),
                self._frame,
                self.inflation,
                self.wall_bias,
            )
        )
        self._cost_at_key, self._cost_at = key, cost
        return cost

    def plan_cell(self, x: float, y: float) -> tuple[int, int]:
        """The planning-grid cell of a map point."""
        if self._aligned:
            r = math.floor((y - self._oy) / self._res)
            c = math.floor((x - self._ox) / self._res)
        else:
            r, c = self.grid.world_to_cell(x, y)
        return (r // self.factor, c // self.factor)

    def plan_cell_centre(self, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """Map-frame centres of planning cells, ``(n, 2)``."""
        g = self.grid
        size = g.resolution * self.factor
        xs = g.origin[0] + (np.asarray(cols) + 0.5) * size
        ys = g.origin[1] + (np.asarray(rows) + 0.5) * size
        return np.column_stack((xs, ys))
