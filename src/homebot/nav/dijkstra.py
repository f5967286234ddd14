"""Dijkstra on a cost grid from one source, compiled (numba): cost-to-go and predecessors.

The same graph and numbers as ``skimage.graph.MCP_Geometric(costs,
fully_connected=True).find_costs([source])``: 8-connected, the edge between
neighbouring cells costs the mean of their costs times the step length (1 or
√2 cells), ``inf`` (or negative) cells are impassable. It returns the
cumulative cost of every cell (``inf`` where unreachable) and, per cell, the
index into :data:`OFFSETS` of the step that reached it (``-1`` for the source
and unreached cells, ``-2`` for impassable ones), so a path is walked back by
subtracting offsets.

Two compiled queues, the same numbers: when every cell costs at least some
``c > 0`` (the costmap's cells cost 1 or more) Dial's bucket queue (buckets
``c`` wide, so a bucket's cells are final when it is reached: no heap, no
log factor); otherwise a binary heap with lazy deletion. On a home's grid the
buckets are about four times as fast as ``MCP_Geometric`` (graph build plus
search), which matters because the navigator runs it once per goal and per
re-plan.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["OFFSETS", "dijkstra", "walk_back"]

OFFSETS = np.array(
    [[-1, -1], [-1, 0], [-1, 1], [0, -1], [0, 1], [1, -1], [1, 0], [1, 1]], dtype=np.intp
)
"""The eight steps ``(drow, dcol)``, in ``MCP_Geometric``'s order."""
OFFSETS.flags.writeable = False

_MAX_BUCKETS = 1 << 16
"""Above this many buckets (cell costs spread too far) the binary heap is used."""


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


@njit(cache=True, nogil=True)
def _run_buckets(
    costs: np.ndarray,
    src: int,
    offsets: np.ndarray,
    width: float,
    nbuckets: int,
    cum: np.ndarray,
    trace: np.ndarray,
) -> None:  # pragma: no cover - compiled; exercised through dijkstra
    """Dial's algorithm: buckets ``width`` wide, ``width`` at most the least edge cost.

    A cell's tentative cost can then only be lowered from an earlier bucket, so
    each bucket's cells are final when it is reached, in any order: the costs
    are those of the heap version, bit for bit (each is the least of the same
    sums); only exact ties may pick another predecessor.
    """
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
    node = np.empty(cap, dtype=np.int64)  # entry -> cell
    nxt = np.empty(cap, dtype=np.int64)  # entry -> next entry in its bucket
    head = np.full(nbuckets, -1, dtype=np.int64)
    done = np.zeros(n, dtype=np.bool_)
    used = 1
    node[0], nxt[0] = src, -1
    head[0] = 0
    cum[src] = 0.0
    pending = 1
    b = 0
    while pending:
        e = head[b]
        head[b] = -1
        while e >= 0:
            u = node[e]
            e = nxt[e]
            pending -= 1
            if done[u]:
                continue
            done[u] = True
            key = cum[u]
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
                    nb = int(nk / width) % nbuckets
                    node[used], nxt[used] = v, head[nb]
                    head[nb] = used
                    used += 1
                    pending += 1
        b = (b + 1) % nbuckets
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
    src = int(source[0]) * c.shape[1] + int(source[1])
    passable = c[np.isfinite(c) & (c >= 0.0)]
    least = float(passable.min()) if passable.size else 0.0
    if least > 0.0:
        # the least edge costs ``least`` (a straight step between two cheapest cells)
        width = least * (1.0 - 1e-9)
        nbuckets = int(2.0 * math.sqrt(2.0) * float(passable.max()) / width) + 2
        if nbuckets <= _MAX_BUCKETS:
            _run_buckets(c, src, OFFSETS, width, nbuckets, cum, trace)
            return cum.reshape(c.shape), trace.reshape(c.shape)
    _run(c, src, OFFSETS, cum, trace)
    return cum.reshape(c.shape), trace.reshape(c.shape)


@njit(cache=True, nogil=True)
def _walk(
    trace: np.ndarray, sr: int, sc: int, gr: int, gc: int, offsets: np.ndarray, out: np.ndarray
) -> int:  # pragma: no cover - compiled; exercised through walk_back
    rows, cols = trace.shape
    r, c = sr, sc
    out[0, 0], out[0, 1] = r, c
    n = 1
    for _ in range(rows * cols):
        if r == gr and c == gc:
            break
        k = trace[r, c]
        if k < 0:
            break
        r, c = r - offsets[k, 0], c - offsets[k, 1]
        out[n, 0], out[n, 1] = r, c
        n += 1
    return n


def walk_back(trace: np.ndarray, start: tuple[int, int], goal: tuple[int, int]) -> np.ndarray:
    """The cells ``(n, 2)`` from ``start`` to ``goal`` along the predecessors of a search.

    The search ran from the goal, so the offset that reached a cell leads from its
    predecessor to it: stepping back along it goes towards the goal. Stops at a
    cell with no predecessor (the goal, or an unreached cell).
    """
    out = np.empty((trace.size + 1, 2), dtype=np.intp)
    n = _walk(trace, int(start[0]), int(start[1]), int(goal[0]), int(goal[1]), OFFSETS, out)
    return out[:n].copy()
