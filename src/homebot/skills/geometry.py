"""Geometry the manipulation skills share: object points, frames, surfaces, free spots.

Objects stand on a location's top at ``offset`` from its centre; their
centre is half their height above the top. The base frame has x forward,
y left and z up from the floor (as :mod:`homebot.robot.arm` expects).

>>> from homebot.world.model import Rect
>>> [round(v, 6) for v in to_base(Pose(1.0, 0.0, math.pi / 2), (1.0, 2.0, 0.8))]
[2.0, 0.0, 0.8]
>>> round(ray_to_rect(Pose(0.0, 0.0, 0.0), Rect(1.0, -1.0, 2.0, 1.0)), 3)
1.0
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence

import numpy as np

from homebot.world.model import Location, Object, Pose, Rect, World

__all__ = [
    "Vec3",
    "object_point",
    "footprint_rect",
    "to_base",
    "ray_to_rect",
    "free_spots",
]

Vec3 = tuple[float, float, float]


def object_point(world: World, obj: Object) -> Vec3:
    """The centre of ``obj`` in the map frame (on its location's top)."""
    loc = world.location(obj.location)
    cx, cy = loc.rect.center
    return (cx + obj.offset[0], cy + obj.offset[1], loc.height + obj.size[2] / 2.0)


def footprint_rect(x: float, y: float, size: Sequence[float], margin: float = 0.0) -> Rect:
    """The axis-aligned footprint of an object of ``size`` centred at ``(x, y)``."""
    hx, hy = size[0] / 2.0 + margin, size[1] / 2.0 + margin
    return Rect(x - hx, y - hy, x + hx, y + hy)


def to_base(base: Pose, point: Vec3) -> Vec3:
    """A map-frame point in the base frame of a robot at ``base`` (inverse of ``base_to_map``)."""
    dx, dy = point[0] - base.x, point[1] - base.y
    c, s = math.cos(base.yaw), math.sin(base.yaw)
    return (c * dx + s * dy, -s * dx + c * dy, point[2])


def ray_to_rect(pose: Pose, rect: Rect) -> float | None:
    """Distance along the heading of ``pose`` to where the ray enters ``rect``.

    ``0.0`` when the position is inside it; ``None`` when the ray misses it.
    """
    o = (pose.x, pose.y)
    d = (math.cos(pose.yaw), math.sin(pose.yaw))
    lo, hi = 0.0, math.inf
    for k, (a, b) in enumerate(((rect.x1, rect.x2), (rect.y1, rect.y2))):
        if abs(d[k]) < 1e-12:
            if not a <= o[k] <= b:
                return None
            continue
        t1, t2 = (a - o[k]) / d[k], (b - o[k]) / d[k]
        lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
    return lo if lo <= hi else None


def free_spots(
    location: Location,
    size: Sequence[float],
    others: Iterable[tuple[float, float, Sequence[float]]],
    *,
    step: float = 0.04,
    edge: float = 0.05,
    gap: float = 0.03,
) -> list[tuple[float, float]]:
    """Centres on ``location``'s top where an object of ``size`` fits without overlap.

    Args:
        location: the placement surface.
        size: ``(width, depth, height)`` of the object to place.
        others: ``(x, y, size)`` of the objects already there (map frame).
        step: grid spacing of the candidates (m).
        edge: keep this far inside the surface's edge.
        gap: keep this far from every other object.

    Returns:
        The free centres, in grid order (rows of increasing y, then x).
    """
    r = location.rect
    hx, hy = size[0] / 2.0 + edge, size[1] / 2.0 + edge
    if r.width < 2 * hx or r.depth < 2 * hy:
        return []
    xs = np.arange(r.x1 + hx, r.x2 - hx + 1e-9, step)
    ys = np.arange(r.y1 + hy, r.y2 - hy + 1e-9, step)
    if xs.size == 0 or ys.size == 0:
        return []
    gx, gy = np.meshgrid(xs, ys)
    ok = np.ones(gx.shape, dtype=bool)
    for ox, oy, osize in others:
        reach_x = (size[0] + osize[0]) / 2.0 + gap
        reach_y = (size[1] + osize[1]) / 2.0 + gap
        ok &= ~((np.abs(gx - ox) < reach_x) & (np.abs(gy - oy) < reach_y))
    return [(float(x), float(y)) for x, y in zip(gx[ok], gy[ok], strict=True)]
