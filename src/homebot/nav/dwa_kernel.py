"""The DWA's per-tick arithmetic, compiled (numba): window, admissibility, scoring; the carrot.

:class:`homebot.nav.dwa.DWA` keeps the NumPy formulation as the readable
reference (and for grids with a rotated origin); this module computes the same
quantities sample by sample in one compiled pass, without the ``(n, k)``
temporaries NumPy needs, which is what makes a 10 Hz control tick cost a few
tens of microseconds. ``tests/test_dwa_kernel.py`` checks both agree.

Grids are passed as flat arrays padded by one ring (``dist_pad``: static
clearance in metres, zero on the ring; ``ctg_pad``: the cost-to-go, ``inf`` on
the ring) together with the origin, inverse cell size and padded shape, so a
look-up is ``pad[r * cols + c]`` with the indices clamped to the ring.
:func:`carrot_kernel` finds the navigator's nearest path point and carrot.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = [
    "admissible_kernel",
    "mark_clearance_kernel",
    "score_kernel",
    "window_kernel",
    "tick_kernel",
    "carrot_kernel",
]


@njit(cache=True, inline="always")
def _look(
    pad: np.ndarray, ox: float, oy: float, inv: float, rows: int, cols: int, x: float, y: float
) -> float:  # pragma: no cover - compiled
    c = int((x - ox) * inv + 1.0)
    r = int((y - oy) * inv + 1.0)
    c = min(max(c, 0), cols - 1)
    r = min(max(r, 0), rows - 1)
    v: float = pad[r * cols + c]
    return v


@njit(cache=True)
def _outline_clear(
    x: float,
    y: float,
    th: float,
    outline: np.ndarray,
    dist_pad: np.ndarray,
    grid: np.ndarray,
    rows: int,
    cols: int,
) -> float:  # pragma: no cover - compiled
    c, s = math.cos(th), math.sin(th)
    best = math.inf
    for j in range(outline.shape[0]):
        ox, oy = outline[j, 0], outline[j, 1]
        d = _look(
            dist_pad,
            grid[0],
            grid[1],
            grid[2],
            rows,
            cols,
            x + c * ox - s * oy,
            y + s * ox + c * oy,
        )
        best = min(best, d)
    return best


@njit(cache=True)
def mark_clearance_kernel(marks: np.ndarray, x: float, y: float) -> float:
    # pragma: no cover - compiled
    """The distance from ``(x, y)`` to the nearest mark (``(m, 2)`` cell centres); inf if none.

    The DWA relaxes the clearance its stops must keep when the robot already stands
    closer than that to a mark (a person's outline seen through noise, marked inside
    the inflation): moves that get no closer stay admissible, as for a static
    obstacle, instead of every command being refused where it stands.
    """
    d2 = math.inf
    for j in range(marks.shape[0]):
        dx, dy = marks[j, 0] - x, marks[j, 1] - y
        d2 = min(d2, dx * dx + dy * dy)
    return math.sqrt(d2)


@njit(cache=True)
def admissible_kernel(
    x: float,
    y: float,
    yaw: float,
    vs: np.ndarray,
    ws: np.ndarray,
    dt: float,
    k: int,
    accel: np.ndarray,
    dist_pad: np.ndarray,
    grid: np.ndarray,
    rows: int,
    cols: int,
    all_marks: np.ndarray,
    reach: float,
    need: float,
    band: float,
    margin: float,
    outline: np.ndarray,
    ok: np.ndarray,
    clear: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """Fill ``ok[i]`` and ``clear[i]`` (least clearance along the braking stop) per sample.

    ``clear[i]`` is 0 for an inadmissible sample (its check stops at the first bad pose).

    ``accel`` is ``(linear, angular)`` acceleration; ``grid`` is ``(ox, oy, inv)``;
    only the marks within ``reach`` of the pose are considered;
    ``need`` the clearance every stop pose must keep, ``band`` the clearance below
    which the footprint outline is checked, ``margin`` the outline's margin.
    """
    # only the marks within reach of the pose count (as in the NumPy reference)
    keep = 0
    marks = np.empty_like(all_marks)
    for j in range(all_marks.shape[0]):
        if math.hypot(all_marks[j, 0] - x, all_marks[j, 1] - y) < reach:
            marks[keep, 0] = all_marks[j, 0]
            marks[keep, 1] = all_marks[j, 1]
            keep += 1
    marks = marks[:keep]
    now = -1.0
    s0, c0 = math.sin(yaw), math.cos(yaw)
    for i in range(vs.shape[0]):
        v, w = vs[i], ws[i]
        t_stop = max(abs(v) / accel[0], abs(w) / accel[1], 1e-9)
        wsafe = w if abs(w) >= 1e-9 else 1e-9
        r = v / wsafe
        bt = 0.0
        least = math.inf
        good = True
        # the heading turns by wsafe * dt * f_m in tick m, f_m = 1 - m dt / t_stop: turn
        # (cos, sin) by that step, and the step by -eps each tick, instead of calling
        # sin and cos at every pose
        c_step, s_step = math.cos(wsafe * dt), math.sin(wsafe * dt)
        eps = wsafe * dt * dt / t_stop
        c_eps, s_eps = math.cos(eps), math.sin(eps)
        ct, st = c0, s0
        for m in range(k):
            f = 1.0 - m * dt / t_stop
            if f <= 0.0:
                break  # stopped: every later pose is the last one again
            if m:
                c_step, s_step = c_step * c_eps + s_step * s_eps, s_step * c_eps - c_step * s_eps
            ct, st = ct * c_step - st * s_step, st * c_step + ct * s_step
            bt += dt * f
            th = yaw + wsafe * bt
            px = x + r * (st - s0)
            py = y - r * (ct - c0)
            d = _look(dist_pad, grid[0], grid[1], grid[2], rows, cols, px, py)
            if marks.shape[0]:
                d2 = d * d
                for j in range(marks.shape[0]):
                    ddx, ddy = px - marks[j, 0], py - marks[j, 1]
                    dm2 = ddx * ddx + ddy * ddy
                    if dm2 < d2:
                        d2 = dm2
                if d2 < d * d:
                    d = math.sqrt(d2)
            least = min(least, d)
            if d < need:
                good = False
            elif d < band:
                if now < 0.0:
                    now = _outline_clear(x, y, yaw, outline, dist_pad, grid, rows, cols)
                limit = min(margin, now)
                if _outline_clear(px, py, th, outline, dist_pad, grid, rows, cols) < limit:
                    good = False
            if not good:
                break  # inadmissible: the rest of its stop does not matter
        ok[i] = good
        clear[i] = least if good else 0.0


@njit(cache=True)
def score_kernel(
    x: float,
    y: float,
    yaw: float,
    vs: np.ndarray,
    ws: np.ndarray,
    ok: np.ndarray,
    clear: np.ndarray,
    times: np.ndarray,
    ctg_pad: np.ndarray,
    plan_grid: np.ndarray,
    plan_rows: int,
    plan_cols: int,
    use_best: bool,
    per_m: float,
    carrot: np.ndarray,
    path: np.ndarray,
    weights: np.ndarray,
    inflation: float,
) -> int:  # pragma: no cover - compiled
    """The index of the best admissible sample (lowest score), or -1 when none is.

    ``weights`` is ``(progress, path, heading, clearance, speed_gain)`` with the
    heading weight already zeroed when the goal is close; ``use_best`` scores the
    best cost-to-go along a rollout (near the goal) instead of its end's. ``times``
    must be evenly spaced (the rollout turns its heading by a fixed step).
    """
    n, steps = vs.shape[0], times.shape[0]
    c_now = _look(ctg_pad, plan_grid[0], plan_grid[1], plan_grid[2], plan_rows, plan_cols, x, y)
    if not math.isfinite(c_now):
        # like NumPy's nanmin(..., initial=0.0) over every finite rollout cost
        c_now = 0.0
        for i in range(n):
            wsafe = ws[i] if abs(ws[i]) >= 1e-9 else 1e-9
            r = vs[i] / wsafe
            for j in range(steps):
                th = yaw + wsafe * times[j]
                px = x + r * (math.sin(th) - math.sin(yaw))
                py = y - r * (math.cos(th) - math.cos(yaw))
                c = _look(
                    ctg_pad, plan_grid[0], plan_grid[1], plan_grid[2], plan_rows, plan_cols, px, py
                )
                if math.isfinite(c) and c < c_now:
                    c_now = c
    best_i = -1
    best = math.inf
    s0, c0 = math.sin(yaw), math.cos(yaw)
    step = times[1] - times[0] if steps > 1 else 0.0
    for i in range(n):
        if not ok[i]:
            continue
        wsafe = ws[i] if abs(ws[i]) >= 1e-9 else 1e-9
        r = vs[i] / wsafe
        c_best = math.inf
        ex = ey = 0.0
        # the times are evenly spaced: turn (cos, sin) of the heading by a fixed step
        # instead of calling sin and cos at every sample
        cd, sd = math.cos(wsafe * step), math.sin(wsafe * step)
        if times[0] == step:  # the first sample is one step on (linspace(step, horizon))
            ct, st = c0 * cd - s0 * sd, s0 * cd + c0 * sd
        else:
            ct, st = math.cos(yaw + wsafe * times[0]), math.sin(yaw + wsafe * times[0])
        for j in range(steps):
            if j:
                ct, st = ct * cd - st * sd, st * cd + ct * sd
            px = x + r * (st - s0)
            py = y - r * (ct - c0)
            c = _look(
                ctg_pad, plan_grid[0], plan_grid[1], plan_grid[2], plan_rows, plan_cols, px, py
            )
            if use_best:
                if c < c_best:
                    c_best = c
            else:
                c_best = c
            ex, ey = px, py
        progress = (c_best - c_now) / per_m if math.isfinite(c_best) else 1e3
        # the heading error to the carrot, wrapped to [0, pi]: the angle between the end
        # heading (ct, st) and the direction to the carrot, one atan2 and no modulo
        ux, uy = carrot[0] - ex, carrot[1] - ey
        head = abs(math.atan2(ct * uy - st * ux, ct * ux + st * uy))
        d_path = 0.0
        if path.shape[0]:
            dmin = math.inf
            for j in range(path.shape[0]):
                ddx, ddy = ex - path[j, 0], ey - path[j, 1]
                dmin = min(dmin, ddx * ddx + ddy * ddy)
            d_path = math.sqrt(dmin)
        score = (
            weights[0] * progress
            + weights[1] * d_path
            + weights[2] * head
            + weights[3] * math.exp(-(clear[i] - inflation) / 0.1)
            - weights[4] * vs[i]
        )
        if score < best:
            best, best_i = score, i
    return best_i


@njit(cache=True)
def window_kernel(
    v: float,
    w: float,
    dt: float,
    fv: np.ndarray,
    fw: np.ndarray,
    limits: np.ndarray,
    vs: np.ndarray,
    ws: np.ndarray,
) -> None:  # pragma: no cover - compiled
    """The dynamic window's samples into ``vs``, ``ws`` (see ``DWA.window``).

    ``limits`` is ``(reverse speed, max speed, linear accel, max yaw rate, angular
    accel, w step)``.
    """
    v_lo = max(-limits[0], v - limits[2] * dt)
    v_hi = min(limits[1], v + limits[2] * dt)
    w_lo = max(-limits[3], w - limits[4] * dt)
    w_hi = min(limits[3], w + limits[4] * dt)
    straight = w_lo <= 0.0 <= w_hi
    snap = limits[5] * (w_hi - w_lo) * 0.5
    for i in range(fv.shape[0]):
        vs[i] = v_lo + fv[i] * (v_hi - v_lo)
        wi = 0.5 * (w_lo + w_hi) + fw[i] * (0.5 * (w_hi - w_lo))
        if straight and abs(wi) <= snap:
            wi = 0.0
        ws[i] = wi


@njit(cache=True)
def tick_kernel(
    x: float,
    y: float,
    yaw: float,
    v: float,
    w: float,
    dt: float,
    fv: np.ndarray,
    fw: np.ndarray,
    limits: np.ndarray,
    k: int,
    accel: np.ndarray,
    dist_pad: np.ndarray,
    grid: np.ndarray,
    rows: int,
    cols: int,
    marks: np.ndarray,
    reach: float,
    need: float,
    band: float,
    margin: float,
    outline: np.ndarray,
    times: np.ndarray,
    ctg_pad: np.ndarray,
    plan_grid: np.ndarray,
    plan_rows: int,
    plan_cols: int,
    use_best: bool,
    per_m: float,
    carrot: np.ndarray,
    path: np.ndarray,
    weights: np.ndarray,
    inflation: float,
    vs: np.ndarray,
    ws: np.ndarray,
    ok: np.ndarray,
    clear: np.ndarray,
) -> int:  # pragma: no cover - compiled
    """One DWA tick in one call: window, admissibility, scoring; the best index or -1."""
    window_kernel(v, w, dt, fv, fw, limits, vs, ws)
    admissible_kernel(
        x, y, yaw, vs, ws, dt, k, accel, dist_pad, grid, rows, cols, marks, reach, need, band,
        margin, outline, ok, clear,
    )  # fmt: skip
    any_ok = False
    for i in range(ok.shape[0]):
        if ok[i]:
            any_ok = True
            break
    if not any_ok:
        return -1
    return score_kernel(
        x, y, yaw, vs, ws, ok, clear, times, ctg_pad, plan_grid, plan_rows, plan_cols, use_best,
        per_m, carrot, path, weights, inflation,
    )  # fmt: skip


@njit(cache=True)
def carrot_kernel(
    pts: np.ndarray, along: np.ndarray, idx: int, x: float, y: float, lookahead: float
) -> tuple[int, int, float]:  # pragma: no cover - compiled
    """Nearest path point among the next 30 from ``idx``, the carrot's index, the distance left.

    ``along`` is the arc length at each path point. The carrot is the first point at
    least ``lookahead`` further along than the nearest one (or the goal).
    """
    n = pts.shape[0]
    hi = min(n, idx + 30)
    best, j = math.inf, idx
    for i in range(idx, hi):
        d = math.hypot(pts[i, 0] - x, pts[i, 1] - y)
        if d < best:
            best, j = d, i
    s0 = along[j]
    remaining = along[n - 1] - s0 + best
    # the first index whose arc length is >= s0 + lookahead (np.searchsorted, left)
    target = s0 + lookahead
    lo, hi = 0, n
    while lo < hi:
        mid = (lo + hi) // 2
        if along[mid] < target:
            lo = mid + 1
        else:
            hi = mid
    return j, min(lo, n - 1), remaining
