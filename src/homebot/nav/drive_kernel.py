"""The navigation control loop compiled (numba): many control ticks in one call.

:class:`homebot.nav.drive.DriveLoop` keeps the loop in Python as the readable
reference (and for grids with a rotated origin or a clock paced to wall time);
:func:`drive_kernel` runs the same ticks — sense (beam choice, ray cast, noise,
marks, doors seen closed), goal test, carrot, DWA, tracking in tight spots,
turning on the spot, stall bookkeeping, acceleration limits, integration,
footprint and people collision, the trajectory — without returning to Python
until something only Python can do is needed: a scheduled event is due, a
door was seen closed, the path must be re-planned, the drive ended, or the
trajectory buffer is full. A tick costs then only its arithmetic (a few tens
of microseconds), not ten interpreted calls.

The loop state lives in two small arrays (``s``: floats, ``i``: integers,
indexed by the ``S_*`` / ``I_*`` constants) that both sides read and write, the
constants in ``p`` (``P_*``); a call resumes where the last one stopped
(``I_MODE``: a fresh tick, after the sensing part, or at the command's
integration). ``tests/test_drive_kernel.py`` drives the same goals both ways.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from homebot.nav.dwa_kernel import (
    admissible_kernel,
    carrot_kernel,
    mark_clearance_kernel,
    tick_kernel,
)
from homebot.nav.marks_kernel import beam_select_kernel, plan_cost_kernel, update_marks_kernel
from homebot.nav.raycast import leaf_cover, scan_kernel

__all__ = ["drive_kernel", "EXIT_NAMES"]

# ---- constants p[...] -------------------------------------------------------------
P_DT, P_TBASE, P_T0, P_TIMEOUT, P_TEVENT = 0, 1, 2, 3, 4
P_TOL, P_YAW_TOL, P_GX, P_GY, P_GYAW = 5, 6, 7, 8, 9
P_INSCRIBED, P_INFLATION, P_LOOKAHEAD, P_W_HEADING, P_W_SPEED = 10, 11, 12, 13, 14
P_REPLAN_AFTER, P_BLOCKED_TIME, P_SAFE, P_REACH = 15, 16, 17, 18
P_VMAX, P_WMAX, P_ALIN, P_AANG = 19, 20, 21, 22
P_MOUNT_X, P_MOUNT_Y, P_SIGMA, P_RMIN, P_RMAX, P_AMIN, P_AINC = 23, 24, 25, 26, 27, 28, 29
P_OBSTACLE_RANGE, P_RES, P_DOOR_COVER = 30, 31, 32
P_MARK_REACH, P_BAND, P_MARGIN = 33, 34, 35
P_OX, P_OY, P_HX, P_HY, P_WALL_BIAS, P_FACTOR = 36, 37, 38, 39, 40, 41
P_TOX, P_TOY, P_TRES, P_CELL = 42, 43, 44, 45
P_SIZE = 46
"""``P_OX``, ``P_OY``, ``P_RES``: the robot's map (costmap); ``P_TOX``, ``P_TOY``, ``P_TRES``:
the truth grid (laser, collisions); ``P_CELL``: the radius of a changed cell or a mark for
the beam choice."""

# ---- float state s[...] -----------------------------------------------------------
S_X, S_Y, S_YAW, S_V, S_W, S_ODO = 0, 1, 2, 3, 4, 5
S_BEST, S_T_BEST, S_STUCK, S_LAST_REPLAN, S_PRECISE = 6, 7, 8, 9, 10
S_V_CMD, S_W_CMD, S_HIT_X, S_HIT_Y = 11, 12, 13, 14
S_SIZE = 15

# ---- integer state i[...] ---------------------------------------------------------
I_STEPS, I_IDX, I_NTRAJ, I_NMARKS, I_CASTS, I_BEAMS = 0, 1, 2, 3, 4, 5
I_MODE, I_PERSON, I_MARKS_CHANGED = 6, 7, 8
I_SIZE = 9

MODE_TICK, MODE_AFTER_SENSE, MODE_APPLY = 0, 1, 2

# ---- why a call returned ------------------------------------------------------------
EXIT_SUCCESS, EXIT_TIMEOUT, EXIT_EVENT, EXIT_DOORS = 0, 1, 2, 3
EXIT_REPLAN_MARKS, EXIT_REPLAN_STUCK, EXIT_BLOCKED = 4, 5, 6
EXIT_COLLISION, EXIT_PERSON, EXIT_FULL = 7, 8, 9
EXIT_NAMES = (
    "success",
    "timeout",
    "event",
    "doors",
    "replan_marks",
    "replan_stuck",
    "blocked",
    "collision",
    "person",
    "full",
)
"""The name of each exit code (for messages and tests)."""

_ROTATE_FIRST = 0.9
_PRECISE_AFTER = 1.5
_TIGHT = 0.5


@njit(cache=True, inline="always")
def _normalize(a: float) -> float:  # pragma: no cover - compiled
    return math.atan2(math.sin(a), math.cos(a))


@njit(cache=True, inline="always")
def _turn_rate(err: float, accel: float, w_max: float) -> float:  # pragma: no cover
    return math.copysign(min(w_max, math.sqrt(2.0 * accel * abs(err) * 0.8), 2.0 * abs(err)), err)


@njit(cache=True)
def _static_clearance(static_dist: np.ndarray, p: np.ndarray, x: float, y: float) -> float:
    # pragma: no cover - compiled; Costmap.clearance_at on an unrotated grid
    r = math.floor((y - p[P_OY]) / p[P_RES])
    c = math.floor((x - p[P_OX]) / p[P_RES])
    if not (0 <= r < static_dist.shape[0] and 0 <= c < static_dist.shape[1]):
        return 0.0
    v: float = static_dist[r, c]
    return v


@njit(cache=True)
def _truth_clearance(edt: np.ndarray, p: np.ndarray, x: float, y: float) -> float:
    # pragma: no cover - compiled; Laser.clearance on an unrotated grid (edt is padded)
    r = math.floor((y - p[P_TOY]) / p[P_TRES])
    c = math.floor((x - p[P_TOX]) / p[P_TRES])
    if not (0 <= r < edt.shape[0] - 2 and 0 <= c < edt.shape[1] - 2):
        return 0.0
    v: float = edt[r + 1, c + 1] * p[P_TRES]
    return v


@njit(cache=True)
def _footprint_hits(
    blocked: np.ndarray, pts: np.ndarray, p: np.ndarray, x: float, y: float, yaw: float
) -> bool:  # pragma: no cover - compiled; Footprint.hits_grid on an unrotated grid
    c, s = math.cos(yaw), math.sin(yaw)
    inv = 1.0 / p[P_TRES]
    rows, cols = blocked.shape
    for j in range(pts.shape[0]):
        wx = x + c * pts[j, 0] - s * pts[j, 1]
        wy = y + s * pts[j, 0] + c * pts[j, 1]
        r = int(math.floor((wy - p[P_TOY]) * inv))
        cc = int(math.floor((wx - p[P_TOX]) * inv))
        if r < 0 or cc < 0 or r >= rows or cc >= cols:
            return True
        if blocked[r, cc]:
            return True
    return False


@njit(cache=True)
def _person_hit(circles: np.ndarray, p: np.ndarray, x: float, y: float, yaw: float) -> int:
    # pragma: no cover - compiled; the first person (by name) the footprint touches, or -1
    c, s = math.cos(yaw), math.sin(yaw)
    reach = p[P_REACH]
    for j in range(circles.shape[0]):
        cx, cy, r = circles[j, 0], circles[j, 1], circles[j, 2]
        if math.hypot(cx - x, cy - y) >= reach + r:
            continue
        dx, dy = cx - x, cy - y
        lx, ly = c * dx + s * dy, -s * dx + c * dy
        ex, ey = max(abs(lx) - p[P_HX], 0.0), max(abs(ly) - p[P_HY], 0.0)
        if math.hypot(ex, ey) < r:
            return j
    return -1


@njit(cache=True)
def _need(p: np.ndarray, here: float, marks: np.ndarray, x: float, y: float) -> float:
    # pragma: no cover - compiled; DWA._need (here: the static clearance at (x, y))
    here = min(here, mark_clearance_kernel(marks, x, y))
    need: float = p[P_INFLATION]
    if here < need:
        need = max(here, p[P_INSCRIBED] + p[P_RES])
    return need


@njit(cache=True)
def _brake(v: float, w: float, p: np.ndarray) -> tuple[float, float]:
    # pragma: no cover - compiled; one tick of braking along the arc (DWA._brake)
    ts = max(abs(v) / p[P_ALIN], abs(w) / p[P_AANG], 1e-9)
    f = max(0.0, 1.0 - p[P_DT] / ts)
    return v * f, w * f


@njit(cache=True)
def _limit(
    v_cmd: float, w_cmd: float, v: float, w: float, p: np.ndarray
) -> tuple[float, float]:  # pragma: no cover - compiled; diffdrive.limit_command
    dv = p[P_ALIN] * p[P_DT]
    dw = p[P_AANG] * p[P_DT]
    v_new = min(max(v_cmd, v - dv), v + dv)
    w_new = min(max(w_cmd, w - dw), w + dw)
    v_new = min(max(v_new, -0.5 * p[P_VMAX]), p[P_VMAX])
    w_new = min(max(w_new, -p[P_WMAX]), p[P_WMAX])
    return v_new, w_new


@njit(cache=True)
def _integrate(
    x: float, y: float, yaw: float, v: float, w: float, dt: float
) -> tuple[float, float, float]:  # pragma: no cover - compiled; diffdrive.integrate
    if abs(w) < 1e-9:
        return x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw
    r = v / w
    yaw2 = yaw + w * dt
    return (
        x + r * (math.sin(yaw2) - math.sin(yaw)),
        y - r * (math.cos(yaw2) - math.cos(yaw)),
        _normalize(yaw2),
    )


@njit(cache=True)
def _path_lethal(
    pts: np.ndarray, idx: int, marks: np.ndarray, x: float, y: float, inflation: float
) -> bool:  # pragma: no cover - compiled; DriveLoop._path_lethal
    for m in range(marks.shape[0]):
        if not math.hypot(marks[m, 0] - x, marks[m, 1] - y) < 4.0:
            continue
        for j in range(idx, pts.shape[0]):
            if math.hypot(pts[j, 0] - marks[m, 0], pts[j, 1] - marks[m, 1]) < inflation:
                return True
    return False


@njit(cache=True)
def _rebuild_marks(marks: np.ndarray, p: np.ndarray, out: np.ndarray) -> int:
    # pragma: no cover - compiled; the marked cells' centres in np.flatnonzero order
    rows, cols = marks.shape
    res = p[P_RES]
    k = 0
    for r in range(rows):
        for c in range(cols):
            if marks[r, c]:
                out[k, 0] = p[P_OX] + (c + 0.5) * res
                out[k, 1] = p[P_OY] + (r + 0.5) * res
                k += 1
    return k


@njit(cache=True)
def _sense(
    p: np.ndarray,
    s: np.ndarray,
    i: np.ndarray,
    rng: np.random.Generator,
    occ: np.ndarray,
    angles: np.ndarray,
    circles: np.ndarray,
    diff_pts: np.ndarray,
    marks: np.ndarray,
    mark_buf: np.ndarray,
    static_dist: np.ndarray,
    frame: np.ndarray,
    cover: np.ndarray,
    picked: np.ndarray,
    rel: np.ndarray,
    sub: np.ndarray,
    full: np.ndarray,
    unexplained: np.ndarray,
    door_buf: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
) -> tuple[bool, bool]:  # pragma: no cover - compiled; KinematicBody._sense
    """One laser read for navigation: (marks changed, a door newly seen closed)."""
    doors, leaves, along_x, door_closed, door_new, spread = door_buf
    x, y, yaw = s[S_X], s[S_Y], s[S_YAW]
    c, sn = math.cos(yaw), math.sin(yaw)
    lx = x + c * p[P_MOUNT_X] - sn * p[P_MOUNT_Y]
    ly = y + sn * p[P_MOUNT_X] + c * p[P_MOUNT_Y]
    nm = i[I_NMARKS]
    if not (circles.shape[0] or diff_pts.shape[0] or nm):
        return False, False
    reach = p[P_OBSTACLE_RANGE] + 0.5
    k = beam_select_kernel(lx, ly, yaw, circles, diff_pts, mark_buf[:nm], p[P_CELL], reach,
                           p[P_AMIN], p[P_AINC], cover, picked)  # fmt: skip
    if k == 0:
        return False, False
    for j in range(k):
        rel[j] = angles[picked[j]]
    res = p[P_TRES]
    inv = 1.0 / res
    gx, gy = lx - p[P_TOX] + res, ly - p[P_TOY] + res
    cap = min(reach, p[P_RMAX])
    if not (0.0 <= gx < occ.shape[1] * res and 0.0 <= gy < occ.shape[0] * res):
        for j in range(k):
            sub[j] = p[P_RMIN]  # off the map: inside a wall
    else:
        i[I_CASTS] += 1
        i[I_BEAMS] += k
        scan_kernel(occ, gx * inv, gy * inv, rel[:k], yaw, cap, cap * inv, res, lx, ly, yaw,
                    circles, p[P_RMIN], p[P_RMAX], sub[:k])  # fmt: skip
    if p[P_SIGMA] > 0:
        noise = rng.standard_normal(k)
        for j in range(k):
            if sub[j] < p[P_RMAX]:
                sub[j] = min(max(sub[j] + noise[j] * p[P_SIGMA], p[P_RMIN]), p[P_RMAX])
            else:
                sub[j] = p[P_RMAX]
    full[:] = np.nan
    for j in range(k):
        full[picked[j]] = sub[j]
    changed, nu = update_marks_kernel(lx, ly, yaw, full, p[P_AMIN], p[P_AINC],
                                      p[P_OBSTACLE_RANGE], p[P_RMAX], mark_buf[:nm], marks,
                                      static_dist, frame, unexplained)  # fmt: skip
    if changed:
        i[I_NMARKS] = _rebuild_marks(marks, p, mark_buf)
        i[I_MARKS_CHANGED] = 1
    if nu == 0 or doors.shape[0] == 0:
        return changed > 0, False
    # doors whose (padded) leaf the unexplained hits cover: seen closed
    usable = np.zeros(doors.shape[0], dtype=np.bool_)
    for d in range(doors.shape[0]):
        near = math.hypot(doors[d, 0] - lx, doors[d, 1] - ly) <= p[P_OBSTACLE_RANGE] + 0.6
        usable[d] = near and not door_closed[d]
    leaf_cover(unexplained[:nu], leaves, along_x, usable, spread)
    found = False
    for d in range(doors.shape[0]):
        door_new[d] = spread[d] >= p[P_DOOR_COVER] * doors[d, 2]
        found = found or door_new[d]
    return changed > 0, found


@njit(cache=True)
def _track(
    p: np.ndarray,
    s: np.ndarray,
    rest: np.ndarray,
    here: float,
    accel: np.ndarray,
    dist_pad: np.ndarray,
    grid: np.ndarray,
    rows: int,
    cols: int,
    marks: np.ndarray,
    outline: np.ndarray,
    one_v: np.ndarray,
    one_w: np.ndarray,
    one_ok: np.ndarray,
    one_clear: np.ndarray,
    brake: int,
) -> tuple[float, float, bool]:  # pragma: no cover - compiled; DriveLoop._track
    x, y, yaw, v, w = s[S_X], s[S_Y], s[S_YAW], s[S_V], s[S_W]
    n = rest.shape[0]
    j, cum = 0, 0.0
    while j < n - 1 and cum < 0.2:
        cum += math.hypot(rest[j + 1, 0] - rest[j, 0], rest[j + 1, 1] - rest[j, 1])
        j += 1
    err = _normalize(math.atan2(rest[j, 1] - y, rest[j, 0] - x) - yaw)
    if abs(err) > 0.25:
        v_cmd, w_cmd = 0.0, _turn_rate(err, p[P_AANG], p[P_WMAX])
    else:
        v_cmd, w_cmd = 0.15, 2.0 * err
    vl, wl = _limit(v_cmd, w_cmd, v, w, p)
    one_v[0], one_w[0] = vl, wl
    need = _need(p, here, marks, x, y)
    admissible_kernel(x, y, yaw, one_v, one_w, p[P_DT], brake, accel, dist_pad, grid, rows, cols,
                      marks, p[P_MARK_REACH], need, p[P_BAND], p[P_MARGIN], outline,
                      one_ok, one_clear)  # fmt: skip
    if one_ok[0]:
        return vl, wl, True
    vb, wb = _brake(v, w, p)
    return vb, wb, False


@njit(cache=True)
def drive_kernel(
    p: np.ndarray,
    s: np.ndarray,
    i: np.ndarray,
    rng: np.random.Generator,
    path: np.ndarray,
    along: np.ndarray,
    ctg_pad: np.ndarray,
    plan_grid: np.ndarray,
    plan_rows: int,
    plan_cols: int,
    dist_pad: np.ndarray,
    static_dist: np.ndarray,
    grid: np.ndarray,
    frame: np.ndarray,
    marks: np.ndarray,
    mark_buf: np.ndarray,
    dwa: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    scratch: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    brake: int,
    occ: np.ndarray,
    edt: np.ndarray,
    blocked: np.ndarray,
    footprint: np.ndarray,
    angles: np.ndarray,
    circles: np.ndarray,
    diff_pts: np.ndarray,
    laser_buf: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    door_buf: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    traj: np.ndarray,
) -> int:  # pragma: no cover - compiled
    """Run control ticks until Python is needed; return the ``EXIT_*`` code.

    ``dwa`` is ``(fv, fw, limits, accel, weights, times, outline)`` of
    :class:`homebot.nav.dwa.DWA`; ``scratch`` its per-sample buffers ``(vs, ws, ok,
    clear)``; ``laser_buf`` ``(cover, picked, rel, sub, full, unexplained)``;
    ``door_buf`` ``(doors, leaves, along_x, seen closed, newly closed, spread)``,
    ``doors`` being ``(n, 3)`` of centre and width. The trajectory is appended to
    ``traj`` from ``i[I_NTRAJ]``.
    """
    fv, fw, limits, accel, weights0, times, outline = dwa
    vs, ws, ok, clear = scratch
    cover, picked, rel, sub, full, unexplained = laser_buf
    dt = p[P_DT]
    rows, cols = int(grid[3]), int(grid[4])
    weights = weights0.copy()
    one_v, one_w = np.empty(1), np.empty(1)
    one_ok, one_clear = np.empty(1, dtype=np.bool_), np.empty(1)
    while True:
        mode = i[I_MODE]
        i[I_MODE] = MODE_TICK
        t = p[P_TBASE] + i[I_STEPS] * dt
        x, y, yaw = s[S_X], s[S_Y], s[S_YAW]
        if mode == MODE_TICK:
            if t >= p[P_TEVENT] - 1e-9:
                return EXIT_EVENT
            if t - p[P_T0] > p[P_TIMEOUT]:
                return EXIT_TIMEOUT
            changed, door_seen = _sense(p, s, i, rng, occ, angles, circles, diff_pts, marks,
                                        mark_buf, static_dist, frame, cover, picked, rel, sub,
                                        full, unexplained, door_buf)  # fmt: skip
            if door_seen:
                i[I_MODE] = MODE_AFTER_SENSE
                return EXIT_DOORS
            if changed and _path_lethal(
                path, i[I_IDX], mark_buf[: i[I_NMARKS]], x, y, p[P_INFLATION]
            ):
                i[I_MODE] = MODE_AFTER_SENSE
                return EXIT_REPLAN_MARKS
        m_pts = mark_buf[: i[I_NMARKS]]
        v, w = s[S_V], s[S_W]
        if mode == MODE_APPLY:
            v_cmd, w_cmd = s[S_V_CMD], s[S_W_CMD]
        elif math.hypot(p[P_GX] - x, p[P_GY] - y) <= p[P_TOL]:
            err = _normalize(p[P_GYAW] - yaw)
            if abs(err) <= p[P_YAW_TOL] and abs(w) < 0.2 and abs(v) < 0.05:
                return EXIT_SUCCESS
            v_cmd, w_cmd = 0.0, _turn_rate(err, p[P_AANG], p[P_WMAX])
        else:
            here = _static_clearance(static_dist, p, x, y)
            room = here - p[P_INSCRIBED]
            lookahead = min(p[P_LOOKAHEAD], max(0.3, 3.0 * room))
            j, kc, remaining = carrot_kernel(path, along, i[I_IDX], x, y, lookahead)
            i[I_IDX] = j
            rest = path[j:]
            if remaining < s[S_BEST] - 0.05:
                s[S_BEST], s[S_T_BEST] = remaining, t
            err = _normalize(math.atan2(path[kc, 1] - y, path[kc, 0] - x) - yaw)
            # the DWA's command (DWA.command)
            final = remaining < p[P_LOOKAHEAD]
            weights[2] = 0.0 if final and remaining < 0.15 else p[P_W_HEADING]
            weights[4] = p[P_W_SPEED] * min(1.0, remaining / max(p[P_LOOKAHEAD], 1e-6))
            fr = math.floor((y - p[P_OY]) / p[P_RES])
            fc = math.floor((x - p[P_OX]) / p[P_RES])
            f = int(p[P_FACTOR])
            r0, c0 = (fr // f) * f, (fc // f) * f
            per_m = 1.0
            if 0 <= r0 < static_dist.shape[0] and 0 <= c0 < static_dist.shape[1]:
                r1, c1 = min(r0 + f, static_dist.shape[0]), min(c0 + f, static_dist.shape[1])
                per_m = plan_cost_kernel(static_dist, r0, r1, c0, c1, m_pts, frame,
                                         p[P_INFLATION], p[P_WALL_BIAS])  # fmt: skip
            need = _need(p, here, m_pts, x, y)
            best_i = tick_kernel(x, y, yaw, v, w, dt, fv, fw, limits, brake, accel, dist_pad,
                                 grid[:3], rows, cols, m_pts, p[P_MARK_REACH], need,
                                 p[P_BAND], p[P_MARGIN], outline, times, ctg_pad, plan_grid,
                                 plan_rows, plan_cols, final, per_m, path[kc], rest[:40],
                                 weights, p[P_INFLATION], vs, ws, ok, clear)  # fmt: skip
            if best_i < 0:
                c_v, c_w = _brake(v, w, p)
                c_ok = False
            else:
                c_v, c_w, c_ok = vs[best_i], ws[best_i], True
            turn_first = _ROTATE_FIRST if room > 0.3 else _ROTATE_FIRST / 2.0
            spin_ok = here >= p[P_INFLATION]
            if t - s[S_T_BEST] > _PRECISE_AFTER or here < _TIGHT:
                s[S_PRECISE] = 1.0
            elif here > _TIGHT + 0.15:
                s[S_PRECISE] = 0.0
            tracked = False
            if s[S_PRECISE] > 0.0:
                v_t, w_t, tracked = _track(p, s, rest, here, accel, dist_pad, grid[:3], rows,
                                           cols, m_pts, outline, one_v, one_w, one_ok,
                                           one_clear, brake)  # fmt: skip
                if tracked:
                    v_cmd, w_cmd = v_t, w_t
                    c_ok = True
            if tracked:
                pass
            elif spin_ok and abs(err) > turn_first and abs(v) < 0.1:
                v_cmd, w_cmd = 0.0, _turn_rate(err, p[P_AANG], p[P_WMAX])
            else:
                v_cmd, w_cmd = c_v, c_w
            stalled = t - s[S_T_BEST]
            if c_ok and stalled < p[P_REPLAN_AFTER] * 3:
                s[S_STUCK] = 0.0
            else:
                s[S_STUCK] += dt
                if s[S_STUCK] >= p[P_BLOCKED_TIME] or stalled >= 2 * p[P_BLOCKED_TIME]:
                    # Python recovers (re-plans around the stall) or ends the drive; on
                    # recovery this tick's command is applied next, as after a re-plan
                    s[S_V_CMD], s[S_W_CMD] = v_cmd, w_cmd
                    i[I_MODE] = MODE_APPLY
                    return EXIT_BLOCKED
                if t - s[S_LAST_REPLAN] >= p[P_REPLAN_AFTER] * (1 if not c_ok else 3):
                    s[S_V_CMD], s[S_W_CMD] = v_cmd, w_cmd
                    i[I_MODE] = MODE_APPLY
                    return EXIT_REPLAN_STUCK
        vn, wn = _limit(v_cmd, w_cmd, v, w, p)
        nx, ny, nyaw = _integrate(x, y, yaw, vn, wn, dt)
        if _truth_clearance(edt, p, nx, ny) <= p[P_SAFE] and _footprint_hits(
            blocked, footprint, p, nx, ny, nyaw
        ):
            s[S_V] = s[S_W] = 0.0
            s[S_HIT_X], s[S_HIT_Y] = nx, ny
            return EXIT_COLLISION
        who = _person_hit(circles, p, nx, ny, nyaw)
        if who >= 0:
            s[S_V] = s[S_W] = 0.0
            i[I_PERSON] = who
            return EXIT_PERSON
        s[S_ODO] += math.hypot(nx - x, ny - y)
        s[S_X], s[S_Y], s[S_YAW], s[S_V], s[S_W] = nx, ny, nyaw, vn, wn
        i[I_STEPS] += 1
        n = i[I_NTRAJ]
        traj[n, 0] = p[P_TBASE] + i[I_STEPS] * dt
        traj[n, 1], traj[n, 2], traj[n, 3] = nx, ny, nyaw
        i[I_NTRAJ] = n + 1
        if n + 1 >= traj.shape[0]:
            return EXIT_FULL
