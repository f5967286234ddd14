"""Differential-drive kinematics: velocity and acceleration limits, exact arc integration.

A command ``(v, w)`` is first limited to the robot's speeds and to what its
accelerations allow within one step, then held for the step; the pose follows
the exact circular arc (a straight line when ``w`` is 0). :func:`rollout` does
the same for many commands at once (the DWA's candidate trajectories).
"""

from __future__ import annotations

import math

import numpy as np

from homebot.robot.spec import BaseSpec
from homebot.world.model import Pose

__all__ = ["limit_command", "integrate", "rollout", "wheel_speeds", "normalize_angle"]


def normalize_angle(a: float) -> float:
    """The angle in ``(-pi, pi]``."""
    return math.atan2(math.sin(a), math.cos(a))


def limit_command(
    v_cmd: float, w_cmd: float, v: float, w: float, dt: float, spec: BaseSpec
) -> tuple[float, float]:
    """The command actually reached within ``dt`` from the current ``(v, w)``.

    Forward speed is limited to ``max_linear_speed``, reverse to half of it, the
    yaw rate to ``max_angular_speed``; each changes by at most its acceleration
    limit times ``dt``.
    """
    dv = spec.max_linear_accel * dt
    dw = spec.max_angular_accel * dt
    v_new = min(max(v_cmd, v - dv), v + dv)
    w_new = min(max(w_cmd, w - dw), w + dw)
    v_new = min(max(v_new, -0.5 * spec.max_linear_speed), spec.max_linear_speed)
    w_new = min(max(w_new, -spec.max_angular_speed), spec.max_angular_speed)
    return v_new, w_new


def integrate(pose: Pose, v: float, w: float, dt: float) -> Pose:
    """The pose after driving ``(v, w)`` for ``dt`` seconds along the exact arc."""
    yaw = pose.yaw
    if abs(w) < 1e-9:
        return Pose(pose.x + v * dt * math.cos(yaw), pose.y + v * dt * math.sin(yaw), yaw)
    r = v / w
    yaw2 = yaw + w * dt
    return Pose(
        pose.x + r * (math.sin(yaw2) - math.sin(yaw)),
        pose.y - r * (math.cos(yaw2) - math.cos(yaw)),
        normalize_angle(yaw2),
    )


def rollout(
    x: float, y: float, yaw: float, v: np.ndarray, w: np.ndarray, times: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poses along constant-command arcs, vectorised.

    Args:
        x: start x.
        y: start y.
        yaw: start heading.
        v: linear speeds, shape ``(n,)``.
        w: yaw rates, shape ``(n,)``.
        times: sample times after the start, shape ``(k,)`` (shared) or ``(n, k)``.

    Returns:
        ``(xs, ys, yaws)``, each ``(n, k)``.
    """
    v = np.asarray(v, dtype=np.float64)
    w = np.asarray(w, dtype=np.float64)
    tt = np.asarray(times, dtype=np.float64)
    if tt.ndim == 1:
        tt = tt[None, :]
    # a yaw rate of exactly 0 becomes 1e-9 rad/s: the arc formula then equals the
    # straight line to ~1e-9 m (float64 keeps sin differences of 1e-9 exact enough)
    ws = np.where(np.abs(w) < 1e-9, 1e-9, w)
    th = yaw + ws[:, None] * tt
    r = (v / ws)[:, None]
    xs = x + r * (np.sin(th) - math.sin(yaw))
    ys = y - r * (np.cos(th) - math.cos(yaw))
    return xs, ys, th


def wheel_speeds(v: float, w: float, spec: BaseSpec) -> tuple[float, float]:
    """Left and right wheel angular speeds (rad/s) for body command ``(v, w)``."""
    half = spec.wheel_separation / 2.0
    return ((v - w * half) / spec.wheel_radius, (v + w * half) / spec.wheel_radius)
