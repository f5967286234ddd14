"""Dijkstra on a cost grid from one source, compiled (numba): cost-to-go and predecessors.

The same graph and numbers as ``skimage.graph.MCP_Geometric(costs,
fully_connected=True).find_costs([source])``: 8-connected, the edge between
neighbouring cells costs the mean of their costs times the step length (1 or
√2 cells), ``inf`` (or negative) cells are impassable. It returns the
cumulative cost of every cell (``inf`` where unreachable) and, per cell, the
index into :data:`OFFSETS` of the step that reached it (``-1`` for the source
and unreached cells, ``-2`` for impassable ones), so a path is walked back by
subtracting offsets. A binary heap with lazy deletion on flat indices, no
Python objects: about twice as fast as ``MCP_Geometric`` (graph build plus
search) on a home's grid, which matters because the navigator runs it once per
goal and per re-plan.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["OFFSETS", "dijkstra"]

OFFSETS = np.array(
    [[-1, -1], [-1, 0], [-1, 1], [0, -1], [0, 1], [1, -1], [1, 0], [1, 1]], dtype=np.intp
)
"""The eight steps ``(drow, dcol)``, in ``MCP_Geometric``'s order."""
OFFSETS.flags.writeable = False


@njit(cache=True, nogil=True)
def _run(
    costs: np.ndarray, src: int, offsets: np.ndarray, cum: np.ndarray, trace: np.ndarray
) -> None:  # pragma: no cover - compiled; exercised through dijkstra
    rows, cols = costs.shape
    n = rows * cols
    flat = costs.ravel()
    for i in range(n):
        c = flat[i]
        cum[i] = math.inf
        trace[i] = -2 if (not c < math.inf) or c < 0.0 else -1
    lengths = np.empty(8)
    for k in range(8):
        lengths[k] = math.sqrt(offsets[k, 0] * offsets[k, 0] + offsets[k, 1] * offsets[k, 1])
    cap = 8 * n + 1
    hk = np.empty(cap)  # heap keys
    hv = np.empty(cap, dtype=np.int64)  # heap values (flat cells)
    size = 0
    cum[src] = 0.0
    hk[0] = 0.0
    hv[0] = src
    size = 1
    done = np.zeros(n, dtype=np.bool_)
    while size:
        key, u = hk[0], hv[0]
        size -= 1
        if size:
            # move the last leaf to the root and sift it down
            lk, lv = hk[size], hv[size]
            i = 0
            while True:
                ch = 2 * i + 1
                if ch >= size:
                    break
                if ch + 1 < size and hk[ch + 1] < hk[ch]:
                    ch += 1
                if hk[ch] < lk:
                    hk[i], hv[i] = hk[ch], hv[ch]
                    i = ch
                else:
                    break
            hk[i], hv[i] = lk, lv
        if done[u] or key > cum[u]:
            continue
        done[u] = True
        ur, uc = u // cols, u % cols
        cu = flat[u]
        for k in range(8):
            vr, vc = ur + offsets[k, 0], uc + offsets[k, 1]
            if vr < 0 or vc < 0 or vr >= rows or vc >= cols:
                continue
            v = vr * cols + vc
            if done[v] or trace[v] == -2:
                continue
            nk = key + 0.5 * (cu + flat[v]) * lengths[k]
            if nk < cum[v]:
                cum[v] = nk
                trace[v] = k
                # push and sift up
                i = size
                size += 1
                while i > 0:
                    p = (i - 1) // 2
                    if hk[p] > nk:
                        hk[i], hv[i] = hk[p], hv[p]
                        i = p
                    else:
                        break
                hk[i], hv[i] = nk, v
    trace[src] = -1


def dijkstra(costs: np.ndarray, source: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Cost-to-go from ``source`` over the grid and the step that reached each cell.

    Args:
        costs: ``(rows, cols)`` cost per cell (``inf`` = impassable); ``source`` must be
            passable.
        source: ``(row, col)`` of the source cell.

    Returns:
        ``(cum, trace)``: float cumulative costs and :data:`OFFSETS` indices, both
        ``(rows, cols)``.
    """
    c = np.ascontiguousarray(costs, dtype=np.float64)
    cum = np.empty(c.size)
    trace = np.empty(c.size, dtype=np.intp)
    _run(c, int(source[0]) * c.shape[1] + int(source[1]), OFFSETS, cum, trace)
    return cum.reshape(c.shape), trace.reshape(c.shape)
