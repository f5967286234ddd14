"""The base's own motions on the kinematic body: short drives, turns, navigation, collisions.

One job: moving the base and telling where it may stand. Translations and
turns the skills ask for are checked against the true grid (walls,
furniture, closed doors) and the people's circles with the footprint, in
one vectorised look-up; navigation is the body's (Dijkstra + DWA). Every
motion keeps the trajectory, the odometer and the truth's position.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.body.result import NavResult
from homebot.robot.joints import JointTrajectory
from homebot.robot.spec import KejiaSpec
from homebot.sim.body import KinematicBody
from homebot.sim.kin_truth import Truth
from homebot.skills.reach import APPROACH_SPEED
from homebot.world.model import Pose

__all__ = ["BaseMotion"]


class BaseMotion:
    """The base's motions and collision checks on ``body``.

    Attributes:
        body: the simulated base.
        spec: the robot.
        truth: whose position and distance follow the base.
        trajectory: ``(t, x, y, yaw)`` of every pose the base passed.
    """

    def __init__(self, body: KinematicBody, spec: KejiaSpec, truth: Truth) -> None:
        self.body = body
        self.spec = spec
        self.truth = truth
        p = body.world.robot_pose
        self.trajectory: list[tuple[float, float, float, float]] = [(0.0, p.x, p.y, p.yaw)]
        self._lead: dict[tuple[int, bool], tuple[np.ndarray, np.ndarray]] = {}

    def sync_pose(self) -> None:
        """Bring the truth's position and distance up to the body and record the pose."""
        p = self.body.pose
        self.truth.distance = self.body.odometer
        self.truth.pos = (p.x, p.y)
        self.trajectory.append((self.body.t, p.x, p.y, p.yaw))

    def advance_to(self, t: float, trajectory: JointTrajectory | None = None) -> None:
        """Run the body's clock up to ``t`` (a timed joint motion), with due door events.

        A kinematic body needs only the time: ``trajectory`` is not read.
        """
        if t > self.body.t:
            self.body.clock.advance(t - self.body.t)
            self.body.run_due_events()

    def collides(self, pose: Pose) -> bool:
        """Whether the footprint at ``pose`` hits a wall, furniture, a closed door or a person."""
        return bool(self.hits([pose], np.zeros(1))[0, 0])

    def first_collision(self, p0: Pose, shifts: np.ndarray) -> int:
        """Index of the first shift along the heading whose footprint hits something, or -1.

        One vectorised look-up for all shifts: the true grid (walls, furniture,
        closed doors) and the people's circles.
        """
        idx = np.flatnonzero(self.hits([p0], shifts)[0])
        return int(idx[0]) if idx.size else -1

    def lead_points(self, forward: bool) -> np.ndarray:
        """The footprint's samples on its leading edge (front when ``forward``, else back)."""
        fp = self.body.footprint
        key = (id(fp.points), forward)
        hit = self._lead.get(key)
        if hit is None or hit[0] is not fp.points:
            pts = fp.points
            lead = pts[:, 0].max() if forward else pts[:, 0].min()
            hit = (pts, pts[np.isclose(pts[:, 0], lead)])
            self._lead[key] = hit
        return hit[1]

    def hits(self, poses: list[Pose], shifts: np.ndarray) -> np.ndarray:
        """Whether the footprint at each pose, shifted, hits something: ``(poses, shifts)``.

        The arithmetic is element for element that of one pose at a time (the
        same operations in the same order, sines and cosines from :mod:`math`),
        so batching poses changes no answer, only the number of NumPy calls.
        """
        fp = self.body.footprint
        pts = fp.points
        if shifts.size > 1 and (np.all(shifts > 0) or np.all(shifts < 0)):
            # a straight move from a free pose sweeps only what its leading edge crosses
            pts = self.lead_points(bool(shifts[0] > 0))
        n = len(poses)
        if n == 1:  # plain floats: the same numbers as (1, 1) arrays, with less overhead
            p = poses[0]
            c: float | np.ndarray = math.cos(p.yaw)
            s: float | np.ndarray = math.sin(p.yaw)
            x0: float | np.ndarray = p.x
            y0: float | np.ndarray = p.y
        else:  # (n, 1): one row per pose
            c = np.array([[math.cos(p.yaw)] for p in poses])
            s = np.array([[math.sin(p.yaw)] for p in poses])
            x0 = np.array([[p.x] for p in poses])
            y0 = np.array([[p.y] for p in poses])
        grid = self.body.truth_grid
        if self.clear_around(c, s, x0, y0, pts, shifts):
            bad = np.zeros((n, shifts.size), dtype=bool)
        else:
            px = (pts[None, :, 0] + shifts[:, None]).ravel()  # (S * P,)
            py = np.broadcast_to(pts[None, :, 1], (shifts.size, pts.shape[0])).ravel()
            xs, ys = x0 + c * px - s * py, y0 + s * px + c * py  # (n, S * P), or (S * P,)
            rows, cols = grid.world_to_cells(np.ravel(xs), np.ravel(ys))
            inside = (rows >= 0) & (cols >= 0) & (rows < grid.rows) & (cols < grid.cols)
            hit = ~inside
            hit[inside] = grid.blocked[rows[inside], cols[inside]]
            bad = np.asarray(hit.reshape(n, shifts.size, -1).any(axis=2))  # (n, S)
        hx, hy = fp.half
        for cx, cy, r in self.body.people_circles():
            lx = c * (cx - x0) + s * (cy - y0) - shifts  # (S,), or (n, S)
            ly = -s * (cx - x0) + c * (cy - y0)  # a float, or (n, 1)
            ex = np.maximum(np.abs(lx) - hx, 0.0)
            ey = max(abs(ly) - hy, 0.0) if n == 1 else np.maximum(np.abs(ly) - hy, 0.0)
            bad |= np.hypot(ex, ey) < r
        return bad

    def clear_around(
        self,
        c: float | np.ndarray,
        s: float | np.ndarray,
        x0: float | np.ndarray,
        y0: float | np.ndarray,
        pts: np.ndarray,
        shifts: np.ndarray,
    ) -> bool:
        """True when no sample of the footprint (at any pose and shift) can be in a blocked cell.

        Every sample lies in the rectangle of the samples' extremes (shifted
        by the extreme shifts), whose cells lie between those of its corners;
        one cell more on every side covers rounding. When all those cells are
        on the map and free, every sample's cell is free: the exact answer
        without placing the samples. Otherwise the caller places them.
        """
        bx = (pts[:, 0].min() + shifts.min(), pts[:, 0].max() + shifts.max())
        by = (pts[:, 1].min(), pts[:, 1].max())
        px = np.array([bx[0], bx[0], bx[1], bx[1]])
        py = np.array([by[0], by[1], by[0], by[1]])
        xs, ys = x0 + c * px - s * py, y0 + s * px + c * py
        grid = self.body.truth_grid
        rows, cols = grid.world_to_cells(np.ravel(xs), np.ravel(ys))
        r0, r1 = int(rows.min()) - 1, int(rows.max()) + 1
        c0, c1 = int(cols.min()) - 1, int(cols.max()) + 1
        if r0 < 0 or c0 < 0 or r1 >= grid.rows or c1 >= grid.cols:
            return False
        return not bool(grid.blocked[r0 : r1 + 1, c0 : c1 + 1].any())

    def ahead(self, pose: Pose, d: float) -> Pose:
        """``pose`` moved ``d`` metres along its heading."""
        return Pose(pose.x + d * math.cos(pose.yaw), pose.y + d * math.sin(pose.yaw), pose.yaw)

    def translate(self, distance: float, speed: float | None = None) -> str:
        """Drive straight by ``distance``, stopping before a collision.

        ``speed`` defaults to the approach speed; it is capped by the base's top speed
        (half of it backwards), with the base's acceleration at both ends.
        """
        if not math.isfinite(distance):
            return f"bad translation {distance}"
        p0 = self.body.pose
        n = int(abs(distance) / 0.01)
        steps = np.append(np.arange(1, n + 1) * 0.01, abs(distance)) * math.copysign(1.0, distance)
        first = self.first_collision(p0, steps)
        done, why = distance, ""
        if first >= 0:
            done = float(steps[first - 1]) if first > 0 else 0.0
            why = f"stopped after {abs(done):.2f} of {abs(distance):.2f} m: in the way"
        a = self.spec.base.max_linear_accel
        top = self.spec.base.max_linear_speed * (1.0 if distance >= 0 else 0.5)
        v = min(APPROACH_SPEED if speed is None else max(float(speed), 1e-3), top)
        dt = abs(done) / v + v / a if abs(done) > 1e-6 else 0.0
        self.body.pose = self.ahead(p0, done)
        self.body.odometer += abs(done)
        self.advance_to(self.body.t + dt)
        self.sync_pose()
        return why

    def turn(self, angle: float) -> str:
        """Turn in place by ``angle`` (rad), unless the footprint would hit something."""
        if not math.isfinite(angle):
            return f"bad turn {angle}"
        p0 = self.body.pose
        sweep = [Pose(p0.x, p0.y, p0.yaw + angle * k / 8) for k in range(1, 9)]
        if self.hits(sweep, np.zeros(1)).any():
            return "no room to turn"
        w = 0.8 * self.spec.base.max_angular_speed
        dt = abs(angle) / w + w / self.spec.base.max_angular_accel
        yaw = math.atan2(math.sin(p0.yaw + angle), math.cos(p0.yaw + angle))
        self.body.pose = Pose(p0.x, p0.y, yaw)
        self.advance_to(self.body.t + dt)
        self.sync_pose()
        return ""

    def go_to(self, goal: Pose) -> NavResult:
        """Navigate with the body (Dijkstra + DWA), keeping the trajectory and odometer."""
        r = self.body.go_to(goal)
        self.trajectory.extend(r.trajectory[1:])
        p = self.body.pose
        self.truth.pos = (p.x, p.y)
        self.truth.distance = self.body.odometer
        return r

    def free_to_stand(self, pose: Pose) -> bool:
        """Whether ``pose`` is navigable (not in the costmap's lethal zone) and collision-free."""
        if not (math.isfinite(pose.x) and math.isfinite(pose.y)):
            return False
        return not self.body.costmap.is_lethal(pose.x, pose.y) and not self.collides(pose)

    def forward_room(self, gap: float, limit: float = 0.6) -> float:
        """Metres the base can drive ahead and stay ``gap`` clear of walls, furniture, people."""
        steps = np.arange(1, int(limit / 0.01) + 1) * 0.01
        first = self.first_collision(self.body.pose, steps + gap)
        if first < 0:
            return float(steps[-1])
        return float(steps[first - 1]) if first > 0 else 0.0
