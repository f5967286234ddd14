"""Where to stand to work at a piece of furniture or to talk to a person.

:func:`furniture_standoff` tries points in front of each side of the furniture's
footprint, at a distance that keeps the whole footprint clear (the costmap's
inflation radius plus a margin from the edge), and picks the one with the most
room; the pose faces the furniture. :func:`person_standoff` stands ~1.2 m in
front of a person, facing them, turning around them until the spot is free.
"""

from __future__ import annotations

import math

import numpy as np

from homebot.nav.costmap import Costmap
from homebot.world.model import Location, Pose

__all__ = ["furniture_standoff", "person_standoff", "STANDOFF_MARGIN"]

STANDOFF_MARGIN = 0.06
"""Metres beyond the inflation radius between the furniture edge and the robot centre."""


def furniture_standoff(costmap: Costmap, location: Location) -> Pose | None:
    """A free pose facing ``location`` from the side with most room, or ``None``.

    Candidates lie on lines parallel to each side at ``inflation + STANDOFF_MARGIN``
    from it, at the side's middle and at a quarter and three quarters of it. A
    candidate is usable when its costmap cell is not lethal; among usable ones the
    one with the most room wins — clearance at the spot plus clearance 0.35 m further
    out, so a side with space to manoeuvre beats a narrow gap (ties: the middle of a
    longer side first).
    """
    r = location.rect
    d = costmap.inflation + STANDOFF_MARGIN
    cands: list[tuple[float, float, float, float]] = []  # x, y, yaw, preference
    for f in (0.5, 0.25, 0.75):
        pref = 1.0 if f == 0.5 else 0.0
        xs = r.x1 + f * r.width
        ys = r.y1 + f * r.depth
        cands.append((xs, r.y1 - d, math.pi / 2, pref + r.width))  # below, facing +y
        cands.append((xs, r.y2 + d, -math.pi / 2, pref + r.width))  # above, facing -y
        cands.append((r.x1 - d, ys, 0.0, pref + r.depth))  # left, facing +x
        cands.append((r.x2 + d, ys, math.pi, pref + r.depth))  # right, facing -x
    arr = np.array(cands)
    # room to stand and to manoeuvre: the clearance there and 0.35 m further out
    out_x = arr[:, 0] - 0.35 * np.cos(arr[:, 2])
    out_y = arr[:, 1] - 0.35 * np.sin(arr[:, 2])
    clear = np.minimum(
        costmap.clearance(arr[:, 0], arr[:, 1]) + costmap.clearance(out_x, out_y), 2.0
    )
    best: tuple[float, float, int] | None = None  # (clearance, preference, -index)
    for i, (x, y, _yaw, pref) in enumerate(cands):
        if costmap.is_lethal(x, y):
            continue
        key = (round(float(clear[i]), 2), pref, -i)
        if best is None or key > best:
            best = key
    if best is None:
        return None
    x, y, yaw, _ = cands[-best[2]]
    return Pose(float(x), float(y), yaw)


def person_standoff(
    costmap: Costmap, person: Pose, distance: float = 1.2, *, radius: float = 0.25
) -> Pose | None:
    """A free pose ``distance`` in front of ``person`` (along their heading), facing them.

    When that spot is taken, tries headings turned by ±30°, ±60°, ... around the
    person, then shorter and longer distances; ``None`` when nothing is free.
    The person's own circle (``radius`` plus inflation) is kept clear as well.
    """
    for dist in (distance, distance - 0.2, distance + 0.3, distance - 0.35):
        for k in range(12):
            turn = math.radians(30.0 * ((k + 1) // 2)) * (1 if k % 2 else -1) if k else 0.0
            a = person.yaw + turn
            x = person.x + dist * math.cos(a)
            y = person.y + dist * math.sin(a)
            if dist < radius + costmap.inflation or costmap.is_lethal(x, y):
                continue
            yaw = math.atan2(person.y - y, person.x - x)
            return Pose(x, y, yaw)
    return None
