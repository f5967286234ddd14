"""Looking at a top from every side: where ``findObj`` stands, and what a look left hidden.

A small object behind a taller one is hidden from one side of a table and in
plain view from another. ``findObj`` sweeps the top from where it stands
(:func:`homebot.skills.perceive.look_at_location`); when part of the top
stayed out of its view — a hole in its depth image behind something, or a
corner outside every look — it walks to the other free sides
(:func:`view_poses`) and sweeps again, until the whole top has been seen or
every side has been tried. :func:`hidden_objects` asks the same question of a
world for ``world check`` and the home generator: which objects no sweep from
any free side shows, with the very camera model of :mod:`homebot.sim.camera`.

>>> from homebot.world.model import Rect
>>> [(round(p.x, 2), round(p.y, 2)) for p in view_poses(Rect(0, 0, 1, 1), 0.5, lambda p: True)]
[(0.5, -0.5), (0.5, 1.5), (-0.5, 0.5), (1.5, 0.5)]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import replace

import numpy as np
from numpy.typing import NDArray

from homebot.body.rig import Rig
from homebot.body.sight import object_centres
from homebot.knowledge.observations import LocationSearched, ObjectSeen
from homebot.robot.spec import DEFAULT_SPEC, KejiaSpec
from homebot.sim.camera import CameraPose, camera_pose, in_view, line_of_sight, look_at
from homebot.skills.motion import Motion
from homebot.skills.perceive import Look, look_at_location
from homebot.world.model import Location, Pose, Rect, World

__all__ = [
    "COVER_LIFT",
    "COVER_STEP",
    "Coverage",
    "hidden_objects",
    "look_around",
    "sweep_targets",
    "view_poses",
]

COVER_LIFT = 0.03
"""Height above the top (m) of the points whose sight tells whether the top was seen."""
COVER_STEP = 0.1
"""Spacing (m) of those points: an object smaller than this can hide between them."""
_ALONG = (0.5, 0.25, 0.75)


def view_poses(rect: Rect, standoff: float, free: Callable[[Pose], bool]) -> list[Pose]:
    """One free pose per side of ``rect`` at ``standoff`` (m) from it, facing it square.

    Per side the middle is tried first, then a quarter and three quarters along
    (as :func:`homebot.nav.standoff.furniture_standoff` does); a side with none
    free is left out. Order: south, north, west, east.
    """
    out: list[Pose] = []
    sides: list[Callable[[float], Pose]] = [
        lambda f: Pose(rect.x1 + f * rect.width, rect.y1 - standoff, math.pi / 2),
        lambda f: Pose(rect.x1 + f * rect.width, rect.y2 + standoff, -math.pi / 2),
        lambda f: Pose(rect.x1 - standoff, rect.y1 + f * rect.depth, 0.0),
        lambda f: Pose(rect.x2 + standoff, rect.y1 + f * rect.depth, math.pi),
    ]
    for at in sides:
        for f in _ALONG:
            pose = at(f)
            if free(pose):
                out.append(pose)
                break
    return out


def sweep_targets(location: Location) -> list[tuple[float, float, float]]:
    """The points a sweep of ``location``'s top aims at: its centre and a 3 × 3 grid
    (the set of :func:`homebot.skills.perceive.sweep_points` with ``n=9``)."""
    r = location.rect
    z = location.height + 0.02
    cx, cy = r.center
    grid = [
        (r.x1 + fx * r.width, r.y1 + fy * r.depth, z)
        for fy in (0.25, 0.5, 0.75)
        for fx in (0.25, 0.5, 0.75)
        if (fx, fy) != (0.5, 0.5)
    ]
    return [(cx, cy, z), *grid]


def _cover_points(location: Location) -> NDArray[np.float64]:
    r = location.rect
    nx = max(1, int(r.width / COVER_STEP))
    ny = max(1, int(r.depth / COVER_STEP))
    xs = r.x1 + (np.arange(nx) + 0.5) * (r.width / nx)
    ys = r.y1 + (np.arange(ny) + 0.5) * (r.depth / ny)
    gx, gy = np.meshgrid(xs, ys)
    z = np.full(gx.size, location.height + COVER_LIFT)
    return np.column_stack([gx.ravel(), gy.ravel(), z])


class Coverage:
    """Which points of a top the looks so far have seen.

    Points under an object that was seen are not asked for (the robot knows
    what stands there); every other point counts as seen once some look had it
    in view with a clear line (walls, furniture and objects block).
    """

    def __init__(self, world: World, location: str) -> None:
        loc = world.location(location)
        self._world = world
        self._location = loc
        self._points = _cover_points(loc)
        self._seen = np.zeros(len(self._points), dtype=bool)

    def skip_under(self, objects: Iterable[str]) -> None:
        """Leave out the points under the named objects (seen, so known to be there)."""
        cx, cy = self._location.rect.center
        for name in objects:
            try:
                o = self._world.object(name)
            except Exception:  # noqa: BLE001 - a false detection names an object elsewhere
                continue
            if o.location != self._location.name:
                continue
            x, y = cx + o.offset[0], cy + o.offset[1]
            w, d, _ = o.size
            under = (np.abs(self._points[:, 0] - x) <= w / 2 + 0.01) & (
                np.abs(self._points[:, 1] - y) <= d / 2 + 0.01
            )
            self._seen |= under

    def add(self, cam: CameraPose, spec: KejiaSpec = DEFAULT_SPEC) -> None:
        """Mark the points one look from ``cam`` saw."""
        todo = np.flatnonzero(~self._seen)
        if todo.size == 0:
            return
        pts = self._points[todo]
        ok = in_view(cam, pts, spec)
        if ok.any():
            sel = np.flatnonzero(ok)
            clear = line_of_sight(self._world, cam.position, pts[sel])
            self._seen[todo[sel[clear]]] = True

    @property
    def complete(self) -> bool:
        """Whether every point has been seen."""
        return bool(self._seen.all())


def _cameras(
    pose: Pose,
    targets: Sequence[tuple[float, float, float]],
    spec: KejiaSpec,
    elevator: float | None = None,
) -> list[CameraPose]:
    out = []
    for t in targets:
        pan, tilt = look_at(pose, t, elevator=elevator, spec=spec)
        out.append(camera_pose(pose, pan, tilt, elevator=elevator, spec=spec))
    return out


def look_around(
    rig: Rig,
    motion: Motion,
    location: str,
    looked_for: str,
    first: Look,
    until: Callable[[list[ObjectSeen]], bool],
    standoff: float,
) -> tuple[Look, list[dict[str, object]]]:
    """findObj's walk round the furniture after a sweep (``first``, all of
    :func:`sweep_targets` from where the robot stands) did not find what it looks for.

    While part of the top has not been seen (:class:`Coverage`), drive to the
    nearest side not yet looked from (:func:`view_poses`, free by the rig's own
    test) and sweep again; stop when ``until(seen so far)`` holds, the top has
    been seen whole, or every side is done. Returns the merged look (its search
    record names everything seen on the top, from any side) and the base moves,
    for the outcome's details. The rig's clock and upper body are kept in step
    with ``motion`` around each drive.
    """
    world = rig.world_now()
    loc = world.location(location)
    targets = sweep_targets(loc)
    cover = Coverage(world, location)
    merged: dict[str, ObjectSeen] = {o.obj: o for o in first.objects}
    cover.skip_under(merged)
    for cam in _cameras(rig.pose, targets, rig.spec, motion.body.elevator):
        cover.add(cam, rig.spec)
    searched = first.searched
    moves: list[dict[str, object]] = []
    start = rig.pose
    views = [
        v
        for v in view_poses(loc.rect, standoff, rig.free_to_stand)
        if math.hypot(v.x - start.x, v.y - start.y) > 0.3
    ]
    views.sort(key=lambda v: math.hypot(v.x - start.x, v.y - start.y))
    for view in views:
        if cover.complete or until(list(merged.values())):
            break
        if motion.t > rig.time:
            rig.advance_to(motion.t, motion.trajectory)
        rig.upper = motion.body
        t0 = rig.time
        r = rig.go_to(view)
        motion.base("look_around", rig.time - t0, ok=r.ok)
        if rig.time > motion.t:
            motion.t = rig.time
        to = [round(view.x, 3), round(view.y, 3)]
        moves.append({"phase": "look_around", "to": to, "ok": r.ok})
        if not r.ok:
            continue
        look = look_at_location(rig, motion, location, looked_for, until=until, looks=len(targets))
        for o in look.objects:
            merged[o.obj] = o
        searched = look.searched or searched
        cover.skip_under(o.obj for o in look.objects)
        for cam in _cameras(rig.pose, targets, rig.spec, motion.body.elevator):
            cover.add(cam, rig.spec)
    objects = tuple(merged.values())
    if searched is not None:
        searched = LocationSearched(motion.t, location, tuple(o.obj for o in objects), looked_for)
    return Look(objects, searched, (), motion.record()), moves


def hidden_objects(
    world: World,
    location: str,
    viewpoints: Sequence[Pose],
    spec: KejiaSpec = DEFAULT_SPEC,
) -> list[str]:
    """The objects on ``location`` that no sweep of its top from any of ``viewpoints``
    (elevator at the top, as findObj looks) shows: in view and in clear sight."""
    loc = world.location(location)
    # a sight line from beside the furniture stays in its room (walls block the rest), so
    # only the objects in that room can stand in it
    here = {x.name for x in world.locations_in(loc.room)}
    world = replace(world, objects=tuple(o for o in world.objects if o.location in here))
    idx, centres = object_centres(world)
    mine = [k for k, i in enumerate(idx) if world.objects[i].location == location]
    if not mine:
        return []
    pts = centres[mine]
    own = np.asarray([idx[k] for k in mine], dtype=np.intp)
    seen = np.zeros(len(mine), dtype=bool)
    targets = sweep_targets(loc)
    for pose in viewpoints:
        for cam in _cameras(pose, targets, spec):
            todo = np.flatnonzero(~seen)
            if todo.size == 0:
                return []
            ok = in_view(cam, pts[todo], spec)
            if ok.any():
                sel = todo[ok]
                clear = line_of_sight(world, cam.position, pts[sel], own_object=own[sel])
                seen[sel[clear]] = True
    return [world.objects[idx[mine[k]]].name for k in np.flatnonzero(~seen)]
