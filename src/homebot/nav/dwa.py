"""The local planner: the Dynamic Window Approach (Fox, Burgard, Thrun 1997).

Each control tick samples the *dynamic window* — the ``(v, w)`` commands
reachable within one tick under the acceleration limits, clipped to the speed
limits — rolls every sample out as a constant-command arc over a short horizon
(all at once, :func:`homebot.sim.diffdrive.rollout`), drops the ones the robot
could not stop on before coming within the inflation radius of a static
obstacle or a laser mark (or, in the band up to the circumscribed radius plus
two cells, before its rectangle's outline touches one), and scores the rest by
progress down the global planner's cost-to-go (Dijkstra from the goal: a
navigation function, so no corner traps), distance from the global path
(which the planner keeps centred in gaps), heading to a carrot on the path,
clearance and speed. The best sample is the command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from homebot.nav.costmap import Costmap
from homebot.nav.dwa_kernel import admissible_kernel, mark_clearance_kernel, tick_kernel
from homebot.nav.planner import CostToGo
from homebot.robot.diffdrive import rollout
from homebot.robot.spec import BaseSpec
from homebot.world.model import Pose

__all__ = ["DWAConfig", "DWA", "DWACommand"]


@dataclass(frozen=True)
class DWAConfig:
    """Tuning of the local planner.

    Attributes:
        v_samples: linear speed samples across the window.
        w_samples: yaw rate samples across the window (odd, so 0 is included).
        horizon: simulated seconds each candidate is rolled out.
        steps: samples along each rollout.
        lookahead: distance (m) of the carrot (the heading target) ahead on the path.
        w_progress: weight of the drop in the global planner's cost-to-go.
        w_path: weight of the rollout end's distance from the global path.
        w_heading: weight of the heading error to the carrot at the rollout's end.
        w_clearance: weight of ``exp(-(clearance - inflation) / 0.1 m)``.
        w_speed: reward for speed.
        reverse_speed: how fast the robot may back up (to get out of a tight spot).

    5 × 11 samples (steps of 0.04 m/s and 0.05 rad/s across a 10 Hz window; ROS's
    dwa_local_planner defaults to 3 × 20): on the ``standard`` suite's first 150
    kinematic episodes as many succeed as with 7 × 15 (82 against 77, no collision
    or timeout either way) at about half the cost per tick.
    """

    v_samples: int = 5
    w_samples: int = 11
    horizon: float = 1.5
    steps: int = 8
    lookahead: float = 0.9
    w_progress: float = 1.0
    w_path: float = 2.0
    w_heading: float = 0.3
    w_clearance: float = 0.5
    w_speed: float = 0.5
    reverse_speed: float = 0.15


@dataclass(frozen=True)
class DWACommand:
    """The chosen command: ``ok`` is false when no candidate was admissible (braking)."""

    v: float
    w: float
    ok: bool
    clearance: float


class DWA:
    """The Dynamic Window Approach local planner over a :class:`Costmap`.

    Args:
        base: the chassis (speed and acceleration limits).
        costmap: static distances and laser marks.
        config: tuning.
    """

    def __init__(self, base: BaseSpec, costmap: Costmap, config: DWAConfig | None = None) -> None:
        self.base = base
        self.costmap = costmap
        self.config = config or DWAConfig()
        cfg = self.config
        self._times = np.linspace(cfg.horizon / cfg.steps, cfg.horizon, cfg.steps)
        fv, fw = np.meshgrid(
            np.linspace(0.0, 1.0, cfg.v_samples),
            np.linspace(-1.0, 1.0, cfg.w_samples),
            indexing="ij",
        )
        self._fv = fv.ravel()
        self._fw = fw.ravel()
        self._w_step = 1.0 / max(1, cfg.w_samples - 1)
        self._accel = np.array([base.max_linear_accel, base.max_angular_accel])
        self._limits = np.array(
            [
                cfg.reverse_speed,
                base.max_linear_speed,
                base.max_linear_accel,
                base.max_angular_speed,
                base.max_angular_accel,
                self._w_step,
            ]
        )
        self._weights = np.array(
            [cfg.w_progress, cfg.w_path, cfg.w_heading, cfg.w_clearance, cfg.w_speed]
        )
        n = self._fv.shape[0]
        self._vs, self._ws = np.empty(n), np.empty(n)
        self._ok, self._clear = np.empty(n, dtype=np.bool_), np.empty(n)
        g = costmap.grid
        self._geom = np.array([g.origin[0], g.origin[1], 1.0 / g.resolution])
        # per-tick constants of the compiled call
        self._padded_shape = (g.rows + 2, g.cols + 2)
        self._reach = self._mark_reach()
        self._ambiguous = base.circumscribed_radius + 2.0 * g.resolution
        self._margin = 1.5 * g.resolution
        self._steps_of: dict[float, int] = {}
        hx, hy = base.length / 2.0, base.width / 2.0
        k = np.linspace(-1.0, 1.0, 5)
        self._outline = np.unique(
            np.concatenate(
                [
                    np.column_stack((k * hx, np.full(5, hy))),
                    np.column_stack((k * hx, np.full(5, -hy))),
                    np.column_stack((np.full(5, hx), k * hy)),
                    np.column_stack((np.full(5, -hx), k * hy)),
                ]
            ),
            axis=0,
        )

    def _outline_clearance(self, xs: np.ndarray, ys: np.ndarray, th: np.ndarray) -> np.ndarray:
        """For each pose, the least clearance of the footprint's outline points."""
        ox, oy = self._outline[:, 0], self._outline[:, 1]
        c, s = np.cos(th)[:, None], np.sin(th)[:, None]
        px = xs[:, None] + c * ox[None, :] - s * oy[None, :]
        py = ys[:, None] + s * ox[None, :] + c * oy[None, :]
        d = self.costmap.clearance(px.ravel(), py.ravel()).reshape(px.shape)
        out: np.ndarray = d.min(axis=1)
        return out

    def _mark_reach(self) -> float:
        """How far from the robot a mark can matter to this tick's candidates."""
        return self.base.max_linear_speed * self.config.horizon + self.costmap.inflation + 0.3

    def _need(self, here: float, pose: Pose) -> float:
        """The clearance every stop pose must keep (less when parked inside the inflation).

        ``here`` is the static clearance at ``pose``; a laser mark nearer than that
        counts as well (:func:`~homebot.nav.dwa_kernel.mark_clearance_kernel`), so a
        mark that appears inside the inflation does not leave the robot with no
        admissible command at all: it may still move in ways that get no closer.
        """
        cm = self.costmap
        marks = np.ascontiguousarray(cm.mark_points, dtype=np.float64).reshape(-1, 2)
        here = min(here, mark_clearance_kernel(marks, pose.x, pose.y))
        need = cm.inflation
        if here < need:
            need = max(here, self.base.inscribed_radius + cm.grid.resolution)
        return need

    def admissible(
        self, pose: Pose, vs: np.ndarray, ws: np.ndarray, dt: float
    ) -> tuple[np.ndarray, np.ndarray, float]:
        """Which commands are safe, the least clearance along their stops, and the clearance here.

        The clearance of an inadmissible command's stop is reported as 0. Compiled
        (:func:`homebot.nav.dwa_kernel.admissible_kernel`) on grids with an unrotated
        origin; :meth:`admissible_reference` otherwise (same result).
        """
        cm = self.costmap
        if cm.grid.origin[2] != 0.0:
            return self.admissible_reference(pose, vs, ws, dt)
        vs = np.ascontiguousarray(vs, dtype=np.float64)
        ws = np.ascontiguousarray(ws, dtype=np.float64)
        here = cm.clearance_at(pose.x, pose.y)
        ok = np.empty(vs.shape[0], dtype=np.bool_)
        clear = np.empty(vs.shape[0])
        g = cm.grid
        admissible_kernel(
            pose.x,
            pose.y,
            pose.yaw,
            vs,
            ws,
            dt,
            self._brake_steps(dt),
            self._accel,
            cm.dist_pad,
            self._geom,
            g.rows + 2,
            g.cols + 2,
            np.ascontiguousarray(cm.mark_points, dtype=np.float64).reshape(-1, 2),
            self._mark_reach(),
            self._need(here, pose),
            self.base.circumscribed_radius + 2.0 * g.resolution,
            1.5 * g.resolution,
            self._outline,
            ok,
            clear,
        )
        return ok, clear, here

    def _brake_steps(self, dt: float) -> int:
        n = self._steps_of.get(dt)
        if n is None:
            n = self._steps_of[dt] = self._brake_steps_for(dt)
        return n

    def _brake_steps_for(self, dt: float) -> int:
        b = self.base
        longest = max(
            b.max_linear_speed / b.max_linear_accel, b.max_angular_speed / b.max_angular_accel
        )
        return math.ceil(longest / dt) + 1

    def admissible_reference(
        self, pose: Pose, vs: np.ndarray, ws: np.ndarray, dt: float
    ) -> tuple[np.ndarray, np.ndarray, float]:
        """Which commands are safe, the least clearance along their stops, and the clearance here.

        The NumPy formulation (the readable reference of the compiled kernel).

        Admissible (Fox et al.): if the robot brakes right after this tick, along the
        same arc, every pose it takes at a tick is clear of the inflated obstacles and
        marks (and, near obstacles, its footprint outline keeps 1.5 cells). Those poses
        are computed exactly (v and w fall together, so the arc stays the same), so the
        check holds at the resolution the robot really moves.
        """
        cfg = self.config
        cm = self.costmap
        b = self.base
        t_stop = np.maximum(np.abs(vs) / b.max_linear_accel, np.abs(ws) / b.max_angular_accel)
        t_stop = np.maximum(t_stop, 1e-9)
        longest = max(
            b.max_linear_speed / b.max_linear_accel, b.max_angular_speed / b.max_angular_accel
        )
        k = math.ceil(longest / dt) + 1
        m = np.arange(k)[None, :]
        frac = np.maximum(0.0, 1.0 - m * dt / t_stop[:, None])
        brake_t = dt * np.cumsum(frac, axis=1)
        bx, by, bth = rollout(pose.x, pose.y, pose.yaw, vs, ws, brake_t)
        clear_k = cm.clearance(bx.ravel(), by.ravel()).reshape(bx.shape)
        marks = cm.mark_points
        if marks.shape[0]:
            reach = b.max_linear_speed * cfg.horizon + cm.inflation + 0.3
            near = marks[np.hypot(marks[:, 0] - pose.x, marks[:, 1] - pose.y) < reach]
            if near.shape[0]:
                dx = bx[:, :, None] - near[None, None, :, 0]
                dy = by[:, :, None] - near[None, None, :, 1]
                clear_k = np.minimum(clear_k, np.sqrt((dx * dx + dy * dy).min(axis=2)))
        here = cm.clearance_at(pose.x, pose.y)
        # from inside the inflated zone (parked close, or a mark seen that close),
        # allow moves that get no closer
        need = self._need(here, pose)
        bad = clear_k < need
        # between the inflation and the circumscribed radius plus two cells, the corners
        # of the rectangle may or may not touch: check the footprint's outline there
        amb = ~bad & (clear_k < b.circumscribed_radius + 2.0 * cm.grid.resolution)
        if amb.any():
            # the outline must keep 1.5 cells; from a pose already closer than that
            # (wedged in a corner), moves that get no closer are allowed, to back out
            margin = 1.5 * cm.grid.resolution
            now = self._outline_clearance(
                np.array([pose.x]), np.array([pose.y]), np.array([pose.yaw])
            )[0]
            limit = min(margin, float(now))
            bad[amb] = self._outline_clearance(bx[amb], by[amb], bth[amb]) < limit
        ok: np.ndarray = np.asarray(~bad.any(axis=1))
        stops: np.ndarray = np.where(ok, np.asarray(clear_k).min(axis=1), 0.0)
        return ok, stops, here

    def window(self, v: float, w: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """The sampled commands ``(vs, ws)``, flat, reachable within ``dt``."""
        b = self.base
        v_lo = max(-self.config.reverse_speed, v - b.max_linear_accel * dt)
        v_hi = min(b.max_linear_speed, v + b.max_linear_accel * dt)
        w_lo = max(-b.max_angular_speed, w - b.max_angular_accel * dt)
        w_hi = min(b.max_angular_speed, w + b.max_angular_accel * dt)
        vs = v_lo + self._fv * (v_hi - v_lo)
        ws = 0.5 * (w_lo + w_hi) + self._fw * (0.5 * (w_hi - w_lo))
        if w_lo <= 0.0 <= w_hi:  # make sure "straight on" is a candidate
            ws[np.abs(ws) <= self._w_step * (w_hi - w_lo) * 0.5] = 0.0
        return vs, ws

    def command(
        self,
        pose: Pose,
        v: float,
        w: float,
        ctg: CostToGo,
        path: np.ndarray,
        carrot: np.ndarray,
        goal_dist: float,
        dt: float,
        *,
        here: float | None = None,
    ) -> DWACommand:
        """The best command for one tick.

        Args:
            pose: the robot's pose.
            v: current linear speed.
            w: current yaw rate.
            ctg: the global planner's cost-to-go field of the goal.
            path: the remaining global path ``(n, 2)``, nearest part first (its first
                40 points feed the path-distance term).
            carrot: the point to head for (on the path, ``lookahead`` ahead).
            goal_dist: remaining distance to the goal along the path.
            dt: the control period.
            here: the static clearance at ``pose`` when the caller has it already
                (``costmap.clearance_at(pose.x, pose.y)``; looked up when ``None``).

        Compiled (:mod:`homebot.nav.dwa_kernel`) on grids with an unrotated origin;
        :meth:`command_reference` otherwise (same choice).
        """
        cm = self.costmap
        if cm.grid.origin[2] != 0.0:
            return self.command_reference(pose, v, w, ctg, path, carrot, goal_dist, dt)
        cfg = self.config
        if here is None:
            here = cm.clearance_at(pose.x, pose.y)
        final = goal_dist < cfg.lookahead
        weights = self._weights
        weights[2] = 0.0 if final and goal_dist < 0.15 else cfg.w_heading
        weights[4] = cfg.w_speed * min(1.0, goal_dist / max(cfg.lookahead, 1e-6))
        pad, geom, rows, cols = ctg.padded()
        vs, ws, ok, clear = self._vs, self._ws, self._ok, self._clear
        i = tick_kernel(
            pose.x,
            pose.y,
            pose.yaw,
            v,
            w,
            dt,
            self._fv,
            self._fw,
            self._limits,
            self._brake_steps(dt),
            self._accel,
            cm.dist_pad,
            self._geom,
            self._padded_shape[0],
            self._padded_shape[1],
            cm.mark_points,
            self._reach,
            self._need(here, pose),
            self._ambiguous,
            self._margin,
            self._outline,
            self._times,
            pad,
            geom,
            rows,
            cols,
            final,
            cm.plan_cost_at(pose.x, pose.y),
            np.asarray(carrot, dtype=np.float64),
            np.ascontiguousarray(path[:40], dtype=np.float64).reshape(-1, 2),
            weights,
            cm.inflation,
            vs,
            ws,
            ok,
            clear,
        )
        if i < 0:
            return self._brake(v, w, dt, here)
        return DWACommand(float(vs[i]), float(ws[i]), True, float(clear[i]))

    def _brake(self, v: float, w: float, dt: float, here: float) -> DWACommand:
        """Brake along the current arc: exactly the stop checked on the last tick."""
        b = self.base
        ts = max(abs(v) / b.max_linear_accel, abs(w) / b.max_angular_accel, 1e-9)
        f = max(0.0, 1.0 - dt / ts)
        return DWACommand(v * f, w * f, False, here)

    def command_reference(
        self,
        pose: Pose,
        v: float,
        w: float,
        ctg: CostToGo,
        path: np.ndarray,
        carrot: np.ndarray,
        goal_dist: float,
        dt: float,
    ) -> DWACommand:
        """The best command for one tick, in NumPy (the compiled kernel's reference).

        Args:
            pose: the robot's pose.
            v: current linear speed.
            w: current yaw rate.
            ctg: the global planner's cost-to-go field of the goal.
            path: the remaining global path ``(n, 2)``, nearest part first (its first
                40 points feed the path-distance term).
            carrot: the point to head for (on the path, ``lookahead`` ahead).
            goal_dist: remaining distance to the goal along the path.
            dt: the control period.
        """
        cfg = self.config
        cm = self.costmap
        vs, ws = self.window(v, w, dt)
        ok, least, here = self.admissible_reference(pose, vs, ws, dt)
        if not ok.any():
            return self._brake(v, w, dt, here)
        clear = np.where(ok, least, 0.0)
        # scoring looks further: the constant command over the whole horizon
        xs, ys, th = rollout(pose.x, pose.y, pose.yaw, vs, ws, self._times)
        ex, ey, eth = xs[:, -1], ys[:, -1], th[:, -1]
        cx, cy = float(carrot[0]), float(carrot[1])
        # progress: how far down the cost-to-go the rollout gets (its best point, so a
        # rollout that passes the goal and goes on is not punished for the overshoot)
        c_now = float(ctg.at(np.array([pose.x]), np.array([pose.y]))[0])
        c_roll = ctg.at(xs.ravel(), ys.ravel()).reshape(xs.shape)
        if not np.isfinite(c_now):
            c_now = float(np.nanmin(np.where(np.isfinite(c_roll), c_roll, np.nan), initial=0.0))
        c_best = c_roll.min(axis=1) if goal_dist < cfg.lookahead else c_roll[:, -1]
        # in metres: divide by the local cost per metre (high near walls), so that
        # progress does not outweigh staying on the centred path in tight places
        per_m = cm.plan_cost_at(pose.x, pose.y)
        progress = np.where(np.isfinite(c_best), (c_best - c_now) / per_m, 1e3)
        head = np.arctan2(cy - ey, cx - ex) - eth
        head = np.abs((head + math.pi) % (2.0 * math.pi) - math.pi)
        final = goal_dist < cfg.lookahead
        speed_gain = cfg.w_speed * min(1.0, goal_dist / max(cfg.lookahead, 1e-6))
        if path.shape[0]:
            seg = path[:40]
            dx = ex[:, None] - seg[None, :, 0]
            dy = ey[:, None] - seg[None, :, 1]
            d_path = np.sqrt((dx * dx + dy * dy).min(axis=1))
        else:
            d_path = np.zeros_like(ex)
        score = (
            cfg.w_progress * progress
            + cfg.w_path * d_path
            + cfg.w_heading * head * (0.0 if final and goal_dist < 0.15 else 1.0)
            + cfg.w_clearance * np.exp(-(clear - cm.inflation) / 0.1)
            - speed_gain * vs
        )
        score = np.where(ok, score, np.inf)
        i = int(np.argmin(score))
        return DWACommand(float(vs[i]), float(ws[i]), True, float(clear[i]))
