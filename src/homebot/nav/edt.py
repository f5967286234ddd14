"""Exact Euclidean distance transform of a 2D grid, compiled (numba).

The same values as :func:`scipy.ndimage.distance_transform_edt` (distance in
cells from each nonzero cell to the nearest zero cell, ``0`` on zero cells),
bit for bit: both are the square root of the same integer squared distance.
SciPy builds the full feature transform (the nearest cell's indices) first and
takes ~4 ms on a 180 × 290 map; the separable lower-envelope algorithm of
Felzenszwalb and Huttenlocher ("Distance Transforms of Sampled Functions",
2012) needs only the squared distances and runs in a fraction of that. The
body builds two transforms per world and the planner one per change of the
laser marks, so this is on the path of every episode.
"""

from __future__ import annotations

import math
from collections import OrderedDict

import numpy as np
from numba import njit
from scipy import ndimage

__all__ = ["distance_transform"]

_FAR = 1e20
"""Squared distance standing for "no zero cell on this line" (exceeds any real one)."""


@njit(cache=True)
def _envelope(
    f: np.ndarray, n: int, d: np.ndarray, v: np.ndarray, z: np.ndarray
) -> None:  # pragma: no cover - compiled
    """1D squared distance transform of sampled function ``f[:n]`` into ``d[:n]``."""
    k = 0
    v[0] = 0
    z[0] = -np.inf
    z[1] = np.inf
    for q in range(1, n):
        fq = f[q] + q * q
        p = v[k]
        s = (fq - (f[p] + p * p)) / (2.0 * (q - p))
        while s <= z[k]:  # never past k = 0: z[0] is -inf
            k -= 1
            p = v[k]
            s = (fq - (f[p] + p * p)) / (2.0 * (q - p))
        k += 1
        v[k] = q
        z[k] = s
        z[k + 1] = np.inf
    k = 0
    for q in range(n):
        while z[k + 1] < q:
            k += 1
        p = v[k]
        d[q] = (q - p) * (q - p) + f[p]


@njit(cache=True)
def _squared_edt(zero: np.ndarray, out: np.ndarray) -> None:  # pragma: no cover - compiled
    """Squared distance (cells) from every cell to the nearest ``True`` of ``zero``."""
    rows, cols = zero.shape
    n = max(rows, cols)
    f = np.empty(n)
    d = np.empty(n)
    v = np.empty(n, dtype=np.int64)
    z = np.empty(n + 1)
    for r in range(rows):  # along each row (contiguous) first, then down each column
        for c in range(cols):
            f[c] = 0.0 if zero[r, c] else _FAR
        _envelope(f, cols, d, v, z)
        for c in range(cols):
            out[r, c] = d[c]
    for c in range(cols):
        for r in range(rows):
            f[r] = out[r, c]
        _envelope(f, rows, d, v, z)
        for r in range(rows):
            out[r, c] = math.sqrt(d[r])


_CACHE: OrderedDict[tuple[tuple[int, ...], bytes], np.ndarray] = OrderedDict()
_CACHE_SIZE = 8


def distance_transform(mask: np.ndarray) -> np.ndarray:
    """Distance (cells) from each ``True`` cell of ``mask`` to the nearest ``False`` one.

    Equal to ``scipy.ndimage.distance_transform_edt(mask)`` for a 2D mask with at
    least one ``False`` cell (SciPy is used when there is none, or for other shapes).
    The last :data:`_CACHE_SIZE` results are remembered by the mask's value (every
    episode on a world transforms the same static maps); the caller gets its own copy.
    """
    m = np.asarray(mask, dtype=bool)
    if m.ndim != 2 or m.size == 0 or m.all():
        return np.asarray(ndimage.distance_transform_edt(m), dtype=np.float64)
    key = (m.shape, np.packbits(m).tobytes())
    hit = _CACHE.get(key)
    if hit is not None:
        _CACHE.move_to_end(key)
        return hit.copy()
    out = np.empty(m.shape, dtype=np.float64)
    _squared_edt(np.ascontiguousarray(~m), out)
    _CACHE[key] = out.copy()
    if len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return out
