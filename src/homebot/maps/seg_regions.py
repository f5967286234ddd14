"""The label image of a room segmentation: seeds by erosion, watershed, merging.

This is the image work behind :func:`homebot.maps.segment.segment_rooms`; it
knows free cells and metres, nothing of rooms' names or the semantic map.
The method follows the morphological and distance-transform segmentations
compared by Bormann et al. (ICRA 2016), with the door test of a Voronoi
segmentation (a door is a narrow and *short* passage):

1. **Clean-up.** Blocked specks that stand alone (chair legs, scan noise:
   under ``clutter_area`` and ``clutter_size`` across) become free, so they
   neither split rooms nor make doors. Big maps are worked on at about
   ``work_resolution`` (a cell is blocked when any of its fine cells is, so a
   thin wall stays a wall); the labels are carried back to the fine cells.
2. **Seeds.** The free space's distance transform ``D`` is thresholded at
   rising radii up to half the widest door. A component that falls apart
   into substantial pieces has lost a narrow passage; each piece is followed
   on its own, and a piece that vanishes leaves its last core as a seed.
3. **Regions** by watershed of ``-D`` from the seeds: borders fall on the
   passages' narrowest points (the saddles of ``D``).
4. **Merging** over the region graph. Two regions are one room when the
   passage between them is wider than ``door_max_width``, when it is not
   narrow against the smaller region (its half width above ``narrow_ratio``
   of that region's largest clearance: a corridor's narrowing), or when it
   stays narrow for longer than ``max_door_depth`` (a gap beside furniture;
   a door is a short gap in a thin wall). A region smaller than
   ``min_room_area`` joins the neighbour it is most widely connected to.

The passage test is rotation-invariant: it probes lines parallel to the
passage's own direction, not the grid's axes.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage

__all__ = [
    "RegionParams",
    "Passage",
    "Regions",
    "region_labels",
    "passages",
    "door_line",
    "door_depth",
]

_EIGHT = np.ones((3, 3), dtype=bool)


@dataclass(frozen=True)
class RegionParams:
    """Knobs of :func:`region_labels` (metres and square metres)."""

    door_max_width: float = 1.5
    min_room_area: float = 1.5
    min_seed_area: float = 0.1
    max_door_depth: float = 0.6
    narrow_ratio: float = 0.8
    clutter_area: float = 0.1
    clutter_size: float = 0.45
    furniture_area: float = 3.0
    furniture_thickness: float = 0.4
    work_resolution: float = 0.1


@dataclass(frozen=True)
class Passage:
    """A passage between two regions of a label image (cell coordinates of that image).

    Attributes:
        a: the lower label.
        b: the higher label.
        center: ``(row, col)`` of the passage's narrowest free point on the border.
        direction: unit ``(drow, dcol)`` along the passage's line (across the way through).
        width: the free width along that line through the centre (cells).
        depth: how far (cells) the passage stays narrow across its line.
        cells: number of border cells.
    """

    a: int
    b: int
    center: tuple[float, float]
    direction: tuple[float, float]
    width: float
    depth: float
    cells: int


# ---- step 1: clean-up and the working grid ---------------------------------


def declutter(blocked: np.ndarray, res: float, p: RegionParams) -> np.ndarray:
    """``blocked`` without the free-standing islands that are no walls.

    An island is an 8-connected blocked piece that does not touch the grid's
    edge. Specks (under ``clutter_area`` and at most ``clutter_size`` long: chair
    legs, scan noise) go, and so does furniture: islands under
    ``furniture_area`` at least ``furniture_thickness`` thick (thicker than an
    inner wall), so a table does not split its room or hide a door.
    """
    comps, n = ndimage.label(blocked, structure=_EIGHT)
    if n == 0:
        return blocked
    sizes = np.bincount(comps.ravel(), minlength=n + 1) * res * res
    objs = ndimage.find_objects(comps)
    rows, cols = blocked.shape
    speck = p.clutter_size / res
    remove = np.zeros(n + 1, dtype=bool)
    for i in np.flatnonzero(sizes[1:] < max(p.clutter_area, p.furniture_area)).tolist():
        sl = objs[i]
        if sl is None:
            continue
        r, c = sl
        if r.start == 0 or c.start == 0 or r.stop == rows or c.stop == cols:
            continue
        if sizes[i + 1] < p.clutter_area and max(r.stop - r.start, c.stop - c.start) <= speck:
            remove[i + 1] = True
        elif sizes[i + 1] < p.furniture_area:
            piece = np.pad(comps[sl] == i + 1, 1)
            thick = 2.0 * float(ndimage.distance_transform_edt(piece).max()) * res
            remove[i + 1] = thick >= p.furniture_thickness
    out: np.ndarray = blocked & ~remove[comps]
    return out


def _coarsen(free: np.ndarray, f: int) -> np.ndarray:
    """Free cells of a grid ``f`` times coarser: free only when every fine cell is."""
    rows, cols = free.shape
    pr, pc = (-rows) % f, (-cols) % f
    padded = np.pad(free, ((0, pr), (0, pc)), constant_values=False)
    out: np.ndarray = np.asarray(
        padded.reshape((rows + pr) // f, f, (cols + pc) // f, f).all(axis=(1, 3))
    )
    return out


def _refine(labels: np.ndarray, free: np.ndarray, f: int) -> np.ndarray:
    """Coarse labels carried to the fine free cells (blocked coarse cells take the nearest)."""
    filled = labels
    for _ in range(2):  # fine free cells in a coarse wall cell lie next to a labelled one
        grown = ndimage.grey_dilation(filled, size=(3, 3))
        filled = np.where(filled > 0, filled, grown)
    fine = np.repeat(np.repeat(filled, f, axis=0), f, axis=1)[: free.shape[0], : free.shape[1]]
    out: np.ndarray = np.where(free, fine, 0).astype(np.int32)
    return out


# ---- step 2: seeds ---------------------------------------------------------


def _seeds(dist: np.ndarray, res: float, p: RegionParams) -> np.ndarray:
    min_cells = max(1, int(p.min_seed_area / (res * res)))
    top = max(1, math.ceil(p.door_max_width / 2.0 / res))
    seeds = np.zeros(dist.shape, dtype=np.int32)
    n_seeds = 0
    active, n_active = ndimage.label(dist > 0)
    sizes = np.bincount(active.ravel(), minlength=n_active + 1)
    keep = sizes >= min_cells
    keep[0] = False
    active = np.where(keep[active], active, 0)
    for k in range(1, top + 1):
        level, n = ndimage.label(dist > k * res)
        sizes = np.bincount(level.ravel(), minlength=n + 1)
        parent = np.zeros(n + 1, dtype=np.int64)
        inner = level > 0
        # components nest: any pixel of a component names its parent at the level below
        parent[level[inner]] = active[inner]
        significant = (sizes >= min_cells) & (parent > 0)
        significant[0] = False
        has_child = np.zeros(int(active.max()) + 1, dtype=bool)
        has_child[parent[significant]] = True
        alive = np.bincount(active.ravel(), minlength=has_child.size) > 0
        alive[0] = False
        vanished = np.flatnonzero(alive & ~has_child)
        if vanished.size:
            lut = np.zeros(has_child.size, dtype=np.int32)
            lut[vanished] = np.arange(n_seeds + 1, n_seeds + 1 + vanished.size, dtype=np.int32)
            n_seeds += int(vanished.size)
            hit = lut[active]
            seeds = np.where(hit > 0, hit, seeds)
        active = np.where(significant[level], level, 0)
        if n == 0 or not significant.any():
            break
    rest = np.flatnonzero(np.bincount(active.ravel()))
    rest = rest[rest > 0]
    if rest.size:
        lut = np.zeros(int(active.max()) + 1, dtype=np.int32)
        lut[rest] = np.arange(n_seeds + 1, n_seeds + 1 + rest.size, dtype=np.int32)
        hit = lut[active]
        seeds = np.where(hit > 0, hit, seeds)
    return seeds


# ---- passages --------------------------------------------------------------


def _runs(m: np.ndarray, reach: int) -> np.ndarray:
    """Per row of the bool matrix ``m``: ``(length, middle offset)`` of the centre's run."""
    left = np.cumprod(m[:, :reach][:, ::-1], axis=1).sum(axis=1)
    right = np.cumprod(m[:, reach + 1 :], axis=1).sum(axis=1)
    on = m[:, reach]
    length = np.where(on, left + right + 1, 0)
    mid = np.where(on, (right - left) // 2, 0)
    out: np.ndarray = np.stack([length, mid], axis=1)
    return out


def _sample(image: np.ndarray, r: np.ndarray, c: np.ndarray) -> np.ndarray:
    """``image`` at the nearest cells of the points (zero/False outside)."""
    ri = np.floor(r + 0.5).astype(np.intp)
    ci = np.floor(c + 0.5).astype(np.intp)
    inside = (ri >= 0) & (ci >= 0) & (ri < image.shape[0]) & (ci < image.shape[1])
    out = np.zeros(r.shape, dtype=image.dtype)
    out[inside] = image[ri[inside], ci[inside]]
    return out


_ANGLES = np.radians(np.arange(-30, 31, 5, dtype=float))
_OFFSETS = np.array([0, -1, 1, -2, 2, -3, 3], dtype=float)


def _reach(width: float) -> int:
    return int(math.ceil(2.0 * width + 4))


def door_line(
    free: np.ndarray, centre: tuple[float, float], u: tuple[float, float], clear: float
) -> tuple[float, tuple[float, float], tuple[float, float]]:
    """The narrowest chord of a passage near ``centre``: ``(width, middle, direction)`` in cells.

    Lines through points a few cells either side of ``centre``, at angles up
    to 30 degrees off ``u``, are probed; the shortest free run among them is
    the door line (ties: the angle nearest ``u``, then the line nearest ``centre``).
    """
    r0, c0 = centre
    reach = _reach(2.0 * clear)
    s = np.arange(-reach, reach + 1, dtype=float)
    base = math.atan2(u[1], u[0])
    ang = np.repeat(base + _ANGLES, _OFFSETS.size)
    k = np.tile(_OFFSETS, _ANGLES.size)
    ur, uc = np.cos(ang), np.sin(ang)
    pr = r0 - k * uc
    pc = c0 + k * ur
    m = _sample(free, pr[:, None] + s * ur[:, None], pc[:, None] + s * uc[:, None])
    runs = _runs(m, reach)
    length = runs[:, 0]
    if not (length > 0).any():
        return float(max(1, round(2 * clear))), centre, u
    order = np.lexsort(
        (np.abs(k), np.repeat(np.abs(_ANGLES), _OFFSETS.size), np.where(length > 0, length, 10**9))
    )
    i = int(order[0])
    a_ur, a_uc = float(ur[i]), float(uc[i])
    mid = float(runs[i, 1])
    return float(length[i]), (float(pr[i] + mid * a_ur), float(pc[i] + mid * a_uc)), (a_ur, a_uc)


def door_depth(
    inside: np.ndarray, centre: tuple[float, float], u: tuple[float, float], width: float,
    max_depth: float,
) -> float:  # fmt: skip
    """How far (cells) a passage stays narrow across its line: a door in a wall is shallow.

    Lines parallel to the door line are probed outwards on both sides until
    one has a run of ``inside`` cells half again as long as the door is wide
    (the room opens up); the count of narrow lines is the depth. ``inside``
    holds the cells of the two regions the passage joins only, so a corridor
    narrowing between two side doors does not open up through them.
    """
    rc, cc = centre
    ur, uc = u
    reach = _reach(width)
    s = np.arange(-reach, reach + 1, dtype=float)
    limit = int(math.ceil(max_depth)) + 1
    need = 1.5 * width + 1
    steps = 1.0
    ks = np.arange(1, limit + 1, dtype=float)
    for sign in (1.0, -1.0):
        qr = rc - sign * ks * uc
        qc = cc + sign * ks * ur
        lens = _runs(_sample(inside, qr[:, None] + s * ur, qc[:, None] + s * uc), reach)[:, 0]
        stop = (lens == 0) | (lens >= need)
        steps += float(np.argmax(stop)) if stop.any() else float(limit)
    return steps


def passages(labels: np.ndarray, dist: np.ndarray) -> list[Passage]:
    """Every passage between two regions: each 8-connected piece of their common border.

    Its door line is measured on the free cells (``labels > 0``); its depth
    is left 0 (it depends on which regions are merged; see :func:`door_depth`).
    """
    rows, cols = labels.shape
    free = labels > 0
    pr: list[np.ndarray] = []
    pc: list[np.ndarray] = []
    keys: list[np.ndarray] = []
    n = int(labels.max()) + 1
    for dr, dc in ((0, 1), (1, 0)):
        a = labels[: rows - dr, : cols - dc]
        b = labels[dr:, dc:]
        m = (a > 0) & (b > 0) & (a != b)
        rr, cc = np.nonzero(m)
        lo = np.minimum(a[m], b[m]).astype(np.int64)
        hi = np.maximum(a[m], b[m]).astype(np.int64)
        key = lo * n + hi
        for r_, c_ in ((rr, cc), (rr + dr, cc + dc)):
            pr.append(r_)
            pc.append(c_)
            keys.append(key)
    kk = np.concatenate(keys) if keys else np.zeros(0, dtype=np.int64)
    if not kk.size:
        return []
    rr = np.concatenate(pr)
    cc = np.concatenate(pc)
    order = np.argsort(kk, kind="stable")
    rr, cc, kk = rr[order], cc[order], kk[order]
    cuts = np.flatnonzero(np.diff(kk)) + 1
    out: list[Passage] = []
    for grp_r, grp_c, grp_k in zip(
        np.split(rr, cuts), np.split(cc, cuts), np.split(kk, cuts), strict=True
    ):
        a_lab, b_lab = divmod(int(grp_k[0]), n)
        r0, c0 = int(grp_r.min()), int(grp_c.min())
        h, w = int(grp_r.max()) - r0 + 1, int(grp_c.max()) - c0 + 1
        img = np.zeros((h, w), dtype=bool)
        img[grp_r - r0, grp_c - c0] = True
        comps, k = ndimage.label(img, structure=_EIGHT)
        for j in range(1, k + 1):
            pr_, pc_ = np.nonzero(comps == j)
            gr, gc = pr_ + r0, pc_ + c0
            d = dist[gr, gc]
            best = int(np.argmax(d))
            u = (1.0, 0.0)
            if gr.size >= 2:
                _, vecs = np.linalg.eigh(np.cov(np.vstack([gr, gc]).astype(float)))
                u = (float(vecs[0, 1]), float(vecs[1, 1]))
            centre = (float(gr[best]), float(gc[best]))
            width, centre, u = door_line(free, centre, u, float(d[best]))
            out.append(Passage(a_lab, b_lab, centre, u, width, 0.0, int(gr.size)))
    return out


# ---- step 4: merging -------------------------------------------------------


def _merge(
    labels: np.ndarray, dist: np.ndarray, res: float, p: RegionParams
) -> tuple[np.ndarray, list[Passage]]:
    """Merge regions (see the module doc); the merged labels and the passages left (doors)."""
    n = int(labels.max()) + 1
    root = np.arange(n, dtype=np.int32)  # the region each label now belongs to
    size = np.zeros(n)
    size[1:] = np.bincount(labels.ravel(), minlength=n)[1:]
    radius = np.zeros(n)
    inside = labels > 0
    np.maximum.at(radius, labels[inside], dist[inside])
    max_depth = p.max_door_depth / res
    door_max = p.door_max_width / res
    min_cells = p.min_room_area / (res * res)
    edges: dict[tuple[int, int], list[Passage]] = {}
    for q in passages(labels, dist) if n > 2 else []:
        edges.setdefault((q.a, q.b), []).append(q)
    depth_of: dict[tuple[int, int, int], float] = {}

    def depth(i: int, q: Passage, a: int, b: int) -> float:
        key = (i, a, b)
        if key not in depth_of:
            member = (root == a) | (root == b)
            member[0] = False
            depth_of[key] = door_depth(member[labels], q.center, q.direction, q.width, max_depth)
        return depth_of[key]

    def joins(ab: tuple[int, int], lst: list[Passage]) -> float:
        """How strongly the pair is one room (> 0) or separated by doors only (<= 0)."""
        a, b = ab
        smaller = min(radius[a], radius[b])
        score = -1.0
        for q in lst:
            if q.width > door_max:
                score = max(score, 3.0 + q.width / door_max)
            elif smaller > 0 and q.width / 2.0 >= p.narrow_ratio * smaller:
                score = max(score, 2.0 + q.width / 2.0 / smaller)
            else:
                d = depth(id(q), q, a, b)
                if d > max_depth:
                    score = max(score, 1.0 + d / max_depth)
        return score

    while edges:
        best: tuple[float, tuple[int, int]] | None = None
        for ab, lst in edges.items():
            sc = joins(ab, lst)
            if sc > 0 and (best is None or sc > best[0]):
                best = (sc, ab)
        if best is not None:
            a, b = best[1]
        else:
            alive = [i for i in range(1, n) if root[i] == i and 0 < size[i] < min_cells]
            pick = None
            for victim in sorted(alive, key=lambda i: size[i]):
                links = [
                    (max(q.width for q in lst), ab) for ab, lst in edges.items() if victim in ab
                ]
                if links:
                    pick = max(links)[1]
                    break
            if pick is None:
                break
            a, b = pick
        root[root == b] = a
        size[a] += size[b]
        size[b] = 0
        radius[a] = max(radius[a], radius[b])
        new: dict[tuple[int, int], list[Passage]] = {}
        for (x, y), lst in edges.items():
            x2, y2 = (a if x == b else x), (a if y == b else y)
            if x2 != y2:
                new.setdefault((min(x2, y2), max(x2, y2)), []).extend(lst)
        edges = new
    root[0] = 0
    merged: np.ndarray = root[labels]
    doors = [
        replace(q, a=k[0], b=k[1], depth=depth(id(q), q, k[0], k[1]))
        for k, lst in edges.items()
        for q in lst
    ]
    return merged, doors


# ---- the whole -------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Regions:
    """The label image at the grid's cells and at the working cells it was made on.

    Attributes:
        labels: room labels ``1..n`` of the grid's cells (0: not free).
        coarse: the same labels on the working cells.
        factor: grid cells per working cell along a side (1: the grid's own cells).
        passages: the doors left between rooms, in working cells.
    """

    labels: np.ndarray
    coarse: np.ndarray
    factor: int
    passages: tuple[Passage, ...]


def region_labels(
    blocked: np.ndarray, res: float, p: RegionParams, unknown: np.ndarray | None = None
) -> Regions:
    """Room labels for a blocked mask with cells of ``res`` metres (see the module doc).

    ``unknown`` cells (part of ``blocked``) stay blocked whatever the clean-up does.
    """
    from skimage.segmentation import watershed

    blocked = declutter(np.asarray(blocked, dtype=bool), res, p)
    if unknown is not None:
        blocked = blocked | unknown
    free_fine = ~blocked
    f = max(1, int(math.floor(p.work_resolution / res + 1e-9)))
    free = _coarsen(free_fine, f) if f > 1 else free_fine
    wres = res * f
    dist = ndimage.distance_transform_edt(np.pad(free, 1))[1:-1, 1:-1]
    seeds = _seeds(dist * wres, wres, p)
    if not seeds.any():
        empty = np.zeros(blocked.shape, dtype=np.int32)
        return Regions(empty, np.zeros(free.shape, dtype=np.int32), f, ())
    regions = np.asarray(watershed(-dist, seeds, mask=free), dtype=np.int32)  # type: ignore[no-untyped-call]
    merged, left = _merge(regions, dist, wres, p)
    present = np.unique(merged)
    present = present[present > 0]
    lut = np.zeros(int(merged.max()) + 1, dtype=np.int32)
    lut[present] = np.arange(1, present.size + 1, dtype=np.int32)
    merged = lut[merged]
    doors = tuple(
        replace(q, a=int(min(lut[q.a], lut[q.b])), b=int(max(lut[q.a], lut[q.b]))) for q in left
    )
    fine = _refine(merged, free_fine, f) if f > 1 else merged
    return Regions(fine, merged, f, doors)
