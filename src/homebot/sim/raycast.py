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

__all__ = ["cast_beams"]


@njit(cache=True, fastmath=False, nogil=True)
def _cast(
    occ: np.ndarray, gx: float, gy: float, angles: np.ndarray, cap: float, out: np.ndarray
) -> None:  # pragma: no cover - compiled; exercised through cast_beams
    rows, cols = occ.shape
    for i in range(angles.shape[0]):
        dx = math.cos(angles[i])
        dy = math.sin(angles[i])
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
        hit = math.inf
        while t < cap:
            if occ[r, c]:
                if 0 < r < rows - 1 and 0 < c < cols - 1:
                    hit = t
                break
            if tmx < tmy:
                t = tmx
                tmx += tdx
                c += sx
            else:
                t = tmy
                tmy += tdy
                r += sy
        out[i] = hit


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
