"""Compiled (numba) look-ups for the costmap's laser marks and the laser's beam choice.

:meth:`homebot.nav.costmap.Costmap.update_beams` folds ranges into the marks
layer here (its NumPy formulation is ``update_beams_reference``);
:meth:`~homebot.nav.costmap.Costmap.plan_cost_at` reads one planning cell's cost
without rebuilding the whole planning grid after every mark change; and
:meth:`homebot.sim.body.KinematicBody._beams_that_matter` picks the beams that
could add or clear a mark. Tests compare each with its NumPy formulation.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["update_marks_kernel", "plan_cost_kernel", "beam_cover_kernel", "beam_select_kernel"]


@njit(cache=True)
def update_marks_kernel(
    x: float,
    y: float,
    yaw: float,
    ranges: np.ndarray,
    angle_min: float,
    increment: float,
    obstacle_range: float,
    range_max: float,
    mark_pts: np.ndarray,
    marks: np.ndarray,
    static_dist: np.ndarray,
    frame: np.ndarray,
    unexplained: np.ndarray,
) -> tuple[int, int]:  # pragma: no cover - compiled
    """Fold laser ranges into ``marks`` in place (see ``Costmap.update_beams``).

    ``frame`` is the grid's ``(origin x, origin y, cos, sin, resolution)``; ``nan``
    ranges were not cast. Returns how many marks changed and how many hits were
    written to ``unexplained`` (the hits the static map does not explain).
    """
    ox, oy, co, si, res = frame[0], frame[1], frame[2], frame[3], frame[4]
    inv = 1.0 / res
    rows, cols = marks.shape
    n = ranges.shape[0]
    changed = 0
    for j in range(mark_pts.shape[0]):
        dx, dy = mark_pts[j, 0] - x, mark_pts[j, 1] - y
        dist = math.sqrt(dx * dx + dy * dy)
        if not dist < obstacle_range:
            continue
        bearing = (math.atan2(dy, dx) - yaw + math.pi) % (2.0 * math.pi) - math.pi
        beam = int(np.rint((bearing - angle_min) / increment))
        if beam < 0 or beam >= n:
            continue
        read = math.nan
        for b in (max(beam - 1, 0), beam, min(beam + 1, n - 1)):
            r = ranges[b]
            if not math.isnan(r) and (math.isnan(read) or r < read):
                read = r
        if read > dist + 2.0 * res:
            gx = co * (mark_pts[j, 0] - ox) + si * (mark_pts[j, 1] - oy)
            gy = -si * (mark_pts[j, 0] - ox) + co * (mark_pts[j, 1] - oy)
            marks[int(math.floor(gy * inv)), int(math.floor(gx * inv))] = False
            changed += 1
    near = min(obstacle_range, range_max)
    k = 0
    for i in range(n):
        r = ranges[i]
        if not r < near:
            continue
        a = angle_min + i * increment + yaw
        hx, hy = x + r * math.cos(a), y + r * math.sin(a)
        dx, dy = hx - ox, hy - oy
        c = int(math.floor((co * dx + si * dy) * inv))
        rr = int(math.floor((-si * dx + co * dy) * inv))
        if rr < 0 or c < 0 or rr >= rows or c >= cols:
            continue
        if static_dist[rr, c] > 2.0 * res:
            unexplained[k, 0] = hx
            unexplained[k, 1] = hy
            k += 1
            if not marks[rr, c]:
                marks[rr, c] = True
                changed += 1
    return changed, k


@njit(cache=True)
def plan_cost_kernel(
    static_dist: np.ndarray,
    r0: int,
    r1: int,
    c0: int,
    c1: int,
    mark_pts: np.ndarray,
    frame: np.ndarray,
    inflation: float,
    wall_bias: float,
) -> float:  # pragma: no cover - compiled
    """The planning cost of the block ``[r0:r1, c0:c1]`` (see ``Costmap.plan_cost_at``).

    The block's greatest clearance (static or from the marks' cell centres) gives
    its least cost (min-pooled); 1 when even that is lethal.
    """
    ox, oy, res = frame[0], frame[1], frame[4]
    best = -1.0
    for r in range(r0, r1):
        cy = oy + (r + 0.5) * res
        for c in range(c0, c1):
            d = static_dist[r, c]
            if mark_pts.shape[0]:
                cx = ox + (c + 0.5) * res
                d2 = d * d
                for j in range(mark_pts.shape[0]):
                    dx, dy = cx - mark_pts[j, 0], cy - mark_pts[j, 1]
                    if dx * dx + dy * dy < d2:
                        d2 = dx * dx + dy * dy
                if d2 < d * d:
                    d = math.sqrt(d2)
            best = max(best, d)
    if best < inflation:
        return 1.0
    return 1.0 + wall_bias * math.exp(-(best - inflation) / 0.3)


@njit(cache=True, inline="always")
def _cover_one(
    x: float,
    y: float,
    yaw: float,
    px: float,
    py: float,
    rj: float,
    reach: float,
    angle_min: float,
    increment: float,
    cover: np.ndarray,
) -> None:  # pragma: no cover - compiled
    n = cover.shape[0]
    dx, dy = px - x, py - y
    d = math.sqrt(dx * dx + dy * dy)
    if d >= reach + rj:
        return
    half = math.asin(min(rj / max(d, 1e-9), 1.0)) if d > rj else math.pi
    bearing = (math.atan2(dy, dx) - yaw + math.pi) % (2.0 * math.pi) - math.pi
    lo = math.floor((bearing - half - angle_min) / increment) - 1
    hi = math.ceil((bearing + half - angle_min) / increment) + 1
    lo_i = int(min(max(lo, 0), n))
    hi_i = int(min(max(hi, -1), n - 1))
    for b in range(lo_i, hi_i + 1):
        cover[b] = True


@njit(cache=True)
def beam_cover_kernel(
    x: float,
    y: float,
    yaw: float,
    circles: np.ndarray,
    cells: np.ndarray,
    marks: np.ndarray,
    cell_radius: float,
    reach: float,
    angle_min: float,
    increment: float,
    cover: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Mark in ``cover`` the beams that pass near a person, a changed cell or a mark in reach.

    ``circles`` are ``(x, y, r)``; ``cells`` (where the truth differs from the map)
    and ``marks`` are points of radius ``cell_radius``. One beam of margin on each
    side.
    """
    for j in range(circles.shape[0]):
        _cover_one(x, y, yaw, circles[j, 0], circles[j, 1], circles[j, 2], reach, angle_min,
                   increment, cover)  # fmt: skip
    for pts in (cells, marks):
        for j in range(pts.shape[0]):
            _cover_one(x, y, yaw, pts[j, 0], pts[j, 1], cell_radius, reach, angle_min,
                       increment, cover)  # fmt: skip


@njit(cache=True)
def beam_select_kernel(
    x: float,
    y: float,
    yaw: float,
    circles: np.ndarray,
    cells: np.ndarray,
    marks: np.ndarray,
    cell_radius: float,
    reach: float,
    angle_min: float,
    increment: float,
    cover: np.ndarray,
    out: np.ndarray,
) -> int:  # pragma: no cover - compiled
    """:func:`beam_cover_kernel` from a cleared ``cover``, the covered indices into ``out``.

    Returns how many beams are covered; their indices, ascending, are ``out[:k]``.
    One call instead of clearing, covering and ``np.flatnonzero`` from Python
    (the navigator asks every control tick, usually for nothing).
    """
    cover[:] = False
    beam_cover_kernel(x, y, yaw, circles, cells, marks, cell_radius, reach, angle_min,
                      increment, cover)  # fmt: skip
    k = 0
    for b in range(cover.shape[0]):
        if cover[b]:
            out[k] = b
            k += 1
    return k
