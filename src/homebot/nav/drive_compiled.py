"""The Python side of the compiled control loop (:mod:`homebot.nav.drive_kernel`).

:func:`run_compiled` finishes a :class:`~homebot.nav.drive.DriveLoop` after its
first plan: it packs the body's state and grids into the kernel's arrays, calls
the kernel, and does what the kernel hands back — run the scheduled events,
block a door seen closed and re-plan, re-plan when laser marks cross the path
or the robot is stuck, end the drive — then calls it again. The body's pose,
speeds, clock, odometer, marks and laser counters are written back after every
call, so an event or a re-plan sees the world as the Python loop would.

The arrays that never change for a body (the DWA's samples, the footprint's
points, buffers) are built once per body (:class:`KernelBuffers`).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from homebot.body.result import NavResult
from homebot.nav import drive_kernel as K
from homebot.outcome import Status
from homebot.world.model import DoorState, Pose

if TYPE_CHECKING:
    from homebot.nav.body_view import DriveBody as KinematicBody
    from homebot.nav.drive import DriveLoop

__all__ = ["KernelBuffers", "can_run_compiled", "run_compiled"]

_TRAJ_ROWS = 2048
"""Trajectory rows the kernel fills before it hands them back."""


def _writable(a: np.ndarray) -> np.ndarray:
    """``a`` itself when writable and C-contiguous, else a copy (one compiled variant)."""
    if a.flags.writeable and a.flags.c_contiguous:
        return a
    return np.array(a, order="C")


class KernelBuffers:
    """The kernel's per-body constants and scratch arrays (built once per body).

    Args:
        body: the body whose DWA, footprint, laser and costmap they serve.
    """

    def __init__(self, body: KinematicBody) -> None:
        dwa, cm, sp, base = body.dwa, body.costmap, body.spec.laser, body.spec.base
        g, tg = cm.grid, body.truth_grid
        self.dwa = (
            dwa._fv,
            dwa._fw,
            dwa._limits,
            dwa._accel,
            dwa._weights.copy(),
            dwa._times,
            dwa._outline,
        )
        n = dwa._fv.shape[0]
        self.scratch = (np.empty(n), np.empty(n), np.empty(n, dtype=np.bool_), np.empty(n))
        beams = sp.beams
        self.laser = (
            np.zeros(beams, dtype=np.bool_),
            np.zeros(beams, dtype=np.intp),
            np.empty(beams),
            np.empty(beams),
            np.empty(beams),
            np.empty((beams, 2)),
        )
        self.angles = np.array(body.laser.angles)
        self.footprint = np.ascontiguousarray(body.footprint.points, dtype=np.float64)
        self.mark_buf = np.empty((g.rows * g.cols, 2))
        self.traj = np.empty((_TRAJ_ROWS, 4))
        self.grid = np.array(
            [g.origin[0], g.origin[1], 1.0 / g.resolution, g.rows + 2, g.cols + 2], dtype=np.float64
        )
        p = np.zeros(K.P_SIZE)
        p[K.P_INSCRIBED] = base.inscribed_radius
        p[K.P_INFLATION] = cm.inflation
        p[K.P_LOOKAHEAD] = dwa.config.lookahead
        p[K.P_W_HEADING] = dwa.config.w_heading
        p[K.P_W_SPEED] = dwa.config.w_speed
        p[K.P_REPLAN_AFTER] = body.config.replan_after
        p[K.P_BLOCKED_TIME] = body.config.blocked_time
        p[K.P_SAFE] = base.circumscribed_radius + 1.5 * body.resolution
        p[K.P_REACH] = math.hypot(*body.footprint.half) + 1e-6
        p[K.P_VMAX], p[K.P_WMAX] = base.max_linear_speed, base.max_angular_speed
        p[K.P_ALIN], p[K.P_AANG] = base.max_linear_accel, base.max_angular_accel
        p[K.P_MOUNT_X], p[K.P_MOUNT_Y] = sp.xyz[0], sp.xyz[1]
        p[K.P_SIGMA], p[K.P_RMIN], p[K.P_RMAX] = sp.noise_sigma, sp.range_min, sp.range_max
        p[K.P_AMIN], p[K.P_AINC] = sp.angle_min, sp.angle_increment
        p[K.P_OBSTACLE_RANGE], p[K.P_RES] = cm.obstacle_range, g.resolution
        p[K.P_DOOR_COVER] = body.config.door_cover
        p[K.P_MARK_REACH], p[K.P_BAND], p[K.P_MARGIN] = dwa._reach, dwa._ambiguous, dwa._margin
        p[K.P_OX], p[K.P_OY] = g.origin[0], g.origin[1]
        p[K.P_HX], p[K.P_HY] = body.footprint.half
        p[K.P_WALL_BIAS], p[K.P_FACTOR] = cm.wall_bias, cm.factor
        p[K.P_TOX], p[K.P_TOY], p[K.P_TRES] = tg.origin[0], tg.origin[1], tg.resolution
        p[K.P_CELL] = body.resolution
        self.params = p
        self.costmap = cm
        self.truth_shape = (tg.rows, tg.cols, tg.resolution, tg.origin)


def can_run_compiled(body: KinematicBody) -> bool:
    """True when the compiled loop applies: unrotated grids, no real-time pacing.

    ``NavConfig.compiled = False`` forces the Python reference loop.
    """
    return (
        body.config.compiled
        and body.costmap.grid.origin[2] == 0.0
        and body.truth_grid.origin[2] == 0.0
        and not body.clock.real_time
    )


def _buffers(body: KinematicBody) -> KernelBuffers:
    buf = body.kernel_buffers
    tg = body.truth_grid
    if (
        not isinstance(buf, KernelBuffers)
        or buf.costmap is not body.costmap
        or buf.truth_shape != (tg.rows, tg.cols, tg.resolution, tg.origin)
    ):
        buf = KernelBuffers(body)
        body.kernel_buffers = buf
    return buf


def run_compiled(loop: DriveLoop, timeout: float) -> NavResult:
    """Drive ``loop``'s goal to the end with the compiled kernel (after its first plan)."""
    b = loop.b
    buf = _buffers(b)
    cm = b.costmap
    p = buf.params
    p[K.P_DT] = b.clock.dt
    p[K.P_T0], p[K.P_TIMEOUT] = loop.t0, timeout
    p[K.P_TOL], p[K.P_YAW_TOL] = loop.tol, loop.yaw_tol
    p[K.P_GX], p[K.P_GY], p[K.P_GYAW] = loop.goal.x, loop.goal.y, loop.goal.yaw
    s = np.zeros(K.S_SIZE)
    s[K.S_BEST], s[K.S_T_BEST], s[K.S_LAST_REPLAN] = math.inf, b.t, b.t
    i = np.zeros(K.I_SIZE, dtype=np.int64)
    centres, leaves, along_x, widths = b._door_leaves()
    doors = np.ascontiguousarray(np.column_stack((centres, widths)), dtype=np.float64)
    door_new = np.zeros(doors.shape[0], dtype=np.bool_)
    spread = np.empty(doors.shape[0])
    names = [d.name for d in b.world.doors]
    while True:
        p[K.P_TBASE] = b.clock.start + b.clock.offset
        p[K.P_TEVENT] = b._events[0][0] if b._events else math.inf
        s[K.S_X], s[K.S_Y], s[K.S_YAW] = b.pose.x, b.pose.y, b.pose.yaw
        s[K.S_V], s[K.S_W], s[K.S_ODO] = b.v, b.w, b.odometer
        i[K.I_STEPS], i[K.I_IDX], i[K.I_NTRAJ] = b.clock.steps, loop.idx, 0
        marks = cm.mark_points
        i[K.I_NMARKS] = marks.shape[0]
        buf.mark_buf[: marks.shape[0]] = marks
        i[K.I_MARKS_CHANGED] = 0
        assert loop.path is not None and loop.ctg is not None
        ctg_pad, plan_grid, plan_rows, plan_cols = loop.ctg.padded()
        closed = np.array([b.doors_seen.get(n) is DoorState.CLOSED for n in names], dtype=np.bool_)
        laser = b.laser
        code = K.drive_kernel(
            p,
            s,
            i,
            b.rng,
            loop.path.points,
            loop._along,
            ctg_pad,
            plan_grid,
            plan_rows,
            plan_cols,
            cm.dist_pad,
            cm.static_dist,
            buf.grid,
            cm._frame,
            cm.marks,
            buf.mark_buf,
            buf.dwa,
            buf.scratch,
            b.dwa._brake_steps(b.clock.dt),
            laser._occ,
            laser._edt,
            _writable(b.truth_grid.blocked),
            buf.footprint,
            buf.angles,
            _writable(b.people_circles()),
            b._diff_pts,
            buf.laser,
            (doors, leaves, along_x, closed, door_new, spread),
            buf.traj,
        )
        # write the state back: the body, the clock, the marks, the counters
        b.pose = Pose(float(s[K.S_X]), float(s[K.S_Y]), float(s[K.S_YAW]))
        b.v, b.w, b.odometer = float(s[K.S_V]), float(s[K.S_W]), float(s[K.S_ODO])
        b.clock.tick(int(i[K.I_STEPS]) - b.clock.steps)
        loop.idx = int(i[K.I_IDX])
        n = int(i[K.I_NTRAJ])
        if n:
            loop.traj.extend(tuple(r) for r in buf.traj[:n].tolist())
        if i[K.I_MARKS_CHANGED]:
            cm.adopt_marks(buf.mark_buf[: int(i[K.I_NMARKS])])
        laser.casts += int(i[K.I_CASTS])
        laser.beams_cast += int(i[K.I_BEAMS])
        i[K.I_CASTS] = i[K.I_BEAMS] = 0
        if code == K.EXIT_FULL:
            continue
        if code == K.EXIT_EVENT:
            b._run_events()
            continue
        if code == K.EXIT_SUCCESS:
            return loop._end(Status.SUCCESS)
        if code == K.EXIT_TIMEOUT:
            return loop._end(Status.TIMEOUT, f"not there after {timeout:.0f} s")
        if code == K.EXIT_COLLISION:
            return loop._end(
                Status.EXECUTION_FAILED,
                f"collision with an obstacle at ({s[K.S_HIT_X]:.2f}, {s[K.S_HIT_Y]:.2f})",
            )
        if code == K.EXIT_PERSON:
            return loop._end(
                Status.EXECUTION_FAILED, f"collision with {sorted(b.people)[int(i[K.I_PERSON])]}"
            )
        if code == K.EXIT_BLOCKED:
            longer = loop.recover(timeout)
            if longer is None:
                return loop.end_stuck()
            # on along the new path (the kernel applies this tick's command first)
            timeout = longer
            p[K.P_TIMEOUT] = timeout
            s[K.S_STUCK] = 0.0
            s[K.S_BEST], s[K.S_T_BEST], s[K.S_LAST_REPLAN] = math.inf, b.t, b.t
            continue
        if code == K.EXIT_DOORS:
            for name in b.close_doors(np.flatnonzero(door_new)):
                loop.doors.append((b.t, name, DoorState.CLOSED))
        # a re-plan: doors seen closed, marks across the path, or stuck
        loop.replans += 1
        s[K.S_LAST_REPLAN] = b.t
        if loop._plan() is None:
            reason, door = loop._blocked_reason()
            return loop._end(Status.BLOCKED, reason, door)
        # the float state carries over (best progress, stall timers, the command to apply)
