"""The local planner: the Dynamic Window Approach (Fox, Burgard, Thrun 1997).

Each control tick samples the *dynamic window* — the ``(v, w)`` commands
reachable within one tick under the acceleration limits, clipped to the speed
limits — rolls every sample out as a constant-command arc over a short horizon
(all at once, :func:`homebot.sim.diffdrive.rollout`), drops the ones that come
within the inflation radius of a static obstacle or a laser mark, and scores
the rest by distance to a carrot point on the global path, heading, distance
from the path, clearance and speed. The best sample is the command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from homebot.nav.costmap import Costmap
from homebot.robot.spec import BaseSpec
from homebot.sim.diffdrive import rollout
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
        lookahead: distance (m) of the carrot ahead on the path.
        w_carrot: weight of the distance from the rollout to the carrot.
        w_heading: weight of the heading error at the rollout's end.
        w_path: weight of the rollout end's distance from the path.
        w_clearance: weight of ``exp(-(clearance - inflation) / 0.1 m)``.
        w_speed: reward for speed.
    """

    v_samples: int = 7
    w_samples: int = 15
    horizon: float = 1.5
    steps: int = 8
    lookahead: float = 0.9
    w_carrot: float = 2.0
    w_heading: float = 0.5
    w_path: float = 1.0
    w_clearance: float = 0.5
    w_speed: float = 0.5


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
        self._dt = -1.0
        self._tick_times = self._times

    def _outline_hits(self, xs: np.ndarray, ys: np.ndarray, th: np.ndarray) -> np.ndarray:
        """True for poses whose footprint outline comes within 1.5 cells of an obstacle."""
        ox, oy = self._outline[:, 0], self._outline[:, 1]
        c, s = np.cos(th)[:, None], np.sin(th)[:, None]
        px = xs[:, None] + c * ox[None, :] - s * oy[None, :]
        py = ys[:, None] + s * ox[None, :] + c * oy[None, :]
        d = self.costmap.clearance(px.ravel(), py.ravel()).reshape(px.shape)
        out: np.ndarray = (d < 1.5 * self.costmap.grid.resolution).any(axis=1)
        return out

    def window(self, v: float, w: float, dt: float) -> tuple[np.ndarray, np.ndarray]:
        """The sampled commands ``(vs, ws)``, flat, reachable within ``dt``."""
        b = self.base
        v_lo = max(0.0, v - b.max_linear_accel * dt)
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
        path: np.ndarray,
        carrot: np.ndarray,
        goal_dist: float,
        dt: float,
    ) -> DWACommand:
        """The best command for one tick.

        Args:
            pose: the robot's pose.
            v: current linear speed.
            w: current yaw rate.
            path: the remaining global path ``(n, 2)``, nearest part first (the first
                40 points are used for the path-distance term).
            carrot: the point to head for (on the path, ``lookahead`` ahead).
            goal_dist: remaining distance to the goal along the path.
            dt: the control period.
        """
        cfg = self.config
        cm = self.costmap
        vs, ws = self.window(v, w, dt)
        # the first sample is the pose after this tick: the one the robot really takes
        if self._dt != dt:
            # every tick up to the longest stop (so that admissibility is checked at the
            # resolution the robot moves), then the coarser horizon samples
            self._dt = dt
            t_stop = self.base.max_linear_speed / self.base.max_linear_accel + dt
            fine = dt * np.arange(1, math.ceil(t_stop / dt) + 1)
            self._tick_times = np.concatenate((fine, self._times[self._times > fine[-1] + 1e-9]))
        xs, ys, th = rollout(pose.x, pose.y, pose.yaw, vs, ws, self._tick_times)
        clear_k = cm.clearance(xs.ravel(), ys.ravel()).reshape(xs.shape)
        marks = cm.mark_points
        if marks.shape[0]:
            reach = self.base.max_linear_speed * cfg.horizon + cm.inflation + 0.3
            near = marks[np.hypot(marks[:, 0] - pose.x, marks[:, 1] - pose.y) < reach]
            if near.shape[0]:
                dx = xs[:, :, None] - near[None, None, :, 0]
                dy = ys[:, :, None] - near[None, None, :, 1]
                clear_k = np.minimum(clear_k, np.sqrt((dx * dx + dy * dy).min(axis=2)))
        here = cm.clearance_at(pose.x, pose.y)
        # from inside the inflated zone (parked close), allow moves that get no closer
        need = cm.inflation
        if here < need:
            need = max(here, self.base.inscribed_radius + cm.grid.resolution)
        # admissible (Fox et al.): the robot can stop before the first sample that is too
        # close, braking at full deceleration after this tick
        bad = clear_k < need
        # between the inflation and the circumscribed radius plus two cells, the corners
        # of the rectangle may or may not touch: check the footprint's outline there
        amb = ~bad & (clear_k < self.base.circumscribed_radius + 2.0 * cm.grid.resolution)
        if amb.any():
            bad[amb] = self._outline_hits(xs[amb], ys[amb], th[amb])
        times = self._tick_times
        # the last sample before the first bad one: the robot must stop by then
        k_bad = bad.argmax(axis=1)
        t_safe = np.where(bad.any(axis=1), times[np.maximum(k_bad - 1, 0)], np.inf)
        ok = (vs / (2.0 * self.base.max_linear_accel) + dt <= t_safe + 1e-9) & ~bad[:, 0]
        clear = np.where(ok, np.where(bad, np.inf, clear_k).min(axis=1), 0.0)
        if not ok.any():
            b = self.base
            v_brake = max(0.0, v - b.max_linear_accel * dt)
            dw = b.max_angular_accel * dt
            return DWACommand(v_brake, float(np.clip(0.0, w - dw, w + dw)), False, here)
        ex, ey, eth = xs[:, -1], ys[:, -1], th[:, -1]
        cx, cy = float(carrot[0]), float(carrot[1])
        final = goal_dist < cfg.lookahead
        if final:  # closest approach to the goal, so that the robot does not overshoot
            d_carrot = np.hypot(xs - cx, ys - cy).min(axis=1)
        else:
            d_carrot = np.hypot(ex - cx, ey - cy)
        head = np.arctan2(cy - ey, cx - ex) - eth
        head = np.abs((head + math.pi) % (2.0 * math.pi) - math.pi)
        if path.shape[0]:
            seg = path[:40]
            dx = ex[:, None] - seg[None, :, 0]
            dy = ey[:, None] - seg[None, :, 1]
            d_path = np.sqrt((dx * dx + dy * dy).min(axis=1))
        else:
            d_path = np.zeros_like(ex)
        speed_gain = cfg.w_speed * min(1.0, goal_dist / max(cfg.lookahead, 1e-6))
        score = (
            cfg.w_carrot * d_carrot
            + cfg.w_heading * head * (0.0 if final and goal_dist < 0.15 else 1.0)
            + cfg.w_path * d_path
            + cfg.w_clearance * np.exp(-(clear - cm.inflation) / 0.1)
            - speed_gain * vs
        )
        score = np.where(ok, score, np.inf)
        i = int(np.argmin(score))
        return DWACommand(float(vs[i]), float(ws[i]), True, float(clear[i]))
