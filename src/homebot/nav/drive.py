"""The navigation control loop behind :meth:`homebot.sim.body.KinematicBody.go_to`.

One :class:`DriveLoop` per goal: plan (Dijkstra's cost-to-go from the goal),
then every control tick read the laser, re-plan when marks block the path or a
door is seen closed, pick a command (DWA; turning on the spot when facing away
from the path; slow close path tracking in tight spots), limit it, integrate,
check the footprint and record the pose. Stuck for ``blocked_time``, it re-plans
around where it stalled (:mod:`homebot.nav.recovery`) a bounded number of times
before it ends blocked. Kept apart from the body so each stays
small; it reads and moves the body it is given.
"""

from __future__ import annotations

import math
from dataclasses import replace
from typing import TYPE_CHECKING

import numpy as np

from homebot.body.result import NavResult
from homebot.maps.grid import door_opening
from homebot.nav.drive_compiled import can_run_compiled, run_compiled
from homebot.nav.dwa_kernel import carrot_kernel
from homebot.nav.planner import CostToGo, PlannedPath
from homebot.nav.recovery import STALL_COST, STALL_RADIUS, stall_point
from homebot.outcome import Status
from homebot.robot.diffdrive import integrate, limit_command, normalize_angle
from homebot.world.model import DoorState, Pose

if TYPE_CHECKING:
    from homebot.nav.body_view import DriveBody as KinematicBody

__all__ = ["DriveLoop", "turn_rate"]

_ROTATE_FIRST = 0.9
"""Heading error (rad) to the carrot beyond which the robot turns on the spot first."""

_PRECISE_AFTER = 1.5
"""Seconds without progress after which the robot tracks the path slowly and closely."""

_TIGHT = 0.5
"""Clearance (m) below which the robot tracks the path slowly and closely."""


class DriveLoop:
    """One ``go_to``: the control loop and its bookkeeping (see :mod:`homebot.sim.body`)."""

    def __init__(
        self,
        body: KinematicBody,
        goal: Pose,
        tolerance: float | None,
        yaw_tolerance: float | None,
        timeout: float | None,
        local: float | None = None,
    ) -> None:
        cfg = body.config
        self.b = body
        self.goal = goal
        self.local = cfg.plan_window if local is None else local
        self.tol = cfg.tolerance if tolerance is None else tolerance
        self.yaw_tol = cfg.yaw_tolerance if yaw_tolerance is None else yaw_tolerance
        self.timeout = timeout
        self.t0 = body.t
        self.odo0 = body.odometer
        self.traj: list[tuple[float, float, float, float]] = [self._sample()]
        self.doors: list[tuple[float, str, DoorState]] = []
        self.replans = 0
        self.recoveries = 0
        """Re-plans around a stall so far (:meth:`recover`)."""
        self.path: PlannedPath | None = None
        self.ctg: CostToGo | None = None
        self.idx = 0
        self._along = np.zeros(1)
        self._safe = body.spec.base.circumscribed_radius + 1.5 * body.resolution
        self._reach = math.hypot(*body.footprint.half) + 1e-6

    def _sample(self) -> tuple[float, float, float, float]:
        p = self.b.pose
        return (self.b.t, p.x, p.y, p.yaw)

    def _end(self, status: Status, reason: str = "", door: str = "") -> NavResult:
        b = self.b
        b.v = b.w = 0.0  # at rest at the end (a success ends slow enough to stop in a tick)
        if self.recoveries:
            b.costmap.clear_penalties()  # the stall discs belong to this drive
        # a scan where the drive ended, for the trace's pictures (noiseless: it draws
        # nothing from the generator, so the run is the same without it)
        scan = b.laser.trace_scan(b.pose, b.t, b.people_circles())
        return NavResult(
            status,
            reason,
            tuple(self.traj),
            b.odometer - self.odo0,
            b.t - self.t0,
            door,
            tuple(self.doors),
            self.replans,
            scan,
        )

    def _plan(self) -> PlannedPath | None:
        b = self.b
        found = b.planner.navigation_function(
            (b.pose.x, b.pose.y), (self.goal.x, self.goal.y), local=self.local
        )
        self.idx = 0
        if found is None:
            self.path = self.ctg = None
            return None
        self.path, self.ctg = found
        steps = np.hypot(np.diff(self.path.points[:, 0]), np.diff(self.path.points[:, 1]))
        self._along = np.concatenate(([0.0], np.cumsum(steps)))  # arc length at each point
        return self.path

    def _blocked_reason(self) -> tuple[str, str]:
        closed = [name for _, name, st in self.doors if st is DoorState.CLOSED]
        if not closed:
            closed = [n for n, st in self.b.doors_seen.items() if st is DoorState.CLOSED]
        if not closed:
            # the way is shut by laser marks: a door whose opening they fill is closed
            # (seen only in part, from afar, but enough to block the way)
            marks = self.b.costmap.mark_points
            for door in self.b.world.doors:
                o = door_opening(door, max(0.1, self.b.resolution), margin=0.0)
                pad = 2.0 * self.b.resolution
                inside = (
                    (marks[:, 0] >= o.x1 - pad)
                    & (marks[:, 0] <= o.x2 + pad)
                    & (marks[:, 1] >= o.y1 - pad)
                    & (marks[:, 1] <= o.y2 + pad)
                )
                if int(inside.sum()) >= 3:
                    self.b.doors_seen[door.name] = DoorState.CLOSED
                    self.doors.append((self.b.t, door.name, DoorState.CLOSED))
                    closed.append(door.name)
        if closed:
            return (f"no path: door {closed[-1]} is closed", closed[-1])
        return ("no path around the obstacles the laser sees", "")

    def end_stuck(self) -> NavResult:
        """End as blocked after too long without a safe way forward (named door if any)."""
        reason, door = self._blocked_reason()
        if not door:
            reason = "blocked: no safe way forward"
            if self.recoveries:
                reason += f" (re-planned around the stall {self.recoveries} times)"
        return self._end(Status.BLOCKED, reason, door)

    def recover(self, timeout: float) -> float | None:
        """Re-plan around where the robot stalled; the drive's new timeout, or ``None``.

        ``None`` when the drive should end blocked instead: no recovery left
        (``NavConfig.recoveries``) or no path at all. Otherwise
        the path ahead of the robot gets a stall disc in the costmap, the plan
        covers the whole map from now on (a way round may leave the start–goal
        box), and the timeout grows by what the new path needs.
        """
        b = self.b
        if self.recoveries >= b.config.recoveries or self.path is None:
            return None
        x, y = stall_point(self.path.points, self._along, self.idx)
        b.costmap.penalise(x, y, STALL_RADIUS, STALL_COST)
        self.recoveries += 1
        self.replans += 1
        self.local = None
        if self._plan() is None:
            return None
        assert self.path is not None
        need = b.t - self.t0 + 60.0 + 4.0 * self.path.length / b.spec.base.max_linear_speed
        return max(timeout, need)

    def run(self) -> NavResult:
        b = self.b
        goal = self.goal
        cm = b.costmap
        if not b.map_grid.is_free(goal.x, goal.y) or cm.is_lethal(goal.x, goal.y):
            return self._end(
                Status.UNREACHABLE,
                f"goal ({goal.x:.2f}, {goal.y:.2f}) is inside an obstacle or too close to one",
            )
        for name in b._sense():
            self.doors.append((b.t, name, DoorState.CLOSED))
        if self._plan() is None:
            if self.doors:
                reason, door = self._blocked_reason()
                return self._end(Status.BLOCKED, reason, door)
            return self._end(Status.UNREACHABLE, "no path")
        assert self.path is not None
        timeout = self.timeout
        if timeout is None:
            timeout = 60.0 + 4.0 * self.path.length / b.spec.base.max_linear_speed
        if can_run_compiled(b):
            return run_compiled(self, timeout)
        dt = b.clock.dt
        stuck = 0.0
        last_replan = b.t
        best, t_best = math.inf, b.t
        precise = False
        version = cm.version
        while True:
            b._run_events()
            if b.t - self.t0 > timeout:
                return self._end(Status.TIMEOUT, f"not there after {timeout:.0f} s")
            new_closed = b._sense()
            for name in new_closed:
                self.doors.append((b.t, name, DoorState.CLOSED))
            if cm.version != version:
                version = cm.version
                if new_closed or self._path_lethal():
                    self.replans += 1
                    last_replan = b.t
                    if self._plan() is None:
                        reason, door = self._blocked_reason()
                        return self._end(Status.BLOCKED, reason, door)
            d_goal = math.hypot(goal.x - b.pose.x, goal.y - b.pose.y)
            if d_goal <= self.tol:
                err = normalize_angle(goal.yaw - b.pose.yaw)
                if abs(err) <= self.yaw_tol and abs(b.w) < 0.2 and abs(b.v) < 0.05:
                    return self._end(Status.SUCCESS)
                v_cmd, w_cmd = (
                    0.0,
                    turn_rate(
                        err, b.w, b.spec.base.max_angular_accel, b.spec.base.max_angular_speed
                    ),
                )
            else:
                # in tight places look less far ahead, so the robot does not cut corners
                here = cm.clearance_at(b.pose.x, b.pose.y)
                room = here - b.spec.base.inscribed_radius
                lookahead = min(b.dwa.config.lookahead, max(0.3, 3.0 * room))
                rest, carrot, remaining = self._carrot(lookahead)
                if remaining < best - 0.05:
                    best, t_best = remaining, b.t
                heading = math.atan2(carrot[1] - b.pose.y, carrot[0] - b.pose.x)
                err = normalize_angle(heading - b.pose.yaw)
                assert self.ctg is not None
                cmd = b.dwa.command(
                    b.pose, b.v, b.w, self.ctg, rest, carrot, remaining, dt, here=here
                )
                turn_first = _ROTATE_FIRST if room > 0.3 else _ROTATE_FIRST / 2.0
                # the circumscribed circle is clear: turning on the spot cannot touch
                spin_ok = here >= cm.inflation
                if b.t - t_best > _PRECISE_AFTER or here < _TIGHT:
                    precise = True
                elif here > _TIGHT + 0.15:
                    precise = False
                tracked = False
                if precise:
                    # tight spot the DWA's arcs do not get through: follow the centred
                    # path closely and slowly, turning on it, each command still checked
                    v_t, w_t, tracked = self._track(rest, dt)
                    if tracked:
                        v_cmd, w_cmd = v_t, w_t
                        cmd = replace(cmd, ok=True)
                if tracked:
                    pass
                elif spin_ok and abs(err) > turn_first and abs(b.v) < 0.1:
                    # facing well away from the path: turn on the spot first
                    base = b.spec.base
                    v_cmd = 0.0
                    w_cmd = turn_rate(err, b.w, base.max_angular_accel, base.max_angular_speed)
                else:
                    v_cmd, w_cmd = cmd.v, cmd.w
                stalled = b.t - t_best
                if cmd.ok and stalled < b.config.replan_after * 3:
                    stuck = 0.0
                else:
                    stuck += dt
                    if stuck >= b.config.blocked_time or stalled >= 2 * b.config.blocked_time:
                        longer = self.recover(timeout)
                        if longer is None:
                            return self.end_stuck()
                        # on along the new path: the stall timers start again
                        timeout = longer
                        stuck = 0.0
                        best, t_best = math.inf, b.t
                        last_replan = b.t
                        version = cm.version
                    elif b.t - last_replan >= b.config.replan_after * (1 if not cmd.ok else 3):
                        self.replans += 1
                        last_replan = b.t
                        if self._plan() is None:
                            reason, door = self._blocked_reason()
                            return self._end(Status.BLOCKED, reason, door)
            v, w = limit_command(v_cmd, w_cmd, b.v, b.w, dt, b.spec.base)
            ended = self.advance(v, w, dt)
            if ended is not None:
                return ended

    def advance(self, v: float, w: float, dt: float) -> NavResult | None:
        """Carry out one tick's command ``(v, w)``; the drive's end if it collided.

        Here the body is kinematic: integrate, check the footprint, move. A
        physical body's loop overrides this (the command drives its wheels).
        """
        b = self.b
        nxt = integrate(b.pose, v, w, dt)
        hit = self._collision(nxt)
        if hit:
            b.v = b.w = 0.0
            return self._end(Status.EXECUTION_FAILED, f"collision with {hit}")
        b.odometer += math.hypot(nxt.x - b.pose.x, nxt.y - b.pose.y)
        b.pose, b.v, b.w = nxt, v, w
        b.clock.tick()
        self.traj.append(self._sample())
        return None

    def _track(self, rest: np.ndarray, dt: float) -> tuple[float, float, bool]:
        """A slow path-tracking command (turn on the spot, then drive) and whether it is safe."""
        b = self.b
        base = b.spec.base
        steps = np.hypot(np.diff(rest[:, 0]), np.diff(rest[:, 1]))
        cum = np.concatenate(([0.0], np.cumsum(steps)))
        tgt = rest[min(int(np.searchsorted(cum, 0.2)), rest.shape[0] - 1)]
        err = normalize_angle(math.atan2(tgt[1] - b.pose.y, tgt[0] - b.pose.x) - b.pose.yaw)
        if abs(err) > 0.25:
            v_cmd = 0.0
            w_cmd = turn_rate(err, b.w, base.max_angular_accel, base.max_angular_speed)
        else:
            v_cmd, w_cmd = 0.15, 2.0 * err
        v, w = limit_command(v_cmd, w_cmd, b.v, b.w, dt, base)
        ok, _, _ = b.dwa.admissible(b.pose, np.array([v]), np.array([w]), dt)
        if bool(ok[0]):
            return v, w, True
        ts = max(abs(b.v) / base.max_linear_accel, abs(b.w) / base.max_angular_accel, 1e-9)
        f = max(0.0, 1.0 - dt / ts)
        return b.v * f, b.w * f, False

    def _collision(self, pose: Pose) -> str:
        b = self.b
        # far from every truth obstacle (centre clearance beyond the circumscribed radius
        # plus a cell's diagonal) no footprint point can touch one: skip the full check
        safe = self._safe
        if b.laser.clearance(pose.x, pose.y) <= safe and b.footprint.hits_grid(b.truth_grid, pose):
            return f"an obstacle at ({pose.x:.2f}, {pose.y:.2f})"
        if not b.people:
            return ""
        # a person whose centre is farther than the footprint's half-diagonal plus their
        # radius cannot touch it (the rectangle lies inside that circle)
        reach = self._reach
        for name in sorted(b.people):
            x, y, r = b.people[name]
            if math.hypot(x - pose.x, y - pose.y) >= reach + r:
                continue
            if b.footprint.distance_to_circle(pose, x, y) < r:
                return name
        return ""

    def _path_lethal(self) -> bool:
        if self.path is None:
            return False
        pts = self.path.points[self.idx :]
        marks = self.b.costmap.mark_points
        if marks.shape[0] == 0 or pts.shape[0] == 0:
            return False
        near = marks[np.hypot(marks[:, 0] - self.b.pose.x, marks[:, 1] - self.b.pose.y) < 4.0]
        if near.shape[0] == 0:
            return False
        d = np.hypot(pts[:, None, 0] - near[None, :, 0], pts[:, None, 1] - near[None, :, 1])
        return bool((d.min(axis=1) < self.b.costmap.inflation).any())

    def _carrot(self, lookahead: float) -> tuple[np.ndarray, np.ndarray, float]:
        """The rest of the path from its nearest point, the carrot, the distance left.

        The nearest point is searched among the next 30 (the robot moves on);
        compiled (:func:`homebot.nav.dwa_kernel.carrot_kernel`).
        """
        assert self.path is not None
        pts = self.path.points
        b = self.b
        j, k, remaining = carrot_kernel(pts, self._along, self.idx, b.pose.x, b.pose.y, lookahead)
        self.idx = int(j)
        return pts[self.idx :], pts[int(k)], float(remaining)


def turn_rate(err: float, w: float, accel: float, w_max: float) -> float:
    """A yaw rate that turns by ``err`` and can still stop in time (rotate in place)."""
    target = math.copysign(min(w_max, math.sqrt(2.0 * accel * abs(err) * 0.8), 2.0 * abs(err)), err)
    return target
