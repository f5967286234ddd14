"""The global planner: Dijkstra's algorithm on the costmap's planning grid.

Dijkstra runs in compiled code (:func:`homebot.nav.dijkstra.dijkstra`, the
graph of ``skimage.graph.MCP_Geometric``: 8-connected, edge cost = mean cell
cost × step length) on the costmap's planning grid (the map's own cells by
default). The search runs from the goal over the whole grid,
which gives the cost-to-go of every cell (a navigation function for the local
planner) and a predecessor for every cell; both are cached per goal until the
costmap changes, so a path query to a known goal is a walk along predecessors. A start or
goal inside the inflated zone (the robot parked close to furniture) is snapped
to the nearest passable planning cell within ``snap`` metres; the returned path
still begins at the exact start and ends at the exact goal.
"""

from __future__ import annotations

import math
from collections import OrderedDict
from dataclasses import dataclass

import numpy as np

from homebot.errors import InputError
from homebot.nav.costmap import Costmap
from homebot.nav.dijkstra import dijkstra, walk_back

__all__ = ["GlobalPlanner", "PlannedPath", "CostToGo"]


@dataclass(frozen=True, eq=False)
class PlannedPath:
    """A global path.

    Attributes:
        points: waypoints ``(n, 2)`` in the map frame, start first, goal last.
        cost: the Dijkstra path cost (cell-cost metres).
    """

    points: np.ndarray
    cost: float

    @property
    def length(self) -> float:
        """Length of the polyline in metres."""
        d = np.diff(self.points, axis=0)
        return float(np.hypot(d[:, 0], d[:, 1]).sum())


class CostToGo:
    """Dijkstra's cost-to-go from every planning cell to one goal (a navigation function).

    It has no local minima in free space, so a local planner that descends it
    cannot get stuck behind a corner the way one chasing a carrot point can.
    Unreachable and off-map cells read ``inf``.
    """

    def __init__(self, costmap: Costmap, cum: np.ndarray) -> None:
        self._cm = costmap
        self._rows, self._cols = cum.shape
        self._flat = np.pad(cum, 1, constant_values=np.inf).ravel()
        g = costmap.grid
        self._geom = np.array([g.origin[0], g.origin[1], 1.0 / (g.resolution * costmap.factor)])

    def padded(self) -> tuple[np.ndarray, np.ndarray, int, int]:
        """The padded flat field, ``[origin x, origin y, 1 / cell size]`` and padded shape.

        For compiled look-ups (:mod:`homebot.nav.dwa_kernel`) on unrotated grids.
        """
        return self._flat, self._geom, self._rows + 2, self._cols + 2

    def at(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        """The cost-to-go of each point's planning cell."""
        g = self._cm.grid
        size = g.resolution * self._cm.factor
        inv = 1.0 / size
        if g.origin[2] == 0.0:
            c = ((np.asarray(xs) - g.origin[0]) * inv + 1.0).astype(np.intp)
            r = ((np.asarray(ys) - g.origin[1]) * inv + 1.0).astype(np.intp)
        else:
            rr, cc = g.world_to_cells(np.asarray(xs), np.asarray(ys))
            r, c = rr // self._cm.factor + 1, cc // self._cm.factor + 1
        c = np.minimum(np.maximum(c, 0), self._cols + 1)
        r = np.minimum(np.maximum(r, 0), self._rows + 1)
        out: np.ndarray = self._flat[r * (self._cols + 2) + c]
        return out


class GlobalPlanner:
    """Dijkstra over a :class:`Costmap`'s planning grid.

    Args:
        costmap: the costmap to plan on (its changes are picked up on the next query).
        snap: how far (m) a blocked start or goal may be moved to a passable cell.
        cache_size: how many goals' Dijkstra fields to keep (per costmap version).
    """

    def __init__(self, costmap: Costmap, *, snap: float = 0.35, cache_size: int = 32) -> None:
        self.costmap = costmap
        self.snap = snap
        self.cache_size = cache_size
        self._fields_version = -1
        self._fields: OrderedDict[
            tuple[tuple[int, int], tuple[int, int, int, int] | None], tuple[np.ndarray, np.ndarray]
        ] = OrderedDict()

    def _snap(self, costs: np.ndarray, cell: tuple[int, int]) -> tuple[int, int] | None:
        r, c = cell
        rows, cols = costs.shape
        if 0 <= r < rows and 0 <= c < cols and np.isfinite(costs[r, c]):
            return cell
        k = max(1, round(self.snap / (self.costmap.grid.resolution * self.costmap.factor)))
        r0, r1 = max(0, r - k), min(rows, r + k + 1)
        c0, c1 = max(0, c - k), min(cols, c + k + 1)
        if r0 >= r1 or c0 >= c1:
            return None
        win = costs[r0:r1, c0:c1]
        ok = np.isfinite(win)
        if not ok.any():
            return None
        rr, cc = np.nonzero(ok)
        d = (rr + r0 - r) ** 2 + (cc + c0 - c) ** 2
        i = int(np.argmin(d))
        return (int(rr[i] + r0), int(cc[i] + c0))

    def _field(
        self, costs: np.ndarray, g: tuple[int, int], box: tuple[int, int, int, int] | None = None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Dijkstra from goal cell ``g``: (cost-to-go, predecessor index) over the grid.

        Over the whole grid, or only inside ``box`` (``r0, r1, c0, c1``; outside it
        every cell is unreached). Kept per goal and box for the current costmap
        version (a small LRU), so later queries to the same goal only walk the
        predecessors.
        """
        cm = self.costmap
        if self._fields_version != cm.version:
            self._fields_version = cm.version
            self._fields.clear()
        key = (g, box)
        hit = self._fields.get(key)
        if hit is None and box is not None:
            key = (g, None)  # the whole grid's field of this goal serves any box
            hit = self._fields.get(key)
            key = key if hit is not None else (g, box)
        if hit is not None:
            self._fields.move_to_end(key)
            return hit
        if box is None:
            field = dijkstra(costs, g)
        else:
            r0, r1, c0, c1 = box
            sub_cum, sub_trace = dijkstra(costs[r0:r1, c0:c1], (g[0] - r0, g[1] - c0))
            cum = np.full(costs.shape, np.inf)
            trace = np.full(costs.shape, -1, dtype=sub_trace.dtype)
            cum[r0:r1, c0:c1] = sub_cum
            trace[r0:r1, c0:c1] = sub_trace
            field = (cum, trace)
        self._fields[key] = field
        if len(self._fields) > self.cache_size:
            self._fields.popitem(last=False)
        return field

    def _box(
        self, costs: np.ndarray, s: tuple[int, int], g: tuple[int, int], margin: float
    ) -> tuple[int, int, int, int] | None:
        """The cells within ``margin`` metres of the box spanned by ``s`` and ``g``."""
        k = math.ceil(margin / (self.costmap.grid.resolution * self.costmap.factor))
        rows, cols = costs.shape
        r0, r1 = max(0, min(s[0], g[0]) - k), min(rows, max(s[0], g[0]) + k + 1)
        c0, c1 = max(0, min(s[1], g[1]) - k), min(cols, max(s[1], g[1]) + k + 1)
        if (r0, r1, c0, c1) == (0, rows, 0, cols):
            return None  # the whole grid anyway
        return (r0, r1, c0, c1)

    def _path(
        self, start: tuple[float, float], goal: tuple[float, float], local: float | None = None
    ) -> tuple[PlannedPath, np.ndarray] | None:
        cm = self.costmap
        costs = cm.plan_costs()
        s = self._snap(costs, cm.plan_cell(*start))
        g = self._snap(costs, cm.plan_cell(*goal))
        if s is None or g is None:
            return None
        box = None if local is None else self._box(costs, s, g, local)
        cum, trace = self._field(costs, g, box)
        total = float(cum[s])
        if not np.isfinite(total):
            if box is not None:  # no way inside the box: look over the whole grid
                return self._path(start, goal)
            return None
        if s == g:
            return PlannedPath(np.array([start, goal], dtype=np.float64), 0.0), cum
        cells = walk_back(trace, s, g)
        pts = cm.plan_cell_centre(cells[:, 0], cells[:, 1])
        pts = np.vstack(([start], pts[1:-1], [goal])) if len(pts) > 2 else np.array([start, goal])
        return PlannedPath(np.asarray(pts, dtype=np.float64), total), cum

    def plan(self, start: tuple[float, float], goal: tuple[float, float]) -> PlannedPath | None:
        """A path from ``start`` to ``goal`` (map points), or ``None`` when there is none.

        The first query to a goal runs Dijkstra from it over the whole grid; later
        queries to the same goal (any start) reuse that field until the costmap changes.
        """
        found = self._path(start, goal)
        return None if found is None else found[0]

    def navigation_function(
        self, start: tuple[float, float], goal: tuple[float, float], *, local: float | None = None
    ) -> tuple[PlannedPath, CostToGo] | None:
        """The path from ``start`` and the cost-to-go field of ``goal``.

        The field is Dijkstra from the goal (shared with :meth:`plan`'s cache); the
        navigator calls this once per goal and per re-plan. With ``local`` the search
        covers only the cells within ``local`` metres of the box spanned by start and
        goal (the cost-to-go is ``inf`` beyond), and the whole grid only when no path
        lies inside: for a short straight move such as driving through a door, whose
        best path cannot leave that box, at a fraction of the cost.
        """
        if local is not None and not (math.isfinite(local) and local > 0.0):
            raise InputError(
                "navigation_function: local",
                f"the window margin must be a positive number of metres, got {local}",
                "pass None to plan on the whole map",
            )
        found = self._path(start, goal, local)
        if found is None:
            return None
        path, cum = found
        return path, CostToGo(self.costmap, cum)
