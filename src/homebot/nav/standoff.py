"""Where to stand to work at a piece of furniture or to talk to a person.

:func:`furniture_standoff` tries points in front of each side of the furniture's
footprint, at a distance that keeps the whole footprint clear (the costmap's
inflation radius plus a margin from the edge), and picks the one with the most
room; the pose faces the furniture. :func:`person_standoff` stands ~1.2 m in
front of a person, facing them, turning around them until the spot is free.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from homebot.nav.costmap import Costmap
from homebot.world.model import Door, Location, Pose, Rect

__all__ = [
    "furniture_standoff",
    "person_standoff",
    "door_passage",
    "door_points",
    "door_point_free",
    "STANDOFF_MARGIN",
]

STANDOFF_MARGIN = 0.06
"""Metres beyond the inflation radius between the furniture edge and the robot centre."""


def furniture_standoff(
    costmap: Costmap,
    location: Location,
    blocked: Callable[[float, float], bool] | None = None,
) -> Pose | None:
    """A free pose facing ``location`` from the side with most room, or ``None``.

    Candidates lie on lines parallel to each side at ``inflation + STANDOFF_MARGIN``
    from it, at the side's middle and at a quarter and three quarters of it. A
    candidate is usable when its costmap cell is not lethal; among usable ones the
    one with the most room wins — clearance at the spot plus clearance 0.35 m further
    out, so a side with space to manoeuvre beats a narrow gap (ties: the middle of a
    longer side first). ``blocked(x, y)`` rules out more candidates (a person
    standing there, for a check without the laser's marks).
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
        if costmap.is_lethal(x, y) or (blocked is not None and blocked(x, y)):
            continue
        key = (round(float(clear[i]), 2), pref, -i)
        if best is None or key > best:
            best = key
    if best is None:
        return None
    x, y, yaw, _ = cands[-best[2]]
    return Pose(float(x), float(y), yaw)


def person_standoff(
    costmap: Costmap,
    person: Pose,
    distance: float = 1.2,
    *,
    radius: float = 0.25,
    room: Rect | None = None,
    clear: Callable[[float, float], bool] | None = None,
) -> Pose | None:
    """A free pose ``distance`` in front of ``person`` (along their heading), facing them.

    When that spot is taken, tries headings turned by ±30°, ±60°, ... around the
    person, then shorter and a little longer distances (every one within a
    hand-over's reach); ``None`` when nothing is free. The person's own circle
    (``radius`` plus inflation) is kept clear as well. With ``room`` the spot
    must lie in it (a hand-over happens in the person's own room, never across
    a wall), and with ``clear`` the line from the spot to the person must be
    clear (``clear(x, y)`` tests the line from ``(x, y)`` to the person).
    """
    for dist in (distance, distance - 0.2, distance - 0.35, distance + 0.15):
        if dist < radius + costmap.inflation:
            continue
        for k in range(12):
            turn = math.radians(30.0 * ((k + 1) // 2)) * (1 if k % 2 else -1) if k else 0.0
            a = person.yaw + turn
            x = person.x + dist * math.cos(a)
            y = person.y + dist * math.sin(a)
            if costmap.is_lethal(x, y):
                continue
            if room is not None and not room.contains(x, y):
                continue
            if clear is not None and not clear(x, y):
                continue
            yaw = math.atan2(person.y - y, person.x - x)
            return Pose(x, y, yaw)
    return None


def door_passage(door: Door, from_rect: Rect, distance: float) -> tuple[Pose, Pose]:
    """The poses ``distance`` before and beyond a door's centre, facing through it."""
    cx, cy = door.rect.center
    if door.rect.width >= door.rect.depth:  # wall along x: pass along y
        ny = 1.0 if from_rect.center[1] < cy else -1.0
        nx = 0.0
    else:
        nx = 1.0 if from_rect.center[0] < cx else -1.0
        ny = 0.0
    yaw = math.atan2(ny, nx)
    return (
        Pose(cx - nx * distance, cy - ny * distance, yaw),
        Pose(cx + nx * distance, cy + ny * distance, yaw),
    )


def _passage_offsets(door_pass: float) -> list[tuple[float, float]]:
    """(distance from the door's centre, lateral shift) to try, the paper's point first."""
    dists = [door_pass - 0.05 * k for k in range(int((door_pass - 0.3) / 0.05 + 1e-9) + 1)]
    dists += [door_pass + 0.2, door_pass + 0.4, door_pass + 0.6]
    out = [(d, 0.0) for d in dists]
    for lat in (0.15, -0.15, 0.3, -0.3):
        out += [(d, lat) for d in dists]
    return out


def door_points(
    costmap: Costmap,
    door: Door,
    from_rect: Rect,
    to_rect: Rect,
    door_pass: float,
    people: np.ndarray | None = None,
    *,
    person_clearance: float = 0.1,
) -> tuple[Pose, Pose]:
    """Where ``move_in`` stops before and beyond ``door``: free of furniture and people.

    The paper's points lie ``door_pass`` before and beyond the door's centre. Where
    that is in the costmap's lethal zone (furniture near the door) or within the
    inflation plus ``person_clearance`` of a person (``people``: rows of ``x, y,
    radius``), the point moves closer in (down to 0.3 m), then further out, then
    sideways along the wall, staying in its room; when nothing is free the paper's
    point is kept (the drive then fails with its reason).
    """
    circles = np.zeros((0, 3)) if people is None else people
    picks: list[Pose] = []
    for side, rect in ((0, from_rect), (1, to_rect)):
        first = door_passage(door, from_rect, door_pass)[side]
        pick = first
        for dist, lat in _passage_offsets(door_pass):
            pose = door_passage(door, from_rect, dist)[side]
            if lat:
                # sideways = along the wall: perpendicular to the heading through the door
                pose = Pose(
                    pose.x - lat * math.sin(pose.yaw), pose.y + lat * math.cos(pose.yaw), pose.yaw
                )
            if door_point_free(costmap, rect, pose, circles, person_clearance):
                pick = pose
                break
        picks.append(pick)
    return picks[0], picks[1]


def door_point_free(
    costmap: Costmap, room: Rect, pose: Pose, people: np.ndarray, person_clearance: float = 0.1
) -> bool:
    """Whether the robot may stop at ``pose`` beside a door: in ``room``, off the lethal
    zone, and clear of every person by their radius, the inflation and the clearance."""
    if not room.contains(pose.x, pose.y) or costmap.is_lethal(pose.x, pose.y):
        return False
    if people.shape[0] == 0:
        return True
    d = np.hypot(people[:, 0] - pose.x, people[:, 1] - pose.y)
    return bool(np.all(d >= people[:, 2] + costmap.inflation + person_clearance))
