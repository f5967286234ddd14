"""Room shapes: an axis-aligned rectangle, or a polygon inside its bounding rectangle.

A room of a homebot world (and of a semantic map) always has a ``rect``; a room
traced from a real map may also have a ``polygon`` (its outline, counter-clockwise,
at least three corners), and then the polygon is the room and the rectangle is
its bounding box. These helpers answer the questions the checker, the
rasteriser and the look-ups ask, for both kinds alike.

>>> from homebot.world.model import Rect
>>> tri = ((0.0, 0.0), (4.0, 0.0), (0.0, 4.0))
>>> contains(Rect(0, 0, 4, 4), tri, 1.0, 1.0), contains(Rect(0, 0, 4, 4), tri, 3.0, 3.0)
(True, False)
>>> bounding_rect(tri)
Rect(x1=0.0, y1=0.0, x2=4.0, y2=4.0)
"""

from __future__ import annotations

from collections.abc import Sequence

from homebot.world.model import Rect

__all__ = ["Point", "contains", "bounding_rect", "polygon_area", "rect_touches", "rect_inside"]

Point = tuple[float, float]


def bounding_rect(polygon: Sequence[Point]) -> Rect:
    """The smallest axis-aligned rectangle around ``polygon``."""
    xs = [float(p[0]) for p in polygon]
    ys = [float(p[1]) for p in polygon]
    return Rect(min(xs), min(ys), max(xs), max(ys))


def polygon_area(polygon: Sequence[Point]) -> float:
    """The signed area (positive when counter-clockwise)."""
    s = 0.0
    n = len(polygon)
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        s += x1 * y2 - x2 * y1
    return s / 2.0


def _in_polygon(polygon: Sequence[Point], x: float, y: float, margin: float) -> bool:
    inside = False
    n = len(polygon)
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            xc = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
            if x < xc:
                inside = not inside
    if inside or margin <= 0:
        return inside
    return _segment_distance(polygon, x, y) <= margin


def _segment_distance(polygon: Sequence[Point], x: float, y: float) -> float:
    best = float("inf")
    n = len(polygon)
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        dx, dy = x2 - x1, y2 - y1
        L = dx * dx + dy * dy
        t = 0.0 if L == 0 else max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / L))
        px, py = x1 + t * dx - x, y1 + t * dy - y
        best = min(best, (px * px + py * py) ** 0.5)
    return best


def contains(rect: Rect, polygon: Sequence[Point], x: float, y: float, margin: float = 0.0) -> bool:
    """Whether the room (``polygon`` if given, else ``rect``) contains the point."""
    if not rect.contains(x, y, margin):
        return False
    if not polygon:
        return True
    return _in_polygon(polygon, x, y, margin)


def rect_touches(rect: Rect, polygon: Sequence[Point], other: Rect, tol: float) -> bool:
    """Whether ``other`` overlaps or comes within ``tol`` of the room."""
    if not rect.intersects(other, margin=tol):
        return False
    if not polygon:
        return True
    import shapely

    room = shapely.Polygon(polygon)
    return bool(room.distance(shapely.box(*other.as_tuple())) <= tol)


def rect_inside(rect: Rect, polygon: Sequence[Point], other: Rect, tol: float) -> bool:
    """Whether ``other`` lies within the room (to ``tol``)."""
    if not other.inside(rect, tol):
        return False
    if not polygon:
        return True
    import shapely

    room = shapely.Polygon(polygon).buffer(tol)
    return bool(room.covers(shapely.box(*other.as_tuple())))
