"""The global planner: Dijkstra's algorithm on the costmap's planning grid.

Dijkstra runs in compiled code (``skimage.graph.MCP_Geometric``, 8-connected,
edge cost = mean cell cost × step length) on the costmap's planning grid (the
map's own cells by default), stopping as soon as the goal cell is settled; the
graph is built once per costmap version and reused across queries. A start or
goal inside the inflated zone (the robot parked close to furniture) is snapped
to the nearest passable planning cell within ``snap`` metres; the returned path
still begins at the exact start and ends at the exact goal.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from skimage.graph import MCP_Geometric

from homebot.nav.costmap import Costmap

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
    """

    def __init__(self, costmap: Costmap, *, snap: float = 0.35) -> None:
        self.costmap = costmap
        self.snap = snap
        self._mcp: MCP_Geometric | None = None
        self._mcp_version = -1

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

    def plan(self, start: tuple[float, float], goal: tuple[float, float]) -> PlannedPath | None:
        """A path from ``start`` to ``goal`` (map points), or ``None`` when there is none."""
        cm = self.costmap
        costs = cm.plan_costs()
        s = self._snap(costs, cm.plan_cell(*start))
        g = self._snap(costs, cm.plan_cell(*goal))
        if s is None or g is None:
            return None
        if s == g:
            return PlannedPath(np.array([start, goal], dtype=np.float64), 0.0)
        if self._mcp is None or self._mcp_version != cm.version:
            # one graph per costmap version: building it costs about as much as a query
            self._mcp = MCP_Geometric(costs, fully_connected=True)
            self._mcp_version = cm.version
        mcp = self._mcp
        cum, _ = mcp.find_costs([s], [g], find_all_ends=True)
        total = float(cum[g])
        if not np.isfinite(total):
            return None
        cells = np.asarray(mcp.traceback(g))
        pts = cm.plan_cell_centre(cells[:, 0], cells[:, 1])
        pts = np.vstack(([start], pts[1:-1], [goal])) if len(pts) > 2 else np.array([start, goal])
        return PlannedPath(np.asarray(pts, dtype=np.float64), total)

    def navigation_function(
        self, start: tuple[float, float], goal: tuple[float, float]
    ) -> tuple[PlannedPath, CostToGo] | None:
        """The path from ``start`` and the cost-to-go field of ``goal`` (one full Dijkstra).

        Costs about as much as the slowest :meth:`plan` (the search cannot stop early);
        the navigator calls it once per goal and per re-plan.
        """
        cm = self.costmap
        costs = cm.plan_costs()
        s = self._snap(costs, cm.plan_cell(*start))
        g = self._snap(costs, cm.plan_cell(*goal))
        if s is None or g is None:
            return None
        if self._mcp is None or self._mcp_version != cm.version:
            self._mcp = MCP_Geometric(costs, fully_connected=True)
            self._mcp_version = cm.version
        mcp = self._mcp
        cum, _ = mcp.find_costs([g])
        total = float(cum[s])
        if not np.isfinite(total):
            return None
        cells = np.asarray(mcp.traceback(s))[::-1]
        pts = cm.plan_cell_centre(cells[:, 0], cells[:, 1])
        pts = np.vstack(([start], pts[1:-1], [goal])) if len(pts) > 2 else np.array([start, goal])
        return PlannedPath(np.asarray(pts, dtype=np.float64), total), CostToGo(cm, cum)
