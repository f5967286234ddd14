"""Exact grid ray casting, compiled: Amanatides–Woo traversal of every beam (numba).

A beam is followed cell by cell (the cell boundary it crosses next is the one
it reaches first), so the range is the exact distance to the face of the first
occupied cell it enters; no cell is ever skipped. Compiled with numba
(``cache=True``: compiled once per machine, then loaded from ``__pycache__``),
a full 683-beam scan of a home visits ~50 000 cells in a fraction of a
millisecond — far below what a vectorised NumPy scheme reaches, because the
per-beam work is a short loop with no array temporaries.

The grid is the occupancy grid padded by one occupied cell on every side, so
every beam stops; a beam that stops on the padding left the map and reads "no
hit".
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["cast_beams", "leaf_cover", "scan_kernel"]


@njit(cache=True, nogil=True, inline="always")
def _dda(
    occ: np.ndarray, gx: float, gy: float, angle: float, cap: float
) -> float:  # pragma: no cover - compiled
    """Cells from ``(gx, gy)`` along ``angle`` to the first occupied cell (``inf``: none)."""
    rows, cols = occ.shape
    dx = math.cos(angle)
    dy = math.sin(angle)
    c = int(math.floor(gx))
    r = int(math.floor(gy))
    sx = 1 if dx > 0.0 else -1
    sy = 1 if dy > 0.0 else -1
    if dx != 0.0:
        tdx = abs(1.0 / dx)
        tmx = ((c + (1 if sx > 0 else 0)) - gx) / dx
    else:
        tdx = math.inf
        tmx = math.inf
    if dy != 0.0:
        tdy = abs(1.0 / dy)
        tmy = ((r + (1 if sy > 0 else 0)) - gy) / dy
    else:
        tdy = math.inf
        tmy = math.inf
    t = 0.0
    while t < cap:
        if occ[r, c]:
            if 0 < r < rows - 1 and 0 < c < cols - 1:
                return t
            return math.inf
        if tmx < tmy:
            t = tmx
            tmx += tdx
            c += sx
        else:
            t = tmy
            tmy += tdy
            r += sy
    return math.inf


@njit(cache=True, nogil=True)
def _cast(
    occ: np.ndarray, gx: float, gy: float, angles: np.ndarray, cap: float, out: np.ndarray
) -> None:  # pragma: no cover - compiled; exercised through cast_beams
    for i in range(angles.shape[0]):
        out[i] = _dda(occ, gx, gy, angles[i], cap)


@njit(cache=True, nogil=True)
def scan_kernel(
    occ: np.ndarray,
    gx: float,
    gy: float,
    rel: np.ndarray,
    grid_yaw: float,
    cap: float,
    cap_cells: float,
    res: float,
    x: float,
    y: float,
    yaw: float,
    circles: np.ndarray,
    range_min: float,
    range_max: float,
    out: np.ndarray,
) -> None:  # pragma: no cover - compiled; exercised through Laser.cast_from
    """Ranges (m) along beams at ``rel`` from the laser heading: grid, then circles, clipped.

    ``(gx, gy)`` is the laser in padded-grid cells, ``grid_yaw`` its heading in the
    grid frame, ``(x, y, yaw)`` its map pose; beams are traced ``cap_cells`` cells
    (``cap`` metres) and a grid hit at ``cap`` or more reads ``range_max``.
    """
    for i in range(rel.shape[0]):
        t = _dda(occ, gx, gy, rel[i] + grid_yaw, cap_cells) * res
        if t >= cap:
            t = range_max
        if circles.shape[0]:
            a = rel[i] + yaw
            ux, uy = math.cos(a), math.sin(a)
            best = range_max
            for j in range(circles.shape[0]):
                ox, oy = x - circles[j, 0], y - circles[j, 1]
                c = ox * ox + oy * oy - circles[j, 2] * circles[j, 2]
                if c <= 0.0:
                    best = 0.0
                    break
                b = ux * ox + uy * oy
                disc = b * b - c
                if disc >= 0.0:
                    tc = -b - math.sqrt(disc)
                    if 0.0 < tc < best:
                        best = tc
            t = min(t, best)
        out[i] = min(max(t, range_min), range_max)


def cast_beams(
    occ_padded: np.ndarray, gx: float, gy: float, angles: np.ndarray, cap: float
) -> np.ndarray:
    """Distances (in cells) from ``(gx, gy)`` along each angle to the first occupied cell.

    Args:
        occ_padded: occupancy, ``(rows + 2, cols + 2)`` booleans, the outer ring occupied.
        gx: start column coordinate in cells (padded grid, so a map point is at >= 1).
        gy: start row coordinate in cells.
        angles: beam directions in the grid frame (rad).
        cap: stop looking after this many cells.

    Returns:
        One distance per angle; ``inf`` for no hit within ``cap`` (or leaving the map).
    """
    out = np.empty(angles.shape[0])
    _cast(
        occ_padded, float(gx), float(gy), np.ascontiguousarray(angles, dtype=np.float64), cap, out
    )
    return out


@njit(cache=True, nogil=True)
def leaf_cover(
    hits: np.ndarray,
    leaves: np.ndarray,
    along_x: np.ndarray,
    usable: np.ndarray,
    spread: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """For each usable door leaf ``(x1, y1, x2, y2)``: how far the hits on it spread.

    ``spread[k]`` is the extent (along the door's width) of the hits inside leaf
    ``k``, or ``-1`` when fewer than 3 hits lie on it or the door is not usable.
    """
    for k in range(leaves.shape[0]):
        spread[k] = -1.0
        if not usable[k]:
            continue
        count = 0
        lo, hi = math.inf, -math.inf
        for i in range(hits.shape[0]):
            hx, hy = hits[i, 0], hits[i, 1]
            if leaves[k, 0] <= hx <= leaves[k, 2] and leaves[k, 1] <= hy <= leaves[k, 3]:
                count += 1
                a = hx if along_x[k] else hy
                lo = min(lo, a)
                hi = max(hi, a)
        if count >= 3:
            spread[k] = hi - lo
